// `dta scenario check FILE...` and `dta scenario show FILE`: parse, validate, summarise and
// print scenario files (docs/model.md#scenario-files).
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/capability_data.h"
#include "model/config.h"
#include "model/error.h"
#include "model/scenario.h"
#include "model/utility.h"

namespace dta::app {

namespace {

// flags shared by the scenario subcommands
struct AreaFlags {
  std::string area;        // --area WxH
  std::string config;      // --config FILE
  bool normalize = false;  // --normalize-weights
};

void add_area_flags(CLI::App* cmd, AreaFlags& flags) {
  cmd->add_option(
      "--area", flags.area,
      "area WxH that scenario coordinates are checked against when a file has no area<w,h> "
      "(default: the configuration's World.Width x World.Height, else 800x600)");
  cmd->add_option("--config", flags.config, "configuration file (docs/model.md#configuration-files) giving the default area");
  cmd->add_flag("--normalize-weights", flags.normalize,
                "scale the configuration's utility weights to sum to 1 instead of rejecting them");
}


// the area a file without `area<w,h>.` is checked against: --area, else the configuration's, else
// 800x600
Area default_area(const AreaFlags& flags) {
  Area area;
  if (!flags.config.empty()) {
    StudyConfig config =
        read_config_file(flags.config, ConfigOptions{.normalize_weights = flags.normalize});
    if (!config.ignored_keys.empty()) {
      std::string keys;
      for (const std::string& k : config.ignored_keys) keys += (keys.empty() ? "" : ", ") + k;
      std::cerr << "dta: note: " << flags.config
                << ": ignored keys of the study's GUI and logging: " << keys << "\n";
    }
    area = config.area;
  }
  if (!flags.area.empty()) area = parse_area(flags.area);
  return area;
}

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string number(double v) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// one line: robots, tasks, events by kind, time span, capabilities, tasks no robot can do
std::string summary(const Scenario& s, const UtilityFunction& uf) {
  std::size_t kinds[5] = {0, 0, 0, 0, 0};
  for (const Event& e : s.events()) ++kinds[e.body.index()];
  CapabilitySet robot_caps, task_caps;
  for (const Robot& r : s.robots())
    robot_caps = CapabilitySet::from_bits(robot_caps.bits() | r.capabilities.bits());
  for (const Task& t : s.tasks())
    task_caps = CapabilitySet::from_bits(task_caps.bits() | t.required.bits());
  // tasks that no robot of the scenario is suitable for (S <= 0 for every robot)
  std::vector<TaskId> orphans;
  for (const Task& t : s.tasks()) {
    bool anyone = false;
    for (const Robot& r : s.robots())
      anyone = anyone || uf.suitability(r.capabilities, t.required) > 0.0;
    if (!anyone) orphans.push_back(t.id);
  }
  std::string line =
      count(s.robots().size(), "robot", "robots") + ", " +
      count(s.tasks().size(), "task", "tasks") + ", " +
      count(s.events().size(), "event", "events") + " (" + std::to_string(kinds[0]) + " enters, " +
      std::to_string(kinds[1]) + " appears, " + std::to_string(kinds[2]) + " generates, " +
      std::to_string(kinds[3]) + " fails, " + std::to_string(kinds[4]) + " transmitted), time " +
      number(s.events().front().time) + " to " + number(s.events().back().time) + ", area " +
      number(s.area().width) + "x" + number(s.area().height) + ", capabilities: robots " +
      (robot_caps.empty() ? "none" : to_file_list(robot_caps)) + "; tasks " +
      (task_caps.empty() ? "none" : to_file_list(task_caps));
  if (!orphans.empty()) {
    line += "; " + count(orphans.size(), "task", "tasks") + " no robot can do (";
    for (std::size_t i = 0; i < orphans.size() && i < 5; ++i) {
      line += (i ? ", T<" : "T<") + std::to_string(orphans[i].value) + ">";
    }
    line += orphans.size() > 5 ? ", ...)" : ")";
  }
  return line;
}


}  // namespace

void add_scenario_commands(CLI::App& root, const GlobalOptions& global) {
  CLI::App* scenario = root.add_subcommand("scenario", "check and show scenario files (docs/model.md#scenario-files)");
  scenario->require_subcommand(1);

  // dta scenario check FILE...
  {
    struct CheckOptions {
      std::vector<std::string> files;
      AreaFlags flags;
      int max_cycles = 0;  // 0: the configuration's AppMaxCycles, else 10000
    };
    auto opts = std::make_shared<CheckOptions>();
    CLI::App* check = scenario->add_subcommand(
        "check",
        "parse and validate scenario files; print one line per file (a summary, or the error as "
        "file:line:column: message); exit 0 only if all are valid");
    check->add_option("FILE", opts->files, "scenario files (- reads standard input)")->required();
    add_area_flags(check, opts->flags);
    check->add_option("--max-cycles", opts->max_cycles,
                      "the horizon that commands are noted against (default: the configuration's AppMaxCycles, else "
                      "10000)")
        ->check(CLI::Range(1, 2147483647));
    check->callback([opts, &global] {
      const Area area = default_area(opts->flags);
      int horizon = opts->max_cycles;
      if (horizon == 0) {
        horizon = opts->flags.config.empty()
                      ? StudyConfig{}.max_cycles
                      : read_config_file(opts->flags.config, ConfigOptions{.normalize_weights = opts->flags.normalize}).max_cycles;
      }
      const CapabilityData data = load_data(global);
      const UtilityFunction uf(UtilityParams{}, data);
      std::size_t invalid = 0;
      for (const std::string& file : opts->files) {
        try {
          Scenario s = read_scenario_file(file, area);
          std::cout << file << ": valid: " << summary(s, uf) << "\n";
          // what no allocator can use: commands past the horizon, tasks sent to failed robots
          for (const std::string& note : scenario_notes(s, horizon)) std::cerr << "dta: note: " << file << ": " << note << "\n";
        } catch (const Error& e) {
          ++invalid;
          std::cout << e.what() << "\n";
        }
      }
      if (invalid > 0) {
        std::cout.flush();
        std::cerr << "dta: error: " << invalid << " of " << opts->files.size()
                  << " scenario files are invalid\n";
        throw CLI::RuntimeError(1);
      }
    });
  }

  // dta scenario show FILE
  {
    struct ShowOptions {
      std::string file;
      AreaFlags flags;
    };
    auto opts = std::make_shared<ShowOptions>();
    CLI::App* show = scenario->add_subcommand(
        "show",
        "print a scenario file in canonical form (one command a line, shortest exact numbers; "
        "area<w,h>. first when the area is not the default)");
    show->add_option("FILE", opts->file, "scenario file (- reads standard input)")->required();
    add_area_flags(show, opts->flags);
    show->callback([opts] {
      const Area area = default_area(opts->flags);
      std::cout << write_scenario(read_scenario_file(opts->file, area), area);
    });
  }
}

}  // namespace dta::app
