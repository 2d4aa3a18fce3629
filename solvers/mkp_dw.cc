// Dantzig-Wolfe bound of the 0-1 multiple knapsack by column generation (Clp master, 0-1
// knapsack pricing) and the packing of its columns into a solution.
#include "solvers/mkp_dw.h"

#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

#include "model/error.h"
#include "solvers/knapsack.h"
#include "solvers/mkp.h"

namespace dta::solvers {
namespace {

using Clock = std::chrono::steady_clock;

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// the largest power of two (at most 2^20) with scale * sum of profits below 2^60, so that
// the scaled reduced profits and their sums stay far from overflow
std::int64_t choose_scale(const MkpInstance& in) {
  std::int64_t total = 0;
  for (std::int64_t p : in.profits) total += p;
  std::int64_t scale = 1;
  while (scale < (std::int64_t{1} << 20) && total < (std::int64_t{1} << 59) / scale) scale *= 2;
  return scale;
}

// item i fits knapsack j on its own and may go there
bool fits(const MkpInstance& in, int i, int j) {
  return in.may_assign(i, j) && in.weights[sz(i)] <= in.capacities[sz(j)];
}

// knapsack j2 < j with the same capacity and the same allowed items (its pricing is j's)
int twin_of(const MkpInstance& in, int j) {
  for (int j2 = 0; j2 < j; ++j2) {
    if (in.capacities[sz(j2)] != in.capacities[sz(j)]) continue;
    bool same = true;
    for (int i = 0; i < in.items() && same; ++i) same = in.may_assign(i, j) == in.may_assign(i, j2);
    if (same) return j2;
  }
  return -1;
}

// the master LP: one row per item, then one per knapsack, all <= 1; maximised
class Master {
 public:
  Master(int items, int knapsacks) : n_(items) {
    lp_.setLogLevel(0);
    lp_.resize(items + knapsacks, 0);
    for (int r = 0; r < items + knapsacks; ++r) {
      lp_.setRowLower(r, -COIN_DBL_MAX);
      lp_.setRowUpper(r, 1.0);
    }
    lp_.setOptimizationDirection(-1.0);
  }

  void add(const DwColumn& col) {
    rows_.clear();
    for (int i : col.items) rows_.push_back(i);
    rows_.push_back(n_ + col.knapsack);
    ones_.assign(rows_.size(), 1.0);
    lp_.addColumn(static_cast<int>(rows_.size()), rows_.data(), ones_.data(), 0.0, 1.0,
                  static_cast<double>(col.profit));
  }

  // solves from the last basis; false if Clp did not reach an optimum
  bool solve() {
    lp_.primal();
    return lp_.isProvenOptimal();
  }

  double value() const { return lp_.objectiveValue(); }
  // dual of row r, >= 0 for a <= row of the maximisation
  double dual(int r) const { return std::max(0.0, lp_.dualRowSolution()[r]); }
  double x(int c) const { return lp_.primalColumnSolution()[c]; }

 private:
  int n_;
  ClpSimplex lp_;
  std::vector<int> rows_;
  std::vector<double> ones_;
};

}  // namespace

void DwOptions::validate() const {
  if (max_rounds < 0) throw Error("DwOptions.max_rounds must be >= 0, got " + std::to_string(max_rounds));
  if (!(time_limit_seconds >= 0.0)) {
    throw Error("DwOptions.time_limit_seconds must be >= 0, got " + std::to_string(time_limit_seconds));
  }
}

DwResult mkp_dw_bound(const MkpInstance& in, const std::vector<std::vector<int>>& start,
                      const DwOptions& options) {
  validate(in);
  options.validate();
  const Clock::time_point t0 = Clock::now();
  const int n = in.items();
  const int m = in.knapsacks();
  DwResult r;
  r.scale = choose_scale(in);
  const std::int64_t S = r.scale;
  // with no knapsack nothing can be packed
  if (m == 0 || n == 0) {
    r.converged = true;
    r.multipliers.assign(sz(n), 0);
    return r;
  }
  Master master(n, m);
  auto add_column = [&](DwColumn col) {
    master.add(col);
    r.columns.push_back(std::move(col));
  };
  // the knapsacks of every starting solution
  for (std::size_t s = 0; s < start.size(); ++s) {
    if (!mkp_is_feasible(in, start[s])) {
      throw Error("mkp_dw_bound: starting solution " + std::to_string(s) + " is not feasible");
    }
    std::vector<DwColumn> cols(sz(m));
    for (int i = 0; i < n; ++i) {
      const int j = start[s][sz(i)];
      if (j < 0) continue;
      cols[sz(j)].items.push_back(i);
      cols[sz(j)].profit += in.profits[sz(i)];
      cols[sz(j)].weight += in.weights[sz(i)];
    }
    for (int j = 0; j < m; ++j) {
      if (cols[sz(j)].items.empty()) continue;
      cols[sz(j)].knapsack = j;
      add_column(std::move(cols[sz(j)]));
    }
  }
  std::vector<int> twin(sz(m));
  for (int j = 0; j < m; ++j) twin[sz(j)] = twin_of(in, j);

  // the lagrangian value of the multipliers lam (scaled), with each knapsack's best filling
  std::vector<std::vector<int>> best_sel(sz(m));
  KnapsackInstance kp;
  std::vector<int> kp_items;
  auto lagrangian = [&](const std::vector<std::int64_t>& lam) {
    std::int64_t ub = std::accumulate(lam.begin(), lam.end(), std::int64_t{0});
    for (int j = 0; j < m; ++j) {
      std::vector<int>& sel = best_sel[sz(j)];
      if (twin[sz(j)] >= 0) {
        sel = best_sel[sz(twin[sz(j)])];
      } else {
        kp.profits.clear();
        kp.weights.clear();
        kp_items.clear();
        kp.capacity = in.capacities[sz(j)];
        for (int i = 0; i < n; ++i) {
          const std::int64_t rp = S * in.profits[sz(i)] - lam[sz(i)];
          if (rp > 0 && fits(in, i, j)) {
            kp.profits.push_back(rp);
            kp.weights.push_back(in.weights[sz(i)]);
            kp_items.push_back(i);
          }
        }
        sel.clear();
        if (!kp_items.empty()) {
          for (int t : solve_knapsack(kp).selected) sel.push_back(kp_items[sz(t)]);
        }
      }
      for (int i : sel) ub += S * in.profits[sz(i)] - lam[sz(i)];
    }
    return ub;
  };

  // round 0: the multipliers 0 give the bound of every knapsack filled on its own
  std::vector<std::int64_t> lam(sz(n), 0);
  std::int64_t best_ub = lagrangian(lam);
  r.multipliers = lam;
  auto price_in = [&](const std::vector<double>& pi, const std::vector<double>& mu) {
    int added = 0;
    for (int j = 0; j < m; ++j) {
      if (best_sel[sz(j)].empty()) continue;
      double rc = -mu[sz(j)];
      DwColumn col;
      col.knapsack = j;
      for (int i : best_sel[sz(j)]) {
        rc += static_cast<double>(in.profits[sz(i)]) - pi[sz(i)];
        col.items.push_back(i);
        col.profit += in.profits[sz(i)];
        col.weight += in.weights[sz(i)];
      }
      std::sort(col.items.begin(), col.items.end());
      if (rc > 1e-9 * std::max(1.0, static_cast<double>(col.profit))) {
        add_column(std::move(col));
        ++added;
      }
    }
    return added;
  };
  std::vector<double> pi(sz(n), 0.0), mu(sz(m), 0.0);
  // the fillings of round 0 are the first columns priced in (no duals yet)
  price_in(pi, mu);
  while (r.rounds < options.max_rounds && best_ub / S > options.target) {
    if (options.time_limit_seconds > 0 &&
        std::chrono::duration<double>(Clock::now() - t0).count() >= options.time_limit_seconds) {
      break;
    }
    ++r.rounds;
    if (!master.solve()) break;
    r.lp_value = master.value();
    for (int i = 0; i < n; ++i) {
      pi[sz(i)] = master.dual(i);
      lam[sz(i)] = std::llround(pi[sz(i)] * static_cast<double>(S));
    }
    for (int j = 0; j < m; ++j) mu[sz(j)] = master.dual(n + j);
    const std::int64_t ub = lagrangian(lam);
    if (ub < best_ub) {
      best_ub = ub;
      r.multipliers = lam;
    }
    if (price_in(pi, mu) == 0) {
      r.converged = true;
      break;
    }
  }
  r.bound = best_ub / S;
  r.x.resize(r.columns.size());
  if (r.rounds > 0) {
    for (std::size_t c = 0; c < r.columns.size(); ++c) r.x[c] = master.x(static_cast<int>(c));
  }
  return r;
}

std::vector<int> mkp_pack_columns(const MkpInstance& in, const DwResult& dw,
                                  std::int64_t node_limit) {
  const int n = in.items();
  const int m = in.knapsacks();
  std::vector<int> best(sz(n), -1);
  // distinct item sets, best master value first
  std::vector<int> order(dw.columns.size());
  std::iota(order.begin(), order.end(), 0);
  auto xval = [&](int c) { return sz(c) < dw.x.size() ? dw.x[sz(c)] : 0.0; };
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (xval(a) != xval(b)) return xval(a) > xval(b);
    if (dw.columns[sz(a)].profit != dw.columns[sz(b)].profit) {
      return dw.columns[sz(a)].profit > dw.columns[sz(b)].profit;
    }
    return a < b;
  });
  std::vector<int> distinct;
  for (int c : order) {
    bool seen = false;
    for (int d : distinct) seen = seen || dw.columns[sz(d)].items == dw.columns[sz(c)].items;
    if (!seen) distinct.push_back(c);
  }
  // knapsacks largest first, each with the columns it can take
  std::vector<int> kord(sz(m));
  std::iota(kord.begin(), kord.end(), 0);
  std::stable_sort(kord.begin(), kord.end(),
                   [&](int a, int b) { return in.capacities[sz(a)] > in.capacities[sz(b)]; });
  std::vector<std::vector<int>> cand(sz(m));
  std::vector<std::int64_t> suffix(sz(m) + 1, 0);  // sum of the best candidates from depth d on
  for (int d = m - 1; d >= 0; --d) {
    const int j = kord[sz(d)];
    std::int64_t top = 0;
    for (int c : distinct) {
      const DwColumn& col = dw.columns[sz(c)];
      if (col.weight > in.capacities[sz(j)]) continue;
      bool ok = true;
      for (int i : col.items) ok = ok && in.may_assign(i, j);
      if (!ok) continue;
      cand[sz(d)].push_back(c);
      top = std::max(top, col.profit);
    }
    suffix[sz(d)] = suffix[sz(d) + 1] + top;
  }
  std::vector<char> used(sz(n), 0);
  std::vector<int> pick(sz(m), -1);  // per depth the column taken, -1 none
  std::int64_t best_value = -1;
  std::int64_t nodes = 0;
  auto dfs = [&](auto&& self, int d, std::int64_t value) -> void {
    if (++nodes > node_limit) return;
    if (value + suffix[sz(d)] <= best_value) return;
    if (d == m) {
      best_value = value;
      std::fill(best.begin(), best.end(), -1);
      for (int e = 0; e < m; ++e) {
        if (pick[sz(e)] < 0) continue;
        for (int i : dw.columns[sz(pick[sz(e)])].items) best[sz(i)] = kord[sz(e)];
      }
      return;
    }
    for (int c : cand[sz(d)]) {
      const DwColumn& col = dw.columns[sz(c)];
      bool free = true;
      for (int i : col.items) free = free && !used[sz(i)];
      if (!free) continue;
      for (int i : col.items) used[sz(i)] = 1;
      pick[sz(d)] = c;
      self(self, d + 1, value + col.profit);
      pick[sz(d)] = -1;
      for (int i : col.items) used[sz(i)] = 0;
      if (nodes > node_limit) return;
    }
    self(self, d + 1, value);
  };
  dfs(dfs, 0, 0);
  return best;
}

}  // namespace dta::solvers
