// The lagrangian and Dantzig-Wolfe bounds of a node of the multiple knapsack search.
// Relaxing "each item at most once" with multipliers lambda_i >= 0 leaves one 0-1 knapsack per
// knapsack over the reduced profits p_i - lambda_i: any MKP solution x is feasible for it and
// sum_j sum_i (p_i - lambda_i) x_ij + sum_i lambda_i >= p(x) since sum_j x_ij <= 1, so
// UB(lambda) = sum_i lambda_i + sum_j KP_j(p - lambda) bounds the node for every lambda >= 0.
// The multipliers come from a projected subgradient (Polyak steps) or, at the root of the
// knapsack search, from the column generation of mkp_dw.h, whose LP bound is the best UB; its
// reduced-cost fixing closes pairs (i, j) that no solution better than the incumbent uses.
// Profits are scaled by LagrangianState::scale (16) so that the multipliers stay integers.
#include <algorithm>
#include <cmath>

#include "solvers/mkp_dw.h"
#include "solvers/mkp_heuristics.h"
#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

std::int64_t Search::lagrangian(int iterations, std::int64_t target, std::int64_t stop_at) {
  const std::int64_t S = lagrangian_.scale;
  std::int64_t best_ub = kInf;
  lagrangian_.best_multipliers = lagrangian_.multipliers;
  double theta = 1.0;
  int since = 0;
  lagrangian_.selection.resize(sz(core_.m));
  lagrangian_.knapsack_value_now.assign(sz(core_.m), 0);
  lagrangian_.knapsack_value.assign(sz(core_.m), 0);
  KnapsackInstance kp;
  std::vector<int> kp_items;
  // the parent's knapsack solutions serve the first iteration if its multipliers are these
  bool reuse = lagrangian_.parent_cache != nullptr && lagrangian_.parent_multipliers != nullptr &&
               lagrangian_.parent_cache->selection.size() == sz(core_.m) &&
               *lagrangian_.parent_multipliers == lagrangian_.multipliers;
  lagrangian_.cached = false;
  for (int it = 0; it < iterations; ++it) {
    std::int64_t ub = 0;
    for (int i : node_.open_items) {
      ub += lagrangian_.multipliers[sz(i)];
      lagrangian_.times_chosen[sz(i)] = 0;
    }
    // one knapsack per residual; twins (same class, same residual) share the solve
    for (int j = 0; j < core_.m; ++j) {
      lagrangian_.selection[sz(j)].clear();
      if (path_.residual[sz(j)] == 0) continue;
      if (reuse) {
        // the parent's solution F of j stays optimal here once the items D of it that went
        // into j since are taken out, with value z - (reduced profit of D): any filling G of
        // what is left, with D, fills j at the parent, so z >= rp(G) + rp(D), and F \ D is one.
        // (an item not path_.decided that may enter j, whose residual it fitted, is still a
        // candidate)
        bool still = true;
        std::int64_t drop_w = 0, drop_rp = 0;
        for (int i : lagrangian_.parent_cache->selection[sz(j)]) {
          if (path_.decided[sz(i)] && path_.bin_of_item[sz(i)] == j) {
            drop_w += core_.weight[sz(i)];
            drop_rp += S * core_.profit[sz(i)] - lagrangian_.multipliers[sz(i)];
          } else {
            still = still && !path_.decided[sz(i)] && may_enter(i, j);
          }
        }
        if (still && lagrangian_.parent_cache->residual[sz(j)] - drop_w == path_.residual[sz(j)]) {
          for (int i : lagrangian_.parent_cache->selection[sz(j)]) {
            if (!path_.decided[sz(i)]) lagrangian_.selection[sz(j)].push_back(i);
          }
          const std::int64_t z = lagrangian_.parent_cache->value[sz(j)] - drop_rp;
          ub += z;
          lagrangian_.knapsack_value_now[sz(j)] = z;
          for (int i : lagrangian_.selection[sz(j)]) ++lagrangian_.times_chosen[sz(i)];
          continue;
        }
      }
      int twin = -1;
      for (int j2 = 0; j2 < j && twin < 0; ++j2) {
        if (core_.knapsack_class[sz(j2)] == core_.knapsack_class[sz(j)] &&
            path_.residual[sz(j2)] == path_.residual[sz(j)])
          twin = j2;
      }
      std::int64_t z = 0;
      if (twin >= 0) {
        lagrangian_.selection[sz(j)] = lagrangian_.selection[sz(twin)];
        for (int i : lagrangian_.selection[sz(j)])
          z += S * core_.profit[sz(i)] - lagrangian_.multipliers[sz(i)];
      } else {
        kp.profits.clear();
        kp.weights.clear();
        kp_items.clear();
        kp.capacity = path_.residual[sz(j)];
        for (int i : node_.open_items) {
          const std::int64_t rp = S * core_.profit[sz(i)] - lagrangian_.multipliers[sz(i)];
          if (rp > 0 && may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)]) {
            kp.profits.push_back(rp);
            kp.weights.push_back(core_.weight[sz(i)]);
            kp_items.push_back(i);
          }
        }
        if (!kp_items.empty()) {
          z = best_filling(kp, knapsack_search_ ? 256 : 16);
          for (int t : filling_) lagrangian_.selection[sz(j)].push_back(kp_items[sz(t)]);
        }
      }
      ub += z;
      lagrangian_.knapsack_value_now[sz(j)] = z;
      for (int i : lagrangian_.selection[sz(j)]) ++lagrangian_.times_chosen[sz(i)];
    }
    reuse = false;
    if (iterations == 1) {
      lagrangian_.cache.residual = path_.residual;
      lagrangian_.cache.selection = lagrangian_.selection;
      lagrangian_.cache.value = lagrangian_.knapsack_value_now;
      lagrangian_.cached = true;
    }
    if (ub < best_ub) {
      best_ub = ub;
      lagrangian_.best_multipliers = lagrangian_.multipliers;
      lagrangian_.knapsack_value = lagrangian_.knapsack_value_now;
      since = 0;
    } else if (++since >= 3) {
      theta *= 0.5;
      since = 0;
    }
    if (best_ub / S <= target) break;
    if (it >= 2 && best_ub / S >= stop_at) break;
    // a selection without conflicts is a solution; with conflicts, keep each item once
    {
      std::vector<int> bin = path_.bin_of_item;
      std::vector<std::int64_t> r = path_.residual;
      std::int64_t v = path_.value;
      for (int i : node_.open_items) {
        if (lagrangian_.times_chosen[sz(i)] == 0) continue;
        for (int j = 0; j < core_.m; ++j) {
          if (r[sz(j)] >= core_.weight[sz(i)] && core_.allowed(i, j) &&
              std::find(lagrangian_.selection[sz(j)].begin(), lagrangian_.selection[sz(j)].end(),
                        i) != lagrangian_.selection[sz(j)].end()) {
            bin[sz(i)] = j;
            r[sz(j)] -= core_.weight[sz(i)];
            v += core_.profit[sz(i)];
            break;
          }
        }
      }
      v += greedy_fill(core_, bin, r, node_.open_items);
      consider(bin, v);
      if (best_ub / S <= incumbent.value - path_.value) break;
    }
    // projected subgradient step (Polyak), g_i = 1 - count_i
    double norm = 0.0;
    for (int i : node_.open_items) {
      const int g = 1 - lagrangian_.times_chosen[sz(i)];
      if (g > 0 && lagrangian_.multipliers[sz(i)] == 0) continue;
      norm += static_cast<double>(g) * g;
    }
    if (norm == 0.0) break;
    const double gap = static_cast<double>(ub - S * std::max<std::int64_t>(target, 0));
    const double step = theta * std::max(gap, static_cast<double>(S)) / norm;
    for (int i : node_.open_items) {
      const int g = 1 - lagrangian_.times_chosen[sz(i)];
      const double nl = static_cast<double>(lagrangian_.multipliers[sz(i)]) - step * g;
      lagrangian_.multipliers[sz(i)] =
          std::max<std::int64_t>(0, static_cast<std::int64_t>(std::llround(nl)));
    }
  }
  lagrangian_.multipliers = lagrangian_.best_multipliers;
  if (best_ub < kInf) {
    lagrangian_.valid = true;
    lagrangian_.bound_scaled = best_ub;
  }
  return best_ub / S;
}

std::int64_t Search::dantzig_wolfe_bound() {
  std::int64_t bound = kInf;
  DwResult pool;                                                    // the columns of all passes
  std::int64_t best_before = incumbent.value, bound_before = kInf;  // at the last fixing
  MkpInstance unrestricted;                                         // the node before any fixing
  // passes: each column generation runs on the pairs the fixing of the pass before left, so
  // that its columns (and their packing) concentrate on the solutions still in question
  for (int pass = 0; pass < 3; ++pass) {
    // the node as an instance of its own: the items of node_.open_items, the residual capacities
    MkpInstance sub;
    const int q = static_cast<int>(node_.open_items.size());
    sub.capacities = path_.residual;
    sub.allowed.assign(sz(q), std::vector<bool>(sz(core_.m), false));
    for (int t = 0; t < q; ++t) {
      const int i = node_.open_items[sz(t)];
      sub.profits.push_back(core_.profit[sz(i)]);
      sub.weights.push_back(core_.weight[sz(i)]);
      for (int j = 0; j < core_.m; ++j) {
        sub.allowed[sz(t)][sz(j)] = may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)];
      }
    }
    // the incumbent's packing of these items starts the master when it fits the node
    std::vector<std::vector<int>> start(1, std::vector<int>(sz(q), -1));
    for (int t = 0; t < q; ++t)
      start[0][sz(t)] =
          incumbent.bin_of_item.empty() ? -1 : incumbent.bin_of_item[sz(node_.open_items[sz(t)])];
    if (!mkp_is_feasible(sub, start[0])) start.clear();
    DwOptions o;
    o.max_rounds = options_.dw_root_rounds;
    o.pricing = options_.dw_pricing;
    o.target = incumbent.value - path_.value;
    if (options_.time_limit_seconds > 0) {
      o.time_limit_seconds = std::max(1e-3, options_.time_limit_seconds - seconds_since(start_));
    }
    DwResult dw = mkp_dw_bound(sub, start, o);
    bound = std::min(bound, dw.bound);
    columns_.converged = dw.converged || dw.attained;
    columns_.multipliers.assign(sz(core_.n), 0);
    for (int t = 0; t < q; ++t) {
      const i128 l = static_cast<i128>(dw.multipliers[sz(t)]) * lagrangian_.scale / dw.scale;
      columns_.multipliers[sz(node_.open_items[sz(t)])] = static_cast<std::int64_t>(l);
    }
    // the columns of every pass packed into a solution, the capacity they leave refilled
    pool.columns.insert(pool.columns.end(), dw.columns.begin(), dw.columns.end());
    pool.x.insert(pool.x.end(), dw.x.begin(), dw.x.end());
    if (pass == 0) unrestricted = sub;
    const std::vector<int> a = mkp_pack_columns(unrestricted, pool, 200'000);
    std::vector<int> bin = path_.bin_of_item;
    std::vector<std::int64_t> r = path_.residual;
    std::int64_t v = path_.value;
    for (int t = 0; t < q; ++t) {
      const int j = a[sz(t)];
      if (j < 0) continue;
      bin[sz(node_.open_items[sz(t)])] = j;
      r[sz(j)] -= core_.weight[sz(node_.open_items[sz(t)])];
      v += core_.profit[sz(node_.open_items[sz(t)])];
    }
    refill_knapsacks(bin, r, v);
    pair_refill(bin, r, v, 3);
    v += greedy_fill(core_, bin, r, node_.open_items);
    consider(bin, v);
    if (bound <= incumbent.value - path_.value || !options_.dw_fixing) break;
    // (a later pass fixes more only against a better incumbent or bound)
    if (pass > 0 && incumbent.value == best_before && bound == bound_before) break;
    best_before = incumbent.value;
    bound_before = bound;
    // reduced-cost fixing against the incumbent: pairs that cannot be in a better solution
    const std::vector<std::vector<bool>> keep =
        mkp_dw_fixing(sub, dw, incumbent.value - path_.value, std::int64_t{1} << 21);
    // (columns_.closed_pairs stays empty until a pair is fixed: may_enter and the root's second
    // evaluation depend on that)
    int newly = 0;
    for (int t = 0; t < q; ++t) {
      for (int j = 0; j < core_.m; ++j) {
        if (!sub.allowed[sz(t)][sz(j)] || keep[sz(t)][sz(j)]) continue;
        if (columns_.closed_pairs.empty())
          columns_.closed_pairs.assign(sz(core_.n) * sz(core_.m), 0);
        columns_.closed_pairs[sz(node_.open_items[sz(t)]) * sz(core_.m) + sz(j)] = 1;
        ++newly;
      }
    }
    if (newly == 0) break;
  }
  return bound;
}

}  // namespace dta::solvers::mkp_internal
