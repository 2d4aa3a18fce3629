// The study's experiments (docs/model.md#scenario-generation) as named suites, defined as data: families of generated
// scenarios, the (tasks, robots) sets, and the allocator / parameter variants to run on each.
//
//   const dta::SuiteDef& suite = dta::find_suite("comparison");
//   dta::SuiteRunOptions opts;               // seed, scenarios per set, base simulator options
//   dta::BenchPlan plan = dta::make_plan(suite, opts, data);
//   dta::HarnessReport r = dta::run_bench(plan, data, dta::make_runner(suite, opts, data), harness);
//
// Suites: comparison (UF, RS, CNP, KS on the four families), weights (the five weight sets with
// UF), proximity (linear against nine sigmoid (m, s) settings with UF), knapsack (UF against KS
// on the homogeneous family), allocators (every allocator, the study's nine and the literature's
// baselines, on the four families), range (UF, CNP, CBBA, uf-intent at a few communication ranges).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "model/capability_data.h"
#include "model/generator.h"
#include "model/geometry.h"
#include "model/utility.h"
#include "sim/allocator.h"
#include "benchmarks/harness.h"
#include "benchmarks/result_schema.h"  // run_metric_columns, run_metric_values
#include "sim/run.h"

namespace dta {

struct SuiteFamily {
  std::string name;            // in runs.csv, e.g. "homogeneous"
  std::string label;           // table title
  GeneratorFamily generator;   // how its scenarios are drawn
};

// one allocator with optional changes to the base utility parameters
struct SuiteVariant {
  std::string name;                        // e.g. "UF", "UF w=0.25/0.25/0.25/0.25"
  AllocatorKind allocator = AllocatorKind::Utility;
  std::optional<UtilityWeights> weights;   // replaces the base weights
  std::optional<ProximityKind> proximity;  // replaces the base proximity function
  std::optional<double> sigmoid_m;         // replaces m (distance units)
  std::optional<double> sigmoid_s;         // replaces s (distance units)
  std::optional<double> comm_range;        // replaces SimOptions::comm_range (distance units)
  std::optional<double> central_range;     // replaces SimOptions::central_range (distance units)
};

struct SuiteDef {
  std::string name;                        // the SUITE of `dta bench SUITE`
  std::string title;                       // the heading of tables.md
  std::string description;                 // one line for --help
  std::vector<SuiteFamily> families;
  std::vector<int> task_counts;            // tasks per scenario
  std::vector<int> robot_counts;           // robots per scenario
  int scenarios_per_set = 50;              // scenarios per (tasks, robots) set
  std::vector<SuiteVariant> variants;
  std::vector<std::string> notes;          // printed under the tables
};

// every suite, in a fixed order
const std::vector<SuiteDef>& suites();
// by name; throws dta::Error listing the suites
const SuiteDef& find_suite(std::string_view name);

// A grid chosen on the command line over a suite taken as its preset: each non-empty field
// replaces the suite's (docs/model.md#scenario-generation).
struct SuiteGrid {
  // families by name: the suites' (homogeneous, random, central, multi) or the generator's
  // (BOMB or another capability, ANY, MULTI, each with an optional _central suffix)
  std::vector<std::string> families;
  std::vector<int> task_counts;
  std::vector<int> robot_counts;
  // the allocators to run, in this order: the suite's variants of each allocator (all five
  // weight sets of `weights` for uf), or the allocator as it is where the suite has none
  std::vector<AllocatorKind> allocators;
};

// The preset with the grid's choices; throws dta::Error naming the bad family. The title and
// the notes say what was changed, so a table never passes for the preset's.
SuiteDef choose_grid(const SuiteDef& preset, const SuiteGrid& grid);

struct SuiteRunOptions {
  int scenarios_per_set = 0;      // scenarios per set; 0: the suite's own number
  std::uint64_t seed = 1;         // base seed of the generated scenarios
  std::string scenarios_dir;      // non-empty: read the scenarios listed in DIR/manifest.csv instead
  SimOptions sim;                 // base simulator options (a --config file sets them)
  Area area;                      // where generated scenarios are placed; of files without `area`
  double appear_window = kTaskAppearWindow;  // generated tasks appear in [0, appear_window)
  std::string config_source;      // where sim came from (recorded in the settings), empty: defaults
  // throws dta::Error naming the bad field
  void validate() const;
};

// Sets opts.sim (weights, speed, endurance, cycles), opts.area and opts.config_source ("NAME
// (hash)": a changed file is a different run) from a study configuration file, read with the
// weights normalised when `normalize_weights`; notes on `err` the keys the suite ignores (its
// allocators, scenario files and the keys without meaning). Returns the file's
// PlotMethodNames.N, for the charts.
std::vector<std::string> read_bench_config(const std::string& config, bool normalize_weights, const SuiteDef& suite,
                                           SuiteRunOptions& opts, std::ostream& err);

// The simulator options of one variant: the base with the variant's changes applied.
SimOptions variant_options(const SimOptions& base, const SuiteVariant& variant);

// The suite's plan: families, variants, metric columns, every scenario (generated from the
// seed, or read from the manifest of options.scenarios_dir), sealed. Throws dta::Error.
BenchPlan make_plan(const SuiteDef& suite, const SuiteRunOptions& options);

// Runs one job with the simulator (thread safe; `data` must outlive it).
JobRunner make_runner(const SuiteDef& suite, const SuiteRunOptions& options, const CapabilityData& data);

}  // namespace dta
