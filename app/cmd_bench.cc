// `dta generate`, `dta bench`, `dta merge`: the study's scenario generator and experiments.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "benchmarks/suites.h"
#include "plots/plots.h"
#include "model/generator.h"
#include "benchmarks/bench_results.h"
#include "benchmarks/harness.h"
#include "sim/parallel.h"

namespace dta::app {

namespace {

// `dta generate`: the generator's options from the flags, the files into --out
struct GenerateArgs {
  GenerateFlags flags;
  std::string out = ".";
};

void run_generate(const GenerateArgs& a, const GlobalOptions& global) {
  const GeneratorOptions o = generator_options_of(a.flags);
  const CapabilityData data = load_data(global);
  const auto entries = generate_to_directory(o, data, a.out);
  std::cout << "wrote " << entries.size() << " scenarios (" << o.family.name() << ", seed " << o.seed
            << ") and manifest.csv to " << a.out << "\n";
}

struct BenchArgs {
  std::string suite;
  int scenarios_per_set = 0;
  int threads = 0;
  std::uint64_t seed = 1;
  std::string out;
  std::string scenarios;
  std::string shard = "0/1";
  SimSetupFlags setting;  // --config, --set, --normalize-weights
  bool no_progress = false;
  bool quiet = false;
  bool plots = false;  // --plots: draw the charts into OUT/plots at the end
  AllocatorFlags allocator;  // communication range and the baselines' parameters
};

void run_bench_command(const BenchArgs& a, const GlobalOptions& global) {
  const auto t0 = std::chrono::steady_clock::now();
  const SuiteDef& suite = find_suite(a.suite);
  SuiteRunOptions opts;
  std::vector<std::string> plot_methods;  // PlotMethodNames.N of --config that name charts
  opts.scenarios_per_set = a.scenarios_per_set;
  opts.seed = a.seed;
  opts.scenarios_dir = a.scenarios;
  const SimSetupFlags& setting = a.setting;
  if (!setting.config.empty()) {
    plot_methods = chart_methods_of(read_bench_config(setting.config, setting.normalize_weights, suite, opts, std::cerr));
  }
  apply_sets(setting.sets, setting.normalize_weights, opts.sim);
  apply_allocator_flags(a.allocator, opts.sim);
  HarnessOptions h;
  h.threads = a.threads;
  h.shard = parse_shard(a.shard);
  h.progress = !a.no_progress;
  h.out_dir = a.out;
  if (h.out_dir.empty()) {
    h.out_dir = "bench-" + suite.name;
    if (h.shard.count > 1) h.out_dir += "-shard" + std::to_string(h.shard.index) + "of" + std::to_string(h.shard.count);
  }
  const CapabilityData data = load_data(global);
  const BenchPlan plan = make_plan(suite, opts);
  const HarnessReport r = run_bench(plan, data, make_runner(suite, opts, data), h);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.quiet) std::cout << r.outputs.tables_md << "\n";
  char line[512];
  std::snprintf(line, sizeof line,
                "bench %s: %zu runs (%zu run now, %zu resumed%s) in %.2f s wall time, %.0f runs/s on %d threads; "
                "outputs in %s\n",
                suite.name.c_str(), r.jobs, r.ran, r.resumed,
                r.dropped_lines ? (", " + std::to_string(r.dropped_lines) + " torn log lines redone").c_str() : "",
                wall, wall > 0.0 ? static_cast<double>(r.ran) / wall : 0.0,
                worker_count(a.threads), h.out_dir.c_str());
  std::cout << line;
  if (a.plots) {
    PlotOptions po;
    po.out_dir = h.out_dir + "/plots";
    po.methods = plot_methods;
    const PlotReport pr = plot_results(h.out_dir, po);
    std::cout << "plots: " << pr.images.size() << " charts in " << po.out_dir << "\n";
  }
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
  gen->add_option("--out", gen_args->out, "output folder (default: the current folder)");
  gen->callback([gen_args, &global] { run_generate(*gen_args, global); });

  // bench
  auto bench_args = std::make_shared<BenchArgs>();
  std::string suite_help = "SUITE:";
  for (const SuiteDef& s : suites()) suite_help += "\n  " + s.name + ": " + s.description;
  CLI::App* bench = root.add_subcommand("bench", "run one of the study's experiments in parallel (resumable)");
  bench->add_option("suite", bench_args->suite, suite_help)->required();
  bench->add_option("--scenarios-per-set", bench_args->scenarios_per_set, "scenarios per (tasks, robots) set (default: the suite's, 50)")
      ->check(CLI::Range(1, 999999));
  bench->add_option("--threads", bench_args->threads, "worker threads (default: one per core)")->check(CLI::Range(0, 4096));
  bench->add_option("--seed", bench_args->seed, "base seed of the generated scenarios")->default_val(1);
  bench->add_option("--out", bench_args->out, "output folder (default: bench-SUITE); rerun the same command to resume");
  bench->add_option("--scenarios", bench_args->scenarios, "read the scenarios of DIR/manifest.csv instead of generating")
      ->check(CLI::ExistingDirectory);
  bench->add_option("--shard", bench_args->shard, "run slice i of N (0-based), e.g. 0/4; combine with `dta merge`");
  add_setting_flags(bench, bench_args->setting);
  bench->add_flag("--no-progress", bench_args->no_progress, "no progress line, even on a terminal");
  bench->add_flag("--quiet", bench_args->quiet, "print only the final line, not the tables");
  bench->add_flag("--plots", bench_args->plots, "draw the study's charts into OUT/plots at the end (gnuplot; see `dta plot`)");
  add_allocator_flags(bench, bench_args->allocator);
  bench->callback([bench_args, &global] { run_bench_command(*bench_args, global); });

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
