// Dantzig-Wolfe bound of the 0-1 multiple knapsack by column generation, and a heuristic that
// packs the generated columns into a solution.
//
// Problem: the MKP of problems.h written over patterns. A column is a set S of items that fits
// knapsack j; the master LP is
//   max sum p(S) x_jS  s.t.  sum of x over the columns holding item i <= 1   (every item),
//                            sum_S x_jS <= 1                                  (every knapsack),
//                            x >= 0.
// Its optimum, the Dantzig-Wolfe bound, equals the best lagrangian bound of relaxing "each
// item at most once" while keeping every knapsack's own constraint; 0-1 knapsacks lack the
// integrality property, so it can be well below the surrogate and LP bounds. On inverse
// strongly correlated instances with few heavy items per knapsack it is within a few units of
// the optimum where the surrogate and fill-count bounds stay 5 to 10 units above.
//
// Column generation: solve the master over the columns found so far (Clp's primal simplex,
// warm started from the previous basis), read the item duals pi_i and the knapsack duals mu_j,
// and price: for every knapsack the 0-1 knapsack of the reduced profits p_i - pi_i
// (solve_knapsack); a filling worth more than mu_j enters as a new column. No new column: the
// master value is the Dantzig-Wolfe bound. Every round also yields a valid bound on its own,
//   L(lambda) = sum_i lambda_i + sum_j max over the fillings S of j of (p(S) - lambda(S)),
// >= the MKP optimum for any lambda >= 0. It is evaluated exactly in integers with lambda the
// duals rounded to multiples of 1 / scale, so the bound returned never depends on floating
// point: the LP only chooses the multipliers.
//
// Complexity: per round one simplex solve on n + m rows and m 0-1 knapsacks over the items
// that fit each knapsack; 10 to 30 rounds at n = 100, m = 10 (twin knapsacks, with the same
// capacity and the same allowed items, are priced once). Knapsacks that differ only in
// capacity are priced together by one DP over the largest capacity once the expanding core
// would cost more (DwPricing): near the optimal multipliers the reduced profits are nearly
// tied and the core's state lists grow long.
//
// Usage:
//   dta::solvers::MkpInstance mkp{.profits = {6, 5, 4}, .weights = {4, 3, 2},
//                                 .capacities = {5, 2}, .allowed = {}};
//   dta::solvers::DwResult dw = dta::solvers::mkp_dw_bound(mkp, {});
//   // dw.bound >= 10 (the optimum); dw.multipliers the lagrangian multipliers of that bound
//   std::vector<int> a = dta::solvers::mkp_pack_columns(mkp, dw, 100'000);
//
// References: G. B. Dantzig, P. Wolfe, "Decomposition principle for linear programs",
// Operations Research 8 (1960) 101-111; S. Martello, P. Toth, "Knapsack Problems", Wiley 1990,
// section 6.2 (the lagrangian relaxation of the MKP); M. E. Lübbecke, J. Desrosiers, "Selected
// topics in column generation", Operations Research 53 (2005) 1007-1023.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "solvers/problems.h"

namespace dta::solvers {

// one pattern of the master: items that fit a knapsack together
struct DwColumn {
  int knapsack = 0;         // the knapsack it was priced for (it may fit others too)
  std::vector<int> items;   // item indices, ascending
  std::int64_t profit = 0;  // sum of their profits
  std::int64_t weight = 0;  // sum of their weights
};

// how the pricing knapsacks are solved: solve_knapsack (the expanding core) per knapsack, one
// DP over capacity shared by the knapsacks that may take the same items
// (solve_knapsack_dp_capacities, while its table has at most 2^24 cells), or Auto: the core
// until its states of a round cost more than the DP's table would (see mkp_dw.cc)
enum class DwPricing { Auto, Core, Dp };

struct DwOptions {
  int max_rounds = 100;             // pricing rounds (master solves) at most
  DwPricing pricing = DwPricing::Auto;
  double time_limit_seconds = 0.0;  // wall time, seconds (0: no limit)
  // stop as soon as the bound is at most this (an incumbent's value: nothing more to prove)
  std::int64_t target = std::numeric_limits<std::int64_t>::min();
  // throws dta::Error naming the bad field (a negative count or limit, NaN)
  void validate() const;
};

struct DwResult {
  std::int64_t bound = 0;   // >= the MKP optimum: the best lagrangian value of the rounds, floored
  double lp_value = 0.0;    // master LP value of the last round
  bool converged = false;   // no column priced out in the last round: lp_value is the DW bound
  // stopped because bound == floor(lp_value): the master value is at most the DW bound, so
  // further rounds could not lower the integer bound (lp_value may still be below the DW bound)
  bool attained = false;
  int rounds = 0;           // pricing rounds run
  int dp_pricings = 0;      // group pricings (one per round and group of knapsacks) by the DP
  std::int64_t scale = 1;   // multipliers are in units of 1 / scale of a profit
  std::vector<std::int64_t> multipliers;  // per item, scale * lambda_i of `bound`
  std::int64_t scaled_value = 0;          // scale * L(lambda) at those multipliers (exact)
  std::vector<DwColumn> columns;          // every column of the master (the starting ones first)
  std::vector<double> x;                  // the last master solution, per column
};

// Column generation from the columns of the solutions in `start` (each an assignment as in
// MkpResult: per item a knapsack or -1; infeasible ones are rejected with dta::Error). Stops on
// convergence, at the target, after max_rounds, or at the time limit; the bound is valid in
// every case. Throws dta::Error if the instance is malformed (validate of mkp.h) or a start
// solution is not feasible.
DwResult mkp_dw_bound(const MkpInstance& instance, const std::vector<std::vector<int>>& start,
                      const DwOptions& options = {});

// Reduced-cost fixing from the multipliers of `dw`: which pairs (item i, knapsack j) a solution
// worth more than `target` may still use. For any lambda >= 0 and any solution with fillings S_j,
//   value = L(lambda) - sum_j delta_j - sum of lambda_i over the items it leaves out,
// delta_j = (best filling of j at reduced profits p - lambda) - (p - lambda)(S_j) >= 0. So a
// pair whose best filling of j containing i falls short of j's best by more than
// L(lambda) - (target + 1) is in no such solution. One DP over capacity for the items of
// positive reduced profit, kept backward (B_t(c): items t.. within c) and rolled forward, gives
// every item's best filling with it in O(n c_j) time per knapsack. Knapsacks that may take the
// same items share the table of the largest of them (O(n max c_j) memory). If one knapsack's
// table would exceed `cell_budget` cells, L(lambda) is not known and nothing is fixed; nor is
// anything with multipliers of the wrong size or a negative one. Returns allowed[i][j] (false:
// fixed out; also false where i may not go into j or does not fit).
std::vector<std::vector<bool>> mkp_dw_fixing(const MkpInstance& instance, const DwResult& dw,
                                             std::int64_t target, std::int64_t cell_budget);

// The best solution made of the columns of `dw`, at most one per knapsack, no item twice: a
// column may go into any knapsack whose capacity holds it and that allows all of its items.
// Depth first over the knapsacks (largest first), each knapsack's candidates in decreasing
// order of their master value and profit, pruned by the sum of the best candidates left;
// stops after node_limit nodes with the best found. Returns an assignment as in MkpResult
// (all -1 if no column fits anywhere); leftover capacity is not refilled.
std::vector<int> mkp_pack_columns(const MkpInstance& instance, const DwResult& dw,
                                  std::int64_t node_limit);

}  // namespace dta::solvers
