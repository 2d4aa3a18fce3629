// Column generation bound of the relaxed route model (Clp master through the LP plugin,
// labelling pricing with ng-routes) and the plan packed from its routes;
// docs/model.md#route-bound-by-column-generation.
#include "solvers/route_cg.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <queue>
#include <string>

#include "model/error.h"
#include "solvers/lp_engines.h"
#include "solvers/solver_util.h"

namespace dta::solvers {
namespace {

using internal::Clock;
using internal::i128;
using internal::sz;

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

// the largest power of two (at most 2^20) with scale * sum of profits at most 2^40: reduced
// profits of routes stay far from overflow even where ng-routes revisit nodes
std::int64_t choose_scale(const RouteInstance& ri) {
  std::int64_t total = 1;
  for (std::int64_t p : ri.profits)
    total = std::min<std::int64_t>(total + p, std::int64_t{1} << 40);
  std::int64_t scale = 1;
  while (scale < (std::int64_t{1} << 20) && total * scale * 2 <= (std::int64_t{1} << 40))
    scale *= 2;
  return scale;
}

// completion of node i by a leg of `leg` cycles from a point free at `free`
// (docs/model.md#route-model); in 128 bits, so that no sum of large times wraps
i128 completion(const RouteInstance& ri, std::int64_t free, std::int64_t leg, int i) {
  const i128 r = ri.release[sz(i)];
  const i128 f = free;
  return ri.wait_then_travel ? std::max(f, r) + leg : std::max(f + leg, r);
}

bool ordered(const RouteInstance& ri, int h, int i) {
  return ri.order.empty() || ri.order[sz(h)] < ri.order[sz(i)];
}

// What pricing needs of a vehicle, prepared once.
struct VehicleData {
  std::vector<int> nodes;  // the nodes it may serve
  int twin = -1;  // an earlier vehicle equal to it in every field (its pricing is that one's)
  // the triangle inequality holds (times exactly, energies within tol) and completions are
  // max(c + T, r) (not wait_then_travel): a route through a node
  // of non-positive reduced profit is then never better than the route skipping it, so pricing
  // leaves such nodes out (see budget)
  bool metric = false;
  // the energy budget of pricing: the vehicle's, plus 1e-9 max(1, B) when metric to cover the
  // tolerance of the triangle check and rounding (a larger budget only adds routes)
  double budget = 0.0;
  std::vector<std::uint64_t> ng;  // per node: its ng-neighbourhood (words per node)
  std::vector<double> min_in;     // per node: least energy of a leg into it
  std::int64_t min_leg = 0;       // least time of any leg it may take
};

bool same_vehicle(const RouteVehicle& a, const RouteVehicle& b) {
  return a.start == b.start && a.deadline == b.deadline && a.budget == b.budget &&
         a.allowed == b.allowed && a.first_time == b.first_time &&
         a.first_energy == b.first_energy && a.time == b.time && a.energy == b.energy;
}

VehicleData prepare(const RouteInstance& ri, int k, int ng_size, int words) {
  const RouteVehicle& v = ri.vehicles[sz(k)];
  const int n = ri.nodes();
  VehicleData d;
  for (int i = 0; i < n; ++i) {
    if (v.allowed.empty() || v.allowed[sz(i)]) d.nodes.push_back(i);
  }
  for (int k2 = 0; k2 < k && d.twin < 0; ++k2) {
    if (same_vehicle(v, ri.vehicles[sz(k2)])) d.twin = k2;
  }
  auto T = [&](int h, int i) { return v.time[sz(h) * sz(n) + sz(i)]; };
  auto E = [&](int h, int i) { return v.energy[sz(h) * sz(n) + sz(i)]; };
  const double slack = 1e-9 * std::max(1.0, v.budget);
  const double tol = slack / (2.0 * (static_cast<double>(n) + 1.0));
  // (with wait_then_travel a detour can be worth it: the vehicle travels towards a node while
  // waiting for its release elsewhere, so the argument needs completions max(c + T, r))
  d.metric = !ri.wait_then_travel;
  for (std::size_t a = 0; a < d.nodes.size() && d.metric; ++a) {
    const int j = d.nodes[a];
    for (int i : d.nodes) {
      if (i == j) continue;
      // from the start, through j or straight to i
      if (v.first_time[sz(i)] > v.first_time[sz(j)] + T(j, i) ||
          v.first_energy[sz(i)] > v.first_energy[sz(j)] + E(j, i) + tol) {
        d.metric = false;
        break;
      }
      for (int h : d.nodes) {
        if (h == j || h == i) continue;
        if (T(h, i) > T(h, j) + T(j, i) || E(h, i) > E(h, j) + E(j, i) + tol) {
          d.metric = false;
          break;
        }
      }
      if (!d.metric) break;
    }
  }
  d.budget = d.metric ? v.budget + slack : v.budget;
  // ng-neighbourhoods: each node and its ng_size - 1 nearest (time there and back, then energy)
  d.ng.assign(sz(n) * sz(words), 0);
  std::vector<int> near;
  for (int i : d.nodes) {
    near = d.nodes;
    std::erase(near, i);
    const std::size_t keep = std::min(near.size(), sz(std::max(0, ng_size - 1)));
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end(),
                      [&](int a, int b) {
                        const i128 ta = static_cast<i128>(T(i, a)) + T(a, i);
                        const i128 tb = static_cast<i128>(T(i, b)) + T(b, i);
                        if (ta != tb) return ta < tb;
                        const double ea = E(i, a) + E(a, i), eb = E(i, b) + E(b, i);
                        if (ea != eb) return ea < eb;
                        return a < b;
                      });
    std::uint64_t* w = &d.ng[sz(i) * sz(words)];
    w[i / 64] |= std::uint64_t{1} << (i % 64);
    for (std::size_t t = 0; t < keep; ++t) w[near[t] / 64] |= std::uint64_t{1} << (near[t] % 64);
  }
  d.min_in.assign(sz(n), 0.0);
  d.min_leg = kNever;
  for (int i : d.nodes) {
    double e = v.first_energy[sz(i)];
    d.min_leg = std::min(d.min_leg, v.first_time[sz(i)]);
    for (int h : d.nodes) {
      if (h == i) continue;
      e = std::min(e, E(h, i));
      d.min_leg = std::min(d.min_leg, T(h, i));
    }
    d.min_in[sz(i)] = e;
  }
  if (d.min_leg == kNever) d.min_leg = 0;
  return d;
}

// A bound on the reduced profit any elementary sequence of further nodes adds within a
// remaining energy and time: the smaller of the fractional knapsack of the positive reduced
// profits (weights: least energy into each node) and the sum of the most profitable nodes
// that fit in the time left at min_leg cycles each.
class CompletionBound {
 public:
  CompletionBound(const VehicleData& d, const std::vector<std::int64_t>& rp) : min_leg_(d.min_leg) {
    std::vector<int> pos;
    for (int i : d.nodes) {
      if (rp[sz(i)] > 0) pos.push_back(i);
    }
    // by density, free nodes first
    std::vector<int> by_density = pos;
    std::sort(by_density.begin(), by_density.end(), [&](int a, int b) {
      const double wa = d.min_in[sz(a)], wb = d.min_in[sz(b)];
      const double pa = static_cast<double>(rp[sz(a)]), pb = static_cast<double>(rp[sz(b)]);
      return pa * wb > pb * wa || (pa * wb == pb * wa && a < b);
    });
    weight_.push_back(0.0);
    value_.push_back(0.0);
    for (int i : by_density) {
      weight_.push_back(weight_.back() + d.min_in[sz(i)]);
      value_.push_back(value_.back() + static_cast<double>(rp[sz(i)]));
    }
    std::vector<std::int64_t> top;
    for (int i : pos) top.push_back(rp[sz(i)]);
    std::sort(top.begin(), top.end(), std::greater<>());
    top_.push_back(0);
    for (std::int64_t p : top) top_.push_back(top_.back() + p);
  }

  // an integer at least the best addition within `energy` and `time` left
  std::int64_t at(double energy, i128 time) const {
    std::size_t count = top_.size() - 1;
    if (min_leg_ > 0) count = static_cast<std::size_t>(std::min<i128>(count, time / min_leg_));
    const std::int64_t by_time = top_[count];
    // (the capacity a hair larger, so rounding in the sums cannot make it too small)
    const double cap = energy * (1.0 + 1e-9) + 1e-9;
    const auto it = std::upper_bound(weight_.begin(), weight_.end(), cap);
    const std::size_t q = static_cast<std::size_t>(it - weight_.begin()) - 1;  // whole items
    double frac = value_[q];
    if (q + 1 < weight_.size()) {
      const double w = weight_[q + 1] - weight_[q];
      const double p = value_[q + 1] - value_[q];
      frac += w > 0.0 ? p * (cap - weight_[q]) / w : p;
    }
    const double by_energy = std::ceil(frac * (1.0 + 1e-9)) + 1.0;
    if (by_energy >= static_cast<double>(by_time)) return by_time;
    return static_cast<std::int64_t>(by_energy);
  }

 private:
  std::int64_t min_leg_;
  std::vector<double> weight_, value_;  // prefix sums by density
  std::vector<std::int64_t> top_;       // prefix sums of the largest reduced profits
};

constexpr std::size_t kHeuristicLabels = 3;

// one partial route of a pricing
struct Label {
  std::int64_t time;
  double energy;
  std::int64_t rc;  // scaled reduced profit
  int node;
  int parent;  // -1: first leg
  bool dead;   // dominated: not extended
};

struct PricingResult {
  std::int64_t best = 0;                 // max(0, best reduced profit), or a bound on it if !exact
  bool exact = true;                     // the labelling finished
  std::vector<std::vector<int>> routes;  // the best positive routes found (distinct node sets)
  std::int64_t labels = 0;
};

// The labelling of vehicle k at reduced profits rp (scaled integers).
// heuristic: at most kHeuristicLabels labels per node (the largest reduced profits kept), so
// fast but not exact (best is then no bound)
PricingResult price(const RouteInstance& ri, int k, const VehicleData& d,
                    const std::vector<std::int64_t>& rp, int words, const RouteCgOptions& opt,
                    Clock::time_point t0, bool heuristic) {
  const RouteVehicle& v = ri.vehicles[sz(k)];
  const int n = ri.nodes();
  PricingResult out;
  const CompletionBound cb(d, rp);
  std::vector<Label> labels;
  std::vector<std::uint64_t> mem;  // words per label
  std::vector<std::vector<int>> at(sz(n));
  using Entry = std::pair<std::int64_t, int>;  // (time, label)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::vector<std::pair<std::int64_t, int>> top;  // (rc, label) of the best routes, positive
  const std::size_t keep = sz(opt.columns_per_pricing);
  std::int64_t best = 0;
  std::vector<std::uint64_t> m2(sz(words));
  auto offer = [&](std::int64_t rc, int label) {
    if (rc <= 0) return;
    best = std::max(best, rc);
    if (top.size() < keep) {
      top.emplace_back(rc, label);
    } else {
      auto low = std::min_element(top.begin(), top.end());
      if (rc > low->first) *low = {rc, label};
    }
  };
  // inserts the label (node, time, energy, rc, parent, memory m2) unless dominated
  auto insert = [&](int node, std::int64_t time, double energy, std::int64_t rc, int parent) {
    std::vector<int>& list = at[sz(node)];
    if (heuristic && list.size() >= kHeuristicLabels) {
      // the label of the smallest reduced profit makes way, or the new one is not kept
      auto low = std::min_element(list.begin(), list.end(), [&](int a, int b) {
        return labels[sz(a)].rc < labels[sz(b)].rc;
      });
      if (labels[sz(*low)].rc >= rc) return;
      labels[sz(*low)].dead = true;
      list.erase(low);
    }
    for (int o : list) {
      const Label& L = labels[sz(o)];
      if (L.time > time || L.energy > energy || L.rc < rc) continue;
      bool subset = true;
      const std::uint64_t* om = &mem[sz(o) * sz(words)];
      for (int w = 0; w < words && subset; ++w) subset = (om[w] & ~m2[sz(w)]) == 0;
      if (subset) return;
    }
    std::erase_if(list, [&](int o) {
      Label& L = labels[sz(o)];
      if (time > L.time || energy > L.energy || rc < L.rc) return false;
      const std::uint64_t* om = &mem[sz(o) * sz(words)];
      for (int w = 0; w < words; ++w) {
        if ((m2[sz(w)] & ~om[w]) != 0) return false;
      }
      L.dead = true;
      return true;
    });
    const int id = static_cast<int>(labels.size());
    labels.push_back(Label{time, energy, rc, node, parent, false});
    mem.insert(mem.end(), m2.begin(), m2.end());
    list.push_back(id);
    queue.emplace(time, id);
  };
  auto out_of_labels = [&]() {
    if (static_cast<std::int64_t>(labels.size()) >= opt.label_limit) return true;
    if (opt.time_limit_seconds > 0 && (labels.size() & 1023u) == 0 &&
        internal::seconds_since(t0) >= opt.time_limit_seconds) {
      return true;
    }
    return false;
  };
  // a node worth visiting: allowed, and (metric vehicles) of positive reduced profit
  auto worth = [&](int i) { return !d.metric || rp[sz(i)] > 0; };
  // extends to node i from (time, energy, rc, memory pm) unless infeasible or unpromising
  auto extend = [&](int i, i128 t, double e, std::int64_t rc, const std::uint64_t* pm, int parent) {
    if (t > v.deadline || e > d.budget) return;
    const std::int64_t rc2 = rc + rp[sz(i)];
    const std::uint64_t* ng = &d.ng[sz(i) * sz(words)];
    for (int w = 0; w < words; ++w) m2[sz(w)] = pm ? (pm[w] & ng[w]) : 0;
    m2[sz(i / 64)] |= std::uint64_t{1} << (i % 64);
    // nothing after it can beat the best route found so far: it is kept only as a route
    const bool promising =
        static_cast<i128>(rc2) + cb.at(d.budget - e, static_cast<i128>(v.deadline) - t) > best;
    if (!promising && rc2 <= 0) return;
    // (a dominated route is worth no more than the label dominating it, offered already)
    const std::size_t before = labels.size();
    insert(i, static_cast<std::int64_t>(t), e, rc2, parent);
    if (labels.size() == before) return;
    offer(rc2, static_cast<int>(before));
    // kept as a route and as a dominating label, but not extended
    if (!promising) labels[before].dead = true;
  };
  bool stopped = false, first_legs_cut = false;
  for (int i : d.nodes) {
    if (!worth(i)) continue;
    if (out_of_labels()) {
      stopped = first_legs_cut = true;
      break;
    }
    extend(i, completion(ri, v.start, v.first_time[sz(i)], i), v.first_energy[sz(i)], 0, nullptr,
           -1);
  }
  std::vector<std::uint64_t> pm(sz(words));
  while (!stopped && !queue.empty()) {
    const int id = queue.top().second;
    if (labels[sz(id)].dead) {
      queue.pop();
      continue;
    }
    if (out_of_labels()) {
      stopped = true;  // (the label stays queued for the bound below)
      break;
    }
    queue.pop();
    const Label L = labels[sz(id)];
    // (a copy: extending appends to mem)
    std::copy_n(mem.begin() + static_cast<std::ptrdiff_t>(sz(id) * sz(words)), words, pm.begin());
    // the label may have been dominated since it was queued; its own bound may also have
    // fallen below the best found meanwhile
    if (static_cast<i128>(L.rc) +
            cb.at(d.budget - L.energy, static_cast<i128>(v.deadline) - L.time) <=
        best) {
      continue;
    }
    for (int i : d.nodes) {
      if (!worth(i) || ((pm[sz(i / 64)] >> (i % 64)) & 1u) || !ordered(ri, L.node, i)) continue;
      const std::size_t hi = sz(L.node) * sz(n) + sz(i);
      extend(i, completion(ri, L.time, v.time[hi], i), L.energy + v.energy[hi], L.rc, pm.data(),
             id);
    }
  }
  out.exact = !stopped;
  out.labels = static_cast<std::int64_t>(labels.size());
  out.best = best;
  if (stopped && !heuristic) {
    // every route not found extends a label still queued (or one dominated by it): the best
    // of those labels' completion bounds, with the best found, bounds them all
    for (; !queue.empty(); queue.pop()) {
      const Label& L = labels[sz(queue.top().second)];
      if (L.dead) continue;
      const std::int64_t b =
          L.rc + cb.at(d.budget - L.energy, static_cast<i128>(v.deadline) - L.time);
      out.best = std::max(out.best, b);
    }
    // (the first legs not tried yet: bounded from the start)
    if (first_legs_cut) {
      out.best = std::max(out.best, cb.at(d.budget, static_cast<i128>(v.deadline) - v.start));
    }
  }
  std::sort(top.begin(), top.end(), std::greater<>());
  std::vector<std::vector<int>> sets;
  for (const auto& [rc, l] : top) {
    std::vector<int> route;
    for (int x = l; x >= 0; x = labels[sz(x)].parent) route.push_back(labels[sz(x)].node);
    std::reverse(route.begin(), route.end());
    std::vector<int> set = route;
    std::sort(set.begin(), set.end());
    if (std::find(sets.begin(), sets.end(), set) != sets.end()) continue;
    sets.push_back(std::move(set));
    out.routes.push_back(std::move(route));
  }
  return out;
}

// one route of the master
struct Column {
  int vehicle = 0;
  std::vector<int> route;   // in the order served (may revisit a node: an ng-route)
  std::int64_t profit = 0;  // sum over its visits
  bool elementary = true;
};

class Master : public lp_plugin::PackingMaster {
 public:
  // rows: one per task, then one per robot (each row's sum at most 1)
  Master(int nodes, int vehicles)
      : PackingMaster(nodes + vehicles), n_(nodes) {}
  void add(const Column& c) {
    rows_.clear();
    coef_.clear();
    std::vector<int> sorted = c.route;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t t = 0; t < sorted.size();) {
      std::size_t u = t;
      while (u < sorted.size() && sorted[u] == sorted[t]) ++u;
      rows_.push_back(sorted[t]);
      coef_.push_back(static_cast<double>(u - t));
      t = u;
    }
    rows_.push_back(n_ + c.vehicle);
    coef_.push_back(1.0);
    add_column(rows_, &coef_, static_cast<double>(c.profit));
  }

 private:
  int n_;
  std::vector<int> rows_;
  std::vector<double> coef_;
};

// completion times of a route of vehicle k (route_is_feasible holds)
std::vector<std::int64_t> completions(const RouteInstance& ri, int k,
                                      const std::vector<int>& route) {
  const RouteVehicle& v = ri.vehicles[sz(k)];
  std::vector<std::int64_t> out;
  std::int64_t t = v.start;
  int prev = -1;
  for (int i : route) {
    const std::int64_t leg =
        prev < 0 ? v.first_time[sz(i)] : v.time[sz(prev) * sz(ri.nodes()) + sz(i)];
    t = static_cast<std::int64_t>(completion(ri, t, leg, i));
    out.push_back(t);
    prev = i;
  }
  return out;
}

double route_energy(const RouteInstance& ri, int k, const std::vector<int>& route) {
  const RouteVehicle& v = ri.vehicles[sz(k)];
  double e = 0.0;
  int prev = -1;
  for (int i : route) {
    e += prev < 0 ? v.first_energy[sz(i)] : v.energy[sz(prev) * sz(ri.nodes()) + sz(i)];
    prev = i;
  }
  return e;
}

// candidate columns per vehicle in the plan's search: those of the largest master values and
// profits (the search's bound scans them at every node)
constexpr std::size_t kPackCandidates = 150;

// the best disjoint choice of feasible elementary columns, one per vehicle at most, then the
// nodes left out inserted where they fit
std::vector<std::vector<int>> pack(const RouteInstance& ri, const std::vector<Column>& cols,
                                   const std::vector<double>& x, std::int64_t node_limit) {
  const int n = ri.nodes();
  const int m = static_cast<int>(ri.vehicles.size());
  const int words = (n + 63) / 64;
  struct Cand {
    int col;
    double x;
    std::int64_t profit;
  };
  std::vector<std::vector<Cand>> cand(sz(m));
  std::vector<std::vector<std::uint64_t>> bits(cols.size());
  for (std::size_t c = 0; c < cols.size(); ++c) {
    if (!cols[c].elementary) continue;
    bits[c].assign(sz(words), 0);
    for (int i : cols[c].route) bits[c][sz(i / 64)] |= std::uint64_t{1} << (i % 64);
    for (int k = 0; k < m; ++k) {
      if (route_is_feasible(ri, k, cols[c].route)) {
        const double xv = cols[c].vehicle == k && c < x.size() ? x[c] : 0.0;
        cand[sz(k)].push_back(Cand{static_cast<int>(c), xv, cols[c].profit});
      }
    }
  }
  for (auto& list : cand) {
    std::sort(list.begin(), list.end(), [](const Cand& a, const Cand& b) {
      if (a.x != b.x) return a.x > b.x;
      if (a.profit != b.profit) return a.profit > b.profit;
      return a.col < b.col;
    });
    // one column per node set, and the search's bounds stay cheap with few candidates
    std::vector<Cand> distinct;
    for (const Cand& c : list) {
      if (distinct.size() >= kPackCandidates) break;
      bool seen = false;
      for (const Cand& o : distinct) seen = seen || bits[sz(o.col)] == bits[sz(c.col)];
      if (!seen) distinct.push_back(c);
    }
    list = std::move(distinct);
  }
  std::vector<std::uint64_t> used(sz(words), 0);
  auto disjoint = [&](int c) {
    for (int w = 0; w < words; ++w) {
      if (bits[sz(c)][sz(w)] & used[sz(w)]) return false;
    }
    return true;
  };
  std::vector<int> pick(sz(m), -1), best_pick(sz(m), -1);
  std::int64_t best_value = -1, nodes = 0;
  auto dfs = [&](auto&& self, int k, std::int64_t value) -> void {
    if (++nodes > node_limit) return;
    std::int64_t rest = 0;
    for (int e = k; e < m; ++e) {
      std::int64_t top = 0;
      for (const Cand& c : cand[sz(e)]) {
        if (c.profit > top && disjoint(c.col)) top = c.profit;
      }
      rest += top;
    }
    if (value + rest <= best_value) return;
    if (k == m) {
      best_value = value;
      best_pick = pick;
      return;
    }
    for (const Cand& c : cand[sz(k)]) {
      if (!disjoint(c.col)) continue;
      for (int w = 0; w < words; ++w) used[sz(w)] |= bits[sz(c.col)][sz(w)];
      pick[sz(k)] = c.col;
      self(self, k + 1, value + c.profit);
      pick[sz(k)] = -1;
      for (int w = 0; w < words; ++w) used[sz(w)] &= ~bits[sz(c.col)][sz(w)];
      if (nodes > node_limit) return;
    }
    self(self, k + 1, value);
  };
  dfs(dfs, 0, 0);
  std::vector<std::vector<int>> routes(sz(m));
  std::vector<char> served(sz(n), 0);
  for (int k = 0; k < m; ++k) {
    if (best_pick[sz(k)] < 0) continue;
    routes[sz(k)] = cols[sz(best_pick[sz(k)])].route;
    for (int i : routes[sz(k)]) served[sz(i)] = 1;
  }
  // cheapest insertion of the nodes left out: each step inserts the (node, vehicle, position)
  // of least added energy per unit of profit among every feasible one, until none is left
  std::vector<int> left;
  for (int i = 0; i < n; ++i) {
    if (!served[sz(i)] && ri.profits[sz(i)] > 0) left.push_back(i);
  }
  std::vector<double> energy(sz(m));
  for (int k = 0; k < m; ++k) energy[sz(k)] = route_energy(ri, k, routes[sz(k)]);
  std::vector<int> trial;
  while (!left.empty()) {
    int best_k = -1;
    std::size_t best_pos = 0, best_t = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < left.size(); ++t) {
      const int i = left[t];
      for (int k = 0; k < m; ++k) {
        const RouteVehicle& v = ri.vehicles[sz(k)];
        if (!v.allowed.empty() && !v.allowed[sz(i)]) continue;
        for (std::size_t p = 0; p <= routes[sz(k)].size(); ++p) {
          trial = routes[sz(k)];
          trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(p), i);
          if (!route_is_feasible(ri, k, trial)) continue;
          const double cost =
              (route_energy(ri, k, trial) - energy[sz(k)]) / static_cast<double>(ri.profits[sz(i)]);
          if (cost < best_cost) {
            best_cost = cost;
            best_k = k;
            best_pos = p;
            best_t = t;
          }
        }
      }
    }
    if (best_k < 0) break;
    std::vector<int>& r = routes[sz(best_k)];
    r.insert(r.begin() + static_cast<std::ptrdiff_t>(best_pos), left[best_t]);
    energy[sz(best_k)] = route_energy(ri, best_k, r);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(best_t));
  }
  return routes;
}

}  // namespace

void RouteCgOptions::validate() const {
  const std::string where = "route column generation options: ";
  if (max_rounds < 0)
    throw Error(where + "max_rounds must be >= 0, got " + std::to_string(max_rounds));
  if (label_limit < 1) {
    throw Error(where + "label_limit must be >= 1, got " + std::to_string(label_limit));
  }
  if (!(time_limit_seconds >= 0.0) || !std::isfinite(time_limit_seconds)) {
    throw Error(where + "time_limit_seconds must be a finite number >= 0");
  }
  if (ng_size < 1) throw Error(where + "ng_size must be >= 1, got " + std::to_string(ng_size));
  if (columns_per_pricing < 1) {
    throw Error(where + "columns_per_pricing must be >= 1, got " +
                std::to_string(columns_per_pricing));
  }
  if (pack_node_limit < 1) {
    throw Error(where + "pack_node_limit must be >= 1, got " + std::to_string(pack_node_limit));
  }
}

const char* to_string(RouteCgStatus s) {
  switch (s) {
    case RouteCgStatus::Proven:
      return "proven";
    case RouteCgStatus::Converged:
      return "converged";
    case RouteCgStatus::Limit:
      return "limit";
  }
  return "limit";
}

RouteCgResult route_cg_bound(const RouteInstance& ri, const RouteCgOptions& opt) {
  validate_shape(ri);
  opt.validate();
  const Clock::time_point t0 = Clock::now();
  const int n = ri.nodes();
  const int m = static_cast<int>(ri.vehicles.size());
  const int words = std::max(1, (n + 63) / 64);
  RouteCgResult r;
  r.routes.resize(sz(m));
  r.completion.resize(sz(m));
  r.scale = choose_scale(ri);
  const std::int64_t S = r.scale;
  std::vector<VehicleData> data;
  for (int k = 0; k < m; ++k) data.push_back(prepare(ri, k, opt.ng_size, words));

  std::vector<Column> cols;
  Master master(n, m);
  std::vector<std::int64_t> lam(sz(n), 0), rp(sz(n));
  std::vector<double> pi(sz(n), 0.0), mu(sz(m), 0.0);
  i128 best_L = -1;
  bool converged = false, limit = false, bound_lowered = false;
  // one pricing round at multipliers lam: the lagrangian value, and the routes of positive
  // reduced profit at the duals (pi, mu) added to the master; returns how many were added
  auto round = [&]() {
    for (int i = 0; i < n; ++i) rp[sz(i)] = S * ri.profits[sz(i)] - lam[sz(i)];
    i128 L = 0;
    for (std::int64_t l : lam) L += l;
    int added = 0;
    std::vector<PricingResult> priced(sz(m));
    auto price_all = [&](bool heuristic) {
      for (int k = 0; k < m; ++k) {
        const VehicleData& d = data[sz(k)];
        if (d.twin >= 0) continue;
        priced[sz(k)] = price(ri, k, d, rp, words, opt, t0, heuristic);
        r.labels += priced[sz(k)].labels;
        if (!heuristic && !priced[sz(k)].exact) r.label_limit_hit = limit = true;
      }
    };
    // the heuristic pricing first; the exact one (and with it a bound) only once that finds
    // no route of positive reduced profit at the duals, and always in round 0
    bool exact = true;
    if (r.rounds > 0) {
      price_all(true);
      for (int k = 0; k < m && exact; ++k) {
        const PricingResult& p = priced[sz(data[sz(k)].twin < 0 ? k : data[sz(k)].twin)];
        for (const std::vector<int>& route : p.routes) {
          double rc = -mu[sz(k)];
          for (int i : route) rc += static_cast<double>(ri.profits[sz(i)]) - pi[sz(i)];
          if (rc > 1e-9 * std::max(1.0, static_cast<double>(route.size()))) exact = false;
        }
      }
    }
    if (exact) price_all(false);
    for (int k = 0; k < m; ++k) {
      const VehicleData& d = data[sz(k)];
      const PricingResult& p = priced[sz(d.twin < 0 ? k : d.twin)];
      L += p.best;
      for (const std::vector<int>& route : p.routes) {
        Column c;
        c.vehicle = k;
        c.route = route;
        double rc = -mu[sz(k)];
        std::vector<int> sorted = route;
        std::sort(sorted.begin(), sorted.end());
        c.elementary = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
        for (int i : route) {
          c.profit += ri.profits[sz(i)];
          rc += static_cast<double>(ri.profits[sz(i)]) - pi[sz(i)];
        }
        if (rc > 1e-9 * std::max(1.0, static_cast<double>(c.profit))) {
          master.add(c);
          cols.push_back(std::move(c));
          ++added;
        }
      }
    }
    if (exact && (best_L < 0 || L < best_L)) {
      best_L = L;
      bound_lowered = true;
    }
    return added;
  };
  auto out_of_time = [&]() {
    return opt.time_limit_seconds > 0 && internal::seconds_since(t0) >= opt.time_limit_seconds;
  };
  // (and never above the profit of the nodes some vehicle may serve)
  std::int64_t eligible = 0;
  for (int i = 0; i < n; ++i) {
    bool some = false;
    for (int k = 0; k < m && !some; ++k) {
      some = std::binary_search(data[sz(k)].nodes.begin(), data[sz(k)].nodes.end(), i);
    }
    if (some) eligible += ri.profits[sz(i)];
  }
  auto bound_now = [&]() { return std::min(eligible, static_cast<std::int64_t>(best_L / S)); };
  // the best plan so far and its value; packed again whenever an exact round lowered the bound
  std::vector<std::vector<int>> plan(sz(m));
  std::int64_t plan_value = -1;
  auto repack = [&]() {
    std::vector<double> x(cols.size(), 0.0);
    if (r.rounds > 0) {
      for (std::size_t c = 0; c < cols.size(); ++c) x[c] = master.x(static_cast<int>(c));
    }
    std::vector<std::vector<int>> routes = pack(ri, cols, x, opt.pack_node_limit);
    std::int64_t value = 0;
    for (const std::vector<int>& route : routes) {
      for (int i : route) value += ri.profits[sz(i)];
    }
    if (value > plan_value) {
      plan_value = value;
      plan = std::move(routes);
    }
  };
  // round 0: multipliers 0, every vehicle's best route on its own
  if (round() == 0) converged = !limit;
  while (!converged) {
    if (r.rounds >= opt.max_rounds || out_of_time()) break;
    ++r.rounds;
    if (!master.solve()) break;
    r.lp_value = master.value();
    master.read_duals(S, pi, lam, mu);
    limit = false;
    bound_lowered = false;
    if (round() == 0) {
      // no route priced out: the LP is optimal, unless a pricing stopped at its limit (then the
      // same duals would come again)
      converged = !limit;
      break;
    }
    // the restricted master's value is at most the lagrangian's: once the integer bound is its
    // floor, no round can lower it
    if (static_cast<double>(best_L / S) <= std::floor(r.lp_value + 1e-9)) {
      converged = true;
      break;
    }
    // a plan worth the bound ends the search (proven)
    if (bound_lowered) {
      repack();
      if (plan_value >= bound_now()) break;
    }
  }
  r.bound = bound_now();
  r.columns = static_cast<std::int64_t>(cols.size());
  if (plan_value < r.bound) repack();
  r.routes = plan;
  r.plan_value = plan_value;
  for (int k = 0; k < m; ++k) r.completion[sz(k)] = completions(ri, k, r.routes[sz(k)]);
  if (r.plan_value >= r.bound) {
    r.status = RouteCgStatus::Proven;
  } else if (converged) {
    r.status = RouteCgStatus::Converged;
  } else {
    r.status = RouteCgStatus::Limit;
  }
  r.seconds = internal::seconds_since(t0);
  return r;
}

}  // namespace dta::solvers
