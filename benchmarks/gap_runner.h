// The runs of `dta gap` and `dta hardness online`: every scenario of a study (files, or a
// generated set) is bounded (oracle/bounds.h) and run with each allocator column, in parallel,
// and the rows are aggregated and written by oracle/gap_study.h (docs/model.md#upper-bounds).
//
//   dta::GapStudySpec spec;                  // scenarios, columns, bound and run options
//   spec.files = {"a.txt", "b.txt"};
//   dta::GapStudy study = dta::run_gap_study(spec, data);
//   dta::check_gap_chain(study);             // every achieved value under its bound
//   dta::write_gap_outputs(study, "out");    // gap.csv, gap.json, gap.md
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/generator.h"
#include "oracle/bounds.h"
#include "oracle/gap_study.h"
#include "sim/allocator.h"
#include "sim/run.h"
#include "sim/sim_setup.h"

namespace dta {

// The oracle and model flags that `dta oracle`, `dta gap` and `dta hardness online` share,
// as given (the defaults are the flags' defaults). The setting (--config, --set,
// --normalize-weights, and --endurance and --max-cycles over them) gives the utility function,
// the speed of robots without one, the endurance, the horizon and the area, to the oracles and
// to the runs alike.
struct OracleFlags {
  SimSetupFlags setting;
  std::string profit = "count";
  double resolution = 0.01;
  std::int64_t node_limit = 500'000;
  std::int64_t mkp_node_limit = 200;
  double time_limit = 0.0;
  int lagrangian_iterations = 300;
  int integer_iterations = 30;
  int route_tasks = 14;
  int route_robots = 3;
};

// the setting the flags give, validated; the configuration's notes go to `err`
SimSetup oracle_setting_of(const OracleFlags& flags, std::ostream& err);
// the oracle options the flags give under that setting, validated (throws dta::Error naming the
// bad field)
OracleOptions oracle_options_of(const OracleFlags& flags, const SimOptions& setting);

// `dta oracle`'s output: one "UAV<n>: T<..> ..." line per robot, the objective and the status
// lines, or all of it as one JSON line (`robots`: the robots' ids, `plan`: each one's task ids);
// robots and tasks by the ids of the scenario file; firstfit's status is "heuristic"
std::string format_oracle_plan(OracleKind kind, const OracleResult& result, const Scenario& scenario,
                               ProfitKind profit, bool json);

// The flags of `dta gap` and `dta hardness online`, as given.
struct GapFlags {
  std::vector<std::string> scenarios;
  std::string family;  // empty: the files
  bool central = false;
  std::string tasks = "1,2,5,10";
  std::string robots = "1,2,5";
  int count = 10;
  std::uint64_t seed = 1;                 // the generated scenarios' base seed
  std::optional<std::uint64_t> run_seed;  // every run's seed; unset: derived from its scenario's
  int threads = 0;
  std::string out;
  std::string allocators = "uf,rs,cnp,ks-firstfit,ks-exact,ks-route";
  std::string format = "md";  // `dta gap`'s standard output: md, csv or json
  bool no_lp = false;
  bool no_progress = false;  // no progress line, even on a terminal
  bool quiet = false;        // the table only: no progress line, no notes
  OracleFlags model;
};

// What a gap study runs.
struct GapStudySpec {
  std::vector<std::string> files;  // scenario files; empty: the generated scenarios of `generate`
  std::optional<GeneratorOptions> generate;  // family, counts, scenarios per set, base seed
  std::vector<std::string> allocators;       // columns: dta run's allocators, ks-firstfit, ks-exact, ks-route
  BoundOptions bounds;                       // the bounds and the oracles of the ks- columns
  SimOptions sim;                            // the runs' setting; its utility also ranks the oracles' tasks
  Area area;                                 // of the files without `area<w,h>.`, and of the generated ones
  std::optional<std::uint64_t> run_seed;     // every run's seed; unset: derived from each scenario's seed
  int threads = 0;                           // worker threads; 0: one per core
  bool progress = false;                     // a progress line of the scenarios on a terminal's stderr
};

// the columns an allocator name stands for
struct AllocatorColumn {
  AllocatorKind kind = AllocatorKind::Utility;
  std::optional<OracleKind> oracle;
};
// "ks-exact" -> KS planned by the exact oracle; "ks" -> KS with firstfit; else dta run's names
AllocatorColumn parse_column(const std::string& name);

// Bounds and runs every scenario with every column, rows in scenario order whatever the
// thread count; the runs of a scenario share spec.run_seed if set, else the seed
// derive_seed(scenario seed, {seed_streams::kGap}) (0 stands for a file's scenario seed).
// Throws dta::Error on a bad spec or scenario.
GapStudy run_gap_study(const GapStudySpec& spec, const CapabilityData& data);

// the study the flags describe: its scenarios (the files, or a generated set), columns and
// options; the configuration's notes go to `err` (nowhere with --quiet); throws dta::Error on
// a bad list or option
GapStudySpec gap_spec_of(const GapFlags& flags, std::ostream& err);

// The chain every row must satisfy (achieved <= best bound); a violation is a bug worth
// stopping for: throws dta::Error naming the scenario, the column and the bound.
void check_gap_chain(const GapStudy& study);

// gap.csv, gap.json and gap.md into `out` (made if missing), each atomically; nothing if empty
void write_gap_outputs(const GapStudy& study, const std::string& out);

// `dta hardness online`: the gap study of `spec` (its generated sets) with the robots placed
// at random and at the centre, grouped by start and tasks per robot, of the study's four
// allocators and KS planned by firstfit and by the exact oracle (spec.allocators is replaced);
// prints the table to `table` and writes online.csv (every row) into `out` unless it is empty.
void run_online_study(const GapStudySpec& spec, const CapabilityData& data, std::ostream& table,
                      const std::string& out);

}  // namespace dta
