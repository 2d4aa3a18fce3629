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

std::int64_t greedy_fill(const Core& core, std::vector<int>& bin, std::vector<std::int64_t>& res,
                         const std::vector<int>& items) {
  std::int64_t gained = 0;
  for (int i : items) {
    if (bin[sz(i)] >= 0) continue;
    int best = -1;
    for (int j = 0; j < core.m; ++j) {
      if (core.allowed(i, j) && core.weight[sz(i)] <= res[sz(j)] &&
          (best < 0 || res[sz(j)] < res[sz(best)]))
        best = j;
    }
    if (best >= 0) {
      bin[sz(i)] = best;
      res[sz(best)] -= core.weight[sz(i)];
      gained += core.profit[sz(i)];
    }
  }
  return gained;
}

namespace {

// local improvement of a full solution: insert, move-and-insert, swap; strictly improving
void local_improve(const Core& core, std::vector<int>& bin, std::vector<std::int64_t>& res) {
  if (static_cast<std::int64_t>(core.n) * core.n * core.m > 40'000'000LL) return;
  bool changed = true;
  for (int pass = 0; pass < 20 && changed; ++pass) {
    changed = false;
    for (int u = 0; u < core.n; ++u) {
      if (bin[sz(u)] >= 0) continue;
      const std::int64_t wu = core.weight[sz(u)];
      // insert into the best-fitting knapsack
      int best = -1;
      for (int j = 0; j < core.m; ++j) {
        if (core.allowed(u, j) && wu <= res[sz(j)] && (best < 0 || res[sz(j)] < res[sz(best)]))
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
      for (int j = 0; j < core.m; ++j) {
        if (top < 0 || res[sz(j)] > res[sz(top)]) {
          if (top >= 0) second = res[sz(top)];
          top = j;
        } else {
          second = std::max(second, res[sz(j)]);
        }
      }
      bool window = false;
      for (int j = 0; j < core.m && !window; ++j)
        window = wu - res[sz(j)] <= (j == top ? second : res[sz(top)]);
      for (int a = 0; a < core.n && !done && window; ++a) {
        const int j = bin[sz(a)];
        if (j < 0 || !core.allowed(u, j) || res[sz(j)] + core.weight[sz(a)] < wu) continue;
        for (int j2 = 0; j2 < core.m; ++j2) {
          if (j2 == j || !core.allowed(a, j2) || core.weight[sz(a)] > res[sz(j2)]) continue;
          bin[sz(a)] = j2;
          res[sz(j2)] -= core.weight[sz(a)];
          res[sz(j)] += core.weight[sz(a)] - wu;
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
      for (int a = 0; a < core.n; ++a) {
        const int j = bin[sz(a)];
        if (j < 0 || !core.allowed(u, j) || core.profit[sz(a)] >= core.profit[sz(u)] ||
            res[sz(j)] + core.weight[sz(a)] < wu)
          continue;
        if (swap_a < 0 || core.profit[sz(a)] < core.profit[sz(swap_a)]) swap_a = a;
      }
      if (swap_a >= 0) {
        const int j = bin[sz(swap_a)];
        res[sz(j)] += core.weight[sz(swap_a)] - wu;
        bin[sz(swap_a)] = -1;
        bin[sz(u)] = j;
        changed = true;
      }
    }
  }
}

}  // namespace

std::vector<int> heuristic_core(const Core& core) {
  std::vector<int> bin(sz(core.n), -1);
  std::vector<std::int64_t> res = core.capacity;
  greedy_fill(core, bin, res, all_items(core));
  local_improve(core, bin, res);
  return bin;
}

// backtracking packing of split_.items[t..] into split_.residual (weights decreasing), with
// symmetry
bool Search::pack(std::size_t t, std::int64_t suffix) {
  if (t == split_.items.size()) return true;
  if (--split_.pack_budget < 0) return false;
  // capacity usable by the remaining items: knapsacks holding at least the smallest one
  const std::int64_t wmin = core_.weight[sz(split_.items.back())];
  std::int64_t usable = 0;
  for (int j = 0; j < core_.m; ++j) {
    if (split_.residual[sz(j)] >= wmin) usable += split_.residual[sz(j)];
  }
  if (usable < suffix) return false;
  const int i = split_.items[t];
  const std::int64_t w = core_.weight[sz(i)];
  // best fit first: the knapsacks in order of increasing residual
  int order[64];
  int q = 0;
  for (int j = 0; j < core_.m && q < 64; ++j) {
    if (core_.allowed(i, j) && split_.residual[sz(j)] >= w) order[q++] = j;
  }
  std::sort(order, order + q, [&](int a, int b) {
    return split_.residual[sz(a)] != split_.residual[sz(b)]
               ? split_.residual[sz(a)] < split_.residual[sz(b)]
               : a < b;
  });
  for (int o = 0; o < q; ++o) {
    const int j = order[o];
    bool twin = false;
    for (int o2 = 0; o2 < o && !twin; ++o2) {
      const int j2 = order[o2];
      twin = core_.knapsack_class[sz(j2)] == core_.knapsack_class[sz(j)] &&
             split_.residual[sz(j2)] == split_.residual[sz(j)];
    }
    if (twin) continue;
    split_.residual[sz(j)] -= w;
    split_.placement[t] = j;
    if (pack(t + 1, suffix - w)) return true;
    split_.residual[sz(j)] += w;
    if (split_.pack_budget < 0) return false;
  }
  return false;
}

bool Search::split(const std::vector<int>& sel) {
  // the subset sums first (cheap); if they leave items out and there are few, a backtracking
  // packing; if that fails too, the subset sums' partial placement stands
  if (split_by_subset_sums(sel) || sel.size() > 64) return split_.complete;
  split_.saved_placement = split_.placement;
  split_.saved_residual = split_.residual;
  split_.saved_items = split_.items;
  // backtracking packing, heaviest first
  split_.items = sel;
  std::sort(split_.items.begin(), split_.items.end(), [&](int a, int b) {
    return core_.weight[sz(a)] != core_.weight[sz(b)] ? core_.weight[sz(a)] > core_.weight[sz(b)]
                                                      : a < b;
  });
  split_.placement.assign(split_.items.size(), -1);
  split_.residual = path_.residual;
  std::int64_t total = 0;
  for (int i : split_.items) total += core_.weight[sz(i)];
  // a serious effort at the root, where closing the gap ends the whole search
  split_.pack_budget =
      nodes <= 1 ? 200'000 : 500 + 50 * static_cast<std::int64_t>(split_.items.size());
  if (pack(0, total)) return true;
  split_.placement.swap(split_.saved_placement);
  split_.residual.swap(split_.saved_residual);
  split_.items.swap(split_.saved_items);
  return false;
}

bool Search::split_by_subset_sums(const std::vector<int>& sel) {
  // fill the knapsacks one at a time by subset sum, smallest residual first, candidates
  // heaviest first
  // (sorted on (weight, index) pairs, so that the comparisons read no other array)
  split_.weight_keys.resize(sel.size());
  for (std::size_t t = 0; t < sel.size(); ++t)
    split_.weight_keys[t] = {core_.weight[sz(sel[t])], sel[t]};
  std::sort(split_.weight_keys.begin(), split_.weight_keys.end(),
            [](const std::pair<std::int64_t, int>& a, const std::pair<std::int64_t, int>& b) {
              return a.first != b.first ? a.first > b.first : a.second < b.second;
            });
  split_.items.resize(sel.size());
  for (std::size_t t = 0; t < sel.size(); ++t) split_.items[t] = split_.weight_keys[t].second;
  split_.placement.assign(sel.size(), -1);
  split_.residual = path_.residual;
  split_.position_of.resize(sz(core_.n));
  for (std::size_t t = 0; t < split_.items.size(); ++t)
    split_.position_of[sz(split_.items[t])] = static_cast<int>(t);
  knapsacks_by_residual_.resize(sz(core_.m));
  std::iota(knapsacks_by_residual_.begin(), knapsacks_by_residual_.end(), 0);
  std::sort(knapsacks_by_residual_.begin(), knapsacks_by_residual_.end(), [&](int a, int b) {
    return split_.residual[sz(a)] != split_.residual[sz(b)]
               ? split_.residual[sz(a)] < split_.residual[sz(b)]
               : a < b;
  });
  std::vector<int> cand, chosen;
  std::size_t placed = 0;
  for (int j : knapsacks_by_residual_) {
    cand.clear();
    for (std::size_t t = 0; t < split_.items.size(); ++t) {
      const int i = split_.items[t];
      if (split_.placement[t] < 0 && core_.allowed(i, j) &&
          core_.weight[sz(i)] <= split_.residual[sz(j)])
        cand.push_back(i);
    }
    if (cand.empty()) continue;
    fill_subset_sum(core_.weight, cand, split_.residual[sz(j)], chosen, split_.first_reach);
    for (int i : chosen) {
      split_.placement[sz(split_.position_of[sz(i)])] = j;
      split_.residual[sz(j)] -= core_.weight[sz(i)];
      ++placed;
    }
  }
  split_.complete = placed == sel.size();
  return split_.complete;
}

void Search::refill_knapsacks(std::vector<int>& bin, std::vector<std::int64_t>& r,
                              std::int64_t& v) {
  KnapsackInstance kp;
  std::vector<int> items;
  for (int j : knapsacks_.by_capacity) {
    if (r[sz(j)] == 0 || path_.residual[sz(j)] == 0) continue;
    kp.profits.clear();
    kp.weights.clear();
    items.clear();
    kp.capacity = path_.residual[sz(j)];
    std::int64_t now = 0;  // profit the split put into j
    for (int i : node_.open_items) {
      const int b = bin[sz(i)];
      if (b == j) now += core_.profit[sz(i)];
      if ((b == j || b < 0) && core_.allowed(i, j) && core_.weight[sz(i)] <= kp.capacity) {
        kp.profits.push_back(core_.profit[sz(i)]);
        kp.weights.push_back(core_.weight[sz(i)]);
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
    for (int t : filling_) {
      bin[sz(items[sz(t)])] = j;
      load += core_.weight[sz(items[sz(t)])];
    }
    r[sz(j)] = path_.residual[sz(j)] - load;
    v += z - now;
  }
}

std::int64_t Search::fill_one(int j, const std::vector<int>& pool) {
  fill_instance_.profits.clear();
  fill_instance_.weights.clear();
  fill_instance_.capacity = path_.residual[sz(j)];
  for (int i : pool) {
    fill_instance_.profits.push_back(core_.profit[sz(i)]);
    fill_instance_.weights.push_back(core_.weight[sz(i)]);
  }
  filling_.clear();
  if (pool.empty()) return 0;
  return best_filling(fill_instance_);
}

std::int64_t Search::best_filling(const KnapsackInstance& kp, std::int64_t dfs_share) {
  std::int64_t z = 0;
  filling_.clear();
  if (kp.profits.size() <= 64 &&
      small_knapsack_.solve(kp.profits, kp.weights, kp.capacity, 20'000, z, filling_, dfs_share)) {
    return z;
  }
  const KnapsackResult kr = solve_knapsack(kp);
  filling_ = kr.selected;
  return kr.value;
}

void Search::pair_refill(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v,
                         int passes) {
  if (core_.m < 2) return;
  std::vector<int> pool_a, pool_b, sel_a;
  taken_by_first_.assign(sz(core_.n), 0);
  for (int pass = 0; pass < passes; ++pass) {
    bool gained = false;
    for (int ta = 0; ta < core_.m; ++ta) {
      const int a = knapsacks_.by_capacity[sz(ta)];
      if (path_.residual[sz(a)] == 0) continue;
      // b: the next larger knapsack, and the largest (once when they are the same)
      const int tbs[2] = {ta + 1, core_.m - 1};
      for (int q = 0; q < (ta + 1 >= core_.m - 1 ? 1 : 2); ++q) {
        const int tb = tbs[q];
        if (tb >= core_.m) continue;
        const int b = knapsacks_.by_capacity[sz(tb)];
        if (path_.residual[sz(b)] == 0) continue;
        // profit of the two now; a's pool: its items, b's and the unplaced ones
        std::int64_t now = 0;
        pool_a.clear();
        for (int i : node_.open_items) {
          const int x = bin[sz(i)];
          if (x == a || x == b) now += core_.profit[sz(i)];
          if ((x == a || x == b || x < 0) && may_enter(i, a) &&
              core_.weight[sz(i)] <= path_.residual[sz(a)]) {
            pool_a.push_back(i);
          }
        }
        const std::int64_t za = fill_one(a, pool_a);
        sel_a.clear();
        for (int t : filling_) sel_a.push_back(pool_a[sz(t)]);
        // b over the rest
        for (int i : sel_a) taken_by_first_[sz(i)] = 1;
        pool_b.clear();
        for (int i : node_.open_items) {
          const int x = bin[sz(i)];
          if ((x == a || x == b || x < 0) && !taken_by_first_[sz(i)] && may_enter(i, b) &&
              core_.weight[sz(i)] <= path_.residual[sz(b)]) {
            pool_b.push_back(i);
          }
        }
        for (int i : sel_a) taken_by_first_[sz(i)] = 0;
        const std::int64_t zb = fill_one(b, pool_b);
        if (za + zb <= now) continue;
        // apply: a and b emptied of the items of node_.open_items, then refilled
        for (int i : node_.open_items) {
          if (bin[sz(i)] == a || bin[sz(i)] == b) bin[sz(i)] = -1;
        }
        std::int64_t load_a = 0, load_b = 0;
        for (int i : sel_a) {
          bin[sz(i)] = a;
          load_a += core_.weight[sz(i)];
        }
        for (int t : filling_) {
          bin[sz(pool_b[sz(t)])] = b;
          load_b += core_.weight[sz(pool_b[sz(t)])];
        }
        r[sz(a)] = path_.residual[sz(a)] - load_a;
        r[sz(b)] = path_.residual[sz(b)] - load_b;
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
    std::vector<int> bin = path_.bin_of_item;
    std::int64_t v = path_.value;
    for (int t = 0; t < core_.m; ++t) {
      const int j = knapsacks_.by_capacity[sz(pass == 0 ? t : core_.m - 1 - t)];
      kp.profits.clear();
      kp.weights.clear();
      items.clear();
      kp.capacity = path_.residual[sz(j)];
      for (int i : node_.open_items) {
        if (bin[sz(i)] < 0 && core_.allowed(i, j) && core_.weight[sz(i)] <= kp.capacity) {
          kp.profits.push_back(core_.profit[sz(i)]);
          kp.weights.push_back(core_.weight[sz(i)]);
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
  const Core core = build_core(in);
  const std::vector<int> bin = heuristic_core(core);
  MkpResult r;
  r.assignment = to_original(core, bin);
  r.value = core.fixed_value + core_value(core, bin);
  r.upper_bound = mkp_surrogate_bound(in);
  r.status = r.value == r.upper_bound ? SolveStatus::Optimal : SolveStatus::Feasible;
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace dta::solvers
