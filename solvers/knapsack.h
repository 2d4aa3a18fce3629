// 0-1 knapsack: exact solvers and the LP (Dantzig) bound.
//
// Problem: n items with profits p_i >= 0 and weights w_i >= 0, one capacity c >= 0;
//   maximise sum p_i x_i  subject to  sum w_i x_i <= c,  x_i in {0, 1}.
//
// Solvers (all exact; every one returns the optimal value, a solution reaching it, the bound):
// - solve_knapsack_dp: dynamic programming over capacity. O(n c) time. Memory: one row of
//   c + 1 values (8 bytes each) plus a decision bit matrix of n' (c + 1) bits (n' = items that
//   fit, zero-weight and zero-profit items removed) when that matrix takes at most 256 MiB;
//   beyond that, divide and conquer on the items (Hirschberg style: two rows of c + 1 values
//   per level, O(c log n) memory for the recursion), still O(n c) time (about twice the work).
// - solve_knapsack_bb: the expanding-core algorithm with dynamic programming on the core
//   (Pisinger's minknap): items are partially sorted by efficiency p/w around the break item
//   only as far as the core needs, a list of undominated (profit, weight) states is extended
//   one item at a time alternately on both sides of the break item, states are fathomed by
//   the linear bound of the next item outside the core, and items outside the core are fixed
//   by a bound test before they enter. When the lists keep growing (strongly correlated and
//   similar instances, where the linear bound is weak), a cardinality bound in the spirit of
//   combo (Martello, Pisinger & Toth 1999) is added: a Lagrangian bound on capacity and on
//   the most items a feasible solution holds (or the fewest items a better solution needs),
//   with multipliers from a least-squares fit p ~ lambda w + mu, tightened per state; and the
//   incumbent is improved by the best exchange of one item. When a large block of items shares
//   the break item's efficiency (subset sum), one swap that fills the capacity exactly is
//   looked up first, by a table over weights, and meets the Dantzig bound: the search then
//   ends before it starts (docs/solvers.md#the-0-1-knapsack-against-combo). Worst case pseudo-polynomial
//   (O(n c) states), in practice O(n) plus a small core. Node and time limits make it stop
//   early with a valid bound (status Feasible). Known weak spot: strongly and inverse strongly
//   correlated instances with a large range (R >= 10^4, few items per weight value) can take
//   seconds, because the optimum needs a multi-item exchange the one-item exchange does not
//   find; combo's further devices (a cardinality-constrained surrogate problem solved
//   recursively, pairing of states with outside items, divisibility) are not implemented.
// - solve_knapsack: the entry point to use; currently the core algorithm.
// - dantzig_bound: the LP relaxation value (sort by efficiency, fill, fraction of the break
//   item). O(n) expected: the break item is found by partitioning, no full sort.
//
// Usage:
//   dta::solvers::KnapsackInstance kp{.profits = {10, 7, 5}, .weights = {4, 3, 2}, .capacity = 5};
//   dta::solvers::KnapsackResult r = dta::solvers::solve_knapsack(kp);
//   // r.status == SolveStatus::Optimal, r.value == 12, r.selected == {1, 2}
//
// References: S. Martello, P. Toth, "Knapsack Problems: Algorithms and Computer
// Implementations", Wiley 1990 (chapter 2: Dantzig bound, DP, reduction); D. Pisinger, "An
// expanding-core algorithm for the exact 0-1 knapsack problem", EJOR 87 (1995) 175-187;
// D. Pisinger, "A minimal algorithm for the 0-1 knapsack problem", Operations Research 45
// (1997) 758-767; S. Martello, D. Pisinger, P. Toth, "Dynamic programming and strong bounds
// for the 0-1 knapsack problem", Management Science 45 (1999) 414-424.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "solvers/problems.h"

namespace dta::solvers {

struct KnapsackOptions {
  std::int64_t node_limit = 0;      // stop after this many DP states / nodes (0: no limit)
  double time_limit_seconds = 0.0;  // stop after this much wall time, seconds (0: no limit)
  // core algorithm: switch the cardinality bound on once this many states were created
  // (0: from the start, -1: never); it is what closes strongly correlated instances
  std::int64_t cardinality_bound_states = 20'000;
  // only solutions worth more than this matter (solve_knapsack / solve_knapsack_bb): the core
  // search drops whatever cannot beat it, as it drops what cannot beat its incumbent. If some
  // solution is worth more, the result is the same optimum as without it; if none is, the
  // result is the best filling it met, with a proven upper_bound of at most max(its value, the
  // cutoff) (Optimal when the two are equal, else Feasible). The lowest value (the default):
  // no cutoff.
  std::int64_t cutoff = std::numeric_limits<std::int64_t>::min();
  // throws dta::Error naming the bad field (negative limits, NaN)
  void validate() const;
};

struct KnapsackResult {
  SolveStatus status = SolveStatus::Optimal;  // Optimal, or Feasible when a limit stopped it
  std::int64_t value = 0;                     // profit of `selected`
  std::int64_t upper_bound = 0;               // proven bound on the optimum (== value if Optimal)
  std::vector<int> selected;                  // chosen item indices, ascending
  std::int64_t nodes = 0;                     // states / DP cells created (work measure)
  double seconds = 0.0;                       // wall time of the solve
};

// Throws dta::Error if the instance is malformed: sizes differ, a negative profit, weight or
// capacity, or a total profit or weight that overflows 64-bit integers.
void validate(const KnapsackInstance& instance);

// Exact DP over capacity; see the header comment for memory: the decision bit matrix is used
// while it has at most `max_decision_bits` bits (default 2^31, 256 MiB), divide and conquer
// beyond. Throws dta::Error if min(c, sum of weights) is above 2^26 (a row of c + 1 values
// would take over 512 MiB).
KnapsackResult solve_knapsack_dp(const KnapsackInstance& instance, std::uint64_t max_decision_bits = std::uint64_t{1} << 31);

// The exact 0-1 knapsack of the same items at several capacities at once (instance.capacity is
// not used): one DP over the largest capacity C, O(n C) time, with n (C + 1) bytes of
// decisions from which every capacity's best filling is read back. Cheaper than one solve per
// capacity when the core algorithm's state lists grow long (reduced profits in column
// generation). Result k is capacity k's (nodes: the cells of the shared table; seconds: the
// whole call). Throws dta::Error for a malformed instance, a negative capacity, C above 2^26,
// or a table of more than `max_decision_bytes` cells (items that fit times C + 1).
std::vector<KnapsackResult> solve_knapsack_dp_capacities(const KnapsackInstance& instance,
                                                         const std::vector<std::int64_t>& capacities,
                                                         std::uint64_t max_decision_bytes = std::uint64_t{1} << 28);

// Exact expanding-core algorithm (minknap); stops early on the limits of `options`.
KnapsackResult solve_knapsack_bb(const KnapsackInstance& instance, const KnapsackOptions& options = {});

// The recommended exact solver.
KnapsackResult solve_knapsack(const KnapsackInstance& instance, const KnapsackOptions& options = {});

// Value of the LP relaxation (0 <= x_i <= 1); >= the integer optimum.
double dantzig_bound(const KnapsackInstance& instance);

}  // namespace dta::solvers
