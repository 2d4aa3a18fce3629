// Random instances of the standard classes (Martello & Toth 1990; Pisinger 1995, 1999) for the
// 0-1 knapsack and the 0-1 multiple knapsack, and random cost matrices for linear assignment.
// Deterministic from the seed (dta::Rng, bit-identical across platforms).
//
// Classes (w: weight, p: profit, R: range, all integers, uniform draws inclusive):
//   unc    uncorrelated:                w uniform in [10, R], p uniform in [10, R]
//   wcor   weakly correlated:           w uniform in [10, R], p uniform in [w - R/10, w + R/10], p >= 1
//   scor   strongly correlated:         w uniform in [10, R], p = w + 10
//   iscor  inverse strongly correlated: p uniform in [10, R], w = p + 10
//   ss     subset sum:                  w uniform in [10, R], p = w
//   ascor  almost strongly correlated:  w uniform in [10, R], p uniform in
//                                       [w + R/10 - R/500, w + R/10 + R/500]
// (R/10 is integer division.) Capacities, W the sum of the weights:
//   sim  similar:    c_j uniform in [floor(0.4 W/m), floor(0.6 W/m)] for j < m
//   dis  dissimilar: c_j uniform in [0, floor((floor(W/2) - sum_{k<j} c_k) / 2)] for j < m
//   and in both the last capacity makes the total floor(W/2). A single knapsack (m = 1) thus
//   gets floor(W/2). The whole instance is redrawn until every capacity holds the smallest
//   item and the largest item fits the largest capacity (at most 10,000 draws, then dta::Error).
// Restrictions (MKP only, optional): each item-knapsack pair allowed with probability
//   allow_probability (1: no restrictions; an item may then fit nowhere, as in the tests).
// Assignment: rows x cols costs uniform integers in [0, R) or uniform reals in [0, 1).
//
// Usage:
//   dta::solvers::GeneratorOptions g{.instance_class = InstanceClass::StronglyCorrelated, .n = 1000};
//   dta::solvers::KnapsackInstance kp = dta::solvers::generate_knapsack(g);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/problems.h"

namespace dta::solvers {

enum class InstanceClass { Uncorrelated, WeaklyCorrelated, StronglyCorrelated, InverseStronglyCorrelated, SubsetSum,
                           AlmostStronglyCorrelated };
enum class CapacityKind { Similar, Dissimilar };

// the names of the command line and files: "unc", "wcor", "scor", "iscor", "ss", "ascor"; "sim",
// "dis"
std::string_view to_string(InstanceClass c);
std::string_view to_string(CapacityKind c);
std::optional<InstanceClass> parse_instance_class(std::string_view name);
std::optional<CapacityKind> parse_capacity_kind(std::string_view name);
// "unc|wcor|scor|iscor|ss|ascor" and "sim|dis", for help texts and error messages
std::string instance_class_names();
// the class of a flag's value; throws dta::Error "FLAG: expected unc|wcor|..., got 'x'"
InstanceClass instance_class_of_flag(std::string_view name, std::string_view flag);
std::string capacity_kind_names();

struct GeneratorOptions {
  InstanceClass instance_class = InstanceClass::Uncorrelated;  // how profits relate to weights
  CapacityKind capacities = CapacityKind::Similar;             // MKP capacities (ignored when m = 1)
  int n = 100;                       // items (>= 1); assignment: rows
  int m = 1;                         // knapsacks (>= 1); assignment: columns
  std::int64_t range = 1000;         // R: weights and profits up to about R (>= 10, <= 10^12)
  double allow_probability = 1.0;    // MKP: probability that an item may use a knapsack, in [0, 1]
  bool real_costs = false;           // assignment: reals in [0, 1) instead of integers in [0, R)
  std::uint64_t seed = 1;            // everything is a function of this
  // throws dta::Error naming the bad field
  void validate() const;
};

// single knapsack of options.n items, capacity floor(W/2); options.m must be 1
KnapsackInstance generate_knapsack(const GeneratorOptions& options);
// multiple knapsack of options.n items and options.m knapsacks
MkpInstance generate_mkp(const GeneratorOptions& options);
// options.n x options.m cost matrix, minimise, nothing forbidden
AssignmentInstance generate_assignment(const GeneratorOptions& options);

// what `dta instance generate` is asked for, by name as its flags give it
struct InstanceFileSpec {
  std::string problem = "kp";         // kp, mkp or lap
  std::string instance_class = "unc"; // instance_class_names()
  std::string capacities = "sim";     // capacity_kind_names()
  std::string costs = "int";          // lap: int (in [0, R)) or real (in [0, 1))
  GeneratorOptions options;           // n, m, range, allow_probability, seed (class and kind: from the names)
};

// The generated instance in its file format (solvers/instance_io.h, solvers/assignment_io.h).
// Refuses, with a dta::Error naming the flag, what the file readers would not read back: a
// total weight beyond 10^17, restrictions on a kp or on more pairs than a file may list, a lap
// beyond the readers' rows and cells.
std::string generate_instance_text(const InstanceFileSpec& spec);

}  // namespace dta::solvers
