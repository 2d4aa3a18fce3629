// `dta run`, `dta verify`, `dta utility`: the simulator from the command line (docs/model.md#simulation, #metrics, #verification-scenarios).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/allocator_flags.h"
#include "app/sim_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "benchmarks/run_batch.h"
#include "model/error.h"
#include "model/file_io.h"
#include "model/scenario.h"
#include "sim/sim_setup.h"
#include "sim/utility_table.h"
#include "sim/verification.h"

namespace dta::app {

namespace {

struct RunFlags {
  std::vector<std::string> scenarios;
  std::string allocators;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string format = "csv";
  std::string out;
  std::string trace;
  bool no_progress = false;
  bool quiet = false;
  SimFlags sim;
};

void do_run(const RunFlags& f, const GlobalOptions& global) {
  if (f.format != "csv" && f.format != "json") throw Error("--format must be csv or json, not '" + f.format + "'");
  std::ostream none(nullptr);  // --quiet: the notes go nowhere
  const SimSetup setup = make_setup(f.sim, f.quiet ? none : std::cerr);
  RunBatchSpec spec;
  spec.files = f.scenarios.empty() ? setup.scenarios_from_config : f.scenarios;
  if (spec.files.empty()) throw Error("no scenario: name scenario files, or a --config with ScenarioFileName.N keys");
  spec.allocators = choose_allocators(f.allocators, setup.allocators_from_config);
  check_distinct_files(scenario_inputs(spec.files, f.sim.setup), {{"--out", f.out}, {"--trace", f.trace}});
  const CapabilityData data = load_data(global);
  spec.area = setup.area;
  spec.options = setup.options;
  spec.seed = f.seed;
  spec.threads = f.threads;
  spec.json = f.format == "json";
  spec.trace = !f.trace.empty();
  spec.progress = !f.no_progress && !f.quiet;
  const RunBatchOutput out = run_batch(spec, data);
  if (f.out.empty()) std::cout << out.results;
  else write_file_atomically(f.out, out.results);
  if (spec.trace) write_file_atomically(f.trace, out.trace);
}

struct VerifyFlags {
  std::string dir;
  SimFlags sim;
};

struct UtilityFlags {
  std::string scenario;
  std::int64_t robot = 0;
  int time = 0;
  std::string allocator = "uf";
  std::uint64_t seed = 1;
  SimFlags sim;
};

}  // namespace

void add_run_commands(CLI::App& root, const GlobalOptions& global) {
  {
    auto f = std::make_shared<RunFlags>();
    CLI::App* cmd = root.add_subcommand("run", "simulate scenarios with allocators; one row (CSV) or object (JSON) per run");
    cmd->add_option("SCENARIO", f->scenarios, "scenario files (default: the config's ScenarioFileName.N)");
    cmd->add_option("--allocator", f->allocators,
                    "allocators, comma separated, or all (the study's four: uf, rs, cnp, ks); by name or the "
                    "study's class name:" + allocators_help());
    add_run_seed_option(cmd, f->seed);
    cmd->add_option("--threads", f->threads, "runs at once, 0: one per core (results are the same for any count)")
        ->default_val(1)
        ->check(CLI::Range(0, 4096));
    cmd->add_option("--format", f->format, "csv or json")->default_val("csv");
    cmd->add_option("--out", f->out, "write the results here (default: standard output)");
    cmd->add_option("--trace", f->trace, "write the event log (cycle, event, robot, task, x, y) as CSV here");
    cmd->add_flag("--no-progress", f->no_progress,
                  "no progress line (shown on standard error when it is a terminal and there are several files)");
    cmd->add_flag("--quiet", f->quiet, "the results only: no progress line and no notes on standard error");
    add_sim_flags(cmd, f->sim);
    cmd->callback([f, &global] { do_run(*f, global); });
  }
  // dta verify
  {
    auto f = std::make_shared<VerifyFlags>();
    CLI::App* cmd = root.add_subcommand("verify", "run the eight verification scenarios of docs/model.md#verification-scenarios with UF; PASS/FAIL each");
    cmd->add_option("--dir", f->dir, "folder with the scenario files (default: DATA_DIR/verification)")
        ->check(CLI::ExistingDirectory);
    add_sim_flags(cmd, f->sim);
    cmd->callback([f, &global] {
      const SimSetup setup = make_setup(f->sim);
      const std::string dir = f->dir.empty() ? data_dir(global) + "/verification" : f->dir;
      verify_folder(dir, load_data(global), setup.options, setup.area, std::cout);
    });
  }
  // dta utility
  {
    auto f = std::make_shared<UtilityFlags>();
    CLI::App* cmd = root.add_subcommand("utility", "a robot's utility table at one cycle: every term, eligibility, target");
    cmd->add_option("--scenario", f->scenario, "scenario file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--robot", f->robot, "robot id as the scenario writes it (n of UAV<n>)")->required();
    cmd->add_option("--time", f->time, "cycle: the table is the robot's decision in that cycle")->required();
    cmd->add_option("--allocator", f->allocator, "whose run to replay up to that cycle (default uf):" + allocators_help());
    add_run_seed_option(cmd, f->seed);
    add_sim_flags(cmd, f->sim);
    cmd->callback([f, &global] {
      const SimSetup setup = make_setup(f->sim);
      const AllocatorKind kind = parse_allocator(f->allocator);
      const CapabilityData data = load_data(global);
      const Scenario scenario = read_scenario_file(f->scenario, setup.area);
      write_utility_table(scenario, data, kind, setup.options, f->seed, f->robot, f->time, std::cout);
    });
  }
}

}  // namespace dta::app
