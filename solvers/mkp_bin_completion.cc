// Bin completion (Fukunaga & Korf 2007) for multiple knapsacks that hold few items: the
// knapsacks are filled one at a time, smallest first, each with a maximal subset of the items
// left. Maximal: an item that still fits could be added, which no optimum needs to refuse.
// Undominated: if one item a of the subset can be replaced by an item e outside it that is at
// least as heavy (and still fits), at least as profitable and allowed in no later knapsack a
// is not (or two items by one such item), exchanging them maps every completion onto one at
// least as good with the other subset, so the dominated subset is not generated; between two
// identical items only the subset holding the larger index is dropped, so that of two equal
// subsets one survives. Subsets whose
// lagrangian reduced profit cannot lift the node's bound above the incumbent are not generated
// either; the last knapsack is a single 0-1 knapsack, and a state (items used, knapsacks done)
// already searched with at least the same profit is not searched again (which also removes the
// symmetry of equal knapsacks).
#include <algorithm>
#include <numeric>

#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

void Search::run_bin_completion() {
  const int n = core_.n;
  const int m = core_.m;
  bin_completion_.allowed_mask.assign(sz(n), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (core_.allowed(i, j)) bin_completion_.allowed_mask[sz(i)] |= std::uint64_t{1} << j;
    }
  }
  // smallest knapsacks first: they have the fewest subsets; the largest comes last and is
  // then solved as a single knapsack
  bin_completion_.order.resize(sz(m));
  std::iota(bin_completion_.order.begin(), bin_completion_.order.end(), 0);
  std::stable_sort(bin_completion_.order.begin(), bin_completion_.order.end(),
                   [&](int a, int b) { return core_.capacity[sz(a)] < core_.capacity[sz(b)]; });
  bin_completion_.multipliers_at_depth.assign(sz(m) + 1, {});
  bin_completion_.bound_at_depth.assign(sz(m) + 1, 0);
  lagrangian_.parent_multipliers = nullptr;
  const std::int64_t b = evaluate(0);
  bin_completion_.multipliers_at_depth[0] = lagrangian_.multipliers;
  bin_completion_.bound_at_depth[0] = b;
  if (b > incumbent.value) complete_bins(0, b);
  complete = !bin_completion_.aborted;
  upper_bound = incumbent.value;
  if (bin_completion_.aborted) {
    for (std::size_t d = 0; d < bin_completion_.bound_at_depth.size(); ++d)
      upper_bound = std::max(upper_bound, bin_completion_.bound_at_depth[d]);
    upper_bound = std::min(upper_bound, std::max(b, incumbent.value));
  }
}

// all maximal subsets of subsets_.candidates (weights decreasing) within subsets_.capacity,
// undominated
void Search::subsets_dfs(std::size_t t, std::uint64_t mask, std::int64_t w, std::int64_t p,
                         std::int64_t rp, std::int64_t min_out) {
  if (subsets_.prune_by_reduced_profit && rp + subsets_.positive_suffix[t] < subsets_.threshold)
    return;
  if (t == subsets_.candidates.size()) {
    const std::int64_t slack = subsets_.capacity - w;
    if (min_out <= slack) return;  // not maximal
    if (options_.dominance) {
      // one item a of the subset replaced by a better item e outside, or two by one
      for (int a : subsets_.candidates) {
        if (!((mask >> a) & 1ULL)) continue;
        for (int e : subsets_.candidates) {
          if ((mask >> e) & 1ULL) continue;
          const std::int64_t wa = core_.weight[sz(a)], we = core_.weight[sz(e)];
          if (we < wa || we > wa + slack || core_.profit[sz(e)] < core_.profit[sz(a)]) continue;
          const std::uint64_t la = bin_completion_.allowed_mask[sz(a)] & subsets_.later_knapsacks,
                              le = bin_completion_.allowed_mask[sz(e)] & subsets_.later_knapsacks;
          if ((le & ~la) != 0) continue;
          const bool same = we == wa && core_.profit[sz(e)] == core_.profit[sz(a)] && la == le;
          if (!same || e < a) return;
        }
      }
      for (int a1 : subsets_.candidates) {
        if (!((mask >> a1) & 1ULL)) continue;
        for (int a2 : subsets_.candidates) {
          if (a2 <= a1 || !((mask >> a2) & 1ULL)) continue;
          const std::int64_t wp = core_.weight[sz(a1)] + core_.weight[sz(a2)],
                             pp = core_.profit[sz(a1)] + core_.profit[sz(a2)];
          const std::uint64_t la = bin_completion_.allowed_mask[sz(a1)] &
                                   bin_completion_.allowed_mask[sz(a2)] & subsets_.later_knapsacks;
          for (int e : subsets_.candidates) {
            if ((mask >> e) & 1ULL) continue;
            const std::int64_t we = core_.weight[sz(e)];
            if (we < wp || we > wp + slack || core_.profit[sz(e)] < pp) continue;
            if (((bin_completion_.allowed_mask[sz(e)] & subsets_.later_knapsacks) & ~la) != 0)
              continue;
            return;
          }
        }
      }
    }
    subsets_.found.push_back({mask, p, rp});
    return;
  }
  const int i = subsets_.candidates[t];
  if (w + core_.weight[sz(i)] <= subsets_.capacity) {
    subsets_dfs(t + 1, mask | (std::uint64_t{1} << i), w + core_.weight[sz(i)],
                p + core_.profit[sz(i)], rp + subsets_.reduced_profit[t], min_out);
  }
  // leaving i out: it must not fit the final slack, which only shrinks from here
  subsets_dfs(t + 1, mask, w, p, rp, std::min(min_out, core_.weight[sz(i)]));
}

void Search::enumerate_subsets(int j, std::uint64_t later) {
  subsets_.candidates.clear();
  for (int i = 0; i < core_.n; ++i) {
    if (!path_.decided[sz(i)] && core_.allowed(i, j) &&
        core_.weight[sz(i)] <= path_.residual[sz(j)])
      subsets_.candidates.push_back(i);
  }
  std::sort(subsets_.candidates.begin(), subsets_.candidates.end(), [&](int a, int b) {
    return core_.weight[sz(a)] != core_.weight[sz(b)] ? core_.weight[sz(a)] > core_.weight[sz(b)]
                                                      : a < b;
  });
  subsets_.capacity = path_.residual[sz(j)];
  subsets_.later_knapsacks = later;
  subsets_.found.clear();
  const std::size_t q = subsets_.candidates.size();
  subsets_.reduced_profit.assign(q, 0);
  subsets_.positive_suffix.assign(q + 1, 0);
  if (subsets_.prune_by_reduced_profit) {
    for (std::size_t t = 0; t < q; ++t)
      subsets_.reduced_profit[t] = lagrangian_.scale * core_.profit[sz(subsets_.candidates[t])] -
                                   lagrangian_.multipliers[sz(subsets_.candidates[t])];
    for (std::size_t t = q; t-- > 0;)
      subsets_.positive_suffix[t] =
          subsets_.positive_suffix[t + 1] + std::max<std::int64_t>(0, subsets_.reduced_profit[t]);
  }
  subsets_dfs(0, 0, 0, 0, 0, kInf);
  // most promising first: by reduced profit when known, else by profit
  std::stable_sort(
      subsets_.found.begin(), subsets_.found.end(), [&](const Subset& a, const Subset& b) {
        return subsets_.prune_by_reduced_profit ? a.reduced > b.reduced : a.profit > b.profit;
      });
}

void Search::complete_bins(std::size_t depth, std::int64_t bound) {
  const std::size_t m = bin_completion_.order.size();
  // the next knapsack some item still fits
  auto fits_some = [&](int j) {
    for (int i = 0; i < core_.n; ++i) {
      if (!path_.decided[sz(i)] && core_.allowed(i, j) &&
          core_.weight[sz(i)] <= path_.residual[sz(j)])
        return true;
    }
    return false;
  };
  while (depth < m && !fits_some(bin_completion_.order[depth])) ++depth;
  if (depth == m) {
    consider(path_.bin_of_item, path_.value);
    return;
  }
  const int j = bin_completion_.order[depth];
  std::uint64_t later = 0;
  for (std::size_t d = depth + 1; d < m; ++d) {
    if (fits_some(bin_completion_.order[d])) later |= std::uint64_t{1} << bin_completion_.order[d];
  }
  if (later == 0) {
    // the last knapsack: a single 0-1 knapsack
    KnapsackInstance kp;
    kp.capacity = path_.residual[sz(j)];
    std::vector<int> items;
    for (int i = 0; i < core_.n; ++i) {
      if (!path_.decided[sz(i)] && core_.allowed(i, j) &&
          core_.weight[sz(i)] <= path_.residual[sz(j)]) {
        kp.profits.push_back(core_.profit[sz(i)]);
        kp.weights.push_back(core_.weight[sz(i)]);
        items.push_back(i);
      }
    }
    const KnapsackResult kr = solve_knapsack(kp);
    if (path_.value + kr.value > incumbent.value) {
      std::vector<int> bin = path_.bin_of_item;
      for (int t : kr.selected) bin[sz(items[sz(t)])] = j;
      consider(bin, path_.value + kr.value);
    }
    return;
  }
  // a state seen before with at least this value was searched already
  const auto key = std::make_pair(bin_completion_.used_mask, depth);
  if (const auto it = bin_completion_.searched.find(key);
      it != bin_completion_.searched.end() && it->second >= path_.value)
    return;

  // reduced-cost test from this node's lagrangian: filling j with T changes the bound by
  // rp(T) - z_j, so only subsets with S (best - value + 1) - UB + z_j <= rp(T) can improve
  const bool have_lr = lagrangian_.valid;
  const std::int64_t ub_s = lagrangian_.bound_scaled;
  const std::int64_t z_j = have_lr ? lagrangian_.knapsack_value[sz(j)] : 0;
  subsets_.prune_by_reduced_profit = have_lr;
  if (have_lr)
    subsets_.threshold = lagrangian_.scale * (incumbent.value - path_.value + 1) - ub_s + z_j;
  enumerate_subsets(j, later);
  std::vector<Subset> subsets = std::move(subsets_.found);
  const std::int64_t saved_res = path_.residual[sz(j)];
  for (const Subset& sub : subsets) {
    if (bound <= incumbent.value) break;
    if (limit_hit()) {
      bin_completion_.aborted = true;
      return;
    }
    ++nodes;
    if (have_lr &&
        ub_s - z_j + sub.reduced < lagrangian_.scale * (incumbent.value - path_.value + 1))
      continue;
    // fill knapsack j with the subset and close it
    for (std::uint64_t mm = sub.mask; mm != 0; mm &= mm - 1) {
      const int i = __builtin_ctzll(mm);
      path_.decided[sz(i)] = 1;
      path_.bin_of_item[sz(i)] = j;
    }
    bin_completion_.used_mask |= sub.mask;
    path_.value += sub.profit;
    path_.residual[sz(j)] = 0;
    lagrangian_.parent_multipliers = &bin_completion_.multipliers_at_depth[depth];
    const std::int64_t b = std::min(bound, evaluate(0));
    if (b > incumbent.value) {
      bin_completion_.multipliers_at_depth[depth + 1] = lagrangian_.multipliers;
      bin_completion_.bound_at_depth[depth + 1] = b;
      complete_bins(depth + 1, b);
      bin_completion_.bound_at_depth[depth + 1] = 0;
    }
    path_.residual[sz(j)] = saved_res;
    path_.value -= sub.profit;
    bin_completion_.used_mask &= ~sub.mask;
    for (std::uint64_t mm = sub.mask; mm != 0; mm &= mm - 1) {
      const int i = __builtin_ctzll(mm);
      path_.decided[sz(i)] = 0;
      path_.bin_of_item[sz(i)] = -1;
    }
    if (bin_completion_.aborted) return;
  }
  if (bin_completion_.searched.size() > 1'000'000)
    bin_completion_.searched.clear();  // bounded memory (about 50 MB)
  auto& slot = bin_completion_.searched[key];
  slot = std::max(slot, path_.value);
}

}  // namespace dta::solvers::mkp_internal
