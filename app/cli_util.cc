#include "app/cli_util.h"

#include <iostream>


#include "model/error.h"
#include "model/names.h"

namespace dta::app {

void add_setting_flags(CLI::App* cmd, SimSetupFlags& f) {
  cmd->add_option("--config", f.config,
                  "a study configuration file (docs/model.md#configuration-files): weights, components, m, s, D_max, "
                  "speed, endurance, cycles, area, CNP period; `dta tune` writes one (best.cfg)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", f.sets,
                  "NAME=VALUE after the configuration, repeatable: w_d, w_p, w_s, w_r, m, s, d_max, cnp_period")
      ->expected(1)  // one value per --set, so a scenario file after it stays a scenario file
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--normalize-weights", f.normalize_weights,
                "scale the four weights (after --config and --set) to sum to 1");
}

std::vector<NamedPath> scenario_inputs(const std::vector<std::string>& scenarios, const SimSetupFlags& setting) {
  std::vector<NamedPath> inputs;
  for (const std::string& file : scenarios) inputs.push_back({"the scenario file", file});
  if (!setting.config.empty()) inputs.push_back({"the configuration", setting.config});
  return inputs;
}

void add_run_seed_option(CLI::App* cmd, std::uint64_t& seed) {
  cmd->add_option("--run-seed", seed, "seed of the runs (RS streams, message loss)")->default_val(1);
  add_deprecated_option(cmd, "--seed", "--run-seed", seed);
}

void deprecation_note(const std::string& old_name, const std::string& new_name) {
  std::cerr << "dta: note: " << old_name << " is deprecated; use " << new_name << "\n";
}

std::string data_dir(const GlobalOptions& global) {
  return global.data_dir.empty() ? default_data_dir() : global.data_dir;
}

CapabilityData load_data(const GlobalOptions& global) { return CapabilityData::load(data_dir(global)); }

void add_value_checks(CLI::App& app) {
  // (an empty name keeps the help text as it was)
  const CLI::Validator non_empty(
      [](std::string& value) -> std::string {
        return value.find_first_not_of(" \t") == std::string::npos ? "must not be empty" : std::string();
      },
      "", "");
  const CLI::Validator non_negative(
      [](std::string& value) -> std::string {
        const std::size_t first = value.find_first_not_of(" \t");
        if (first != std::string::npos && value[first] == '-') {
          return "must be a non-negative integer, got '" + value + "'";
        }
        return {};
      },
      "", "");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0) continue;  // a flag: no value to check
    // first of the option's validators, so an empty value is named as such rather than as out
    // of range or not a number: Option::check appends, Option::transform(Validator) inserts at the
    // front and keeps the validator as given (here non-modifying: it sees a copy of the value)
    option->transform(CLI::Validator(non_empty).non_modifying());
    if (option->get_type_name().rfind("UINT", 0) == 0) option->check(non_negative);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_value_checks(*sub);
}

namespace {

// "dta run", the command line of `app` from the root
std::string command_path(const CLI::App* app) {
  std::string path;
  for (const CLI::App* a = app; a != nullptr; a = a->get_parent()) {
    path = (a->get_parent() == nullptr ? std::string("dta") : a->get_name()) + (path.empty() ? "" : " ") + path;
  }
  return path;
}

// the nearest of `names` to `word` (model/names.h's rule), or empty
std::string nearest(const std::vector<std::string>& names, const std::string& word) {
  std::vector<NamedValue<int>> table;
  for (const std::string& n : names) table.push_back({0, {n}, ""});
  return std::string(near_miss(table, word));
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string usage_error_line(CLI::App& root, const CLI::ParseError& error) {
  // the deepest subcommand the parse reached
  CLI::App* app = &root;
  for (std::vector<CLI::App*> parsed = app->get_subcommands(); !parsed.empty(); parsed = app->get_subcommands()) {
    app = parsed.front();
  }
  const std::string where = command_path(app);
  std::string message = error.what();
  const std::vector<std::string> left = app->remaining();
  const std::vector<CLI::App*> subs = app->get_subcommands([](CLI::App*) { return true; });
  const bool extras = dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr;
  // CLI11 reports a missing subcommand before the words it could not place
  const bool no_subcommand = dynamic_cast<const CLI::RequiredError*>(&error) != nullptr && !subs.empty() &&
                             app->get_subcommands().empty() && message.find("subcommand") != std::string::npos;
  std::vector<std::string> sub_names;
  for (const CLI::App* sub : subs) sub_names.push_back(sub->get_name());
  const std::string word = left.empty() ? std::string() : left.front();
  if (extras && word.size() > 1 && word[0] == '-') {
    std::vector<std::string> flags;
    for (const CLI::Option* o : app->get_options()) {
      for (const std::string& n : o->get_lnames()) flags.push_back("--" + n);
    }
    const std::string name = word.substr(0, word.find('='));
    message = "unknown flag '" + name + "' of `" + where + "`";
    if (const std::string guess = nearest(flags, name); !guess.empty()) message += "; did you mean '" + guess + "'?";
  } else if ((extras || no_subcommand) && !subs.empty() && !word.empty() && word[0] != '-') {
    message = "unknown subcommand '" + word + "' of `" + where + "` (valid: " + joined(sub_names) + ")";
    if (const std::string guess = nearest(sub_names, word); !guess.empty()) message += "; did you mean '" + guess + "'?";
  } else if (no_subcommand) {
    message = "`" + where + "` needs a subcommand: " + joined(sub_names);
  } else if (message.rfind(": ", 0) == 0) {
    // CLI11 names a hidden option (an old spelling) by an empty name: the one given is it
    for (const CLI::Option* o : app->get_options()) {
      if (o->get_group().empty() && o->count() > 0 && !o->get_lnames().empty()) {
        message = "--" + o->get_lnames().front() + message;
        break;
      }
    }
  }
  return message + " (see `" + where + " --help`)";
}

}  // namespace dta::app
