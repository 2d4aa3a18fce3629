// `dta replay SCENARIO --allocator uf[,cnp...]`: a self-contained HTML page animating the runs.
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "app/sim_flags.h"
#include "benchmarks/run_batch.h"
#include "model/capability_data.h"
#include "model/error.h"
#include "model/file_io.h"
#include "model/scenario.h"
#include "plots/replay.h"
#include "sim/allocator.h"
#include "sim/allocator_registry.h"
#include "sim/run.h"

namespace dta::app {

namespace {

struct ReplayArgs {
  std::string scenario;
  std::string allocators;
  std::string out = "run.html";
  std::uint64_t seed = 1;
  bool quiet = false;  // no "replay: ..." line, no notes
  SimFlags sim;
};

void run_replay(const ReplayArgs& a, const GlobalOptions& global) {
  std::ostringstream dropped;  // --quiet: no notes
  const SimSetup setup = make_setup(a.sim, a.quiet ? static_cast<std::ostream&>(dropped) : std::cerr);
  check_distinct_files(scenario_inputs({a.scenario}, a.sim.setup), {{"--out", a.out}});
  const CapabilityData data = load_data(global);
  const Scenario scenario = read_scenario_file(a.scenario, setup.area);
  // --allocator, else the configuration's MobileRobotType, else UF alone (a page of all four is
  // one flag away)
  const std::vector<AllocatorKind> kinds = a.allocators.empty() && setup.allocators_from_config.empty()
                                               ? std::vector<AllocatorKind>{AllocatorKind::Utility}
                                               : choose_allocators(a.allocators, setup.allocators_from_config);
  std::vector<ReplayRun> runs;
  for (AllocatorKind kind : kinds) {
    TraceCollector trace;
    const RunResult result = run(scenario, data, kind, setup.options, a.seed, &trace);
    runs.push_back({std::string(allocator_info(kind).label), std::move(trace.events), result.metrics, trace.messages.groups()});
  }
  write_file_atomically(a.out, replay_html(scenario, runs, setup.options.endurance), false);
  if (a.quiet) return;
  std::cout << "replay: " << runs.size() << " run(s) of " << scenario.robots().size() << " robots and "
            << scenario.tasks().size() << " tasks in " << a.out << "\n";
}

}  // namespace

void add_replay_commands(CLI::App& root, const GlobalOptions& global) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = root.add_subcommand("replay", "write a self-contained HTML page animating a run (or several side by side)");
  cmd->add_option("scenario", args->scenario, "the scenario file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--allocator", args->allocators,
                  "allocators, comma separated, or all (default: the configuration's MobileRobotType, else uf):" +
                      allocators_help());
  cmd->add_option("--out", args->out, "the HTML file")->default_val("run.html");
  add_run_seed_option(cmd, args->seed);
  cmd->add_flag("--quiet", args->quiet, "print nothing (errors aside)");
  add_sim_flags(cmd, args->sim);
  cmd->callback([args, &global] { run_replay(*args, global); });
}

}  // namespace dta::app
