// Max-profit generalised assignment (multiple knapsack with knapsack-dependent weights): exact
// branch and bound, and an enumeration for tiny instances as a cross-check.
//
// Problem: n items with profits p_i >= 0, m knapsacks with capacities c_j >= 0, weights
// w_ij >= 0 that depend on the knapsack, and a table allowed[i][j];
//   maximise sum_ij p_i x_ij  s.t.  sum_i w_ij x_ij <= c_j (every j),  sum_j x_ij <= 1 (every i),
//   x_ij in {0, 1},  x_ij = 0 where allowed[i][j] is false.
// Items need not all be placed (the max-profit form). With w_ij the same in every allowed
// knapsack it is the 0-1 multiple knapsack problem with assignment restrictions, and
// solve_gap hands it to solve_mkp (mkp.h) first; if solve_mkp's own limits (GapOptions::mkp)
// stop it, the search below goes on from its solution and its bound. Strongly NP-hard.
//
// Method (solve_gap, weights that differ between knapsacks): depth-first branch and bound
// over the items in order of decreasing p_i / min_j w_ij; item k goes into each allowed
// knapsack it fits (cheapest weight first), or is left out. Two bounds at a node, the smaller
// used (each is the profit so far plus a relaxation of the free items):
// - surrogate: one knapsack of capacity sum_j r_j (r the residual capacities) in which item i
//   weighs min w_ij over the allowed knapsacks it still fits; its Dantzig (LP) value.
// - lagrangian (Martello & Toth ch. 7; Fisher, Jaikumar & Van Wassenhove 1986 adjust the
//   multipliers of the same relaxation by a multiplier-adjustment method instead): relaxing
//   "each item at most once" with multipliers lambda_i >= 0 leaves one knapsack per knapsack,
//   L = sum_i lambda_i + sum_j LP_j(p - lambda, w_.j, r_j), over the free items that fit some
//   allowed knapsack. lambda by projected subgradient (Polyak steps towards the incumbent) at
//   the root; at its best it is the LP bound of the generalised assignment, which charges
//   each knapsack its own weights (the surrogate pools the capacities, and is weak when the
//   items' cheapest knapsacks differ). Then, at the root only, a few more iterations with
//   each knapsack's 0-1 optimum (solve_knapsack, knapsack.h) in place of its LP: Martello &
//   Toth's relaxation of the assignment constraints, tighter by up to one item per knapsack.
//   Other nodes use the LP form with the root's LP multipliers (still valid).
// The bounds are real and rounded down (profits are integers). The incumbent is the best of
// a greedy (items by efficiency, each into the allowed knapsack where it fits with the least
// weight), the caller's start assignment, and every lagrangian solution of the root, LP or
// 0-1, repaired (items taken whole, each once, then the greedy).
// Limits: on a node or time limit the search returns status Feasible, the best solution and
// upper_bound = the largest bound of the nodes left open (>= the optimum, <= root_bound).
// Complexity: O((m + 1)^n) nodes in the worst case, O(n (m + log n)) per node; the root's
// subgradient O(iterations m n log n), plus m 0-1 knapsack solves per integer iteration.
//
// Usage:
//   dta::solvers::GapInstance g;
//   g.profits = {1, 1}; g.capacities = {5, 5};
//   g.weights = {4, 6,    // item 0: 4 in knapsack 0, 6 in knapsack 1
//                6, 4};   // item 1
//   dta::solvers::GapResult r = dta::solvers::solve_gap(g);   // r.value == 2, assignment {0, 1}
//
// References: S. Martello, P. Toth, "Knapsack Problems", Wiley 1990, chapter 7 (generalised
// assignment, its relaxations and branch and bound); surrogate relaxation as in chapter 6;
// M. L. Fisher, R. Jaikumar, L. N. Van Wassenhove, "A multiplier adjustment method for the
// generalized assignment problem", Management Science 32 (1986) 1095-1103.
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/mkp.h"
#include "solvers/problems.h"

namespace dta::solvers {

struct GapInstance {
  std::vector<std::int64_t> profits;     // p_i >= 0
  std::vector<std::int64_t> capacities;  // c_j >= 0
  std::vector<std::int64_t> weights;     // row-major items x knapsacks, w_ij >= 0
  std::vector<bool> allowed;             // row-major items x knapsacks; empty: every pair allowed
  int items() const { return static_cast<int>(profits.size()); }
  int knapsacks() const { return static_cast<int>(capacities.size()); }
  std::int64_t weight(int i, int j) const {
    return weights[static_cast<std::size_t>(i) * capacities.size() + static_cast<std::size_t>(j)];
  }
  bool may_assign(int i, int j) const {
    return allowed.empty() || allowed[static_cast<std::size_t>(i) * capacities.size() + static_cast<std::size_t>(j)];
  }
};

struct GapOptions {
  std::int64_t node_limit = 0;      // stop after this many branch-and-bound nodes (0: no limit)
  double time_limit_seconds = 0.0;  // stop after this much wall time, seconds (0: no limit)
  // subgradient iterations of the lagrangian bound at the root (0: the surrogate bound only)
  int lagrangian_iterations = 300;
  // then subgradient iterations with each knapsack's 0-1 optimum (solve_knapsack) in place of
  // its LP, at the root (0: off)
  int integer_iterations = 30;
  bool use_mkp = true;              // hand instances with knapsack-independent weights to solve_mkp
  // options of solve_mkp for those instances (its own limits: its nodes cost far more)
  MkpOptions mkp;
  // throws dta::Error naming the bad field
  void validate() const;
};

struct GapResult {
  SolveStatus status = SolveStatus::Optimal;  // Optimal, or Feasible when a limit stopped the search
  std::int64_t value = 0;                     // profit of `assignment`
  std::int64_t upper_bound = 0;               // proven bound on the optimum (== value if Optimal)
  std::int64_t root_bound = 0;                // the bound at the root (>= upper_bound)
  std::vector<int> assignment;                // per item: its knapsack, or -1 if left out
  std::int64_t nodes = 0;                     // branch-and-bound nodes explored
  double seconds = 0.0;                       // wall time
  bool solved_as_mkp = false;                 // the weights did not depend on the knapsack: solve_mkp ran
};

// Throws dta::Error on a malformed instance (sizes, negative numbers, overflowing sums).
void validate(const GapInstance& instance);

// True if every item weighs the same in all knapsacks it may go into.
bool gap_weights_uniform(const GapInstance& instance);
// The MKP of an instance with uniform weights (each item's weight in an allowed knapsack; 0 if
// it is allowed nowhere). Throws dta::Error if the weights are not uniform.
MkpInstance gap_to_mkp(const GapInstance& instance);
// The inverse: the MKP as a generalised assignment, item i weighing w_i in every knapsack it
// may use (the restrictions kept), so solve_gap's own search can be measured on the instances
// solve_mkp takes (`dta hardness growth --solver gap`).
GapInstance mkp_to_gap(const MkpInstance& instance);

// Exact (see the header comment); stops early on the limits of `options` (options.mkp's for
// instances handed to solve_mkp), then status is Feasible and upper_bound the bound of the
// nodes left open.
// `start`, if not empty, is a feasible assignment (one entry per item, as in GapResult) the
// search starts from: the result is never worse than it (throws dta::Error if it is infeasible).
GapResult solve_gap(const GapInstance& instance, const GapOptions& options = {}, const std::vector<int>& start = {});

// The root bounds on their own (rounded down, >= the optimum): the surrogate, and the
// lagrangian after `iterations` subgradient steps (0: at lambda = 0, every knapsack's LP over
// all items).
std::int64_t gap_surrogate_bound(const GapInstance& instance);
std::int64_t gap_lagrangian_bound(const GapInstance& instance, int iterations = 300);

// Tries all (m + 1)^n assignments: a cross-check for tiny instances. Throws dta::Error if
// (m + 1)^n exceeds 10^7.
GapResult solve_gap_enumerate(const GapInstance& instance);

// True if `assignment` has one entry per item, each -1 or an allowed knapsack, within capacity.
bool gap_is_feasible(const GapInstance& instance, const std::vector<int>& assignment);

}  // namespace dta::solvers
