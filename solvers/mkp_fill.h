// Internal to the multiple knapsack solver (solvers/mkp_*.cc); not part of the public API of
// solvers/mkp.h.
//
// Fillings of a single knapsack that the bounds and heuristics of the solver share:
// - max_subset_sum: the largest sum of a subset of weights not above a capacity. The fill of a
//   knapsack is a subset sum of the weights that may enter it, so it can replace the capacity
//   in every bound (a reduced capacity c'_j <= c_j loses no solution).
// - fill_subset_sum: a subset of candidates that fills one knapsack as much as it can (greedy
//   down to a small residual, then an exact subset-sum DP); the split of the surrogate
//   solution into the knapsacks, a heuristic: what it places is feasible, what it leaves out
//   stays unplaced.
// - SmallKnapsack: an exact 0-1 knapsack for the few-dozen-item knapsacks of the lagrangian
//   and the refills, where solve_knapsack's setup costs more than the search.
#pragma once

#include <cstdint>
#include <vector>

namespace dta::solvers::mkp_internal {

// largest subset sum <= cap of `weights` (bitset shift-or); O(q cap / 64)
std::int64_t max_subset_sum(const std::vector<std::int64_t>& weights, std::int64_t cap,
                            std::vector<std::uint64_t>& bits);

// subset of cand (sorted by decreasing weight) filling capacity cap as much as possible: take all
// if they fit, else greedy down to a small residual and an exact subset-sum DP (first-reach table,
// O(q r)) over a pool of the remaining candidates; returns the chosen positions in `out`
void fill_subset_sum(const std::vector<std::int64_t>& wt, const std::vector<int>& cand,
                     std::int64_t cap, std::vector<int>& out, std::vector<int>& reach);

// exact 0-1 knapsack by depth-first branch and bound with the Dantzig bound (Horowitz & Sahni
// 1974), for the small knapsacks of the lagrangian: a few dozen items of which few fit; a DP
// over capacity (at most 64 items, 2^20 cells) takes over when the search runs long, after
// dp_cost / dfs_share nodes (dp_cost = items x cells). Returns false if it needs more than
// `budget` nodes and the DP is too large (the caller then uses solve_knapsack).
class SmallKnapsack {
 public:
  bool solve(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& w,
             std::int64_t cap, std::int64_t budget, std::int64_t& value, std::vector<int>& selected,
             std::int64_t dfs_share = 16);

 private:
  bool dfs(int t, std::int64_t cw, std::int64_t cp);

  std::vector<int> order_, path_, best_path_;
  std::vector<std::int64_t> profit_, weight_;
  std::vector<std::int64_t> weight_prefix_, profit_prefix_;  // prefix sums of weight_ and profit_
  bool narrow_ = true;
  static constexpr std::int64_t kDpBudget = 1 << 20;  // cells of the DP fallback
  std::vector<std::int64_t> best_within_;
  std::vector<std::uint64_t> chosen_within_;
  std::int64_t capacity_ = 0, budget_ = 0, best_value_ = 0;
};

}  // namespace dta::solvers::mkp_internal
