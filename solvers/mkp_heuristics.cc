// Heuristics of the multiple knapsack solver (see mkp_heuristics.h): the greedy and the local
// improvement, and the node heuristics of Search. The split (bound and bound, Pisinger 1999)
// tries to place the surrogate solution into the knapsacks: subset-sum fillings one knapsack
// after another, then for few items a backtracking packing; a complete placement is an MKP
// solution worth the surrogate bound, which closes the node. What it leaves short is refilled
// knapsack by knapsack by exact 0-1 knapsacks over a knapsack's own items and the unplaced
// ones (each refill is kept only when it gains, so the solution only improves), at the root
// also by the pair exchange and by sequential 0-1 knapsacks.
#include "solvers/mkp_heuristics.h"

#include <algorithm>
#include <numeric>

#include "solvers/knapsack.h"
#include "solvers/mkp_fill.h"
#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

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

std::vector<int> heuristic_core(const Core& c) {
  std::vector<int> bin(sz(c.n), -1);
  std::vector<std::int64_t> res = c.cap;
  greedy_fill(c, bin, res, all_items(c));
  local_improve(c, bin, res);
  return bin;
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

}  // namespace dta::solvers::mkp_internal

namespace dta::solvers {

using mkp_internal::build_core;
using mkp_internal::Clock;
using mkp_internal::Core;
using mkp_internal::core_value;
using mkp_internal::heuristic_core;
using mkp_internal::seconds_since;
using mkp_internal::to_original;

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

}  // namespace dta::solvers
