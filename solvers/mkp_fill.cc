// Fillings of a single knapsack for the multiple knapsack solver (see mkp_fill.h): the largest
// subset sum, a subset filling a knapsack as much as it can, and the small exact 0-1 knapsack.
#include "solvers/mkp_fill.h"

#include <algorithm>
#include <numeric>

#include "solvers/mkp_core.h"

namespace dta::solvers::mkp_internal {

std::int64_t max_subset_sum(const std::vector<std::int64_t>& weights, std::int64_t cap,
                            std::vector<std::uint64_t>& bits) {
  const std::size_t words = static_cast<std::size_t>(cap / 64 + 1);
  bits.assign(words, 0);
  bits[0] = 1;
  const std::size_t top_bit = static_cast<std::size_t>(cap % 64);
  const std::uint64_t top_mask = top_bit == 63 ? ~0ULL : ((1ULL << (top_bit + 1)) - 1);
  for (std::int64_t w : weights) {
    const std::size_t ws = static_cast<std::size_t>(w / 64);
    const unsigned bs = static_cast<unsigned>(w % 64);
    if (ws >= words) continue;
    for (std::size_t t = words; t-- > ws;) {
      const std::size_t s = t - ws;
      std::uint64_t v = bits[s] << bs;
      if (bs != 0 && s > 0) v |= bits[s - 1] >> (64 - bs);
      bits[t] |= v;
    }
    bits[words - 1] &= top_mask;
    if ((bits[words - 1] >> top_bit) & 1ULL) return cap;
  }
  for (std::size_t t = words; t-- > 0;) {
    if (bits[t] != 0) {
      return static_cast<std::int64_t>(t * 64) + (63 - __builtin_clzll(bits[t]));
    }
  }
  return 0;
}

void fill_subset_sum(const std::vector<std::int64_t>& wt, const std::vector<int>& cand,
                     std::int64_t cap, std::vector<int>& out, std::vector<int>& reach) {
  out.clear();
  std::int64_t total = 0, wmax = 0;
  for (int c : cand) {
    total += wt[sz(c)];
    wmax = std::max(wmax, wt[sz(c)]);
  }
  if (total <= cap) {
    out = cand;
    return;
  }
  constexpr std::int64_t kBudget = 4'000'000;
  // sums of k items of weights in [wlow, wmax] cover [k wlow, k wmax]; from k >= wlow /
  // (wmax - wlow) on these ranges overlap, so the residual left to the DP must hold that many
  // items (plus two) for an exact fill to be likely. Narrow weight ranges (strongly and inverse
  // strongly correlated items, whose surrogate solution is the heavy end) need many; wlow is
  // the weight at the 90 % position, so that a few light outliers do not decide
  const std::int64_t wlow = wt[sz(cand[(cand.size() - 1) * 9 / 10])];
  const std::int64_t items_kept =
      std::clamp<std::int64_t>(wlow / std::max<std::int64_t>(1, wmax - wlow) + 2, 2, 16);
  const std::int64_t keep = std::min(cap, items_kept * wmax);
  std::int64_t r = cap;
  std::vector<int> pool;
  if (static_cast<std::int64_t>(cand.size()) * (cap + 1) > kBudget) {
    // large: the DP pool is every stride-th candidate (so that it spans the whole weight
    // range), as many as the budget allows for a residual of about keep + wmax; the others go
    // in greedily, heaviest first, down to a residual of about keep
    // (and no larger than leaves the others enough weight, about cap - keep, for the greedy)
    const auto count = static_cast<std::int64_t>(cand.size());
    const auto spare =
        static_cast<std::int64_t>(static_cast<i128>(count) * (total - cap + keep) / total);
    const std::size_t pool_size = static_cast<std::size_t>(
        std::clamp<std::int64_t>(std::min(kBudget / (keep + wmax + 1), spare), 1, count));
    std::vector<std::uint8_t> in_pool(cand.size(), 0);
    for (std::size_t k = 0; k < pool_size; ++k) in_pool[k * cand.size() / pool_size] = 1;
    for (std::size_t t = 0; t < cand.size(); ++t) {
      if (in_pool[t]) continue;
      const std::int64_t w = wt[sz(cand[t])];
      if (r - w < keep) continue;
      r -= w;
      out.push_back(cand[t]);
    }
    for (std::size_t t = 0; t < cand.size(); ++t) {
      if (!in_pool[t]) continue;
      const std::int64_t w = wt[sz(cand[t])];
      // too few other items: the heaviest pool items go in greedily too
      if (r > keep + wmax && r - w >= keep) {
        r -= w;
        out.push_back(cand[t]);
        continue;
      }
      if (w <= r) pool.push_back(cand[t]);
    }
    if (static_cast<std::int64_t>(pool.size() + 1) * (r + 1) > kBudget) {
      // shrink only (an empty pool stays empty)
      pool.resize(std::min(
          pool.size(), static_cast<std::size_t>(std::max<std::int64_t>(1, kBudget / (r + 1) - 1))));
    }
  } else {
    for (int c : cand) {
      if (wt[sz(c)] <= r) pool.push_back(c);
    }
  }
  // the pool heavier first: the DP's first-reach table then prefers heavy items and leaves
  // the light, flexible ones to the knapsacks filled later
  if (r > kBudget) {
    // nothing sensible for a DP: plain greedy
    for (int c : pool) {
      if (wt[sz(c)] <= r) {
        r -= wt[sz(c)];
        out.push_back(c);
      }
    }
    return;
  }
  const int q = static_cast<int>(pool.size());
  reach.assign(sz(static_cast<int>(r) + 1), -1);
  reach[0] = q;
  std::int64_t best = 0;
  for (int t = 0; t < q && best < r; ++t) {
    const std::int64_t w = wt[sz(pool[sz(t)])];
    for (std::int64_t s = r; s >= w; --s) {
      if (reach[static_cast<std::size_t>(s)] < 0 && reach[static_cast<std::size_t>(s - w)] >= 0) {
        reach[static_cast<std::size_t>(s)] = t;
        best = std::max(best, s);
      }
    }
  }
  for (std::int64_t s = best; s > 0;) {
    const int t = reach[static_cast<std::size_t>(s)];
    out.push_back(pool[sz(t)]);
    s -= wt[sz(pool[sz(t)])];
  }
}

bool SmallKnapsack::solve(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& w,
                          std::int64_t cap, std::int64_t budget, std::int64_t& value,
                          std::vector<int>& selected, std::int64_t dfs_share) {
  const int q = static_cast<int>(p.size());
  order_.resize(sz(q));
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    if (more_efficient(p[sz(a)], w[sz(a)], p[sz(b)], w[sz(b)])) return true;
    if (more_efficient(p[sz(b)], w[sz(b)], p[sz(a)], w[sz(a)])) return false;
    return a < b;
  });
  profit_.resize(sz(q));
  weight_.resize(sz(q));
  weight_prefix_.assign(sz(q) + 1, 0);
  profit_prefix_.assign(sz(q) + 1, 0);
  for (int t = 0; t < q; ++t) {
    profit_[sz(t)] = p[sz(order_[sz(t)])];
    weight_[sz(t)] = w[sz(order_[sz(t)])];
    weight_prefix_[sz(t) + 1] = weight_prefix_[sz(t)] + weight_[sz(t)];
    profit_prefix_[sz(t) + 1] = profit_prefix_[sz(t)] + profit_[sz(t)];
  }
  // the fractional term in 64 bits when profit x residual cannot overflow
  std::int64_t pmax = 0;
  for (std::int64_t v : profit_) pmax = std::max(pmax, v);
  narrow_ = pmax < (std::int64_t{1} << 31) && cap < (std::int64_t{1} << 31);
  capacity_ = cap;
  best_value_ = 0;
  path_.clear();
  best_path_.clear();
  // the search first, cut short where a DP over capacity would cost less (items of nearly
  // equal efficiency, as the lagrangian's reduced profits often are, make the Dantzig bound
  // weak and the search long): after dp_cost / dfs_share nodes (the knapsack search's
  // lagrangian passes 256, where the search mostly fails on inverse strongly correlated
  // items; the other searches pass 16, their few-item knapsacks are solved sooner by the search)
  const std::int64_t dp_cost = static_cast<std::int64_t>(q) * (cap + 1);
  const bool dp_ok = q <= 64 && dp_cost <= kDpBudget;
  budget_ = dp_ok ? std::min(budget, std::max<std::int64_t>(256, dp_cost / dfs_share)) : budget;
  selected.clear();
  if (dfs(0, 0, 0)) {
    value = best_value_;
    for (int t : best_path_) selected.push_back(order_[sz(t)]);
    return true;
  }
  if (!dp_ok) return false;
  // best_within_[r]: best profit within capacity r, chosen_within_[r] its items (bit t: item t of
  // profit_)
  best_within_.assign(static_cast<std::size_t>(cap) + 1, 0);
  chosen_within_.assign(static_cast<std::size_t>(cap) + 1, 0);
  for (int t = 0; t < q; ++t) {
    const std::int64_t wt = weight_[sz(t)], pt = profit_[sz(t)];
    for (std::int64_t r = cap; r >= wt; --r) {
      const auto ri = static_cast<std::size_t>(r), si = static_cast<std::size_t>(r - wt);
      if (best_within_[si] + pt > best_within_[ri]) {
        best_within_[ri] = best_within_[si] + pt;
        chosen_within_[ri] = chosen_within_[si] | (std::uint64_t{1} << t);
      }
    }
  }
  const auto top = static_cast<std::size_t>(cap);
  value = best_within_[top];
  for (int t = 0; t < q; ++t) {
    if ((chosen_within_[top] >> t) & 1ULL) selected.push_back(order_[sz(t)]);
  }
  return true;
}

bool SmallKnapsack::dfs(int t, std::int64_t cw, std::int64_t cp) {
  if (cp > best_value_) {
    best_value_ = cp;
    best_path_ = path_;
  }
  const int q = static_cast<int>(profit_.size());
  if (t == q) return true;
  // Dantzig bound of the rest: items t.. are all undecided, so the break item is found on
  // the prefix sums (the last position b with weight_prefix_[b] - weight_prefix_[t] <= residual)
  const std::int64_t rw = capacity_ - cw;
  const auto first = weight_prefix_.begin() + t;
  const auto it = std::upper_bound(first, weight_prefix_.end(), *first + rw);
  const int b = static_cast<int>(it - weight_prefix_.begin()) - 1;  // items t..b-1 fit whole
  std::int64_t ub = cp + profit_prefix_[sz(b)] - profit_prefix_[sz(t)];
  if (b < q) {
    const std::int64_t left = rw - (weight_prefix_[sz(b)] - weight_prefix_[sz(t)]);
    ub +=
        narrow_
            ? profit_[sz(b)] * left / weight_[sz(b)]
            : static_cast<std::int64_t>(static_cast<i128>(profit_[sz(b)]) * left / weight_[sz(b)]);
  }
  if (ub <= best_value_) return true;
  if (--budget_ < 0) return false;
  if (weight_[sz(t)] <= rw) {
    path_.push_back(t);
    if (!dfs(t + 1, cw + weight_[sz(t)], cp + profit_[sz(t)])) return false;
    path_.pop_back();
  }
  return dfs(t + 1, cw, cp);
}

}  // namespace dta::solvers::mkp_internal
