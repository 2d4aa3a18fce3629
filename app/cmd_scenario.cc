// `dta scenario check FILE...` and `dta scenario show FILE`: parse, validate, summarise and
// print scenario files (docs/model.md#scenario-files).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/lists.h"
#include "model/capability_data.h"
#include "model/config.h"
#include "model/error.h"
#include "model/scenario.h"
#include "model/scenario_summary.h"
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

// what scenario files are read and noted against, from one read of the configuration: the
// area of a file without `area<w,h>.` (--area, else the configuration's, else 800x600) and the
// horizon (`max_cycles` when positive, else the configuration's AppMaxCycles, else 10000)
struct ScenarioSettings {
  Area area;
  int max_cycles = StudyConfig{}.max_cycles;
};

ScenarioSettings scenario_settings(const AreaFlags& flags, int max_cycles) {
  ScenarioSettings s;
  if (!flags.config.empty()) {
    const StudyConfig config = read_config_file(flags.config, ConfigOptions{.normalize_weights = flags.normalize});
    if (!config.ignored_keys.empty()) {
      std::cerr << "dta: note: " << flags.config << ": ignored keys of the study's GUI and logging: "
                << join_names(config.ignored_keys) << "\n";
    }
    s.area = config.area;
    s.max_cycles = config.max_cycles;
  }
  if (!flags.area.empty()) s.area = parse_area(flags.area);
  if (max_cycles > 0) s.max_cycles = max_cycles;
  return s;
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
      const ScenarioSettings settings = scenario_settings(opts->flags, opts->max_cycles);
      const CapabilityData data = load_data(global);
      const UtilityFunction uf(UtilityParams{}, data);
      const std::size_t invalid =
          check_scenario_files(opts->files, settings.area, settings.max_cycles, uf, std::cout, std::cerr);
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
      const Area area = scenario_settings(opts->flags, 0).area;
      std::cout << write_scenario(read_scenario_file(opts->file, area), area);
    });
  }
}

}  // namespace dta::app
