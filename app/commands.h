// Each subcommand group registers itself on the root CLI11 app. Callbacks throw dta::Error
// for bad input; main() prints it as one line and exits non-zero.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace dta::app {

// options every subcommand can see
struct GlobalOptions {
  std::string data_dir;  // --data-dir: survey and suitability files (default: the shipped data/)
};

void add_scenario_commands(CLI::App& root, const GlobalOptions& global);
// `dta solve kp|mkp FILE` and `dta instance generate` (cmd_solve.cc)
void add_solve_commands(CLI::App& root, const GlobalOptions& global);
// generate, bench, reproduce, merge (app/cmd_bench.cc)
void add_bench_commands(CLI::App& root, const GlobalOptions& global);

// run, verify, utility (app/cmd_run.cc)
void add_run_commands(CLI::App& root, const GlobalOptions& global);
// oracle, gap, hardness (app/cmd_oracle.cc)
void add_oracle_commands(CLI::App& root, const GlobalOptions& global);
// tune, eval (app/cmd_tune.cc)
void add_tune_commands(CLI::App& root, const GlobalOptions& global);
// plot (app/cmd_plot.cc)
void add_plot_commands(CLI::App& root, const GlobalOptions& global);
// replay (app/cmd_replay.cc)
void add_replay_commands(CLI::App& root, const GlobalOptions& global);

}  // namespace dta::app
