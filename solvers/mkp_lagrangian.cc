// The lagrangian and Dantzig-Wolfe bounds of a node of the multiple knapsack search.
// Relaxing "each item at most once" with multipliers lambda_i >= 0 leaves one 0-1 knapsack per
// knapsack over the reduced profits p_i - lambda_i: any MKP solution x is feasible for it and
// sum_j sum_i (p_i - lambda_i) x_ij + sum_i lambda_i >= p(x) since sum_j x_ij <= 1, so
// UB(lambda) = sum_i lambda_i + sum_j KP_j(p - lambda) bounds the node for every lambda >= 0.
// The multipliers come from a projected subgradient (Polyak steps) or, at the root of the
// knapsack search, from the column generation of mkp_dw.h, whose LP bound is the best UB; its
// reduced-cost fixing closes pairs (i, j) that no solution better than the incumbent uses.
// Profits are scaled by lagrangian scale (16) to keep the multipliers integral.
#include <algorithm>
#include <cmath>

#include "solvers/mkp_dw.h"
#include "solvers/mkp_heuristics.h"
#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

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

}  // namespace dta::solvers::mkp_internal
