// dta: dynamic multi-robot task allocation toolkit. One program, one subcommand per job.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli_util.h"
#include "app/commands.h"
#include "benchmarks/mpi_transport.h"
#include "model/error.h"

namespace {

// the subcommands each registration function adds to the root, in the order of the help
struct CommandGroup {
  std::initializer_list<std::string_view> names;
  void (*add)(CLI::App& root, const dta::app::GlobalOptions& global);
};

const CommandGroup kGroups[] = {
    {{"scenario"}, dta::app::add_scenario_commands},
    {{"solve", "instance"}, dta::app::add_solve_commands},
    {{"generate", "bench", "reproduce", "merge"}, dta::app::add_bench_commands},
    {{"tune", "eval"}, dta::app::add_tune_commands},
    {{"run", "verify", "utility"}, dta::app::add_run_commands},
    {{"oracle", "gap", "hardness"}, dta::app::add_oracle_commands},
    {{"plot"}, dta::app::add_plot_commands},
    {{"replay"}, dta::app::add_replay_commands},
};

// the subcommand named: the first word that is not a flag (nor the value of --data-dir) and
// comes before any --help; "" when there is none
std::string_view subcommand_word(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    const std::string_view arg = argv[a];
    if (arg == "--data-dir") {
      ++a;
      continue;
    }
    if (arg == "--help" || arg == "-h" || arg == "--help-all" || arg == "--") break;
    if (arg.empty() || arg[0] == '-') continue;
    return arg;
  }
  return "";
}

// Which groups the command line needs (docs/performance.md#start-up): building every
// subcommand's options costs more than many commands' whole work, so only the group of the
// subcommand named is built; `dta --version` alone needs none; anything else (no subcommand, an
// unknown one, --help before it) builds them all, so that the help and the usage errors list
// every one.
std::vector<const CommandGroup*> groups_needed(int argc, char** argv) {
  const std::string_view word = subcommand_word(argc, argv);
  for (const CommandGroup& g : kGroups) {
    for (std::string_view name : g.names) {
      if (name == word) return {&g};
    }
  }
  if (argc > 1 && std::all_of(argv + 1, argv + argc, [](const char* a) { return std::strcmp(a, "--version") == 0; })) {
    return {};
  }
  std::vector<const CommandGroup*> all;
  for (const CommandGroup& g : kGroups) all.push_back(&g);
  return all;
}

// Under an MPI launcher of several ranks only `dta bench` spreads its work over them; any other
// command would run once per rank on the same files (docs/model.md#distributed-runs), so it is
// refused before it starts. Returns the error line, or "" to go on.
std::string refused_under_mpi(int argc, char** argv) {
  const std::string_view word = subcommand_word(argc, argv);
  if (word.empty() || word == "bench") return "";
  dta::LauncherInfo launcher;
  try {
    launcher = dta::launcher_from_env();
  } catch (const dta::Error& e) {
    return e.what();
  }
  if (launcher.size <= 1) return "";
  return std::string(word) + ": runs as one process; under an MPI launcher of " + std::to_string(launcher.size) +
         " ranks (" + launcher.variable + ") only `dta bench` spreads its work over the ranks";
}

}  // namespace

int main(int argc, char** argv) {
  if (const std::string refused = refused_under_mpi(argc, argv); !refused.empty()) {
    std::cerr << "dta: error: " << refused << "\n";
    return 2;
  }
  CLI::App root{"dta: dynamic multi-robot task allocation (utility-function allocators, baselines, oracles)"};
  root.set_version_flag("--version", std::string("dta ") + DTA_VERSION);
  root.require_subcommand(1);

  dta::app::GlobalOptions global;
  root.add_option("--data-dir", global.data_dir,
                  "folder with uav_survey.csv and suitability.csv (default: the shipped data/, or $DTA_DATA_DIR)")
      ->check(CLI::ExistingDirectory);

  for (const CommandGroup* group : groups_needed(argc, argv)) group->add(root, global);
  dta::app::add_value_checks(root);

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end here too, with their text and exit code 0
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return root.exit(e);
    // a command that printed its own errors and asks for this exit code
    if (dynamic_cast<const CLI::RuntimeError*>(&e) != nullptr) return e.get_exit_code();
    // a command line that cannot be run: one line, exit code 2 (bad input is 1)
    std::cerr << "dta: error: " << dta::app::usage_error_line(root, e) << "\n";
    return 2;
  } catch (const dta::Error& e) {
    std::cerr << "dta: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dta: internal error: " << e.what() << "\n";
    return 3;
  }
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "dta: error: writing standard output failed\n";
    return 1;
  }
  return 0;
}
