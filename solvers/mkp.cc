// 0-1 multiple knapsack: reduction, bounds, heuristics, branch and bound, subset DP.
#include "solvers/mkp.h"
#include "solvers/mkp_dw.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>

#include "model/error.h"
#include "solvers/knapsack.h"

namespace dta::solvers {

namespace {

__extension__ typedef __int128 i128;
using Clock = std::chrono::steady_clock;
constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max();

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// p_a / w_a > p_b / w_b without division (weights > 0)
bool more_efficient(std::int64_t pa, std::int64_t wa, std::int64_t pb, std::int64_t wb) {
  return static_cast<i128>(pa) * wb > static_cast<i128>(pb) * wa;
}

// the reduced problem the search works on: items that matter (profit > 0, weight > 0, fitting
// some allowed knapsack), sorted by decreasing efficiency; zero-weight items already placed
struct Core {
  int n = 0;
  int m = 0;
  std::vector<std::int64_t> w;
  std::vector<std::int64_t> p;
  std::vector<int> orig;            // index in the caller's instance
  std::vector<std::uint8_t> allow;  // n x m: may go into j and w_i <= c_j
  std::vector<std::int64_t> cap;    // m capacities
  std::vector<int> bin_class;       // knapsacks with the same allowed column share a class
  std::vector<int> fixed;           // caller's assignment of the items decided in reduction
  std::int64_t fixed_value = 0;
  bool allowed(int i, int j) const { return allow[sz(i) * sz(m) + sz(j)] != 0; }
};

Core build_core(const MkpInstance& in) {
  Core c;
  c.m = in.knapsacks();
  c.cap = in.capacities;
  const int n_all = in.items();
  c.fixed.assign(sz(n_all), -1);
  std::vector<int> active;
  for (int i = 0; i < n_all; ++i) {
    const std::int64_t p = in.profits[sz(i)];
    const std::int64_t w = in.weights[sz(i)];
    if (p <= 0) continue;
    int first = -1;
    for (int j = 0; j < c.m && first < 0; ++j) {
      if (in.may_assign(i, j) && w <= in.capacities[sz(j)]) first = j;
    }
    if (first < 0) continue;
    if (w == 0) {
      c.fixed[sz(i)] = first;
      c.fixed_value += p;
      continue;
    }
    active.push_back(i);
  }
  // decreasing efficiency, then decreasing weight, then index (deterministic); the ratio in
  // floating point decides when it is clearly apart, the exact cross product otherwise
  // (the key carries profit and weight so that the comparisons read no other array)
  struct Key {
    double e;
    std::int64_t p;
    std::int64_t w;
    int i;
  };
  std::vector<Key> keys(active.size());
  for (std::size_t q = 0; q < active.size(); ++q) {
    const int i = active[q];
    const std::int64_t p = in.profits[sz(i)], w = in.weights[sz(i)];
    keys[q] = {static_cast<double>(p) / static_cast<double>(w), p, w, i};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& ka, const Key& kb) {
    if (ka.e > kb.e * (1.0 + 1e-9)) return true;
    if (kb.e > ka.e * (1.0 + 1e-9)) return false;
    if (more_efficient(ka.p, ka.w, kb.p, kb.w)) return true;
    if (more_efficient(kb.p, kb.w, ka.p, ka.w)) return false;
    if (ka.w != kb.w) return ka.w > kb.w;
    return ka.i < kb.i;
  });
  for (std::size_t q = 0; q < active.size(); ++q) active[q] = keys[q].i;
  c.n = static_cast<int>(active.size());
  c.orig = active;
  c.w.resize(sz(c.n));
  c.p.resize(sz(c.n));
  c.allow.assign(sz(c.n) * sz(c.m), 0);
  // (fitting[j]: how many items may go into j, counted in the same pass)
  const bool unrestricted = in.allowed.empty();
  std::vector<int> fitting(sz(c.m), 0);
  for (int k = 0; k < c.n; ++k) {
    const Key& key = keys[sz(k)];
    c.w[sz(k)] = key.w;
    c.p[sz(k)] = key.p;
    std::uint8_t* row = c.allow.data() + sz(k) * sz(c.m);
    for (int j = 0; j < c.m; ++j) {
      const bool ok = (unrestricted || in.allowed[sz(key.i)][sz(j)]) && key.w <= c.cap[sz(j)];
      row[sz(j)] = ok ? 1 : 0;
      fitting[sz(j)] += ok ? 1 : 0;
    }
  }
  // classes of knapsacks by their allowed columns; capacity does not matter for symmetry,
  // since two knapsacks with equal residual capacity and equal columns are interchangeable
  c.bin_class.assign(sz(c.m), -1);
  int classes = 0;
  if (unrestricted) {
    // no restrictions: the items fitting j are those of weight <= c_j, nested sets, so two
    // columns are equal when they hold as many items
    for (int j = 0; j < c.m; ++j) {
      if (c.bin_class[sz(j)] >= 0) continue;
      c.bin_class[sz(j)] = classes;
      for (int j2 = j + 1; j2 < c.m; ++j2) {
        if (c.bin_class[sz(j2)] < 0 && fitting[sz(j2)] == fitting[sz(j)]) c.bin_class[sz(j2)] = classes;
      }
      ++classes;
    }
    return c;
  }
  for (int j = 0; j < c.m; ++j) {
    if (c.bin_class[sz(j)] >= 0) continue;
    c.bin_class[sz(j)] = classes;
    for (int j2 = j + 1; j2 < c.m; ++j2) {
      if (c.bin_class[sz(j2)] >= 0) continue;
      bool same = true;
      for (int k = 0; k < c.n && same; ++k) same = c.allowed(k, j) == c.allowed(k, j2);
      if (same) c.bin_class[sz(j2)] = classes;
    }
    ++classes;
  }
  return c;
}

// largest subset sum <= cap of `weights` (bitset shift-or); O(q cap / 64)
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

// subset of cand (sorted by decreasing weight) filling capacity cap as much as possible: take all
// if they fit, else greedy down to a small residual and an exact subset-sum DP (first-reach table,
// O(q r)) over a pool of the remaining candidates; returns the chosen positions in `out`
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
    const auto spare = static_cast<std::int64_t>(static_cast<i128>(count) * (total - cap + keep) / total);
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
      pool.resize(std::min(pool.size(), static_cast<std::size_t>(std::max<std::int64_t>(
                                            1, kBudget / (r + 1) - 1))));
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

// exact 0-1 knapsack by depth-first branch and bound with the Dantzig bound (Horowitz & Sahni
// 1974), for the small knapsacks of the lagrangian: a few dozen items of which few fit; a DP
// over capacity (at most 64 items, 2^20 cells) takes over when the search runs long, after
// dp_cost / dfs_share nodes (dp_cost = items x cells). Returns false if it needs more than
// `budget` nodes and the DP is too large (the caller then uses solve_knapsack).
class SmallKnapsack {
 public:
  bool solve(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& w,
             std::int64_t cap, std::int64_t budget, std::int64_t& value,
             std::vector<int>& selected, std::int64_t dfs_share = 16) {
    const int q = static_cast<int>(p.size());
    idx_.resize(sz(q));
    std::iota(idx_.begin(), idx_.end(), 0);
    std::sort(idx_.begin(), idx_.end(), [&](int a, int b) {
      if (more_efficient(p[sz(a)], w[sz(a)], p[sz(b)], w[sz(b)])) return true;
      if (more_efficient(p[sz(b)], w[sz(b)], p[sz(a)], w[sz(a)])) return false;
      return a < b;
    });
    ps_.resize(sz(q));
    ws_.resize(sz(q));
    wpre_.assign(sz(q) + 1, 0);
    ppre_.assign(sz(q) + 1, 0);
    for (int t = 0; t < q; ++t) {
      ps_[sz(t)] = p[sz(idx_[sz(t)])];
      ws_[sz(t)] = w[sz(idx_[sz(t)])];
      wpre_[sz(t) + 1] = wpre_[sz(t)] + ws_[sz(t)];
      ppre_[sz(t) + 1] = ppre_[sz(t)] + ps_[sz(t)];
    }
    // the fractional term in 64 bits when profit x residual cannot overflow
    std::int64_t pmax = 0;
    for (std::int64_t v : ps_) pmax = std::max(pmax, v);
    narrow_ = pmax < (std::int64_t{1} << 31) && cap < (std::int64_t{1} << 31);
    cap_ = cap;
    best_ = 0;
    cur_.clear();
    best_set_.clear();
    // the search first, cut short where a DP over capacity would cost less (items of nearly
    // equal efficiency, as the lagrangian's reduced profits often are, make the Dantzig bound
    // weak and the search long): after dp_cost / dfs_share nodes (the knapsack search's
    // lagrangian passes 256: at 16 the search took 45 % of the processor time of the inverse
    // strongly correlated n = 100, m = 10 instances, mostly to fail; bin completion keeps 16,
    // its few-item knapsacks are 1.5 times slower in all at 256)
    const std::int64_t dp_cost = static_cast<std::int64_t>(q) * (cap + 1);
    const bool dp_ok = q <= 64 && dp_cost <= kDpBudget;
    budget_ = dp_ok ? std::min(budget, std::max<std::int64_t>(256, dp_cost / dfs_share)) : budget;
    selected.clear();
    if (dfs(0, 0, 0)) {
      value = best_;
      for (int t : best_set_) selected.push_back(idx_[sz(t)]);
      return true;
    }
    if (!dp_ok) return false;
    // f[r]: best profit within capacity r, chosen[r] the items (bit t: item t of ps_)
    f_.assign(static_cast<std::size_t>(cap) + 1, 0);
    chosen_.assign(static_cast<std::size_t>(cap) + 1, 0);
    for (int t = 0; t < q; ++t) {
      const std::int64_t wt = ws_[sz(t)], pt = ps_[sz(t)];
      for (std::int64_t r = cap; r >= wt; --r) {
        const auto ri = static_cast<std::size_t>(r), si = static_cast<std::size_t>(r - wt);
        if (f_[si] + pt > f_[ri]) {
          f_[ri] = f_[si] + pt;
          chosen_[ri] = chosen_[si] | (std::uint64_t{1} << t);
        }
      }
    }
    const auto top = static_cast<std::size_t>(cap);
    value = f_[top];
    for (int t = 0; t < q; ++t) {
      if ((chosen_[top] >> t) & 1ULL) selected.push_back(idx_[sz(t)]);
    }
    return true;
  }

 private:
  bool dfs(int t, std::int64_t cw, std::int64_t cp) {
    if (cp > best_) {
      best_ = cp;
      best_set_ = cur_;
    }
    const int q = static_cast<int>(ps_.size());
    if (t == q) return true;
    // Dantzig bound of the rest: items t.. are all undecided, so the break item is found on
    // the prefix sums (the last position b with wpre[b] - wpre[t] <= residual)
    const std::int64_t rw = cap_ - cw;
    const auto first = wpre_.begin() + t;
    const auto it = std::upper_bound(first, wpre_.end(), *first + rw);
    const int b = static_cast<int>(it - wpre_.begin()) - 1;  // items t..b-1 fit whole
    std::int64_t ub = cp + ppre_[sz(b)] - ppre_[sz(t)];
    if (b < q) {
      const std::int64_t left = rw - (wpre_[sz(b)] - wpre_[sz(t)]);
      ub += narrow_ ? ps_[sz(b)] * left / ws_[sz(b)]
                    : static_cast<std::int64_t>(static_cast<i128>(ps_[sz(b)]) * left / ws_[sz(b)]);
    }
    if (ub <= best_) return true;
    if (--budget_ < 0) return false;
    if (ws_[sz(t)] <= rw) {
      cur_.push_back(t);
      if (!dfs(t + 1, cw + ws_[sz(t)], cp + ps_[sz(t)])) return false;
      cur_.pop_back();
    }
    return dfs(t + 1, cw, cp);
  }

  std::vector<int> idx_, cur_, best_set_;
  std::vector<std::int64_t> ps_, ws_;
  std::vector<std::int64_t> wpre_, ppre_;  // prefix sums of ws_ and ps_
  bool narrow_ = true;
  static constexpr std::int64_t kDpBudget = 1 << 20;  // cells of the DP fallback
  std::vector<std::int64_t> f_;
  std::vector<std::uint64_t> chosen_;
  std::int64_t cap_ = 0, budget_ = 0, best_ = 0;
};

// greedy by efficiency into the best-fitting knapsack, then local improvement; works on
// `bin` (per core item, -1 = out) and the residuals `res` in place
std::int64_t greedy_fill(const Core& c, std::vector<int>& bin, std::vector<std::int64_t>& res,
                         const std::vector<int>& items) {
  std::int64_t gained = 0;
  for (int i : items) {
    if (bin[sz(i)] >= 0) continue;
    int best = -1;
    for (int j = 0; j < c.m; ++j) {
      if (c.allowed(i, j) && c.w[sz(i)] <= res[sz(j)] && (best < 0 || res[sz(j)] < res[sz(best)]))
        best = j;
    }
    if (best >= 0) {
      bin[sz(i)] = best;
      res[sz(best)] -= c.w[sz(i)];
      gained += c.p[sz(i)];
    }
  }
  return gained;
}

// local improvement of a full solution: insert, move-and-insert, swap; strictly improving
void local_improve(const Core& c, std::vector<int>& bin, std::vector<std::int64_t>& res) {
  if (static_cast<std::int64_t>(c.n) * c.n * c.m > 40'000'000LL) return;
  bool changed = true;
  for (int pass = 0; pass < 20 && changed; ++pass) {
    changed = false;
    for (int u = 0; u < c.n; ++u) {
      if (bin[sz(u)] >= 0) continue;
      const std::int64_t wu = c.w[sz(u)];
      // insert into the best-fitting knapsack
      int best = -1;
      for (int j = 0; j < c.m; ++j) {
        if (c.allowed(u, j) && wu <= res[sz(j)] && (best < 0 || res[sz(j)] < res[sz(best)]))
          best = j;
      }
      if (best >= 0) {
        bin[sz(u)] = best;
        res[sz(best)] -= wu;
        changed = true;
        continue;
      }
      // move an item a out of knapsack j into another knapsack, then insert u into j: a needs
      // w_a >= w_u - res_j and room elsewhere, w_a <= the largest other residual; when no
      // knapsack leaves such a window, no item is tried
      bool done = false;
      int top = -1;  // the largest residual's knapsack, then the second largest residual
      std::int64_t second = -1;
      for (int j = 0; j < c.m; ++j) {
        if (top < 0 || res[sz(j)] > res[sz(top)]) {
          if (top >= 0) second = res[sz(top)];
          top = j;
        } else {
          second = std::max(second, res[sz(j)]);
        }
      }
      bool window = false;
      for (int j = 0; j < c.m && !window; ++j) window = wu - res[sz(j)] <= (j == top ? second : res[sz(top)]);
      for (int a = 0; a < c.n && !done && window; ++a) {
        const int j = bin[sz(a)];
        if (j < 0 || !c.allowed(u, j) || res[sz(j)] + c.w[sz(a)] < wu) continue;
        for (int j2 = 0; j2 < c.m; ++j2) {
          if (j2 == j || !c.allowed(a, j2) || c.w[sz(a)] > res[sz(j2)]) continue;
          bin[sz(a)] = j2;
          res[sz(j2)] -= c.w[sz(a)];
          res[sz(j)] += c.w[sz(a)] - wu;
          bin[sz(u)] = j;
          done = true;
          break;
        }
      }
      if (done) {
        changed = true;
        continue;
      }
      // swap u with the assigned item of least profit it can replace, if that gains
      int swap_a = -1;
      for (int a = 0; a < c.n; ++a) {
        const int j = bin[sz(a)];
        if (j < 0 || !c.allowed(u, j) || c.p[sz(a)] >= c.p[sz(u)] || res[sz(j)] + c.w[sz(a)] < wu)
          continue;
        if (swap_a < 0 || c.p[sz(a)] < c.p[sz(swap_a)]) swap_a = a;
      }
      if (swap_a >= 0) {
        const int j = bin[sz(swap_a)];
        res[sz(j)] += c.w[sz(swap_a)] - wu;
        bin[sz(swap_a)] = -1;
        bin[sz(u)] = j;
        changed = true;
      }
    }
  }
}

// the most of the candidate items (weights w) that fit together in a knapsack of capacity cap,
// the lightest first, and at most limit; scratch holds the sorted weights
std::size_t most_items_fitting(const std::vector<std::int64_t>& w, const std::vector<int>& cand, std::int64_t cap,
                               std::size_t limit, std::vector<std::int64_t>& scratch) {
  scratch.clear();
  for (int i : cand) scratch.push_back(w[sz(i)]);
  std::sort(scratch.begin(), scratch.end());
  std::size_t count = 0;
  std::int64_t sum = 0;
  for (std::int64_t x : scratch) {
    if (sum + x > cap || count == limit) break;
    sum += x;
    ++count;
  }
  return count;
}

// the fill-count bound: with t_i = w_i - p_i, the profit of a set S is w(S) - t(S). For a
// solution with K items in all, k_j of them in knapsack j: the fill of j is at most G_j(k_j),
// the largest sum of exactly k_j weights of the items that may enter j not above c_j; the total
// fill is at most min(sum_j G_j(k_j), the K largest weights, cap_sum), and t(S) is at least
// the K smallest t_i. Maximised over (k_1, .., k_m) this bounds the profit of the items; for
// inverse strongly correlated items (t_i = 10) it weighs the fill each knapsack can reach
// against the items it needs to reach it, which the surrogate pools.
// G_j is exact (a bitset per count) where that costs at most `exact_budget` word operations,
// else relaxed to min(red_j, the k heaviest candidates' weights), concave in k, so that all
// relaxed knapsacks merge by their sorted increments. Only the counts K whose pooled bound
// min(K largest weights, cap_sum) - (K smallest t_i) exceeds `target` are examined (the others
// cannot exceed it). cand[j]: the items that may enter knapsack j (weights <= cap[j]);
// `items`: all of them; red[j] <= cap[j] a bound on the fill of j.
struct DeficitScratch {
  std::vector<std::int64_t> g, inc, d, nd, conv;
  std::int64_t left = 0;  // DP cells left to this call of fill_count_bound
};
struct CountBoundScratch {
  std::vector<std::uint64_t> bits;
  std::vector<std::int64_t> g, d, nd, tw, ts, hw, ht, inc;
  std::vector<std::vector<std::int64_t>> gs;  // per knapsack its G_j(0..), exact or relaxed
  std::vector<std::int64_t> chain, pd;        // nested bound per count, prefix convolution
  std::vector<std::size_t> order;
  DeficitScratch def;
};
// "no way": the count bounds' value of an unreachable count (far from overflow when added)
constexpr std::int64_t kNoCount = std::numeric_limits<std::int64_t>::min() / 4;

// the knapsacks whose per-count values are concave, merged: d[k] = the sum of the k largest
// of their increments `inc` (sorted here), kNoCount past them; d has K + 1 entries. Returns
// the largest count reached.
std::size_t merge_concave(std::vector<std::int64_t>& inc, std::size_t K, std::vector<std::int64_t>& d) {
  std::sort(inc.begin(), inc.end(), std::greater<>());
  d.assign(K + 1, kNoCount);
  d[0] = 0;
  const std::size_t reach = std::min(K, inc.size());
  for (std::size_t k = 1; k <= reach; ++k) d[k] = d[k - 1] + inc[k - 1];
  return reach;
}

// one more knapsack with per-count values g[0..] (kNoCount: that count impossible) added to
// d (counts 0..reach reached) by a max-plus convolution up to count K; returns the new reach.
// `scratch` is overwritten.
std::size_t add_knapsack_counts(std::vector<std::int64_t>& d, std::size_t reach,
                                const std::vector<std::int64_t>& g, std::size_t K,
                                std::vector<std::int64_t>& scratch) {
  scratch.assign(K + 1, kNoCount);
  for (std::size_t x = 0; x <= reach; ++x) {
    if (d[x] == kNoCount) continue;
    for (std::size_t k = 0; k < g.size() && x + k <= K; ++k) {
      if (g[k] != kNoCount) scratch[x + k] = std::max(scratch[x + k], d[x] + g[k]);
    }
  }
  d.swap(scratch);
  return std::min(K, reach + (g.empty() ? 0 : g.size() - 1));
}

// the largest sum over the knapsacks of phi_j(k_j), sum_j k_j = K, phi_j(k) the best sum of
// exactly k values v_i = a w_i - (16 - a) max(0, tau - w_i) of items of cand[j] within cap[j]
// (exact by a DP over count and capacity if it costs at most `budget` cells, else min(a red_j,
// the k largest v_i), concave in k, merged by increments); kNoCount if K items cannot be placed
std::int64_t deficit_count_bound(const std::vector<std::int64_t>& w,
                                 const std::vector<std::vector<int>>& cand,
                                 const std::vector<std::int64_t>& cap,
                                 const std::vector<std::int64_t>& red, std::size_t kk,
                                 std::int64_t tau, std::int64_t a, std::int64_t budget,
                                 DeficitScratch& sc) {
  const std::size_t m = cand.size();
  auto value = [&](int i) {
    return a * w[sz(i)] - (16 - a) * std::max<std::int64_t>(0, tau - w[sz(i)]);
  };
  sc.inc.clear();
  std::vector<std::size_t> exact;
  std::vector<std::size_t> kmax(m, 0);
  for (std::size_t j = 0; j < m; ++j) {
    if (cand[j].empty()) continue;
    kmax[j] = most_items_fitting(w, cand[j], cap[j], kk, sc.g);
    const i128 cells = static_cast<i128>(cand[j].size()) * kmax[j] * (cap[j] + 1);
    if (cells <= budget && cells <= sc.left) {
      sc.left -= static_cast<std::int64_t>(cells);
      exact.push_back(j);
      continue;
    }
    // relaxed: min(a red_j, the k largest values), increments of it
    sc.g.clear();
    for (int i : cand[j]) sc.g.push_back(value(i));
    std::sort(sc.g.begin(), sc.g.end(), std::greater<>());
    std::int64_t top = 0, prev = 0;
    for (std::size_t k = 1; k <= kmax[j]; ++k) {
      top += sc.g[k - 1];
      const std::int64_t f = std::min(a * red[j], top);
      sc.inc.push_back(f - prev);
      prev = f;
    }
  }
  // concave increments merge in decreasing order (the first k of them: the best k-item share)
  std::size_t reach = merge_concave(sc.inc, kk, sc.d);
  for (std::size_t j : exact) {
    const std::size_t km = kmax[j];
    const auto cols = static_cast<std::size_t>(cap[j]) + 1;
    // f[k][c]: best sum of exactly k values within weight c
    sc.nd.assign((km + 1) * cols, kNoCount);
    for (std::size_t c = 0; c < cols; ++c) sc.nd[c] = 0;
    for (int i : cand[j]) {
      const auto wi = static_cast<std::size_t>(w[sz(i)]);
      const std::int64_t vi = value(i);
      for (std::size_t k = km; k >= 1; --k) {
        std::int64_t* dst = sc.nd.data() + k * cols;
        const std::int64_t* src = sc.nd.data() + (k - 1) * cols;
        for (std::size_t c = cols; c-- > wi;) {
          if (src[c - wi] != kNoCount && src[c - wi] + vi > dst[c]) dst[c] = src[c - wi] + vi;
        }
      }
    }
    sc.g.assign(km + 1, kNoCount);
    for (std::size_t k = 0; k <= km; ++k) sc.g[k] = sc.nd[k * cols + cols - 1];
    reach = add_knapsack_counts(sc.d, reach, sc.g, kk, sc.conv);
  }
  return sc.d[kk];
}

std::int64_t fill_count_bound(const std::vector<std::int64_t>& w, const std::vector<std::int64_t>& p,
                              const std::vector<int>& items,
                              const std::vector<std::vector<int>>& cand,
                              const std::vector<std::int64_t>& cap,
                              const std::vector<std::int64_t>& red, std::int64_t cap_sum,
                              std::int64_t target, std::int64_t exact_budget,
                              std::int64_t deficit_budget, CountBoundScratch& sc) {
  const std::size_t m = cand.size();
  const std::size_t q = items.size();
  // pooled: the K largest weights (hw) and the K smallest losses (ht)
  sc.tw.clear();
  sc.ts.clear();
  for (int i : items) {
    sc.tw.push_back(w[sz(i)]);
    sc.ts.push_back(w[sz(i)] - p[sz(i)]);
  }
  std::sort(sc.tw.begin(), sc.tw.end(), std::greater<>());
  std::sort(sc.ts.begin(), sc.ts.end());
  sc.hw.assign(q + 1, 0);
  sc.ht.assign(q + 1, 0);
  for (std::size_t k = 1; k <= q; ++k) {
    sc.hw[k] = sc.hw[k - 1] + sc.tw[k - 1];
    sc.ht[k] = sc.ht[k - 1] + sc.ts[k - 1];
  }
  std::int64_t best = 0;  // K = 0
  std::size_t khi = 0, klo = q + 1;
  for (std::size_t k = 1; k <= q; ++k) {
    if (std::min(sc.hw[k], cap_sum) - sc.ht[k] > target) {
      khi = k;
      klo = std::min(klo, k);
    }
  }
  for (std::size_t k = khi + 1; k <= q; ++k) {
    best = std::max(best, std::min(sc.hw[k], cap_sum) - sc.ht[k]);
  }
  if (khi == 0) return best;
  sc.def.left = deficit_budget;
  // relaxed knapsacks: increments of min(red_j, k heaviest) in inc; exact ones convolved after
  sc.inc.clear();
  std::vector<std::size_t> exact;
  std::vector<std::size_t> kmax(m, 0);
  sc.gs.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    sc.gs[j].assign(1, 0);
    if (cand[j].empty()) continue;
    kmax[j] = most_items_fitting(w, cand[j], cap[j], khi, sc.g);
    const i128 cost = static_cast<i128>(cand[j].size()) * kmax[j] * (cap[j] / 64 + 1);
    if (cost <= exact_budget) {
      exact.push_back(j);
      continue;
    }
    std::int64_t fill = 0;
    for (std::size_t k = 1; k <= kmax[j]; ++k) {
      const std::int64_t next = std::min(red[j], fill + sc.g[sc.g.size() - k]);
      sc.inc.push_back(next - fill);
      sc.gs[j].push_back(next);
      fill = next;
    }
  }
  // d[K]: the largest sum_j G_j(k_j) with sum_j k_j = K, K <= khi
  std::size_t reach = merge_concave(sc.inc, khi, sc.d);
  for (std::size_t j : exact) {
    const std::size_t km = kmax[j];
    // G_j(k) by a bitset per count: bit s of row k set if k items weigh exactly s
    const std::size_t words = static_cast<std::size_t>(cap[j] / 64 + 1);
    sc.bits.assign((km + 1) * words, 0);
    sc.bits[0] = 1;
    const std::size_t top_bit = static_cast<std::size_t>(cap[j] % 64);
    const std::uint64_t top_mask = top_bit == 63 ? ~0ULL : ((1ULL << (top_bit + 1)) - 1);
    for (int i : cand[j]) {
      const std::size_t ws = static_cast<std::size_t>(w[sz(i)] / 64);
      const unsigned bs = static_cast<unsigned>(w[sz(i)] % 64);
      for (std::size_t k = km; k >= 1; --k) {
        const std::uint64_t* src = sc.bits.data() + (k - 1) * words;
        std::uint64_t* dst = sc.bits.data() + k * words;
        for (std::size_t t = words; t-- > ws;) {
          const std::size_t s = t - ws;
          std::uint64_t v = src[s] << bs;
          if (bs != 0 && s > 0) v |= src[s - 1] >> (64 - bs);
          dst[t] |= v;
        }
        dst[words - 1] &= top_mask;
      }
    }
    sc.g.assign(km + 1, kNoCount);
    for (std::size_t k = 0; k <= km; ++k) {
      const std::uint64_t* row = sc.bits.data() + k * words;
      for (std::size_t t = words; t-- > 0;) {
        if (row[t] != 0) {
          sc.g[k] = std::min(red[j], static_cast<std::int64_t>(t * 64) +
                                         (63 - __builtin_clzll(row[t])));
          break;
        }
      }
    }
    sc.gs[j] = sc.g;
    reach = add_knapsack_counts(sc.d, reach, sc.g, khi, sc.nd);
  }
  // nested: for the t smallest knapsacks B (by capacity) and the rest A, a solution with k_B
  // items in B fills B at most D_B(k_B) (their G_j convolved) and A at most min(the K - k_B
  // largest weights, the sum of A's red_j), which sees small knapsacks that only light items
  // fill without slack (iscor dissimilar n = 1000: a knapsack of 64 and one of 1,113 against
  // nine of up to 111,925). Examined for the counts klo..khi the pooled bound leaves open.
  sc.chain.assign(khi + 1, kInf);
  sc.order.clear();
  for (std::size_t j = 0; j < m; ++j) {
    if (!cand[j].empty()) sc.order.push_back(j);
  }
  std::stable_sort(sc.order.begin(), sc.order.end(), [&](std::size_t a, std::size_t b) { return cap[a] < cap[b]; });
  std::int64_t cap_a = 0;
  for (std::size_t j : sc.order) cap_a += red[j];
  sc.pd.assign(khi + 1, kNoCount);
  sc.pd[0] = 0;
  std::size_t pd_reach = 0;
  for (std::size_t t = 0; t + 1 < sc.order.size(); ++t) {
    const std::size_t j = sc.order[t];
    pd_reach = add_knapsack_counts(sc.pd, pd_reach, sc.gs[j], khi, sc.nd);
    cap_a -= red[j];
    for (std::size_t k = klo; k <= khi; ++k) {
      std::int64_t most = kNoCount;
      for (std::size_t kb = 0; kb <= std::min(k, pd_reach); ++kb) {
        if (sc.pd[kb] != kNoCount) most = std::max(most, sc.pd[kb] + std::min(sc.hw[k - kb], cap_a));
      }
      sc.chain[k] = std::min(sc.chain[k], most);
    }
  }
  for (std::size_t k = 1; k <= reach; ++k) {
    if (sc.d[k] == kNoCount) continue;
    std::int64_t bk = std::min({sc.d[k], sc.hw[k], cap_sum, sc.chain[k]}) - sc.ht[k];
    if (bk > target && deficit_budget > 0) {
      // the deficit: K items weigh at most H(K) less, for each of them lighter than the K-th
      // largest weight tau, its shortfall tau - w_i. So 16 F <= a sum_j f_j + (16 - a) (H(K)
      // - sum_j d_j) for a in [0, 16], which splits by knapsack into the best sum of exactly
      // k_j values v_i = a w_i - (16 - a) max(0, tau - w_i) within c_j (a DP over count and
      // capacity where it costs at most deficit_budget cells, else min(a red_j, the k largest
      // v_i)), convolved over the knapsacks as d is
      // (until the count is closed; the DP cells of all of them within deficit_budget)
      const std::int64_t tau = sc.tw[k - 1];
      for (std::int64_t a : {15, 14, 12}) {
        const std::int64_t db =
            deficit_count_bound(w, cand, cap, red, k, tau, a, deficit_budget, sc.def);
        if (db == kNoCount) break;  // no way to place k items: bk stands
        bk = std::min(bk, ((16 - a) * sc.hw[k] + db) / 16 - sc.ht[k]);
        if (bk <= target) break;
      }
    }
    best = std::max(best, bk);
  }
  return best;
}

std::vector<int> all_items(const Core& c) {
  std::vector<int> v(sz(c.n));
  std::iota(v.begin(), v.end(), 0);
  return v;
}

// the heuristic solution on the core: per core item its knapsack or -1
std::vector<int> heuristic_core(const Core& c) {
  std::vector<int> bin(sz(c.n), -1);
  std::vector<std::int64_t> res = c.cap;
  greedy_fill(c, bin, res, all_items(c));
  local_improve(c, bin, res);
  return bin;
}

std::int64_t core_value(const Core& c, const std::vector<int>& bin) {
  std::int64_t v = 0;
  for (int i = 0; i < c.n; ++i) {
    if (bin[sz(i)] >= 0) v += c.p[sz(i)];
  }
  return v;
}

// true if more than `limit` subsets of the items allowed in knapsack j fit it (a counting DP
// over capacity, saturated at the limit); capacities above 10^6 count as too many
bool many_subsets(const Core& c, int j, std::int64_t limit) {
  const std::int64_t cap = c.cap[sz(j)];
  if (cap > 1'000'000) return true;
  std::vector<std::int64_t> count(static_cast<std::size_t>(cap) + 1, 0);
  count[0] = 1;
  for (int i = 0; i < c.n; ++i) {
    if (!c.allowed(i, j)) continue;
    const std::int64_t w = c.w[sz(i)];
    for (std::int64_t x = cap; x >= w; --x) {
      count[static_cast<std::size_t>(x)] = std::min(
          limit, count[static_cast<std::size_t>(x)] + count[static_cast<std::size_t>(x - w)]);
    }
  }
  std::int64_t total = 0;
  for (std::int64_t v : count) {
    total = std::min(limit, total + v);
    if (total >= limit) return true;
  }
  return false;
}

// bin completion for few items per knapsack (bit masks: at most 64 items and knapsacks; at
// most 8 items per knapsack on average, or else every knapsack but the largest with at most 5
// million fitting subsets), item branching otherwise
bool use_bin_completion(const Core& c, const MkpOptions& o) {
  if (o.search == MkpSearch::Items || o.search == MkpSearch::Knapsacks) return false;
  const bool fits = c.n <= 64 && c.m <= 64 && c.m >= 2;
  if (o.search == MkpSearch::BinCompletion || !fits) return fits;
  // at most 8 items per knapsack on average: the reduced-cost test keeps the subsets few
  if (c.n <= 8 * c.m) return true;
  int largest = 0;
  for (int j = 1; j < c.m; ++j) {
    if (c.cap[sz(j)] > c.cap[sz(largest)]) largest = j;
  }
  for (int j = 0; j < c.m; ++j) {
    if (j != largest && many_subsets(c, j, 5'000'000)) return false;
  }
  return true;
}

// the depth-first branch and bound over core items
class Search {
 public:
  Search(const Core& core, const MkpOptions& options, Clock::time_point start)
      : c_(core), opt_(options), start_(start) {}

  void run();

  std::int64_t best_value = 0;
  std::vector<int> best_bin;
  std::int64_t upper_bound = 0;
  bool complete = true;
  std::int64_t nodes = 0;

 private:
  struct Frame {
    int item = 0;                   // core item branched on
    std::size_t first = 0;          // its children in children_
    int count = 0;                  // number of children
    int next = 0;                   // next child to try
    int applied = -2;               // child now applied: knapsack, -1 left out, -2 none
    std::int64_t bound = 0;         // bound of this node
    std::vector<std::int64_t> lam;  // lagrangian multipliers reached at this node (may be empty)
  };

  // bound of the node whose undecided items are k..n-1; may improve the incumbent; sets
  // first_item_ to the first undecided item that still fits somewhere (n if none)
  std::int64_t evaluate(int k);
  // bin completion: fill the knapsacks of bc_order_ one at a time with maximal, undominated
  // subsets of the items left (for at most 64 items and 64 knapsacks)
  void run_bin_completion(std::int64_t root_bound);
  void bc(std::size_t depth, std::int64_t bound);
  void enumerate_subsets(int j, std::uint64_t later);
  void subsets_dfs(std::size_t t, std::uint64_t mask, std::int64_t w, std::int64_t p,
                   std::int64_t rp, std::int64_t min_out);
  // try to place `sel` (core items) into the residual knapsacks; complete placement -> true;
  // placements in split_bin_ (per item of sel), the residuals in split_res_
  bool split(const std::vector<int>& sel);
  bool split_by_subset_sums(const std::vector<int>& sel);
  bool place_complete_ = false;  // the last split_by_subset_sums placed everything
  std::vector<int> saved_place_, saved_sorted_;
  std::vector<std::int64_t> saved_pres_;
  bool pack(std::size_t t, std::int64_t suffix);
  // knapsack-by-knapsack search (Pisinger's mulknap): item i into the first open knapsack or
  // out of it (and out of its empty twins)
  void run_knapsacks();
  // second pass of the split: each knapsack the subset sums left short is refilled by a 0-1
  // knapsack over its own items and the items placed nowhere (bin, residuals r, value v)
  void refill_knapsacks(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v);
  // pair exchange: knapsack a refilled by a 0-1 knapsack over its items, those of knapsack b and
  // the items placed nowhere, then b over what is left; kept when the two gain (b: the largest
  // knapsack, and the next larger one); repeated while it gains, at most `passes` times
  void pair_refill(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v,
                   int passes);
  // the best 0-1 knapsack filling of knapsack j (capacity res_[j]) from `pool` (items of rem_
  // allowed in j): its value, its items in kp_sel_ (positions in pool)
  std::int64_t fill_one(int j, const std::vector<int>& pool);
  // the exact 0-1 knapsack of kp: its value, its items in kp_sel_ (positions in kp); the
  // depth-first search and DP of SmallKnapsack for at most 64 items (dfs_share as there),
  // solve_knapsack beyond or when that runs too long
  std::int64_t best_filling(const KnapsackInstance& kp, std::int64_t dfs_share = 16);
  // incumbent from one 0-1 knapsack per knapsack in turn (smallest first, then largest
  // first), each over the items the previous ones left
  void sequential_fill();
  // the bound test of the node just evaluated: items that cannot be in a solution better than
  // the incumbent leave the subtree (marked used_, recorded on trail_); needs brk_ >= 0
  void reduce_items(std::int64_t bound);
  // the first knapsack position (in kord_) some item of rem_ may enter, m if none
  int first_open_position() const;
  // i may enter knapsack j on this path: allowed there and not excluded by branching
  bool may_enter(int i, int j) const {
    return may_enter_unfixed(i, j) && (fixed_out_.empty() || !fixed_out_[sz(i) * sz(c_.m) + sz(j)]);
  }
  // the same before the root's reduced-cost fixing
  bool may_enter_unfixed(int i, int j) const {
    return c_.allowed(i, j) && kpos_[sz(j)] >= from_[sz(i)];
  }
  // pairs (item, knapsack) of no solution better than the incumbent, by the reduced-cost fixing
  // of the root's column generation (empty: none)
  std::vector<std::uint8_t> fixed_out_;
  void consider(const std::vector<int>& bin, std::int64_t value);
  bool limit_hit();
  // the Dantzig-Wolfe bound of the node by column generation (mkp_dw.h), relative to value_;
  // the packing of its columns may improve the incumbent; sets dw_lam_ (scaled by lr_scale_)
  std::int64_t dantzig_wolfe();
  std::vector<std::int64_t> dw_lam_;  // multipliers of the root's column generation (or empty)
  bool dw_converged_ = false;         // it converged or attained the floor of its master value
  bool dw_ran_ = false;               // the root's column generation has run

  const Core& c_;
  const MkpOptions& opt_;
  Clock::time_point start_;

  std::vector<std::int64_t> res_;  // residual capacities
  std::vector<int> bin_;           // current partial assignment (core items)
  std::int64_t value_ = 0;         // profit of bin_
  std::vector<int> excluded_;      // items left out by branching on the current path
  std::vector<int> children_;
  std::vector<Frame> stack_;
  int first_item_ = 0;
  std::vector<std::uint8_t> used_;  // items placed by bin completion or the knapsack search
  // knapsack search: knapsacks by increasing capacity (kord_), the position of each (kpos_),
  // per item the first position it may still enter (from_: 0 unless excluded by branching)
  bool knapsacks_mode_ = false;
  std::vector<int> kord_;
  std::vector<int> kpos_;
  std::vector<int> from_;
  std::vector<int> trail_;  // items removed by reduce_items, undone per node
  // the break item of the last evaluate's surrogate (-1: none, everything fitted), the profit
  // and weight of the items before it and the surrogate capacity
  int brk_ = -1;
  std::int64_t brk_psum_ = 0;
  std::int64_t brk_wsum_ = 0;
  std::int64_t brk_cap_ = 0;
  const std::vector<std::int64_t>* parent_lam_ = nullptr;
  // the lagrangian knapsacks of a node evaluated with one iteration: a child evaluated at the
  // same multipliers keeps knapsack j's solution when every item of it may still enter j and
  // j's residual is unchanged but for the items of it put into j since (its candidates only
  // shrink down the tree, so it stays optimal: see lagrangian)
  struct LrCache {
    std::vector<std::int64_t> res;         // residuals at that node
    std::vector<std::vector<int>> sel;     // per knapsack its knapsack solution
    std::vector<std::int64_t> z;           // per knapsack its value (scaled)
  };
  const LrCache* parent_cache_ = nullptr;  // the parent's (knapsack search only), or null
  LrCache cache_out_;                      // this node's, when lr_cached_
  bool lr_cached_ = false;

  // bin completion state
  struct Subset {
    std::uint64_t mask = 0;
    std::int64_t profit = 0;
    std::int64_t reduced = 0;  // sum of S p_i - lambda_i (when the lagrangian ran)
  };
  bool sub_use_rp_ = false;                        // prune subsets by their reduced profit
  std::int64_t sub_threshold_ = 0;                 // keep only subsets of reduced profit >= this
  std::vector<std::int64_t> sub_rp_;               // per candidate position: S p - lambda
  std::vector<std::int64_t> sub_rp_suffix_;        // sum of the positive ones from a position on
  std::vector<int> bc_order_;                      // knapsacks in the order they are filled
  std::vector<std::uint64_t> allow_mask_;          // per item: knapsacks it may go into (and fits)
  std::vector<std::vector<std::int64_t>> bc_lam_;  // multipliers per depth
  std::vector<std::int64_t> bc_bounds_;            // bound of the node open at each depth
  std::vector<int> sub_cand_;                      // candidates of the knapsack being filled
  std::int64_t sub_cap_ = 0;
  std::uint64_t sub_later_ = 0;
  std::vector<Subset> sub_out_;
  std::uint64_t used_mask_ = 0;
  struct KeyHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::size_t>& k) const {
      return std::hash<std::uint64_t>()(k.first * 0x9e3779b97f4a7c15ULL + k.second);
    }
  };
  std::unordered_map<std::pair<std::uint64_t, std::size_t>, std::int64_t, KeyHash> memo_;
  bool aborted_ = false;

  // scratch
  std::vector<int> rem_;  // (ascending)
  std::vector<std::int64_t> red_;
  std::vector<std::int64_t> wlist_;
  std::vector<std::uint64_t> bits_;
  std::vector<int> reach_;
  std::vector<int> sorted_;
  std::vector<std::pair<std::int64_t, int>> wkeys_;  // (weight, item) of split_by_subset_sums
  std::vector<int> pos_of_;                          // item -> position in sorted_ (its items)
  std::vector<int> place_;
  std::vector<std::int64_t> pres_;
  std::int64_t pack_budget_ = 0;
  std::vector<int> order_;

  // fill-count bound state
  std::vector<std::vector<int>> cb_cand_;
  CountBoundScratch cb_scratch_;
  bool cb_useful_ = true;
  std::int64_t cb_tries_ = 0, cb_gains_ = 0;
  // a step of evaluate that runs while it pays: after each try that did not, the next one waits
  // twice as many calls (up to 64); after one that did, the next call tries again
  struct Backoff {
    std::int64_t wait = 0;   // calls since the last try
    std::int64_t every = 1;  // calls between tries
    bool due() {
      if (++wait < every) return false;
      wait = 0;
      return true;
    }
    void paid(bool yes) { every = yes ? 1 : std::min<std::int64_t>(2 * every, 64); }
  };
  Backoff cb_backoff_, split_backoff_;  // the fill-count bound's and the split's
  // the surrogate knapsack of a node: its items (a count: see evaluate), capacity, bound
  // (relative to value_) and solution
  struct Surrogate {
    bool valid = false;
    std::size_t items = 0;
    std::int64_t capacity = 0;
    std::int64_t bound = 0;
    std::vector<int> selected;
  };
  const Surrogate* parent_sur_ = nullptr;  // the parent's (knapsack search only), or null
  Surrogate sur_out_;                      // this node's, when valid

  // lagrangian relaxation of "each item at most once" (profits scaled by lr_scale_)
  // stops early when after 3 iterations the bound is still >= stop_at (no gain over the surrogate)
  std::int64_t lagrangian(int iterations, std::int64_t target, std::int64_t stop_at);
  bool lr_enabled_ = false;
  std::int64_t lr_scale_ = 16;
  std::vector<std::int64_t> lam_;         // multipliers of the node being evaluated (scaled)
  std::vector<std::int64_t> best_lam_;    // scratch
  std::vector<int> count_;                // per core item: knapsacks choosing it
  std::vector<int> lr_pick_;              // per core item: a knapsack choosing it
  std::vector<std::vector<int>> lr_sel_;  // per knapsack: the items its knapsack solve took
  SmallKnapsack small_kp_;
  KnapsackInstance kp_;
  std::vector<int> kp_sel_;
  std::vector<std::uint8_t> taken_;  // pair_refill: items knapsack a took
  bool lr_valid_ = false;           // the last evaluate ran the lagrangian
  std::int64_t lr_ub_s_ = 0;        // its best bound (scaled, relative to value_)
  std::vector<std::int64_t> lr_z_;  // per knapsack: its knapsack value at that bound
  std::vector<std::int64_t> lr_z_cur_;
};

void Search::consider(const std::vector<int>& bin, std::int64_t value) {
  if (value > best_value) {
    best_value = value;
    best_bin = bin;
  }
}

bool Search::limit_hit() {
  if (opt_.node_limit > 0 && nodes >= opt_.node_limit) return true;
  if (opt_.time_limit_seconds > 0 && seconds_since(start_) > opt_.time_limit_seconds) {
    return true;
  }
  return false;
}

// backtracking packing of sorted_[t..] into pres_ (weights decreasing), with symmetry
bool Search::pack(std::size_t t, std::int64_t suffix) {
  if (t == sorted_.size()) return true;
  if (--pack_budget_ < 0) return false;
  // capacity usable by the remaining items: knapsacks holding at least the smallest one
  const std::int64_t wmin = c_.w[sz(sorted_.back())];
  std::int64_t usable = 0;
  for (int j = 0; j < c_.m; ++j) {
    if (pres_[sz(j)] >= wmin) usable += pres_[sz(j)];
  }
  if (usable < suffix) return false;
  const int i = sorted_[t];
  const std::int64_t w = c_.w[sz(i)];
  // best fit first: the knapsacks in order of increasing residual
  int order[64];
  int q = 0;
  for (int j = 0; j < c_.m && q < 64; ++j) {
    if (c_.allowed(i, j) && pres_[sz(j)] >= w) order[q++] = j;
  }
  std::sort(order, order + q, [&](int a, int b) {
    return pres_[sz(a)] != pres_[sz(b)] ? pres_[sz(a)] < pres_[sz(b)] : a < b;
  });
  for (int o = 0; o < q; ++o) {
    const int j = order[o];
    bool twin = false;
    for (int o2 = 0; o2 < o && !twin; ++o2) {
      const int j2 = order[o2];
      twin = c_.bin_class[sz(j2)] == c_.bin_class[sz(j)] && pres_[sz(j2)] == pres_[sz(j)];
    }
    if (twin) continue;
    pres_[sz(j)] -= w;
    place_[t] = j;
    if (pack(t + 1, suffix - w)) return true;
    pres_[sz(j)] += w;
    if (pack_budget_ < 0) return false;
  }
  return false;
}

bool Search::split(const std::vector<int>& sel) {
  // the subset sums first (cheap); if they leave items out and there are few, a backtracking
  // packing; if that fails too, the subset sums' partial placement stands
  if (split_by_subset_sums(sel) || sel.size() > 64) return place_complete_;
  saved_place_ = place_;
  saved_pres_ = pres_;
  saved_sorted_ = sorted_;
  // backtracking packing, heaviest first
  sorted_ = sel;
  std::sort(sorted_.begin(), sorted_.end(), [&](int a, int b) {
    return c_.w[sz(a)] != c_.w[sz(b)] ? c_.w[sz(a)] > c_.w[sz(b)] : a < b;
  });
  place_.assign(sorted_.size(), -1);
  pres_ = res_;
  std::int64_t total = 0;
  for (int i : sorted_) total += c_.w[sz(i)];
  // a serious effort at the root, where closing the gap ends the whole search
  pack_budget_ = nodes <= 1 ? 200'000 : 500 + 50 * static_cast<std::int64_t>(sorted_.size());
  if (pack(0, total)) return true;
  place_.swap(saved_place_);
  pres_.swap(saved_pres_);
  sorted_.swap(saved_sorted_);
  return false;
}

bool Search::split_by_subset_sums(const std::vector<int>& sel) {
  // fill the knapsacks one at a time by subset sum, smallest residual first, candidates
  // heaviest first
  // (sorted on (weight, index) pairs, so that the comparisons read no other array)
  wkeys_.resize(sel.size());
  for (std::size_t t = 0; t < sel.size(); ++t) wkeys_[t] = {c_.w[sz(sel[t])], sel[t]};
  std::sort(wkeys_.begin(), wkeys_.end(), [](const std::pair<std::int64_t, int>& a,
                                             const std::pair<std::int64_t, int>& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  sorted_.resize(sel.size());
  for (std::size_t t = 0; t < sel.size(); ++t) sorted_[t] = wkeys_[t].second;
  place_.assign(sel.size(), -1);
  pres_ = res_;
  pos_of_.resize(sz(c_.n));
  for (std::size_t t = 0; t < sorted_.size(); ++t) pos_of_[sz(sorted_[t])] = static_cast<int>(t);
  order_.resize(sz(c_.m));
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return pres_[sz(a)] != pres_[sz(b)] ? pres_[sz(a)] < pres_[sz(b)] : a < b;
  });
  std::vector<int> cand, chosen;
  std::size_t placed = 0;
  for (int j : order_) {
    cand.clear();
    for (std::size_t t = 0; t < sorted_.size(); ++t) {
      const int i = sorted_[t];
      if (place_[t] < 0 && c_.allowed(i, j) && c_.w[sz(i)] <= pres_[sz(j)]) cand.push_back(i);
    }
    if (cand.empty()) continue;
    fill_subset_sum(c_.w, cand, pres_[sz(j)], chosen, reach_);
    for (int i : chosen) {
      place_[sz(pos_of_[sz(i)])] = j;
      pres_[sz(j)] -= c_.w[sz(i)];
      ++placed;
    }
  }
  place_complete_ = placed == sel.size();
  return place_complete_;
}

std::int64_t Search::evaluate(int k) {
  lr_valid_ = false;
  sur_out_.valid = false;
  // the undecided items that still fit some allowed residual
  rem_.clear();
  for (int i = k; i < c_.n; ++i) {
    if (used_[sz(i)]) continue;
    for (int j = 0; j < c_.m; ++j) {
      if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
        rem_.push_back(i);
        break;
      }
    }
  }
  first_item_ = rem_.empty() ? c_.n : rem_[0];
  if (rem_.empty()) {
    consider(bin_, value_);
    return value_;
  }
  // below the root of the knapsack search, after a converged column generation, the
  // lagrangian at the parent's multipliers goes first: it reuses most of the parent's knapsack
  // solutions and is the strongest bound there (on iscor m = 10, n = 100 it closed most nodes
  // the surrogate left open), so the surrogate and its split run only where it fails
  std::int64_t lr_first = kInf;
  if (knapsacks_mode_ && lr_enabled_ && dw_converged_ && parent_lam_ != nullptr && !parent_lam_->empty() &&
      static_cast<int>(rem_.size()) <= opt_.lagrangian_max_items) {
    lam_ = *parent_lam_;
    lr_first = value_ + lagrangian(opt_.lagrangian_node_iterations_dw, best_value - value_, kInf);
    if (lr_first <= best_value) return lr_first;
  }
  // residuals reduced to the largest reachable sum of the weights allowed there
  std::int64_t cap_sum = 0;
  red_.assign(sz(c_.m), 0);
  for (int j = 0; j < c_.m; ++j) {
    if (res_[sz(j)] == 0) continue;
    // (count and sum first; the weights are listed only when the subset sum is affordable)
    std::int64_t s = 0, count = 0;
    for (int i : rem_) {
      if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
        ++count;
        s += c_.w[sz(i)];
      }
    }
    std::int64_t r = std::min(s, res_[sz(j)]);
    if (s > res_[sz(j)] && count * (res_[sz(j)] / 64 + 1) <= (1LL << 16)) {
      wlist_.clear();
      for (int i : rem_) {
        if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) wlist_.push_back(c_.w[sz(i)]);
      }
      r = max_subset_sum(wlist_, res_[sz(j)], bits_);
    }
    red_[sz(j)] = r;
    cap_sum += r;
  }
  // Dantzig bound on the surrogate knapsack (rem_ is in efficiency order)
  std::int64_t wsum = 0, psum = 0;
  std::int64_t dantzig = -1;
  brk_ = -1;
  for (int i : rem_) {
    if (wsum + c_.w[sz(i)] > cap_sum) {
      const i128 frac = static_cast<i128>(cap_sum - wsum) * c_.p[sz(i)] / c_.w[sz(i)];
      dantzig = psum + static_cast<std::int64_t>(frac);
      brk_ = i;
      brk_psum_ = psum;
      brk_wsum_ = wsum;
      brk_cap_ = cap_sum;
      break;
    }
    wsum += c_.w[sz(i)];
    psum += c_.p[sz(i)];
  }
  std::vector<int> sel;
  std::int64_t bound = 0;
  if (dantzig < 0) {
    // everything left fits the surrogate: it takes all of it
    sel = rem_;
    bound = value_ + psum;
  } else {
    if (std::min(lr_first, value_ + dantzig) <= best_value) return std::min(lr_first, value_ + dantzig);
    // (the same items and capacity as the parent's surrogate: rem_ only shrinks down the tree,
    // so the same size is the same set; typically the child that left an item out)
    if (parent_sur_ != nullptr && parent_sur_->valid && parent_sur_->items == rem_.size() &&
        parent_sur_->capacity == cap_sum) {
      sur_out_ = *parent_sur_;
    } else {
      KnapsackInstance kp;
      kp.capacity = cap_sum;
      kp.profits.reserve(rem_.size());
      kp.weights.reserve(rem_.size());
      for (int i : rem_) {
        kp.profits.push_back(c_.p[sz(i)]);
        kp.weights.push_back(c_.w[sz(i)]);
      }
      KnapsackOptions ko;
      if (opt_.time_limit_seconds > 0) {
        ko.time_limit_seconds = std::max(1e-3, opt_.time_limit_seconds - seconds_since(start_));
      }
      // (only a surrogate worth more than the incumbent keeps the node open: the core search
      // drops the rest; 4x faster on iscor m = 10, n = 100 dissimilar seed 5)
      ko.cutoff = best_value - value_;
      const KnapsackResult kr = solve_knapsack(kp, ko);
      sur_out_.valid = true;
      sur_out_.items = rem_.size();
      sur_out_.capacity = cap_sum;
      sur_out_.bound = std::min(kr.upper_bound, dantzig);
      sur_out_.selected.clear();
      for (int t : kr.selected) sur_out_.selected.push_back(rem_[sz(t)]);
    }
    bound = value_ + sur_out_.bound;
    sel = sur_out_.selected;
    if (std::min(lr_first, bound) <= best_value) return std::min(lr_first, bound);
  }
  bound = std::min(bound, lr_first);
  // the split, in the knapsack search while it pays: after a split that neither placed the
  // whole surrogate nor improved the incumbent the next one waits twice as many nodes (up to
  // 64), after one that did the next node splits again (on iscor m = 10, n = 100 dissimilar
  // seed 5 it ran at 125,000 nodes and never succeeded, at 40 % of the time)
  if (opt_.bound_and_bound && (!knapsacks_mode_ || nodes <= 1 || split_backoff_.due())) {
    const std::int64_t before = best_value;
    // bound and bound: split the surrogate solution into the knapsacks
    const bool full = split(sel);
    std::vector<int> bin = bin_;
    std::int64_t v = value_;
    for (std::size_t t = 0; t < sorted_.size(); ++t) {
      if (place_[t] >= 0) {
        bin[sz(sorted_[t])] = place_[t];
        v += c_.p[sz(sorted_[t])];
      }
    }
    if (!full && knapsacks_mode_) refill_knapsacks(bin, pres_, v);
    // (the root's heuristics once: not again when the root is evaluated after its fixing)
    const bool first_root = nodes <= 1 && !dw_ran_;
    if (!full && knapsacks_mode_ && first_root && v < bound) pair_refill(bin, pres_, v, 3);
    if (!full && knapsacks_mode_ && first_root) sequential_fill();
    if (!full) v += greedy_fill(c_, bin, pres_, rem_);
    consider(bin, v);
    split_backoff_.paid(full || best_value > before);
    if (bound <= best_value) return bound;
  }
  // the Dantzig-Wolfe bound at the root of the knapsack search (its multipliers start the
  // lagrangian of every node below)
  // (once: the root is evaluated again on the pairs its reduced-cost fixing leaves, where the
  // surrogate, its split and the other bounds see the smaller problem)
  if (knapsacks_mode_ && nodes <= 1 && !dw_ran_ && lr_enabled_ && opt_.dw_root_rounds > 0 &&
      static_cast<int>(rem_.size()) <= opt_.lagrangian_max_items) {
    dw_ran_ = true;
    bound = std::min(bound, value_ + dantzig_wolfe());
    if (bound <= best_value) return bound;
    if (!fixed_out_.empty()) return std::min(bound, evaluate(k));
  }
  // the fill-count bound (knapsack search only; dropped when 64 tries gained nothing, and like
  // the split waiting twice as many nodes after each try that did not close its node: on
  // iscor m = 10, n = 100 dissimilar seed 5, after the lagrangian, it closed 31 of 60,000)
  if (knapsacks_mode_ && opt_.count_bound && cb_useful_ && (nodes <= 1 || cb_backoff_.due())) {
    cb_cand_.resize(sz(c_.m));
    for (int j = 0; j < c_.m; ++j) {
      cb_cand_[sz(j)].clear();
      if (res_[sz(j)] == 0) continue;
      for (int i : rem_) {
        if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) cb_cand_[sz(j)].push_back(i);
      }
    }
    // (the deficit refinement at the root only, where closing the gap ends the search, and not
    // after a converged column generation: on iscor m = 10, n = 100, seeds 1-30, it closed one
    // more root there but cost 20 % of a typical root; without it the median time of the
    // dissimilar cell fell from 0.22 to 0.17 s, with the same instances proven)
    const std::int64_t cb =
        fill_count_bound(c_.w, c_.p, rem_, cb_cand_, res_, red_, cap_sum, best_value - value_,
                         1 << 18, nodes <= 1 && !dw_converged_ ? (1 << 27) : 0, cb_scratch_);
    {
      ++cb_tries_;
      if (value_ + cb < bound) {
        ++cb_gains_;
        bound = value_ + cb;
      }
      if (cb_tries_ >= 64 && cb_gains_ == 0) cb_useful_ = false;
      cb_backoff_.paid(bound <= best_value);
      if (bound <= best_value) return bound;
    }
  }
  // the lagrangian bound, from the multipliers of the parent node (or the Dantzig ones)
  if (lr_first == kInf && lr_enabled_ && static_cast<int>(rem_.size()) <= opt_.lagrangian_max_items) {
    const bool root = parent_lam_ == nullptr || parent_lam_->empty();
    if (root && !dw_lam_.empty()) {
      lam_ = dw_lam_;
    } else if (root) {
      // lambda_i = p_i - e w_i above the critical efficiency e = p_b / w_b of the break item
      lam_.assign(sz(c_.n), 0);
      std::int64_t ws = 0;
      int brk = -1;
      for (int i : rem_) {
        if (ws + c_.w[sz(i)] > cap_sum) {
          brk = i;
          break;
        }
        ws += c_.w[sz(i)];
      }
      if (brk >= 0) {
        for (int i : rem_) {
          if (i == brk) break;
          const i128 l = static_cast<i128>(lr_scale_) * c_.p[sz(i)] -
                         static_cast<i128>(lr_scale_) * c_.p[sz(brk)] * c_.w[sz(i)] / c_.w[sz(brk)];
          lam_[sz(i)] = std::max<std::int64_t>(0, static_cast<std::int64_t>(l));
        }
      }
    } else {
      lam_ = *parent_lam_;
    }
    // (after a converged column generation its multipliers are already the best ones)
    int iterations = opt_.lagrangian_root_iterations;
    if (!(root && nodes <= 1)) {
      iterations = dw_converged_ ? opt_.lagrangian_node_iterations_dw
                                 : opt_.lagrangian_node_iterations;
    } else if (dw_converged_) {
      iterations = 1;
    }
    const std::int64_t lr =
        lagrangian(iterations, best_value - value_, root && nodes <= 1 ? kInf : bound - value_);
    bound = std::min(bound, value_ + lr);
  }
  return bound;
}

std::int64_t Search::lagrangian(int iterations, std::int64_t target, std::int64_t stop_at) {
  const std::int64_t S = lr_scale_;
  std::int64_t best_ub = kInf;
  best_lam_ = lam_;
  double theta = 1.0;
  int since = 0;
  lr_sel_.resize(sz(c_.m));
  lr_z_cur_.assign(sz(c_.m), 0);
  lr_z_.assign(sz(c_.m), 0);
  KnapsackInstance kp;
  std::vector<int> kp_items;
  // the parent's knapsack solutions serve the first iteration if its multipliers are these
  bool reuse = parent_cache_ != nullptr && parent_lam_ != nullptr &&
               parent_cache_->sel.size() == sz(c_.m) && *parent_lam_ == lam_;
  lr_cached_ = false;
  for (int it = 0; it < iterations; ++it) {
    std::int64_t ub = 0;
    for (int i : rem_) {
      ub += lam_[sz(i)];
      count_[sz(i)] = 0;
    }
    // one knapsack per residual; twins (same class, same residual) share the solve
    for (int j = 0; j < c_.m; ++j) {
      lr_sel_[sz(j)].clear();
      if (res_[sz(j)] == 0) continue;
      if (reuse) {
        // the parent's solution F of j stays optimal here once the items D of it that went
        // into j since are taken out, with value z - (reduced profit of D): any filling G of
        // what is left, with D, fills j at the parent, so z >= rp(G) + rp(D), and F \ D is one.
        // (an item not used_ that may enter j, whose residual it fitted, is still a candidate)
        bool still = true;
        std::int64_t drop_w = 0, drop_rp = 0;
        for (int i : parent_cache_->sel[sz(j)]) {
          if (used_[sz(i)] && bin_[sz(i)] == j) {
            drop_w += c_.w[sz(i)];
            drop_rp += S * c_.p[sz(i)] - lam_[sz(i)];
          } else {
            still = still && !used_[sz(i)] && may_enter(i, j);
          }
        }
        if (still && parent_cache_->res[sz(j)] - drop_w == res_[sz(j)]) {
          for (int i : parent_cache_->sel[sz(j)]) {
            if (!used_[sz(i)]) lr_sel_[sz(j)].push_back(i);
          }
          const std::int64_t z = parent_cache_->z[sz(j)] - drop_rp;
          ub += z;
          lr_z_cur_[sz(j)] = z;
          for (int i : lr_sel_[sz(j)]) {
            ++count_[sz(i)];
            lr_pick_[sz(i)] = j;
          }
          continue;
        }
      }
      int twin = -1;
      for (int j2 = 0; j2 < j && twin < 0; ++j2) {
        if (c_.bin_class[sz(j2)] == c_.bin_class[sz(j)] && res_[sz(j2)] == res_[sz(j)]) twin = j2;
      }
      std::int64_t z = 0;
      if (twin >= 0) {
        lr_sel_[sz(j)] = lr_sel_[sz(twin)];
        for (int i : lr_sel_[sz(j)]) z += S * c_.p[sz(i)] - lam_[sz(i)];
      } else {
        kp.profits.clear();
        kp.weights.clear();
        kp_items.clear();
        kp.capacity = res_[sz(j)];
        for (int i : rem_) {
          const std::int64_t rp = S * c_.p[sz(i)] - lam_[sz(i)];
          if (rp > 0 && may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
            kp.profits.push_back(rp);
            kp.weights.push_back(c_.w[sz(i)]);
            kp_items.push_back(i);
          }
        }
        if (!kp_items.empty()) {
          z = best_filling(kp, knapsacks_mode_ ? 256 : 16);
          for (int t : kp_sel_) lr_sel_[sz(j)].push_back(kp_items[sz(t)]);
        }
      }
      ub += z;
      lr_z_cur_[sz(j)] = z;
      for (int i : lr_sel_[sz(j)]) {
        ++count_[sz(i)];
        lr_pick_[sz(i)] = j;
      }
    }
    reuse = false;
    if (iterations == 1) {
      cache_out_.res = res_;
      cache_out_.sel = lr_sel_;
      cache_out_.z = lr_z_cur_;
      lr_cached_ = true;
    }
    if (ub < best_ub) {
      best_ub = ub;
      best_lam_ = lam_;
      lr_z_ = lr_z_cur_;
      since = 0;
    } else if (++since >= 3) {
      theta *= 0.5;
      since = 0;
    }
    if (best_ub / S <= target) break;
    if (it >= 2 && best_ub / S >= stop_at) break;
    // a selection without conflicts is a solution; with conflicts, keep each item once
    {
      std::vector<int> bin = bin_;
      std::vector<std::int64_t> r = res_;
      std::int64_t v = value_;
      for (int i : rem_) {
        if (count_[sz(i)] == 0) continue;
        for (int j = 0; j < c_.m; ++j) {
          if (r[sz(j)] >= c_.w[sz(i)] && c_.allowed(i, j) &&
              std::find(lr_sel_[sz(j)].begin(), lr_sel_[sz(j)].end(), i) != lr_sel_[sz(j)].end()) {
            bin[sz(i)] = j;
            r[sz(j)] -= c_.w[sz(i)];
            v += c_.p[sz(i)];
            break;
          }
        }
      }
      v += greedy_fill(c_, bin, r, rem_);
      consider(bin, v);
      if (best_ub / S <= best_value - value_) break;
    }
    // projected subgradient step (Polyak), g_i = 1 - count_i
    double norm = 0.0;
    for (int i : rem_) {
      const int g = 1 - count_[sz(i)];
      if (g > 0 && lam_[sz(i)] == 0) continue;
      norm += static_cast<double>(g) * g;
    }
    if (norm == 0.0) break;
    const double gap = static_cast<double>(ub - S * std::max<std::int64_t>(target, 0));
    const double step = theta * std::max(gap, static_cast<double>(S)) / norm;
    for (int i : rem_) {
      const int g = 1 - count_[sz(i)];
      const double nl = static_cast<double>(lam_[sz(i)]) - step * g;
      lam_[sz(i)] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::llround(nl)));
    }
  }
  lam_ = best_lam_;
  if (best_ub < kInf) {
    lr_valid_ = true;
    lr_ub_s_ = best_ub;
  }
  return best_ub / S;
}

std::int64_t Search::dantzig_wolfe() {
  std::int64_t bound = kInf;
  DwResult pool;            // the columns of all passes
  std::int64_t best_before = best_value, bound_before = kInf;  // at the last fixing
  MkpInstance unrestricted;  // the node before any fixing
  // passes: each column generation runs on the pairs the fixing of the pass before left, so
  // that its columns (and their packing) concentrate on the solutions still in question
  for (int pass = 0; pass < 3; ++pass) {
    // the node as an instance of its own: the items of rem_, the residual capacities
    MkpInstance sub;
    const int q = static_cast<int>(rem_.size());
    sub.capacities = res_;
    sub.allowed.assign(sz(q), std::vector<bool>(sz(c_.m), false));
    for (int t = 0; t < q; ++t) {
      const int i = rem_[sz(t)];
      sub.profits.push_back(c_.p[sz(i)]);
      sub.weights.push_back(c_.w[sz(i)]);
      for (int j = 0; j < c_.m; ++j) {
        sub.allowed[sz(t)][sz(j)] = may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)];
      }
    }
    // the incumbent's packing of these items starts the master when it fits the node
    std::vector<std::vector<int>> start(1, std::vector<int>(sz(q), -1));
    for (int t = 0; t < q; ++t) start[0][sz(t)] = best_bin.empty() ? -1 : best_bin[sz(rem_[sz(t)])];
    if (!mkp_is_feasible(sub, start[0])) start.clear();
    DwOptions o;
    o.max_rounds = opt_.dw_root_rounds;
    o.pricing = opt_.dw_pricing;
    o.target = best_value - value_;
    if (opt_.time_limit_seconds > 0) {
      o.time_limit_seconds = std::max(1e-3, opt_.time_limit_seconds - seconds_since(start_));
    }
    DwResult dw = mkp_dw_bound(sub, start, o);
    bound = std::min(bound, dw.bound);
    dw_converged_ = dw.converged || dw.attained;
    dw_lam_.assign(sz(c_.n), 0);
    for (int t = 0; t < q; ++t) {
      const i128 l = static_cast<i128>(dw.multipliers[sz(t)]) * lr_scale_ / dw.scale;
      dw_lam_[sz(rem_[sz(t)])] = static_cast<std::int64_t>(l);
    }
    // the columns of every pass packed into a solution, the capacity they leave refilled
    pool.columns.insert(pool.columns.end(), dw.columns.begin(), dw.columns.end());
    pool.x.insert(pool.x.end(), dw.x.begin(), dw.x.end());
    if (pass == 0) unrestricted = sub;
    const std::vector<int> a = mkp_pack_columns(unrestricted, pool, 200'000);
    std::vector<int> bin = bin_;
    std::vector<std::int64_t> r = res_;
    std::int64_t v = value_;
    for (int t = 0; t < q; ++t) {
      const int j = a[sz(t)];
      if (j < 0) continue;
      bin[sz(rem_[sz(t)])] = j;
      r[sz(j)] -= c_.w[sz(rem_[sz(t)])];
      v += c_.p[sz(rem_[sz(t)])];
    }
    refill_knapsacks(bin, r, v);
    pair_refill(bin, r, v, 3);
    v += greedy_fill(c_, bin, r, rem_);
    consider(bin, v);
    if (bound <= best_value - value_ || !opt_.dw_fixing) break;
    // (a later pass fixes more only against a better incumbent or bound)
    if (pass > 0 && best_value == best_before && bound == bound_before) break;
    best_before = best_value;
    bound_before = bound;
    // reduced-cost fixing against the incumbent: pairs that cannot be in a better solution
    const std::vector<std::vector<bool>> keep =
        mkp_dw_fixing(sub, dw, best_value - value_, std::int64_t{1} << 21);
    // (fixed_out_ stays empty until a pair is fixed: may_enter and the root's second
    // evaluation depend on that)
    int newly = 0;
    for (int t = 0; t < q; ++t) {
      for (int j = 0; j < c_.m; ++j) {
        if (!sub.allowed[sz(t)][sz(j)] || keep[sz(t)][sz(j)]) continue;
        if (fixed_out_.empty()) fixed_out_.assign(sz(c_.n) * sz(c_.m), 0);
        fixed_out_[sz(rem_[sz(t)]) * sz(c_.m) + sz(j)] = 1;
        ++newly;
      }
    }
    if (newly == 0) break;
  }
  return bound;
}

void Search::run() {
  const int n = c_.n;
  const int m = c_.m;
  res_ = c_.cap;
  bin_.assign(sz(n), -1);
  value_ = 0;
  count_.assign(sz(n), 0);
  lr_pick_.assign(sz(n), -1);
  used_.assign(sz(n), 0);
  from_.assign(sz(n), 0);
  kord_.resize(sz(m));
  std::iota(kord_.begin(), kord_.end(), 0);
  std::stable_sort(kord_.begin(), kord_.end(),
                   [&](int a, int b) { return c_.cap[sz(a)] < c_.cap[sz(b)]; });
  kpos_.assign(sz(m), 0);
  for (int t = 0; t < m; ++t) kpos_[sz(kord_[sz(t)])] = t;
  {
    // scaled profits must stay far from overflow
    std::int64_t ps = 0;
    for (std::int64_t p : c_.p) ps += p;
    lr_enabled_ = (opt_.lagrangian_root_iterations > 0 || opt_.lagrangian_node_iterations > 0) &&
                  m > 1 && ps < (std::int64_t{1} << 56);
  }
  // incumbent from the greedy with local improvement
  best_bin = heuristic_core(c_);
  best_value = core_value(c_, best_bin);

  std::vector<int> tried;
  // open the node whose undecided items are k..; returns false if it was pruned
  auto open = [&](int k, std::int64_t parent_bound) {
    parent_lam_ = stack_.empty() ? nullptr : &stack_.back().lam;
    std::int64_t b = std::min(parent_bound, evaluate(k));
    if (b <= best_value || first_item_ >= n) return;
    const int i = first_item_;
    Frame f;
    f.item = i;
    f.first = children_.size();
    f.bound = b;
    if (lr_enabled_ && !lam_.empty()) f.lam = lam_;
    lam_.clear();
    // knapsacks in order of increasing residual (best fit first)
    order_.resize(sz(m));
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), [&](int a, int bb) {
      return res_[sz(a)] != res_[sz(bb)] ? res_[sz(a)] < res_[sz(bb)] : a < bb;
    });
    tried.clear();
    for (int j : order_) {
      if (!c_.allowed(i, j) || c_.w[sz(i)] > res_[sz(j)]) continue;
      bool skip = false;
      if (opt_.symmetry) {
        for (int j2 : tried) {
          if (c_.bin_class[sz(j2)] == c_.bin_class[sz(j)] && res_[sz(j2)] == res_[sz(j)]) {
            skip = true;
            break;
          }
        }
      }
      if (!skip && opt_.dominance) {
        const std::size_t from = excluded_.size() > 128 ? excluded_.size() - 128 : 0;
        for (std::size_t e = from; e < excluded_.size() && !skip; ++e) {
          const int x = excluded_[e];
          skip = c_.allowed(x, j) && c_.w[sz(x)] <= c_.w[sz(i)] && c_.p[sz(x)] >= c_.p[sz(i)];
        }
      }
      tried.push_back(j);  // a skipped twin still stands for its class
      if (!skip) children_.push_back(j);
    }
    children_.push_back(-1);
    f.count = static_cast<int>(children_.size() - f.first);
    stack_.push_back(f);
  };

  nodes = 1;
  if (use_bin_completion(c_, opt_)) {
    run_bin_completion(kInf);
    return;
  }
  if (opt_.search != MkpSearch::Items) {
    knapsacks_mode_ = true;
    run_knapsacks();
    return;
  }
  open(0, kInf);
  std::int64_t root_bound = stack_.empty() ? best_value : stack_.front().bound;
  while (!stack_.empty()) {
    Frame& f = stack_.back();
    // undo the child applied last
    if (f.applied >= 0) {
      res_[sz(f.applied)] += c_.w[sz(f.item)];
      value_ -= c_.p[sz(f.item)];
      bin_[sz(f.item)] = -1;
    } else if (f.applied == -1) {
      excluded_.pop_back();
    }
    f.applied = -2;
    if (f.next == f.count || f.bound <= best_value) {
      children_.resize(f.first);
      stack_.pop_back();
      continue;
    }
    if (limit_hit()) {
      complete = false;
      break;
    }
    const int child = children_[f.first + sz(f.next)];
    ++f.next;
    f.applied = child;
    const int item = f.item;
    const std::int64_t bound = f.bound;
    if (child >= 0) {
      res_[sz(child)] -= c_.w[sz(item)];
      value_ += c_.p[sz(item)];
      bin_[sz(item)] = child;
    } else {
      excluded_.push_back(item);
    }
    ++nodes;
    open(item + 1, bound);  // may reallocate stack_: f is not used after this
  }
  upper_bound = best_value;
  if (!complete) {
    for (const Frame& f : stack_) upper_bound = std::max(upper_bound, f.bound);
    upper_bound = std::min(upper_bound, std::max(root_bound, best_value));
  }
}

void Search::refill_knapsacks(std::vector<int>& bin, std::vector<std::int64_t>& r,
                              std::int64_t& v) {
  KnapsackInstance kp;
  std::vector<int> items;
  for (int j : kord_) {
    if (r[sz(j)] == 0 || res_[sz(j)] == 0) continue;
    kp.profits.clear();
    kp.weights.clear();
    items.clear();
    kp.capacity = res_[sz(j)];
    std::int64_t now = 0;  // profit the split put into j
    for (int i : rem_) {
      const int b = bin[sz(i)];
      if (b == j) now += c_.p[sz(i)];
      if ((b == j || b < 0) && c_.allowed(i, j) && c_.w[sz(i)] <= kp.capacity) {
        kp.profits.push_back(c_.p[sz(i)]);
        kp.weights.push_back(c_.w[sz(i)]);
        items.push_back(i);
      }
    }
    if (items.empty()) continue;
    const std::int64_t z = best_filling(kp);
    if (z <= now) continue;
    for (int i : items) {
      if (bin[sz(i)] == j) bin[sz(i)] = -1;
    }
    std::int64_t load = 0;
    for (int t : kp_sel_) {
      bin[sz(items[sz(t)])] = j;
      load += c_.w[sz(items[sz(t)])];
    }
    r[sz(j)] = res_[sz(j)] - load;
    v += z - now;
  }
}

std::int64_t Search::fill_one(int j, const std::vector<int>& pool) {
  kp_.profits.clear();
  kp_.weights.clear();
  kp_.capacity = res_[sz(j)];
  for (int i : pool) {
    kp_.profits.push_back(c_.p[sz(i)]);
    kp_.weights.push_back(c_.w[sz(i)]);
  }
  kp_sel_.clear();
  if (pool.empty()) return 0;
  return best_filling(kp_);
}

std::int64_t Search::best_filling(const KnapsackInstance& kp, std::int64_t dfs_share) {
  std::int64_t z = 0;
  kp_sel_.clear();
  if (kp.profits.size() <= 64 &&
      small_kp_.solve(kp.profits, kp.weights, kp.capacity, 20'000, z, kp_sel_, dfs_share)) {
    return z;
  }
  const KnapsackResult kr = solve_knapsack(kp);
  kp_sel_ = kr.selected;
  return kr.value;
}

void Search::pair_refill(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v,
                         int passes) {
  if (c_.m < 2) return;
  std::vector<int> pool_a, pool_b, sel_a;
  taken_.assign(sz(c_.n), 0);
  for (int pass = 0; pass < passes; ++pass) {
    bool gained = false;
    for (int ta = 0; ta < c_.m; ++ta) {
      const int a = kord_[sz(ta)];
      if (res_[sz(a)] == 0) continue;
      // b: the next larger knapsack, and the largest (once when they are the same)
      const int tbs[2] = {ta + 1, c_.m - 1};
      for (int q = 0; q < (ta + 1 >= c_.m - 1 ? 1 : 2); ++q) {
        const int tb = tbs[q];
        if (tb >= c_.m) continue;
        const int b = kord_[sz(tb)];
        if (res_[sz(b)] == 0) continue;
        // profit of the two now; a's pool: its items, b's and the unplaced ones
        std::int64_t now = 0;
        pool_a.clear();
        for (int i : rem_) {
          const int x = bin[sz(i)];
          if (x == a || x == b) now += c_.p[sz(i)];
          if ((x == a || x == b || x < 0) && may_enter(i, a) && c_.w[sz(i)] <= res_[sz(a)]) {
            pool_a.push_back(i);
          }
        }
        const std::int64_t za = fill_one(a, pool_a);
        sel_a.clear();
        for (int t : kp_sel_) sel_a.push_back(pool_a[sz(t)]);
        // b over the rest
        for (int i : sel_a) taken_[sz(i)] = 1;
        pool_b.clear();
        for (int i : rem_) {
          const int x = bin[sz(i)];
          if ((x == a || x == b || x < 0) && !taken_[sz(i)] && may_enter(i, b) &&
              c_.w[sz(i)] <= res_[sz(b)]) {
            pool_b.push_back(i);
          }
        }
        for (int i : sel_a) taken_[sz(i)] = 0;
        const std::int64_t zb = fill_one(b, pool_b);
        if (za + zb <= now) continue;
        // apply: a and b emptied of the items of rem_, then refilled
        for (int i : rem_) {
          if (bin[sz(i)] == a || bin[sz(i)] == b) bin[sz(i)] = -1;
        }
        std::int64_t load_a = 0, load_b = 0;
        for (int i : sel_a) {
          bin[sz(i)] = a;
          load_a += c_.w[sz(i)];
        }
        for (int t : kp_sel_) {
          bin[sz(pool_b[sz(t)])] = b;
          load_b += c_.w[sz(pool_b[sz(t)])];
        }
        r[sz(a)] = res_[sz(a)] - load_a;
        r[sz(b)] = res_[sz(b)] - load_b;
        v += za + zb - now;
        gained = true;
      }
    }
    if (!gained) return;
  }
}

void Search::sequential_fill() {
  KnapsackInstance kp;
  std::vector<int> items;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> bin = bin_;
    std::int64_t v = value_;
    for (int t = 0; t < c_.m; ++t) {
      const int j = kord_[sz(pass == 0 ? t : c_.m - 1 - t)];
      kp.profits.clear();
      kp.weights.clear();
      items.clear();
      kp.capacity = res_[sz(j)];
      for (int i : rem_) {
        if (bin[sz(i)] < 0 && c_.allowed(i, j) && c_.w[sz(i)] <= kp.capacity) {
          kp.profits.push_back(c_.p[sz(i)]);
          kp.weights.push_back(c_.w[sz(i)]);
          items.push_back(i);
        }
      }
      if (items.empty()) continue;
      const KnapsackResult kr = solve_knapsack(kp);
      for (int q : kr.selected) bin[sz(items[sz(q)])] = j;
      v += kr.value;
    }
    consider(bin, v);
  }
}

void Search::reduce_items(std::int64_t bound) {
  if (brk_ < 0 || bound <= best_value) return;
  const std::int64_t pb = c_.p[sz(brk_)], wb = c_.w[sz(brk_)];
  // x_i = 1 for an item past the break item: the Dantzig bound drops by w_i e - p_i
  // (e = pb / wb); below best + 1 the item cannot be in a better solution
  bool past = false;
  std::size_t kept = 0;
  for (std::size_t q = 0; q < rem_.size(); ++q) {
    const int i = rem_[q];
    if (i == brk_) past = true;
    bool drop = false;
    if (past && i != brk_) {
      const i128 lhs =
          static_cast<i128>(value_ + brk_psum_ + c_.p[sz(i)] - best_value - 1) * wb +
          static_cast<i128>(brk_cap_ - brk_wsum_ - c_.w[sz(i)]) * pb;
      drop = lhs < 0;
    }
    if (drop) {
      used_[sz(i)] = 1;
      trail_.push_back(i);
    } else {
      rem_[kept++] = i;
    }
  }
  rem_.resize(kept);
}

int Search::first_open_position() const {
  for (int t = 0; t < c_.m; ++t) {
    const int j = kord_[sz(t)];
    if (res_[sz(j)] == 0) continue;
    for (int i : rem_) {
      if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) return t;
    }
  }
  return c_.m;
}

void Search::run_knapsacks() {
  struct KFrame {
    int item = 0;            // branched on: into knapsack `bin`, then out of it
    int bin = 0;             // the knapsack
    int next_from = 0;       // from_ of the item in the second child
    int saved_from = 0;      // its from_ before
    int stage = 0;           // 0: first child next, 1: second child next, 2: done
    std::size_t trail = 0;   // trail_ size before this node's reductions
    std::int64_t bound = 0;  // bound of this node
    int position = 0;        // the knapsack's position in kord_
    std::vector<std::int64_t> lam;  // lagrangian multipliers reached here (may be empty)
    LrCache cache;                  // its lagrangian knapsacks (when evaluated in one iteration)
    Surrogate sur;                  // its surrogate knapsack (when solved)
    // the best filling of the knapsack alone its item was picked from, when the item leads it
    std::vector<int> filling;
  };
  std::vector<KFrame> st;
  // the exchange of closed_filling_dominated (below), decided at once when the deepest frame's
  // item b would go into its knapsack j while an item i as heavy and at least as profitable
  // was kept out of j on the path: i fits in place of b whatever else j takes
  auto into_dominated = [&](const std::vector<KFrame>& path) {
    const KFrame& fb = path.back();
    const int b = fb.item;
    const int j = fb.bin;
    for (std::size_t a = 0; a + 1 < path.size(); ++a) {
      if (path[a].bin != j || path[a].stage != 2) continue;
      const int i = path[a].item;
      if (c_.w[sz(i)] != c_.w[sz(b)] || c_.p[sz(i)] < c_.p[sz(b)]) continue;
      bool movable = true;
      for (int k = 0; k < c_.m && movable; ++k) {
        if (kpos_[sz(k)] > fb.position && c_.allowed(i, k) && !c_.allowed(b, k)) movable = false;
      }
      if (movable) return true;
    }
    return false;
  };
  // filling dominance (bin completion's, on the path): the knapsack j at a position from the
  // deepest frame's up to `end` is closed with its filling F final. If an item i left out of j
  // by a frame of j (second child) and an item b put into j by a later frame (first child)
  // have w_b <= w_i, p_b <= p_i, and i fits in place of b (w(F) - w_b + w_i <= c_j), then every
  // solution S of this subtree is matched by S' = S with i and b exchanged (b where S has i, or
  // nowhere): S' is feasible (b may go wherever i may: checked), worth at least S, and in the
  // first child of i's frame, searched before. No item, or a pair of items put in after i's
  // frame, is tried in place of b too.
  auto closed_filling_dominated = [&](const std::vector<KFrame>& path, int end) {
    const std::size_t d = path.size();
    for (int q = path.back().position; q < end; ++q) {
      const int j = kord_[sz(q)];
      for (std::size_t a = 0; a < d; ++a) {
        if (path[a].bin != j || path[a].stage != 2) continue;
        const int i = path[a].item;
        auto exchangeable = [&](std::int64_t w, std::int64_t p, int b1, int b2) {
          if (w > c_.w[sz(i)] || p > c_.p[sz(i)] || res_[sz(j)] + w < c_.w[sz(i)]) return false;
          for (int k = 0; k < c_.m && b1 >= 0; ++k) {
            if (kpos_[sz(k)] < end || !c_.allowed(i, k)) continue;
            if (!c_.allowed(b1, k) || (b2 >= 0 && !c_.allowed(b2, k))) return false;
          }
          return true;
        };
        // (no b at all: i fits the residual j is closed with, and moves there)
        if (exchangeable(0, 0, -1, -1)) return true;
        for (std::size_t e = a + 1; e < d; ++e) {
          if (path[e].bin != j || path[e].stage != 1) continue;
          const int b = path[e].item;
          if (exchangeable(c_.w[sz(b)], c_.p[sz(b)], b, -1)) return true;
          for (std::size_t g = e + 1; g < d; ++g) {
            if (path[g].bin != j || path[g].stage != 1) continue;
            const int b2 = path[g].item;
            if (exchangeable(c_.w[sz(b)] + c_.w[sz(b2)], c_.p[sz(b)] + c_.p[sz(b2)], b, b2)) return true;
          }
        }
      }
    }
    return false;
  };
  std::vector<int> items;
  KnapsackInstance kp;
  // evaluate the node of the current state; push it if it must be branched on
  auto open = [&](std::int64_t parent_bound) {
    parent_lam_ = st.empty() ? nullptr : &st.back().lam;
    parent_cache_ = st.empty() ? nullptr : &st.back().cache;
    parent_sur_ = st.empty() ? nullptr : &st.back().sur;
    const std::int64_t b = std::min(parent_bound, evaluate(0));
    parent_sur_ = nullptr;
    if (b <= best_value || rem_.empty()) return;
    KFrame f;
    f.trail = trail_.size();
    f.bound = b;
    if (lr_enabled_ && !lam_.empty()) f.lam = lam_;
    if (lr_enabled_ && lr_cached_ && lr_valid_) f.cache = std::move(cache_out_);
    if (sur_out_.valid) f.sur = std::move(sur_out_);
    sur_out_.valid = false;
    lam_.clear();
    reduce_items(b);
    const int t = first_open_position();
    // the knapsacks closed since the parent's (positions from the parent's up to t): a closed
    // filling that an item left out of it would improve is dominated, and so is the subtree
    const bool dominated = opt_.dominance && !st.empty() && t > st.back().position &&
                           closed_filling_dominated(st, std::min(t, c_.m));
    if (t >= c_.m || dominated) {
      // (or every item left was reduced away: the incumbent is the best of this subtree)
      if (!dominated) consider(bin_, value_);
      for (std::size_t q = f.trail; q < trail_.size(); ++q) used_[sz(trail_[q])] = 0;
      trail_.resize(f.trail);
      return;
    }
    f.position = t;
    const int j = kord_[sz(t)];
    // the item to branch on: the most efficient one of the best filling of knapsack j alone
    // that may enter j. That filling ignores the root's reduced-cost fixing (which closes
    // pairs, not items, and so would change the order the search meets the solutions in: the
    // fixed pairs only prune); only if none of its items may enter j is it taken over the
    // pairs left open.
    int pick = -1;
    // (the first child of a frame of j whose item led its filling: the rest of that filling is
    // the best filling here, as in the lagrangian's reuse, while its items are all still
    // candidates of j)
    std::vector<int> filling;  // the first pass's filling, in rem_'s order
    if (!st.empty() && st.back().stage == 1 && st.back().bin == j && !st.back().filling.empty()) {
      const std::vector<int>& pf = st.back().filling;
      bool still = true;
      for (std::size_t q = 1; q < pf.size() && still; ++q) {
        still = !used_[sz(pf[q])] && may_enter_unfixed(pf[q], j) &&
                std::binary_search(rem_.begin(), rem_.end(), pf[q]);
      }
      if (still) {
        filling.assign(pf.begin() + 1, pf.end());
        for (int i : filling) {
          if (may_enter(i, j)) {
            pick = i;
            break;
          }
        }
      }
    }
    for (int pass = filling.empty() ? 0 : 1; pass < 2 && pick < 0; ++pass) {
      const bool open_only = pass == 1;
      if (open_only && fixed_out_.empty()) break;
      kp.profits.clear();
      kp.weights.clear();
      kp.capacity = res_[sz(j)];
      items.clear();
      for (int i : rem_) {
        const bool may = open_only ? may_enter(i, j) : may_enter_unfixed(i, j);
        if (may && c_.w[sz(i)] <= kp.capacity) {
          kp.profits.push_back(c_.p[sz(i)]);
          kp.weights.push_back(c_.w[sz(i)]);
          items.push_back(i);
        }
      }
      if (items.empty()) continue;
      best_filling(kp);
      std::sort(kp_sel_.begin(), kp_sel_.end());
      if (!open_only) {
        for (int q : kp_sel_) filling.push_back(items[sz(q)]);
      }
      for (int q : kp_sel_) {
        if (may_enter(items[sz(q)], j)) {
          pick = items[sz(q)];
          break;
        }
      }
    }
    if (pick < 0) {
      // (an empty filling: the most efficient item that may enter j)
      for (int i : rem_) {
        if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
          pick = i;
          break;
        }
      }
    }
    f.item = pick;
    f.bin = j;
    if (!filling.empty() && filling.front() == pick) f.filling = std::move(filling);
    f.saved_from = from_[sz(pick)];
    // symmetry: when j and the knapsacks after it are empty twins (same capacity, same allowed
    // items) and no item is excluded from part of that run, leaving the item out of j leaves
    // it out of all of them (a solution with it in a twin is a solution with it in j)
    int e = t;
    if (opt_.symmetry && res_[sz(j)] == c_.cap[sz(j)]) {
      while (e + 1 < c_.m) {
        const int j2 = kord_[sz(e + 1)];
        if (c_.bin_class[sz(j2)] != c_.bin_class[sz(j)] || c_.cap[sz(j2)] != c_.cap[sz(j)] ||
            res_[sz(j2)] != c_.cap[sz(j2)])
          break;
        ++e;
      }
      for (int i = 0; i < c_.n && e > t; ++i) {
        if (!used_[sz(i)] && from_[sz(i)] > t && from_[sz(i)] <= e) e = t;
      }
    }
    f.next_from = e + 1;
    st.push_back(std::move(f));
  };

  open(kInf);
  const std::int64_t root_bound = st.empty() ? best_value : st.front().bound;
  while (!st.empty()) {
    KFrame& f = st.back();
    const int i = f.item;
    if (f.stage == 1) {
      // undo the first child
      used_[sz(i)] = 0;
      bin_[sz(i)] = -1;
      res_[sz(f.bin)] += c_.w[sz(i)];
      value_ -= c_.p[sz(i)];
    } else if (f.stage == 2) {
      from_[sz(i)] = f.saved_from;
      for (std::size_t q = f.trail; q < trail_.size(); ++q) used_[sz(trail_[q])] = 0;
      trail_.resize(f.trail);
      st.pop_back();
      continue;
    }
    if (f.bound <= best_value) {
      f.stage = 2;
      continue;
    }
    if (limit_hit()) {
      complete = false;
      break;
    }
    ++nodes;
    const std::int64_t bound = f.bound;
    if (f.stage == 0 && opt_.dominance && into_dominated(st)) {
      // the first child is matched by the first child of an earlier frame: straight to the
      // second
      f.stage = 2;
      from_[sz(i)] = f.next_from;
      open(bound);
      continue;
    }
    if (f.stage == 0) {
      f.stage = 1;
      used_[sz(i)] = 1;
      bin_[sz(i)] = f.bin;
      res_[sz(f.bin)] -= c_.w[sz(i)];
      value_ += c_.p[sz(i)];
    } else {
      f.stage = 2;
      from_[sz(i)] = f.next_from;
    }
    open(bound);  // may reallocate st: f is not used after this
  }
  upper_bound = best_value;
  if (!complete) {
    // open subtrees: the second child of every frame still in its first child, and the node
    // being worked on (the deepest frame)
    for (std::size_t d = 0; d < st.size(); ++d) {
      if (st[d].stage <= 1 || d + 1 == st.size()) upper_bound = std::max(upper_bound, st[d].bound);
    }
    upper_bound = std::min(upper_bound, std::max(root_bound, best_value));
  }
}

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

// map a core assignment back to the caller's items
std::vector<int> to_original(const Core& c, const std::vector<int>& bin) {
  std::vector<int> a = c.fixed;
  for (int k = 0; k < c.n; ++k) a[sz(c.orig[sz(k)])] = bin[sz(k)];
  return a;
}

std::string field(const char* name, int index) {
  return std::string(name) + "[" + std::to_string(index) + "]";
}

}  // namespace

void MkpOptions::validate() const {
  if (node_limit < 0)
    throw Error("MkpOptions.node_limit must be >= 0 (0: no limit), got " +
                std::to_string(node_limit));
  if (!(time_limit_seconds >= 0.0) || std::isinf(time_limit_seconds)) {
    throw Error("MkpOptions.time_limit_seconds must be a finite number >= 0 (0: no limit), got " +
                std::to_string(time_limit_seconds));
  }
  if (lagrangian_root_iterations < 0) {
    throw Error("MkpOptions.lagrangian_root_iterations must be >= 0, got " +
                std::to_string(lagrangian_root_iterations));
  }
  if (lagrangian_node_iterations < 0) {
    throw Error("MkpOptions.lagrangian_node_iterations must be >= 0, got " +
                std::to_string(lagrangian_node_iterations));
  }
  if (lagrangian_max_items < 0) {
    throw Error("MkpOptions.lagrangian_max_items must be >= 0, got " +
                std::to_string(lagrangian_max_items));
  }
  if (dw_root_rounds < 0) {
    throw Error("MkpOptions.dw_root_rounds must be >= 0, got " + std::to_string(dw_root_rounds));
  }
  if (lagrangian_node_iterations_dw < 0) {
    throw Error("MkpOptions.lagrangian_node_iterations_dw must be >= 0, got " +
                std::to_string(lagrangian_node_iterations_dw));
  }
}

void validate(const MkpInstance& in) {
  const std::size_t n = in.profits.size();
  if (in.weights.size() != n) {
    throw Error("mkp instance: " + std::to_string(n) + " profits but " +
                std::to_string(in.weights.size()) + " weights");
  }
  std::int64_t ps = 0, ws = 0, cs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    if (in.profits[i] < 0)
      throw Error("mkp instance: " + field("profits", ii) + " is negative (" +
                  std::to_string(in.profits[i]) + ")");
    if (in.weights[i] < 0)
      throw Error("mkp instance: " + field("weights", ii) + " is negative (" +
                  std::to_string(in.weights[i]) + ")");
    if (in.profits[i] > kInf - ps)
      throw Error("mkp instance: the sum of the profits overflows 64-bit integers");
    if (in.weights[i] > kInf - ws)
      throw Error("mkp instance: the sum of the weights overflows 64-bit integers");
    ps += in.profits[i];
    ws += in.weights[i];
  }
  for (std::size_t j = 0; j < in.capacities.size(); ++j) {
    const std::int64_t c = in.capacities[j];
    if (c < 0)
      throw Error("mkp instance: " + field("capacities", static_cast<int>(j)) + " is negative (" +
                  std::to_string(c) + ")");
    if (c > kInf - cs)
      throw Error("mkp instance: the sum of the capacities overflows 64-bit integers");
    cs += c;
  }
  if (!in.allowed.empty()) {
    if (in.allowed.size() != n) {
      throw Error("mkp instance: allowed has " + std::to_string(in.allowed.size()) + " rows for " +
                  std::to_string(n) + " items");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (in.allowed[i].size() != in.capacities.size()) {
        throw Error("mkp instance: " + field("allowed", static_cast<int>(i)) + " has " +
                    std::to_string(in.allowed[i].size()) + " entries for " +
                    std::to_string(in.capacities.size()) + " knapsacks");
      }
    }
  }
}

bool mkp_is_feasible(const MkpInstance& in, const std::vector<int>& assignment) {
  if (assignment.size() != in.profits.size()) return false;
  std::vector<std::int64_t> load(in.capacities.size(), 0);
  for (int i = 0; i < in.items(); ++i) {
    const int j = assignment[sz(i)];
    if (j == -1) continue;
    if (j < 0 || j >= in.knapsacks() || !in.may_assign(i, j)) return false;
    load[sz(j)] += in.weights[sz(i)];
    if (load[sz(j)] > in.capacities[sz(j)]) return false;
  }
  return true;
}

std::int64_t mkp_value(const MkpInstance& in, const std::vector<int>& assignment) {
  std::int64_t v = 0;
  for (std::size_t i = 0; i < assignment.size() && i < in.profits.size(); ++i) {
    if (assignment[i] >= 0) v += in.profits[i];
  }
  return v;
}

std::int64_t mkp_surrogate_bound(const MkpInstance& in) {
  validate(in);
  KnapsackInstance kp;
  for (std::int64_t c : in.capacities) kp.capacity += c;
  for (int i = 0; i < in.items(); ++i) {
    bool fits = false;
    for (int j = 0; j < in.knapsacks() && !fits; ++j) {
      fits = in.may_assign(i, j) && in.weights[sz(i)] <= in.capacities[sz(j)];
    }
    if (!fits) continue;
    kp.profits.push_back(in.profits[sz(i)]);
    kp.weights.push_back(in.weights[sz(i)]);
  }
  return solve_knapsack(kp).value;
}

std::int64_t mkp_fill_count_bound(const MkpInstance& in, bool exact, bool deficit) {
  validate(in);
  const int m = in.knapsacks();
  std::vector<std::vector<int>> cand(sz(m));
  std::vector<int> items;
  for (int i = 0; i < in.items(); ++i) {
    bool fits = false;
    for (int j = 0; j < m; ++j) {
      if (in.may_assign(i, j) && in.weights[sz(i)] <= in.capacities[sz(j)]) {
        cand[sz(j)].push_back(i);
        fits = true;
      }
    }
    if (fits) items.push_back(i);
  }
  std::int64_t cap_sum = 0;
  std::vector<std::int64_t> wl, red(sz(m), 0);
  std::vector<std::uint64_t> bits;
  for (int j = 0; j < m; ++j) {
    wl.clear();
    for (int i : cand[sz(j)]) wl.push_back(in.weights[sz(i)]);
    red[sz(j)] = max_subset_sum(wl, in.capacities[sz(j)], bits);
    cap_sum += red[sz(j)];
  }
  CountBoundScratch sc;
  // every count examined (no target), every knapsack exact or every one relaxed
  return fill_count_bound(in.weights, in.profits, items, cand, in.capacities, red, cap_sum, -1,
                          exact ? kInf : -1, deficit ? (exact ? kInf : 0) : 0, sc);
}

double mkp_lp_bound(const MkpInstance& in) {
  validate(in);
  KnapsackInstance kp;
  kp.profits = in.profits;
  kp.weights = in.weights;
  for (std::int64_t c : in.capacities) kp.capacity += c;
  return dantzig_bound(kp);
}

MkpResult mkp_heuristic(const MkpInstance& in) {
  const auto start = Clock::now();
  validate(in);
  const Core c = build_core(in);
  const std::vector<int> bin = heuristic_core(c);
  MkpResult r;
  r.assignment = to_original(c, bin);
  r.value = c.fixed_value + core_value(c, bin);
  r.upper_bound = mkp_surrogate_bound(in);
  r.status = r.value == r.upper_bound ? SolveStatus::Optimal : SolveStatus::Feasible;
  r.seconds = seconds_since(start);
  return r;
}

MkpResult solve_mkp(const MkpInstance& in, const MkpOptions& options) {
  const auto start = Clock::now();
  validate(in);
  options.validate();
  const Core c = build_core(in);
  Search s(c, options, start);
  s.run();
  MkpResult r;
  r.assignment = to_original(c, s.best_bin);
  r.value = c.fixed_value + s.best_value;
  r.upper_bound = c.fixed_value + s.upper_bound;
  r.status = s.complete ? SolveStatus::Optimal : SolveStatus::Feasible;
  if (r.value == r.upper_bound) r.status = SolveStatus::Optimal;
  r.nodes = s.nodes;
  r.seconds = seconds_since(start);
  return r;
}

MkpResult solve_mkp_dp(const MkpInstance& in) {
  const auto start = Clock::now();
  validate(in);
  const int n = in.items();
  const int m = in.knapsacks();
  if (n > 14)
    throw Error("solve_mkp_dp: " + std::to_string(n) + " items; the subset DP takes at most 14");
  if (m > 32)
    throw Error("solve_mkp_dp: " + std::to_string(m) +
                " knapsacks; the subset DP takes at most 32");
  const std::size_t full = (std::size_t{1} << n) - 1;
  // weight and profit of every subset
  std::vector<std::int64_t> wsum(full + 1, 0), psum(full + 1, 0);
  for (std::size_t s = 1; s <= full; ++s) {
    const int i = __builtin_ctzll(s);
    wsum[s] = wsum[s & (s - 1)] + in.weights[sz(i)];
    psum[s] = psum[s & (s - 1)] + in.profits[sz(i)];
  }
  // f[u]: best profit of the knapsacks done so far using items of u only
  std::vector<std::int64_t> f(full + 1, 0), g(full + 1, 0);
  std::vector<std::vector<std::uint16_t>> choice(sz(m), std::vector<std::uint16_t>(full + 1, 0));
  std::vector<std::uint8_t> fits(full + 1, 0);
  for (int j = 0; j < m; ++j) {
    std::size_t allowed_mask = 0;
    for (int i = 0; i < n; ++i) {
      if (in.may_assign(i, j)) allowed_mask |= std::size_t{1} << i;
    }
    for (std::size_t s = 0; s <= full; ++s) {
      fits[s] = ((s & ~allowed_mask) == 0 && wsum[s] <= in.capacities[sz(j)]) ? 1 : 0;
    }
    for (std::size_t u = 0; u <= full; ++u) {
      std::int64_t best = f[u];
      std::size_t arg = 0;
      for (std::size_t t = u; t != 0; t = (t - 1) & u) {
        if (fits[t] && psum[t] + f[u & ~t] > best) {
          best = psum[t] + f[u & ~t];
          arg = t;
        }
      }
      g[u] = best;
      choice[sz(j)][u] = static_cast<std::uint16_t>(arg);
    }
    std::swap(f, g);
  }
  MkpResult r;
  r.assignment.assign(sz(n), -1);
  std::size_t u = full;
  for (int j = m; j-- > 0;) {
    const std::size_t t = choice[sz(j)][u];
    for (int i = 0; i < n; ++i) {
      if ((t >> i) & 1U) r.assignment[sz(i)] = j;
    }
    u &= ~t;
  }
  r.value = f[full];
  r.upper_bound = r.value;
  r.status = SolveStatus::Optimal;
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace dta::solvers
