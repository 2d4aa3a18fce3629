// Bin completion (Fukunaga & Korf 2007) for multiple knapsacks that hold few items: the
// knapsacks are filled one at a time, smallest first, each with a maximal subset of the items
// left. Maximal: an item that still fits could be added, which no optimum needs to refuse.
// Undominated: if one item of the subset can be replaced by a heavier, more profitable item
// outside it (or two items by one) that is allowed in the knapsacks left wherever it is, the
// exchange maps every completion onto one at least as good with the other subset, so the
// dominated subset is not generated. Subsets whose lagrangian reduced profit cannot lift the
// node's bound above the incumbent are not generated either; the last knapsack is a single
// 0-1 knapsack, and a state (items used, knapsacks done) already searched with at least the
// same profit is not searched again (which also removes the symmetry of equal knapsacks).
#include <algorithm>
#include <numeric>

#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

void Search::run_bin_completion(std::int64_t root_bound) {
  const int n = c_.n;
  const int m = c_.m;
  allow_mask_.assign(sz(n), 0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (c_.allowed(i, j)) allow_mask_[sz(i)] |= std::uint64_t{1} << j;
    }
  }
  // smallest knapsacks first: they have the fewest subsets; the largest comes last and is
  // then solved as a single knapsack
  bc_order_.resize(sz(m));
  std::iota(bc_order_.begin(), bc_order_.end(), 0);
  std::stable_sort(bc_order_.begin(), bc_order_.end(),
                   [&](int a, int b) { return c_.cap[sz(a)] < c_.cap[sz(b)]; });
  bc_lam_.assign(sz(m) + 1, {});
  bc_bounds_.assign(sz(m) + 1, 0);
  parent_lam_ = nullptr;
  const std::int64_t b = std::min(root_bound, evaluate(0));
  bc_lam_[0] = lam_;
  bc_bounds_[0] = b;
  if (b > best_value) bc(0, b);
  complete = !aborted_;
  upper_bound = best_value;
  if (aborted_) {
    for (std::size_t d = 0; d < bc_bounds_.size(); ++d)
      upper_bound = std::max(upper_bound, bc_bounds_[d]);
    upper_bound = std::min(upper_bound, std::max(b, best_value));
  }
}

// all maximal subsets of sub_cand_ (weights decreasing) within sub_cap_, undominated
void Search::subsets_dfs(std::size_t t, std::uint64_t mask, std::int64_t w, std::int64_t p,
                         std::int64_t rp, std::int64_t min_out) {
  if (sub_use_rp_ && rp + sub_rp_suffix_[t] < sub_threshold_) return;
  if (t == sub_cand_.size()) {
    const std::int64_t slack = sub_cap_ - w;
    if (min_out <= slack) return;  // not maximal
    if (opt_.dominance) {
      // one item a of the subset replaced by a better item e outside, or two by one
      for (int a : sub_cand_) {
        if (!((mask >> a) & 1ULL)) continue;
        for (int e : sub_cand_) {
          if ((mask >> e) & 1ULL) continue;
          const std::int64_t wa = c_.w[sz(a)], we = c_.w[sz(e)];
          if (we < wa || we > wa + slack || c_.p[sz(e)] < c_.p[sz(a)]) continue;
          const std::uint64_t la = allow_mask_[sz(a)] & sub_later_,
                              le = allow_mask_[sz(e)] & sub_later_;
          if ((le & ~la) != 0) continue;
          const bool same = we == wa && c_.p[sz(e)] == c_.p[sz(a)] && la == le;
          if (!same || e < a) return;
        }
      }
      for (int a1 : sub_cand_) {
        if (!((mask >> a1) & 1ULL)) continue;
        for (int a2 : sub_cand_) {
          if (a2 <= a1 || !((mask >> a2) & 1ULL)) continue;
          const std::int64_t wp = c_.w[sz(a1)] + c_.w[sz(a2)], pp = c_.p[sz(a1)] + c_.p[sz(a2)];
          const std::uint64_t la = allow_mask_[sz(a1)] & allow_mask_[sz(a2)] & sub_later_;
          for (int e : sub_cand_) {
            if ((mask >> e) & 1ULL) continue;
            const std::int64_t we = c_.w[sz(e)];
            if (we < wp || we > wp + slack || c_.p[sz(e)] < pp) continue;
            if (((allow_mask_[sz(e)] & sub_later_) & ~la) != 0) continue;
            return;
          }
        }
      }
    }
    sub_out_.push_back({mask, p, rp});
    return;
  }
  const int i = sub_cand_[t];
  if (w + c_.w[sz(i)] <= sub_cap_) {
    subsets_dfs(t + 1, mask | (std::uint64_t{1} << i), w + c_.w[sz(i)], p + c_.p[sz(i)],
                rp + sub_rp_[t], min_out);
  }
  // leaving i out: it must not fit the final slack, which only shrinks from here
  subsets_dfs(t + 1, mask, w, p, rp, std::min(min_out, c_.w[sz(i)]));
}

void Search::enumerate_subsets(int j, std::uint64_t later) {
  sub_cand_.clear();
  for (int i = 0; i < c_.n; ++i) {
    if (!used_[sz(i)] && c_.allowed(i, j) && c_.w[sz(i)] <= res_[sz(j)]) sub_cand_.push_back(i);
  }
  std::sort(sub_cand_.begin(), sub_cand_.end(), [&](int a, int b) {
    return c_.w[sz(a)] != c_.w[sz(b)] ? c_.w[sz(a)] > c_.w[sz(b)] : a < b;
  });
  sub_cap_ = res_[sz(j)];
  sub_later_ = later;
  sub_out_.clear();
  const std::size_t q = sub_cand_.size();
  sub_rp_.assign(q, 0);
  sub_rp_suffix_.assign(q + 1, 0);
  if (sub_use_rp_) {
    for (std::size_t t = 0; t < q; ++t)
      sub_rp_[t] = lr_scale_ * c_.p[sz(sub_cand_[t])] - lam_[sz(sub_cand_[t])];
    for (std::size_t t = q; t-- > 0;)
      sub_rp_suffix_[t] = sub_rp_suffix_[t + 1] + std::max<std::int64_t>(0, sub_rp_[t]);
  }
  subsets_dfs(0, 0, 0, 0, 0, kInf);
  // most promising first: by reduced profit when known, else by profit
  std::stable_sort(sub_out_.begin(), sub_out_.end(), [&](const Subset& a, const Subset& b) {
    return sub_use_rp_ ? a.reduced > b.reduced : a.profit > b.profit;
  });
}

void Search::bc(std::size_t depth, std::int64_t bound) {
  const std::size_t m = bc_order_.size();
  // the next knapsack some item still fits
  auto fits_some = [&](int j) {
    for (int i = 0; i < c_.n; ++i) {
      if (!used_[sz(i)] && c_.allowed(i, j) && c_.w[sz(i)] <= res_[sz(j)]) return true;
    }
    return false;
  };
  while (depth < m && !fits_some(bc_order_[depth])) ++depth;
  if (depth == m) {
    consider(bin_, value_);
    return;
  }
  const int j = bc_order_[depth];
  std::uint64_t later = 0;
  for (std::size_t d = depth + 1; d < m; ++d) {
    if (fits_some(bc_order_[d])) later |= std::uint64_t{1} << bc_order_[d];
  }
  if (later == 0) {
    // the last knapsack: a single 0-1 knapsack
    KnapsackInstance kp;
    kp.capacity = res_[sz(j)];
    std::vector<int> items;
    for (int i = 0; i < c_.n; ++i) {
      if (!used_[sz(i)] && c_.allowed(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
        kp.profits.push_back(c_.p[sz(i)]);
        kp.weights.push_back(c_.w[sz(i)]);
        items.push_back(i);
      }
    }
    const KnapsackResult kr = solve_knapsack(kp);
    if (value_ + kr.value > best_value) {
      std::vector<int> bin = bin_;
      for (int t : kr.selected) bin[sz(items[sz(t)])] = j;
      consider(bin, value_ + kr.value);
    }
    return;
  }
  // a state seen before with at least this value was searched already
  const auto key = std::make_pair(used_mask_, depth);
  if (const auto it = memo_.find(key); it != memo_.end() && it->second >= value_) return;

  // reduced-cost test from this node's lagrangian: filling j with T changes the bound by
  // rp(T) - z_j, so only subsets with S (best - value + 1) - UB + z_j <= rp(T) can improve
  const bool have_lr = lr_valid_;
  const std::int64_t ub_s = lr_ub_s_;
  const std::int64_t z_j = have_lr ? lr_z_[sz(j)] : 0;
  sub_use_rp_ = have_lr;
  if (have_lr) sub_threshold_ = lr_scale_ * (best_value - value_ + 1) - ub_s + z_j;
  enumerate_subsets(j, later);
  std::vector<Subset> subsets = std::move(sub_out_);
  const std::int64_t saved_res = res_[sz(j)];
  for (const Subset& sub : subsets) {
    if (bound <= best_value) break;
    if (limit_hit()) {
      aborted_ = true;
      return;
    }
    ++nodes;
    if (have_lr && ub_s - z_j + sub.reduced < lr_scale_ * (best_value - value_ + 1)) continue;
    // fill knapsack j with the subset and close it
    for (std::uint64_t mm = sub.mask; mm != 0; mm &= mm - 1) {
      const int i = __builtin_ctzll(mm);
      used_[sz(i)] = 1;
      bin_[sz(i)] = j;
    }
    used_mask_ |= sub.mask;
    value_ += sub.profit;
    res_[sz(j)] = 0;
    parent_lam_ = &bc_lam_[depth];
    const std::int64_t b = std::min(bound, evaluate(0));
    if (b > best_value) {
      bc_lam_[depth + 1] = lam_;
      bc_bounds_[depth + 1] = b;
      bc(depth + 1, b);
      bc_bounds_[depth + 1] = 0;
    }
    res_[sz(j)] = saved_res;
    value_ -= sub.profit;
    used_mask_ &= ~sub.mask;
    for (std::uint64_t mm = sub.mask; mm != 0; mm &= mm - 1) {
      const int i = __builtin_ctzll(mm);
      used_[sz(i)] = 0;
      bin_[sz(i)] = -1;
    }
    if (aborted_) return;
  }
  if (memo_.size() > 1'000'000) memo_.clear();  // bounded memory (about 50 MB)
  auto& slot = memo_[key];
  slot = std::max(slot, value_);
}

}  // namespace dta::solvers::mkp_internal
