// `dta generate`, `dta bench`, `dta merge`: the study's scenario generator and experiments.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "app/sim_flags.h"
#include "benchmarks/bench_results.h"
#include "benchmarks/harness.h"
#include "benchmarks/mpi_transport.h"
#include "benchmarks/reproduction.h"
#include "benchmarks/suites.h"
#include "model/file_io.h"
#include "model/generator.h"
#include "model/lists.h"
#include "plots/plots.h"
#include "sim/allocator_registry.h"
#include "sim/parallel.h"
#include "sim/sim_setup.h"

namespace dta::app {

namespace {

// `dta generate`: the generator's options from the flags, the files into --out
struct GenerateArgs {
  GenerateFlags flags;
  std::string out = ".";
  bool quiet = false;  // no "wrote ..." line
};

void run_generate(const GenerateArgs& a, const GlobalOptions& global) {
  const GeneratorOptions o = generator_options_of(a.flags);
  const CapabilityData data = load_data(global);
  const auto entries = generate_to_directory(o, data, a.out);
  if (a.quiet) return;
  std::cout << "wrote " << entries.size() << " scenarios (" << o.family.name() << ", seed " << o.seed
            << ") and manifest.csv to " << a.out << "\n";
}

struct BenchArgs {
  std::string suite = "comparison";
  std::string families;     // --family: comma list (empty: the suite's)
  std::string tasks;        // --tasks
  std::string robots;       // --robots
  std::string allocators;   // --allocator
  int count = 0;            // --count: scenarios per set (0: the suite's)
  int threads = 0;
  std::uint64_t seed = 1;
  std::string out;
  std::string scenarios;
  std::string shard = "0/1";
  std::string format = "md";  // what goes to standard output: md tables, csv runs, json aggregates
  std::optional<double> appear_window;  // --appear-window (empty: the generator's default)
  SimSetupFlags setting;  // --config, --set, --normalize-weights and the run options
  bool no_progress = false;
  bool quiet = false;
  bool plots = false;  // --plots: draw the charts into OUT/plots at the end
  bool mpi = false;    // --mpi: use the MPI plugin even without a launcher's variables
  AllocatorFlags allocator;  // communication range and the baselines' parameters
};

// the suite with the grid of the flags
SuiteDef chosen_suite(const BenchArgs& a) {
  SuiteGrid grid;
  if (!a.families.empty()) grid.families = split_names(a.families);
  if (!a.tasks.empty()) grid.task_counts = parse_count_list(a.tasks, "--tasks");
  if (!a.robots.empty()) grid.robot_counts = parse_count_list(a.robots, "--robots");
  if (!a.allocators.empty()) grid.allocators = parse_allocator_list(a.allocators);
  return choose_grid(find_suite(a.suite), grid);
}

void run_bench_command(const BenchArgs& a, const GlobalOptions& global) {
  const auto t0 = std::chrono::steady_clock::now();
  // under an MPI launcher: the job's ranks (docs/model.md#distributed-runs); finalized on return
  const std::unique_ptr<Transport> mpi = open_mpi_transport(a.mpi);
  const bool distributed = mpi != nullptr && mpi->size() > 1;
  const SuiteDef suite = chosen_suite(a);
  SuiteRunOptions opts;
  std::vector<std::string> plot_methods;  // PlotMethodNames.N of --config that name charts
  opts.scenarios_per_set = a.count;
  opts.seed = a.seed;
  opts.scenarios_dir = a.scenarios;
  if (a.appear_window) opts.appear_window = *a.appear_window;
  const SimSetupFlags& setting = a.setting;
  if (!setting.config.empty()) {
    std::ostringstream dropped;  // --quiet: no notes
    plot_methods = chart_methods_of(read_bench_config(setting.config, setting.normalize_weights, suite, opts,
                                                      a.quiet ? static_cast<std::ostream&>(dropped) : std::cerr));
  }
  apply_sets(setting.sets, setting.normalize_weights, opts.sim);
  apply_run_flags(setting, opts.sim);
  apply_allocator_flags(a.allocator, opts.sim);
  HarnessOptions h;
  h.threads = a.threads;
  // a rank is a process on a core of its own: one worker each unless --threads says otherwise
  if (distributed && h.threads == 0) h.threads = 1;
  if (distributed) h.transport = mpi.get();
  h.shard = parse_shard(a.shard);
  h.progress = !a.no_progress && !a.quiet;
  h.out_dir = a.out;
  if (h.out_dir.empty()) {
    h.out_dir = "bench-" + suite.name;
    if (h.shard.count > 1) h.out_dir += "-shard" + std::to_string(h.shard.index) + "of" + std::to_string(h.shard.count);
  }
  const CapabilityData data = load_data(global);
  const BenchPlan plan = make_plan(suite, opts);
  if (distributed && mpi->rank() == 0) {
    print_on_sigterm("dta: error: bench " + suite.name +
                     ": stopped by the MPI launcher (did a rank die?); the runs "
                     "finished so far are in " +
                     h.out_dir +
                     "/runs.log: run the same command again, with any "
                     "number of ranks, to resume\n");
  }
  const HarnessReport r = run_bench(plan, data, make_runner(suite, opts, data), h);
  if (distributed && mpi->rank() != 0) return;  // rank 0 writes and prints
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // csv and json keep standard output to the data; the summary line goes to stderr then
  std::ostream& summary = a.format == "md" ? std::cout : std::cerr;
  if (a.format == "csv") std::cout << r.outputs.runs_csv;
  else if (a.format == "json") std::cout << r.outputs.aggregates_json;
  else if (!a.quiet) std::cout << r.outputs.tables_md << "\n";
  char line[512];
  const std::string workers = distributed ? std::to_string(r.ranks) + " MPI ranks x " +
                                                std::to_string(h.threads) + " threads (" +
                                                std::to_string(r.chunks) + " chunks handed out)"
                                          : std::to_string(worker_count(a.threads)) + " threads";
  std::snprintf(
      line, sizeof line,
      "bench %s: %zu runs (%zu run now, %zu resumed%s) in %.2f s wall time, %.0f runs/s on %s; "
      "outputs in %s\n",
      suite.name.c_str(), r.jobs, r.ran, r.resumed,
      r.dropped_lines ? (", " + std::to_string(r.dropped_lines) + " torn log lines redone").c_str()
                      : "",
      wall, wall > 0.0 ? static_cast<double>(r.ran) / wall : 0.0, workers.c_str(),
      h.out_dir.c_str());
  summary << line;
  if (a.plots) {
    PlotOptions po;
    po.out_dir = h.out_dir + "/plots";
    po.methods = plot_methods;
    const PlotReport pr = plot_results(h.out_dir, po);
    summary << "plots: " << pr.images.size() << " charts in " << po.out_dir << "\n";
  }
}

// `dta reproduce`: the suites behind the study's tables, then the report beside its numbers
struct ReproduceArgs {
  ReproductionSpec spec;
  std::string study;  // the study's numbers (default: DATA_DIR/study/results.json)
  bool no_progress = false;
  bool quiet = false;
};

void run_reproduce(ReproduceArgs a, const GlobalOptions& global) {
  a.spec.progress = !a.no_progress && !a.quiet;
  const std::string study_file = a.study.empty() ? data_dir(global) + "/study/results.json" : a.study;
  std::string command = "dta reproduce";
  if (a.spec.scenarios_per_set > 0) command += " --count " + std::to_string(a.spec.scenarios_per_set);
  if (a.spec.seed != 1) command += " --seed " + std::to_string(a.spec.seed);
  if (a.spec.sensitivity) command += " --sensitivity";
  const std::string md = run_reproduction(a.spec, load_data(global), read_file_text(study_file), study_file, command);
  if (!a.quiet) std::cout << md;
  std::cout << "reproduce: report in " << a.spec.out_dir << "/reproduction.md, runs in " << a.spec.out_dir
            << "/{comparison,knapsack,weights,proximity" << (a.spec.sensitivity ? ",sensitivity" : "") << "}\n";
}

void run_merge(const std::vector<std::string>& dirs, const std::string& out, bool quiet) {
  const BenchOutputs merged = merge_results(dirs);
  make_output_folder(out);
  write_outputs(out, merged);
  if (!quiet) std::cout << merged.tables_md << "\n";
  const std::size_t rows = static_cast<std::size_t>(std::count(merged.runs_csv.begin(), merged.runs_csv.end(), '\n')) - 1;
  std::cout << "merged " << rows << " runs from " << dirs.size() << " folders into " << out << "\n";
}

}  // namespace

void add_bench_commands(CLI::App& root, const GlobalOptions& global) {
  // generate
  auto gen_args = std::make_shared<GenerateArgs>();
  CLI::App* gen = root.add_subcommand(
      "generate", "write random scenarios (docs/model.md#scenario-generation) and a manifest (also the study's form: TASKS ROBOTS CAPS CENTRAL)");
  gen->add_option("args", gen_args->flags.positional, "the study's positional form: TASKS ROBOTS CAPS CENTRAL(0|1)");
  // an option given with an empty value is an error, not the default
  const CLI::Validator not_empty([](std::string& v) { return v.empty() ? std::string("empty value") : std::string(); },
                                 "", "not empty");
  gen->add_option("--tasks", gen_args->flags.tasks, "task counts, comma separated (default 1,2,5,10,25,50,100)")
      ->check(not_empty);
  gen->add_option("--robots", gen_args->flags.robots, "robot counts, comma separated (default 1,2,5,10)")->check(not_empty);
  gen->add_option("--family", gen_args->flags.caps, "BOMB or another capability (homogeneous), ANY, or MULTI")
      ->check(not_empty);
  add_deprecated_option(gen, "--caps", "--family", gen_args->flags.caps)->check(not_empty);
  gen->add_flag("--central", gen_args->flags.central, "robots start at the area's centre");
  gen->add_option("--count", gen_args->flags.count, "scenarios per (tasks, robots) set")->default_val(50)->check(CLI::Range(1, 999999));
  gen->add_option("--seed", gen_args->flags.seed, "base seed")->default_val(1);
  gen->add_option("--area", gen_args->flags.area, "area WIDTHxHEIGHT (default 800x600)");
  gen->add_option("--appear-window", gen_args->flags.appear_window,
                  "tasks appear uniformly in [0, W) cycles (default 2500); the same draws, the appear times scaled");
  gen->add_option("--out", gen_args->out, "output folder (default: the current folder)");
  gen->add_flag("--quiet", gen_args->quiet, "print nothing (errors aside)");
  gen->callback([gen_args, &global] { run_generate(*gen_args, global); });

  // bench
  auto bench_args = std::make_shared<BenchArgs>();
  std::string suite_help = "SUITE:";
  for (const SuiteDef& s : suites()) suite_help += "\n  " + s.name + ": " + s.description;
  CLI::App* bench = root.add_subcommand(
      "bench", "run one of the study's experiments in parallel (resumable); the grid flags change the suite's");
  bench->add_option("suite", bench_args->suite, suite_help + "\n(default: comparison)");
  bench->add_option("--family", bench_args->families,
                    "families, comma separated (default: the suite's): homogeneous, random, central, multi, or the "
                    "generator's BOMB (or another capability), ANY, MULTI, each optionally with _central");
  bench->add_option("--tasks", bench_args->tasks, "task counts, comma separated (default: the suite's, 1,2,5,10,25,50,100)");
  bench->add_option("--robots", bench_args->robots, "robot counts, comma separated (default: the suite's, 1,2,5,10)");
  bench->add_option("--count", bench_args->count, "scenarios per (tasks, robots) set (default: the suite's, 50)")
      ->check(CLI::Range(1, 999999));
  add_deprecated_option(bench, "--scenarios-per-set", "--count", bench_args->count)->check(CLI::Range(1, 999999));
  bench->add_option("--allocator", bench_args->allocators,
                    "allocators, comma separated, in column order: the suite's variants of each (all of `weights` "
                    "for uf), else the allocator as it is (default: the suite's); all: the study's four:" +
                        allocators_help());
  bench->add_option("--threads", bench_args->threads, "worker threads (default: one per core)")->check(CLI::Range(0, 4096));
  bench->add_option("--seed", bench_args->seed, "base seed of the generated scenarios (each run's seed derives from its scenario's)")
      ->default_val(1);
  bench->add_option("--out", bench_args->out, "output folder (default: bench-SUITE); rerun the same command to resume");
  bench->add_option("--scenarios", bench_args->scenarios, "read the scenarios of DIR/manifest.csv instead of generating")
      ->check(CLI::ExistingDirectory);
  bench->add_option("--appear-window", bench_args->appear_window,
                    "generated tasks appear uniformly in [0, W) cycles (default 2500; the same draws, the appear "
                    "times scaled)");
  bench->add_option("--shard", bench_args->shard, "run slice i of N (0-based), e.g. 0/4; combine with `dta merge`");
  bench->add_option("--format", bench_args->format,
                    "standard output: md (the tables, default), csv (runs.csv) or json (aggregates.json); with csv "
                    "or json the summary line goes to stderr")
      ->check(CLI::IsMember({"md", "csv", "json"}));
  add_setting_flags(bench, bench_args->setting);
  add_run_option_flags(bench, bench_args->setting);
  bench->add_flag("--no-progress", bench_args->no_progress, "no progress line, even on a terminal");
  bench->add_flag("--quiet", bench_args->quiet, "print only the final line: no tables, no progress line");
  bench->add_flag("--plots", bench_args->plots, "draw the study's charts into OUT/plots at the end (gnuplot; see `dta plot`)");
  add_allocator_flags(bench, bench_args->allocator);
  bench->add_flag(
      "--mpi", bench_args->mpi,
      "spread the runs over the MPI job's ranks even when no launcher variable says so (under "
      "mpirun or srun this is automatic); needs libdta_mpi.so next to dta");
  bench->callback([bench_args, &global] { run_bench_command(*bench_args, global); });

  // reproduce
  auto rep = std::make_shared<ReproduceArgs>();
  CLI::App* repro = root.add_subcommand(
      "reproduce", "run the suites behind the source study's tables and write its numbers beside ours (docs/reproduction.md)");
  repro->add_option("--count", rep->spec.scenarios_per_set, "scenarios per (tasks, robots) set (default: the suites', 50)")
      ->check(CLI::Range(1, 999999));
  repro->add_option("--seed", rep->spec.seed, "base seed of the generated scenarios")->default_val(1);
  repro->add_option("--threads", rep->spec.threads, "worker threads (default: one per core)")->check(CLI::Range(0, 4096));
  repro->add_option("--out", rep->spec.out_dir, "output folder: OUT/SUITE per suite and OUT/reproduction.md; rerun to resume")
      ->default_val("reproduction");
  repro->add_option("--study", rep->study, "the study's numbers (default: DATA_DIR/study/results.json)")
      ->check(CLI::ExistingFile);
  repro->add_flag("--sensitivity", rep->spec.sensitivity,
                  "also run the comparison suite under each changed option (horizon, CNP's auction period, "
                  "re-auction, re-opening and bid energy, the generator's appear window, reactivity's origin) into "
                  "OUT/sensitivity/ and add which findings move and what stays unexplained");
  repro->add_flag("--no-progress", rep->no_progress, "no progress line, even on a terminal");
  repro->add_flag("--quiet", rep->quiet, "print only the final line, not the report");
  repro->callback([rep, &global] { run_reproduce(*rep, global); });

  // merge
  auto merge_dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  auto merge_quiet = std::make_shared<bool>(false);
  CLI::App* merge = root.add_subcommand("merge", "combine the output folders of `dta bench --shard` runs into one");
  merge->add_option("dirs", *merge_dirs, "the shard output folders")->required()->check(CLI::ExistingDirectory);
  merge->add_option("--out", *merge_out, "the merged output folder")->required();
  merge->add_flag("--quiet", *merge_quiet, "print only the final line, not the tables");
  merge->callback([merge_dirs, merge_out, merge_quiet] { run_merge(*merge_dirs, *merge_out, *merge_quiet); });
}

}  // namespace dta::app
