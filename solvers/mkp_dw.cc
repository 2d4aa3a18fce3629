// Dantzig-Wolfe bound of the 0-1 multiple knapsack by column generation (Clp master, 0-1
// knapsack pricing) and the packing of its columns into a solution.
#include "solvers/mkp_dw.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "model/error.h"
#include "solvers/knapsack.h"
#include "solvers/lp_engines.h"
#include "solvers/mkp.h"
#include "solvers/solver_util.h"

namespace dta::solvers {
namespace {

using internal::Clock;
using internal::i128;
using internal::sz;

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

// pricing by one DP over capacity for a whole group of knapsacks: at most this many cells
// (bytes of decisions), and taken once the expanding core's states of a round, each costing
// about kCoreStateCost DP cells of time, outnumber the table (measured on iscor n = 100,
// m = 10: 6 ns a state, 0.6 ns a cell without AVX2, 0.2 with it)
constexpr std::int64_t kPricingCells = std::int64_t{1} << 24;
constexpr std::int64_t kCoreStateCost = 8;

// per knapsack, its group: the largest knapsack g such that the items that fit this one
// (fits) are exactly the items that fit g and are no heavier than its capacity. A group's
// knapsacks then differ only in capacity, so one DP over g's capacity serves them all (an item
// heavier than a capacity never enters a filling within it). Without restrictions, or with
// the restrictions of "fits the residual capacity" only, every knapsack is in one group.
std::vector<int> same_items_groups(const MkpInstance& in) {
  const int m = in.knapsacks();
  std::vector<int> order(sz(m));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return in.capacities[sz(a)] > in.capacities[sz(b)]; });
  std::vector<int> group(sz(m), -1);
  std::vector<int> heads;  // the first (largest) knapsack of every group so far
  for (int j : order) {
    for (int g : heads) {
      bool same = true;
      for (int i = 0; i < in.items() && same; ++i) {
        if (in.weights[sz(i)] <= in.capacities[sz(j)]) same = fits(in, i, j) == fits(in, i, g);
      }
      if (same) {
        group[sz(j)] = g;
        break;
      }
    }
    if (group[sz(j)] < 0) {
      group[sz(j)] = j;
      heads.push_back(j);
    }
  }
  return group;
}

// per group head (as in same_items_groups), its knapsacks in index order; empty elsewhere
std::vector<std::vector<int>> group_members(const std::vector<int>& group) {
  std::vector<std::vector<int>> members(group.size());
  for (std::size_t j = 0; j < group.size(); ++j) members[sz(group[j])].push_back(static_cast<int>(j));
  return members;
}

// the master LP: one row per item, then one per knapsack, all <= 1; maximised
class Master : public lp_plugin::PackingMaster {
 public:
  // Clp runs in the LP-engines plugin, loaded on first use (solvers/lp_engines.h)
  Master(int items, int knapsacks) : PackingMaster(items + knapsacks), n_(items) {}

  void add(const DwColumn& col) {
    rows_.clear();
    for (int i : col.items) rows_.push_back(i);
    rows_.push_back(n_ + col.knapsack);
    add_column(rows_, nullptr, static_cast<double>(col.profit));
  }

 private:
  int n_;
  std::vector<int> rows_;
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

  // the lagrangian value of the multipliers lam (scaled), with each knapsack's best filling.
  // Per group of knapsacks that may take the same items, the fillings come either from one
  // solve_knapsack per knapsack (the expanding core) or from one DP over the group's largest
  // capacity for all of them; the DP is taken once the core's states of the group's last round
  // cost more than its table. (At reduced profits near the optimal multipliers many fillings
  // are nearly as good, the core's state lists grow long and the DP wins; at the first rounds
  // the core is far cheaper.)
  const std::vector<int> group = same_items_groups(in);
  // per group (at its head): its knapsacks and their capacities, in index order
  const std::vector<std::vector<int>> members = group_members(group);
  std::vector<std::vector<std::int64_t>> caps(sz(m));
  for (int j = 0; j < m; ++j) caps[sz(group[sz(j)])].push_back(in.capacities[sz(j)]);
  std::vector<std::int64_t> core_states(sz(m), -1);  // per group: the last round's (-1: none yet)
  std::vector<std::vector<int>> best_sel(sz(m));
  KnapsackInstance kp;
  std::vector<int> kp_items;
  // the pricing knapsack of knapsack j: its items of positive reduced profit that fit it (in
  // kp and kp_items); returns their weight sum
  auto load_items = [&](int j, const std::vector<std::int64_t>& lam) {
    kp.profits.clear();
    kp.weights.clear();
    kp_items.clear();
    std::int64_t weight_sum = 0;
    for (int i = 0; i < n; ++i) {
      const std::int64_t rp = S * in.profits[sz(i)] - lam[sz(i)];
      if (rp > 0 && fits(in, i, j)) {
        kp.profits.push_back(rp);
        kp.weights.push_back(in.weights[sz(i)]);
        kp_items.push_back(i);
        weight_sum += in.weights[sz(i)];
      }
    }
    return weight_sum;
  };
  auto price_group = [&](int g, const std::vector<std::int64_t>& lam) {
    // (the head has the group's largest capacity)
    const std::int64_t largest = in.capacities[sz(g)];
    const std::int64_t weight_sum = load_items(g, lam);
    const i128 cells = static_cast<i128>(kp_items.size()) * (static_cast<i128>(std::min(largest, weight_sum)) + 1);
    const bool dp_cheaper = core_states[sz(g)] >= 0 && static_cast<i128>(core_states[sz(g)]) * kCoreStateCost > cells;
    if (cells <= static_cast<i128>(kPricingCells) &&
        (options.pricing == DwPricing::Dp || (options.pricing == DwPricing::Auto && dp_cheaper))) {
      ++r.dp_pricings;
      const std::vector<KnapsackResult> res = solve_knapsack_dp_capacities(kp, caps[sz(g)], kPricingCells);
      for (std::size_t k = 0; k < members[sz(g)].size(); ++k) {
        std::vector<int>& sel = best_sel[sz(members[sz(g)][k])];
        sel.clear();
        for (int t : res[k].selected) sel.push_back(kp_items[sz(t)]);
      }
      return;
    }
    std::int64_t states = 0;
    for (int j : members[sz(g)]) {
      std::vector<int>& sel = best_sel[sz(j)];
      if (twin[sz(j)] >= 0) {
        sel = best_sel[sz(twin[sz(j)])];
        continue;
      }
      load_items(j, lam);
      kp.capacity = in.capacities[sz(j)];
      sel.clear();
      if (!kp_items.empty()) {
        const KnapsackResult res = solve_knapsack(kp);
        states += res.nodes;
        for (int t : res.selected) sel.push_back(kp_items[sz(t)]);
      }
    }
    core_states[sz(g)] = states;
  };
  auto lagrangian = [&](const std::vector<std::int64_t>& lam) {
    std::int64_t ub = std::accumulate(lam.begin(), lam.end(), std::int64_t{0});
    for (int g = 0; g < m; ++g) {
      if (group[sz(g)] == g) price_group(g, lam);
    }
    for (int j = 0; j < m; ++j) {
      for (int i : best_sel[sz(j)]) ub += S * in.profits[sz(i)] - lam[sz(i)];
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
  // the fillings of round 0 are the first columns priced in (no duals yet); with none (no item
  // of positive profit fits a knapsack it may go into) the bound L(0) = 0 is final
  price_in(pi, mu);
  if (r.columns.empty()) r.converged = true;
  while (!r.converged && r.rounds < options.max_rounds && best_ub / S > options.target) {
    if (options.time_limit_seconds > 0 &&
        std::chrono::duration<double>(Clock::now() - t0).count() >= options.time_limit_seconds) {
      break;
    }
    ++r.rounds;
    if (!master.solve()) break;
    r.lp_value = master.value();
    master.read_duals(S, pi, lam, mu);
    const std::int64_t ub = lagrangian(lam);
    if (ub < best_ub) {
      best_ub = ub;
      r.multipliers = lam;
    }
    if (price_in(pi, mu) == 0) {
      r.converged = true;
      break;
    }
    // the master value is at most the Dantzig-Wolfe bound: once the bound is its floor, no
    // round can lower the (integer) bound any more
    if (best_ub / S <= static_cast<std::int64_t>(std::floor(r.lp_value))) {
      r.attained = true;
      break;
    }
  }
  r.bound = best_ub / S;
  r.scaled_value = best_ub;
  r.x.resize(r.columns.size());
  if (r.rounds > 0) {
    for (std::size_t c = 0; c < r.columns.size(); ++c) r.x[c] = master.x(static_cast<int>(c));
  }
  return r;
}

std::vector<std::vector<bool>> mkp_dw_fixing(const MkpInstance& in, const DwResult& dw,
                                             std::int64_t target, std::int64_t cell_budget) {
  const int n = in.items();
  const int m = in.knapsacks();
  std::vector<std::vector<bool>> allowed(sz(n), std::vector<bool>(sz(m), false));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) allowed[sz(i)][sz(j)] = fits(in, i, j);
  }
  // (the argument needs lambda >= 0: other multipliers fix nothing)
  if (dw.multipliers.size() != sz(n)) return allowed;
  for (std::int64_t l : dw.multipliers) {
    if (l < 0) return allowed;
  }
  const std::int64_t S = dw.scale;
  const std::vector<std::int64_t>& lam = dw.multipliers;
  std::vector<std::int64_t> rp(sz(n));
  for (int i = 0; i < n; ++i) rp[sz(i)] = S * in.profits[sz(i)] - lam[sz(i)];
  // L(lambda) is recomputed from the same DPs (it is dw.scaled_value when dw came from
  // mkp_dw_bound). The knapsacks of a group (same_items_groups) share the table of its head,
  // the largest of them, read at c <= c_j. One knapsack whose table would exceed the budget
  // leaves L(lambda) unknown: nothing is fixed, and no DP is run (checked first; the head's
  // table is the largest of its group).
  const std::vector<int> group = same_items_groups(in);
  std::vector<std::vector<int>> pos(sz(m));  // per head: the items of positive reduced profit that fit it
  for (int g = 0; g < m; ++g) {
    if (group[sz(g)] != g) continue;
    for (int i = 0; i < n; ++i) {
      if (fits(in, i, g) && rp[sz(i)] > 0) pos[sz(g)].push_back(i);
    }
    // (compared in 128 bits: a capacity near 2^63 must not wrap the count)
    const i128 cells = (static_cast<i128>(pos[sz(g)].size()) + 1) * (static_cast<i128>(in.capacities[sz(g)]) + 1);
    if (cells > static_cast<i128>(cell_budget)) return allowed;
  }
  std::int64_t L = std::accumulate(lam.begin(), lam.end(), std::int64_t{0});
  std::vector<std::int64_t> back;  // back[t * (C + 1) + c]: positive items t.. within c
  std::vector<std::int64_t> fwd;   // positive items ..t-1 within c
  std::vector<std::vector<std::int64_t>> shortfall(sz(m));  // per knapsack, per item (-1: fits not)
  std::vector<std::int64_t> best(sz(m), 0);                 // per knapsack: its best filling
  const std::vector<std::vector<int>> members_of = group_members(group);
  for (int g = 0; g < m; ++g) {
    if (group[sz(g)] != g) continue;
    const std::vector<int>& members = members_of[sz(g)];
    const std::vector<int>& pg = pos[sz(g)];
    const std::size_t P = pg.size();
    const std::size_t C = static_cast<std::size_t>(in.capacities[sz(g)]) + 1;
    back.resize((P + 1) * C);
    std::fill(back.begin() + static_cast<std::ptrdiff_t>(P * C),
              back.begin() + static_cast<std::ptrdiff_t>((P + 1) * C), 0);
    for (std::size_t t = P; t-- > 0;) {
      const std::size_t wt = static_cast<std::size_t>(in.weights[sz(pg[t])]);
      const std::int64_t* below = &back[(t + 1) * C];
      std::int64_t* row = &back[t * C];
      for (std::size_t c = 0; c < C; ++c) {
        row[c] = c >= wt ? std::max(below[c], below[c - wt] + rp[sz(pg[t])]) : below[c];
      }
    }
    for (int j : members) {
      best[sz(j)] = back[static_cast<std::size_t>(in.capacities[sz(j)])];
      L += best[sz(j)];
      shortfall[sz(j)].assign(sz(n), -1);
    }
    // with item i forced into j: r_i + the best of the others within c_j - w_i (the items
    // before it in fwd, those after it in back)
    fwd.assign(C, 0);
    for (std::size_t t = 0; t < P; ++t) {
      const int i = pg[t];
      const std::size_t wt = static_cast<std::size_t>(in.weights[sz(i)]);
      const std::int64_t* after = &back[(t + 1) * C];
      for (int j : members) {
        if (in.weights[sz(i)] > in.capacities[sz(j)]) continue;
        const std::size_t left = static_cast<std::size_t>(in.capacities[sz(j)]) - wt;
        std::int64_t rest = 0;
        for (std::size_t c = 0; c <= left; ++c) rest = std::max(rest, fwd[c] + after[left - c]);
        shortfall[sz(j)][sz(i)] = best[sz(j)] - (rp[sz(i)] + rest);
      }
      // fwd over items ..t (a 0-1 update, capacities downwards)
      for (std::size_t c = C; c-- > wt;) fwd[c] = std::max(fwd[c], fwd[c - wt] + rp[sz(i)]);
    }
    // the items of non-positive reduced profit, against every positive one (fwd is complete)
    for (int j : members) {
      for (int i = 0; i < n; ++i) {
        if (!fits(in, i, j) || rp[sz(i)] > 0) continue;
        shortfall[sz(j)][sz(i)] =
            best[sz(j)] - (rp[sz(i)] + fwd[static_cast<std::size_t>(in.capacities[sz(j)] - in.weights[sz(i)])]);
      }
    }
  }
  const i128 slack = static_cast<i128>(L) - static_cast<i128>(S) * (static_cast<i128>(target) + 1);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      if (allowed[sz(i)][sz(j)] && static_cast<i128>(shortfall[sz(j)][sz(i)]) > slack) allowed[sz(i)][sz(j)] = false;
    }
  }
  return allowed;
}

std::vector<int> mkp_pack_columns(const MkpInstance& in, const DwResult& dw,
                                  std::int64_t node_limit) {
  const int n = in.items();
  const int m = in.knapsacks();
  std::vector<int> best(sz(n), -1);
  const std::size_t words = (sz(n) + 63) / 64;
  // distinct item sets (as bit sets), best master value first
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
  std::vector<std::uint64_t> bits(distinct.size() * words, 0);
  for (std::size_t d = 0; d < distinct.size(); ++d) {
    for (int i : dw.columns[sz(distinct[d])].items) bits[d * words + sz(i) / 64] |= std::uint64_t{1} << (i % 64);
  }
  // knapsacks largest first, each with the columns (positions in distinct) it can take
  std::vector<int> kord(sz(m));
  std::iota(kord.begin(), kord.end(), 0);
  std::stable_sort(kord.begin(), kord.end(),
                   [&](int a, int b) { return in.capacities[sz(a)] > in.capacities[sz(b)]; });
  std::vector<std::vector<std::size_t>> cand(sz(m));
  for (int d = 0; d < m; ++d) {
    const int j = kord[sz(d)];
    for (std::size_t t = 0; t < distinct.size(); ++t) {
      const DwColumn& col = dw.columns[sz(distinct[t])];
      if (col.weight > in.capacities[sz(j)]) continue;
      bool ok = true;
      for (int i : col.items) ok = ok && in.may_assign(i, j);
      if (ok) cand[sz(d)].push_back(t);
    }
  }
  std::vector<std::uint64_t> used(words, 0);
  auto disjoint = [&](std::size_t t) {
    for (std::size_t k = 0; k < words; ++k) {
      if (bits[t * words + k] & used[k]) return false;
    }
    return true;
  };
  std::vector<std::size_t> pick(sz(m), distinct.size());  // per depth the column taken (size: none)
  std::int64_t best_value = -1;
  std::int64_t nodes = 0;
  auto dfs = [&](auto&& self, int d, std::int64_t value) -> void {
    if (++nodes > node_limit) return;
    // bound: every knapsack left takes its best column free of the items used so far
    std::int64_t rest = 0;
    for (int e = d; e < m; ++e) {
      std::int64_t top = 0;
      for (std::size_t t : cand[sz(e)]) {
        const std::int64_t pr = dw.columns[sz(distinct[t])].profit;
        if (pr > top && disjoint(t)) top = pr;
      }
      rest += top;
    }
    if (value + rest <= best_value) return;
    if (d == m) {
      best_value = value;
      std::fill(best.begin(), best.end(), -1);
      for (int e = 0; e < m; ++e) {
        if (pick[sz(e)] == distinct.size()) continue;
        for (int i : dw.columns[sz(distinct[pick[sz(e)]])].items) best[sz(i)] = kord[sz(e)];
      }
      return;
    }
    for (std::size_t t : cand[sz(d)]) {
      if (!disjoint(t)) continue;
      for (std::size_t k = 0; k < words; ++k) used[k] |= bits[t * words + k];
      pick[sz(d)] = t;
      self(self, d + 1, value + dw.columns[sz(distinct[t])].profit);
      pick[sz(d)] = distinct.size();
      for (std::size_t k = 0; k < words; ++k) used[k] &= ~bits[t * words + k];
      if (nodes > node_limit) return;
    }
    self(self, d + 1, value);
  };
  dfs(dfs, 0, 0);
  return best;
}

}  // namespace dta::solvers
