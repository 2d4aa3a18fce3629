// dta: dynamic multi-robot task allocation toolkit. One program, one subcommand per job.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/error.h"

int main(int argc, char** argv) {
  CLI::App root{"dta: dynamic multi-robot task allocation (utility-function allocators, baselines, oracles)"};
  root.set_version_flag("--version", std::string("dta ") + DTA_VERSION);
  root.require_subcommand(1);

  dta::app::GlobalOptions global;
  root.add_option("--data-dir", global.data_dir,
                  "folder with uav_survey.csv and suitability.csv (default: the shipped data/, or $DTA_DATA_DIR)")
      ->check(CLI::ExistingDirectory);

  dta::app::add_scenario_commands(root, global);
  dta::app::add_solve_commands(root, global);
  dta::app::add_bench_commands(root, global);
  dta::app::add_tune_commands(root, global);
  dta::app::add_run_commands(root, global);
  dta::app::add_oracle_commands(root, global);
  dta::app::add_plot_commands(root, global);
  dta::app::add_replay_commands(root, global);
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
