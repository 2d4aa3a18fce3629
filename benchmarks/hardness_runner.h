// The studies of `dta hardness reduce` and `dta hardness growth`: how hard the allocation
// problem is, measured on generated 0-1 multiple knapsack instances (solvers/instance_generator.h).
//
//   reduce: every instance becomes a one-base scenario (oracle/reduction.h,
//           docs/model.md#knapsack-view); the exact oracle on it must return the MKP optimum.
//   growth: runtime, nodes and proven share of the exact solvers against n, m and the class.
//
// Both print a Markdown table row by row to `table` (a long study shows its progress, and a
// progress line of the instances on standard error when it is a terminal) and write
// their CSV of every instance into `out` unless it is empty. Instance k of a cell (class, n, m)
// has the seed derive_seed(seed, {class, n, m, k}).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "model/capability_data.h"

namespace dta {

struct ReductionStudySpec {
  std::vector<std::string> classes;  // instance class names (unc, wcor, scor, iscor, ss)
  std::vector<int> n;                // item counts
  std::vector<int> m;                // knapsack counts
  int count = 10;                    // instances per (class, n, m)
  std::uint64_t seed = 1;            // base seed
  bool priority = false;             // profits 60/p with p random in 1..5; else equal profits
  std::int64_t range = 100;          // weights up to about this (distance units)
  std::string out;                   // write reduction.csv here (empty: nowhere)
  bool progress = false;             // a progress line of the instances on a terminal's stderr
};

// The generated instances of `spec` through the reduction; throws dta::Error if the exact
// oracle and the MKP solver differ on any instance (after printing the table).
void run_reduction_study(const ReductionStudySpec& spec, const CapabilityData& data, std::ostream& table);

// One MKP instance file through the reduction: prints both values to `out` and throws
// dta::Error if they differ; writes the scenario (with its capacities in a comment) to
// `scenario_out` unless it is empty.
void run_reduction_file(const std::string& file, const std::string& scenario_out, const CapabilityData& data,
                        std::ostream& out);

struct GrowthStudySpec {
  std::vector<std::string> solvers = {"mkp"};  // mkp (solve_mkp), gap (solve_gap's own search)
  std::vector<std::string> classes;            // instance class names
  std::string capacities = "sim";              // sim or dis
  std::vector<int> n;                          // item counts
  std::vector<int> m;                          // knapsack counts
  int count = 5;                               // instances per cell
  std::uint64_t seed = 1;                      // base seed
  std::int64_t range = 1000;                   // R of the generator
  std::int64_t node_limit = 1'000'000;         // per solve (0: none)
  double time_limit = 2.0;                     // per solve, seconds (0: none)
  std::string out;                             // write growth.csv here (empty: nowhere)
  bool progress = false;                       // a progress line of the solves on a terminal's stderr
};

// Solves every instance of every cell with each solver and prints one table row per cell
// (a cell the generator cannot fill says so); throws dta::Error on a bad spec.
void run_growth_study(const GrowthStudySpec& spec, std::ostream& table);

// The flags of `dta hardness reduce`, as given (lists comma separated): one --file through
// run_reduction_file, else the generated study.
struct ReductionFlags {
  std::string file;
  std::string write_scenario;
  std::string classes = "unc,wcor,scor,iscor,ss";
  std::string n = "6,10,14";
  std::string m = "1,2,3";
  int count = 10;
  std::uint64_t seed = 1;
  std::string profit = "count";  // count or priority
  std::int64_t range = 100;
  std::string out;
  bool no_progress = false;  // no progress line, even on a terminal
  bool quiet = false;        // the table only (there are no notes): no progress line
};
void run_reduction_command(const ReductionFlags& flags, const CapabilityData& data, std::ostream& out);

// The flags of `dta hardness growth`, as given (lists comma separated).
struct GrowthFlags {
  std::string classes = "unc,wcor,scor,iscor,ss";
  std::string n = "20,40,80,160";
  std::string m = "2,5,10";
  int count = 5;
  std::uint64_t seed = 1;
  std::int64_t range = 1000;
  std::int64_t node_limit = 1'000'000;
  double time_limit = 2.0;
  std::string capacities = "sim";
  std::string solvers = "mkp";
  std::string out;
  bool no_progress = false;  // no progress line, even on a terminal
  bool quiet = false;        // the table only (there are no notes): no progress line
};
void run_growth_command(const GrowthFlags& flags, std::ostream& table);

}  // namespace dta
