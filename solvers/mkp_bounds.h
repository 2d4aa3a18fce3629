// Internal to the multiple knapsack solver (solvers/mkp_*.cc); not part of the public API of
// solvers/mkp.h.
//
// The fill-count bound of the knapsack search and of mkp_fill_count_bound (see solvers/mkp.h).
// With losses t_i = w_i - p_i the profit of a set S is w(S) - t(S). A solution with k_j items
// in knapsack j fills j at most G_j(k_j), the largest sum of exactly k_j weights of the items
// that may enter j not above c_j; with K items in all it fills at most the K largest weights,
// and it loses at least the K smallest t_i. Every solution has some counts (k_1, .., k_m), so
// the maximum over them of min(sum_j G_j(k_j), the K largest weights, sum_j c'_j) less the K
// smallest losses bounds the optimum. Two refinements tighten each count K:
// - nested: for the t smallest knapsacks B and the rest A, the k_B items in B fill B at most
//   D_B(k_B) (their G_j convolved) and the K - k_B others fill A at most min(their K - k_B
//   largest weights, A's capacities);
// - deficit: with tau the K-th largest weight, K items weigh at most H(K) (the K largest) less
//   the shortfalls max(0, tau - w_i) of their items, and by a multiplier a / 16 that combines
//   with the per-knapsack fills into one DP over count and capacity per knapsack.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dta::solvers::mkp_internal {

// the deficit refinement's part of CountBoundScratch
struct DeficitScratch {
  std::vector<std::int64_t> values;         // per count a knapsack's best, or sorted values
  std::vector<std::int64_t> increments;     // of the relaxed knapsacks
  std::vector<std::int64_t> best_at_count;  // over the knapsacks merged so far
  std::vector<std::int64_t> table;          // the DP over count and capacity of one knapsack
  std::vector<std::int64_t> convolution;    // scratch of add_knapsack_counts
  std::int64_t cells_left = 0;              // DP cells left to this call of fill_count_bound
};
// the scratch of fill_count_bound, kept by the caller across calls (no allocation per node)
struct CountBoundScratch {
  std::vector<std::uint64_t> bits;           // per count a bitset of the reachable weight sums
  std::vector<std::int64_t> fill_at_count;   // G_j(0..) of one knapsack
  std::vector<std::int64_t> best_at_count;   // max sum_j G_j(k_j) with sum_j k_j = K
  std::vector<std::int64_t> convolution;     // scratch of add_knapsack_counts
  std::vector<std::int64_t> weights_desc;    // the items' weights, decreasing
  std::vector<std::int64_t> losses_asc;      // their losses t_i, increasing
  std::vector<std::int64_t> heaviest_sum;    // H(K): the K largest weights
  std::vector<std::int64_t> least_loss_sum;  // the K smallest losses
  std::vector<std::int64_t> increments;      // of the relaxed knapsacks' G_j
  std::vector<std::vector<std::int64_t>> fill_by_knapsack;  // per knapsack its G_j(0..)
  std::vector<std::int64_t> nested_bound;                   // per count the nested bound
  std::vector<std::int64_t> nested_prefix;                  // D_B of the smallest knapsacks so far
  std::vector<std::size_t> by_capacity;  // the knapsacks with candidates, by capacity
  DeficitScratch deficit;
};

// the fill-count bound of the file comment; for inverse strongly correlated items (t_i = 10)
// it weighs the fill each knapsack can reach against the items it needs to reach it, which the
// surrogate pools. G_j is exact (a bitset per count) where that costs at most `exact_budget` word operations,
// else relaxed to min(red_j, the k heaviest candidates' weights), concave in k, so that all
// relaxed knapsacks merge by their sorted increments. Only the counts K whose pooled bound
// min(K largest weights, cap_sum) - (K smallest t_i) exceeds `target` are examined (the others
// cannot exceed it). cand[j]: the items that may enter knapsack j (weights <= cap[j]);
// `items`: all of them; red[j] <= cap[j] a bound on the fill of j.
std::int64_t fill_count_bound(const std::vector<std::int64_t>& w,
                              const std::vector<std::int64_t>& p, const std::vector<int>& items,
                              const std::vector<std::vector<int>>& cand,
                              const std::vector<std::int64_t>& cap,
                              const std::vector<std::int64_t>& red, std::int64_t cap_sum,
                              std::int64_t target, std::int64_t exact_budget,
                              std::int64_t deficit_budget, CountBoundScratch& sc);

}  // namespace dta::solvers::mkp_internal
