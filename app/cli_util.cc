#include "app/cli_util.h"


#include "model/error.h"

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

}  // namespace dta::app
