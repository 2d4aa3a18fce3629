// `dta replay SCENARIO --allocator uf[,cnp...]`: a self-contained HTML page animating the runs.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/capability_data.h"
#include "model/error.h"
#include "model/generator.h"
#include "model/scenario.h"
#include "plots/replay.h"
#include "sim/allocator.h"
#include "sim/run.h"

namespace dta::app {

namespace {

struct ReplayArgs {
  std::string scenario;
  std::string allocators = "uf";
  std::string out = "run.html";
  std::uint64_t seed = 1;
  int max_cycles = 10000;
};

void run_replay(const ReplayArgs& a, const GlobalOptions& global) {
  SimOptions options;
  options.max_cycles = a.max_cycles;
  options.validate();
  const CapabilityData data = load_data(global);
  const Scenario scenario = read_scenario_file(a.scenario);
  std::vector<ReplayRun> runs;
  for (AllocatorKind kind : parse_allocator_list(a.allocators)) {
    TraceCollector trace;
    const RunResult result = run(scenario, data, kind, options, a.seed, &trace);
    runs.push_back({std::string(to_string(kind)), std::move(trace.events), result.metrics, trace.messages.groups()});
  }
  write_file_atomically(a.out, replay_html(scenario, runs, options.endurance), false);
  std::cout << "replay: " << runs.size() << " run(s) of " << scenario.robots().size() << " robots and "
            << scenario.tasks().size() << " tasks in " << a.out << "\n";
}

}  // namespace

void add_replay_commands(CLI::App& root, const GlobalOptions& global) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = root.add_subcommand("replay", "write a self-contained HTML page animating a run (or several side by side)");
  cmd->add_option("scenario", args->scenario, "the scenario file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--allocator", args->allocators, "allocators, comma separated (uf, rs, cnp, ks)")->default_val("uf");
  cmd->add_option("--out", args->out, "the HTML file")->default_val("run.html");
  cmd->add_option("--seed", args->seed, "run seed")->default_val(1);
  cmd->add_option("--max-cycles", args->max_cycles, "cycles simulated at most")->default_val(10000)->check(CLI::Range(1, 100000000));
  cmd->callback([args, &global] { run_replay(*args, global); });
}

}  // namespace dta::app
