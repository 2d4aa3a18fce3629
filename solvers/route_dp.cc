#include "solvers/route_dp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "model/error.h"

namespace dta::solvers {

namespace {

// one Pareto label of a (set, last node) state
struct Label {
  std::int64_t time;  // completion time of the last node
  double energy;      // energy spent so far
  int node;           // the last node
  int parent;         // label it extends, -1 for the first leg
};

bool allows(const RouteVehicle& v, int i) { return v.allowed.empty() || v.allowed[static_cast<std::size_t>(i)]; }

// node i may follow node h in a route
bool ordered(const RouteInstance& ri, int h, int i) {
  return ri.order.empty() || ri.order[static_cast<std::size_t>(h)] < ri.order[static_cast<std::size_t>(i)];
}

// completion time of node i reached by a leg of `leg` from a point free at time `free`
std::int64_t completion(const RouteInstance& ri, std::int64_t free, std::int64_t leg, int i) {
  const std::int64_t r = ri.release[static_cast<std::size_t>(i)];
  return ri.wait_then_travel ? std::max(free, r) + leg : std::max(free + leg, r);
}

// every set of nodes the vehicle can serve, and one witnessing label per feasible set
struct VehicleSets {
  std::vector<char> feasible;  // per mask
  std::vector<int> witness;    // per mask: a label whose route serves exactly the mask, -1 for none
  std::vector<Label> labels;
};

VehicleSets vehicle_sets(const RouteInstance& ri, const RouteVehicle& v) {
  const int n = ri.nodes();
  const std::size_t full = std::size_t{1} << n;
  VehicleSets out;
  out.feasible.assign(full, 0);
  out.witness.assign(full, -1);
  out.feasible[0] = 1;
  // state (mask, last) -> label indices, Pareto-minimal in (time, energy)
  std::vector<std::vector<int>> state(full * static_cast<std::size_t>(n));
  auto insert = [&](std::size_t mask, int node, Label l) {
    std::vector<int>& list = state[mask * static_cast<std::size_t>(n) + static_cast<std::size_t>(node)];
    for (int k : list) {
      const Label& o = out.labels[static_cast<std::size_t>(k)];
      if (o.time <= l.time && o.energy <= l.energy) return;
    }
    std::erase_if(list, [&](int k) {
      const Label& o = out.labels[static_cast<std::size_t>(k)];
      return l.time <= o.time && l.energy <= o.energy;
    });
    list.push_back(static_cast<int>(out.labels.size()));
    out.labels.push_back(l);
    if (!out.feasible[mask]) {
      out.feasible[mask] = 1;
      out.witness[mask] = list.back();
    }
  };
  // first legs
  for (int i = 0; i < n; ++i) {
    if (!allows(v, i)) continue;
    const std::int64_t t = completion(ri, v.start, v.first_time[static_cast<std::size_t>(i)], i);
    const double e = v.first_energy[static_cast<std::size_t>(i)];
    if (t <= v.deadline && e <= v.budget) insert(std::size_t{1} << i, i, Label{t, e, i, -1});
  }
  // extensions, masks in increasing order (every insertion goes to a larger mask)
  for (std::size_t mask = 1; mask < full; ++mask) {
    if (!out.feasible[mask]) continue;
    for (int h = 0; h < n; ++h) {
      if (!((mask >> h) & 1u)) continue;
      const std::vector<int> list = state[mask * static_cast<std::size_t>(n) + static_cast<std::size_t>(h)];
      for (int k : list) {
        const Label l = out.labels[static_cast<std::size_t>(k)];
        for (int i = 0; i < n; ++i) {
          if (((mask >> i) & 1u) || !allows(v, i) || !ordered(ri, h, i)) continue;
          const std::size_t hi = static_cast<std::size_t>(h) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
          const std::int64_t t = completion(ri, l.time, v.time[hi], i);
          const double e = l.energy + v.energy[hi];
          if (t <= v.deadline && e <= v.budget) insert(mask | (std::size_t{1} << i), i, Label{t, e, i, k});
        }
      }
    }
    // the lists of this mask are not needed any more
    for (int h = 0; h < n; ++h) {
      std::vector<int>().swap(state[mask * static_cast<std::size_t>(n) + static_cast<std::size_t>(h)]);
    }
  }
  return out;
}

}  // namespace

void validate(const RouteInstance& ri) {
  const int n = ri.nodes();
  if (n > kRouteMaxNodes) {
    throw Error("route instance: " + std::to_string(n) + " nodes, the exact DP takes at most " +
                std::to_string(kRouteMaxNodes));
  }
  if (static_cast<int>(ri.vehicles.size()) > kRouteMaxVehicles) {
    throw Error("route instance: " + std::to_string(ri.vehicles.size()) + " vehicles, the exact DP takes at most " +
                std::to_string(kRouteMaxVehicles));
  }
  validate_shape(ri);
}

void validate_shape(const RouteInstance& ri) {
  const int n = ri.nodes();
  if (ri.release.size() != ri.profits.size()) throw Error("route instance: release and profits differ in size");
  if (!ri.order.empty() && ri.order.size() != ri.profits.size()) throw Error("route instance: order needs one rank per node");
  for (int i = 0; i < n; ++i) {
    if (ri.profits[static_cast<std::size_t>(i)] < 0) throw Error("route instance: profit of node " + std::to_string(i) + " is negative");
  }
  const std::size_t nn = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  for (std::size_t k = 0; k < ri.vehicles.size(); ++k) {
    const RouteVehicle& v = ri.vehicles[k];
    const std::string where = "route instance: vehicle " + std::to_string(k) + ": ";
    if (v.first_time.size() != static_cast<std::size_t>(n) || v.first_energy.size() != static_cast<std::size_t>(n)) {
      throw Error(where + "first_time and first_energy need one entry per node");
    }
    if (v.time.size() != nn || v.energy.size() != nn) throw Error(where + "time and energy need n x n entries");
    if (!v.allowed.empty() && v.allowed.size() != static_cast<std::size_t>(n)) throw Error(where + "allowed needs one entry per node");
    if (!(v.budget >= 0.0) || !std::isfinite(v.budget)) throw Error(where + "budget must be a finite number >= 0");
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      if (v.first_time[i] < 0 || !(v.first_energy[i] >= 0.0)) throw Error(where + "negative or NaN first leg to node " + std::to_string(i));
    }
    for (std::size_t i = 0; i < nn; ++i) {
      if (v.time[i] < 0 || !(v.energy[i] >= 0.0)) throw Error(where + "negative or NaN leg " + std::to_string(i / static_cast<std::size_t>(n)) + " -> " + std::to_string(i % static_cast<std::size_t>(n)));
    }
  }
}

RouteResult solve_routes(const RouteInstance& ri) {
  validate(ri);
  const auto t0 = std::chrono::steady_clock::now();
  const int n = ri.nodes();
  const int m = static_cast<int>(ri.vehicles.size());
  const std::size_t full = std::size_t{1} << n;
  RouteResult r;
  r.routes.resize(static_cast<std::size_t>(m));
  r.completion.resize(static_cast<std::size_t>(m));

  std::vector<std::int64_t> profit(full, 0);
  for (std::size_t mask = 1; mask < full; ++mask) {
    const int low = __builtin_ctzll(static_cast<unsigned long long>(mask));
    profit[mask] = profit[mask & (mask - 1)] + ri.profits[static_cast<std::size_t>(low)];
  }

  // H_k(U): the best profit of vehicles 0..k-1 using nodes within U; choice[k][U] the set of k-1
  std::vector<VehicleSets> sets;
  sets.reserve(static_cast<std::size_t>(m));
  std::vector<std::int64_t> h(full, 0), next(full, 0);
  std::vector<std::vector<std::uint32_t>> choice(static_cast<std::size_t>(m), std::vector<std::uint32_t>(full, 0));
  for (int k = 0; k < m; ++k) {
    sets.push_back(vehicle_sets(ri, ri.vehicles[static_cast<std::size_t>(k)]));
    r.labels += static_cast<std::int64_t>(sets.back().labels.size());
    const std::vector<char>& feasible = sets.back().feasible;
    for (std::size_t u = 0; u < full; ++u) {
      std::int64_t best = h[u];
      std::uint32_t pick = 0;
      for (std::size_t t = u; t != 0; t = (t - 1) & u) {
        if (!feasible[t]) continue;
        const std::int64_t v = h[u & ~t] + profit[t];
        if (v > best) {
          best = v;
          pick = static_cast<std::uint32_t>(t);
        }
      }
      next[u] = best;
      choice[static_cast<std::size_t>(k)][u] = pick;
    }
    h.swap(next);
  }
  r.value = h[full - 1];

  // the routes: each vehicle's chosen set, from its witness label back to the first leg
  std::size_t u = full - 1;
  for (int k = m - 1; k >= 0; --k) {
    const std::size_t t = choice[static_cast<std::size_t>(k)][u];
    u &= ~t;
    if (t == 0) continue;
    const VehicleSets& vs = sets[static_cast<std::size_t>(k)];
    std::vector<int>& route = r.routes[static_cast<std::size_t>(k)];
    std::vector<std::int64_t>& times = r.completion[static_cast<std::size_t>(k)];
    for (int l = vs.witness[t]; l >= 0; l = vs.labels[static_cast<std::size_t>(l)].parent) {
      route.push_back(vs.labels[static_cast<std::size_t>(l)].node);
      times.push_back(vs.labels[static_cast<std::size_t>(l)].time);
    }
    std::reverse(route.begin(), route.end());
    std::reverse(times.begin(), times.end());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

bool route_is_feasible(const RouteInstance& ri, int vehicle, const std::vector<int>& route) {
  if (vehicle < 0 || vehicle >= static_cast<int>(ri.vehicles.size())) return false;
  const RouteVehicle& v = ri.vehicles[static_cast<std::size_t>(vehicle)];
  const int n = ri.nodes();
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  std::int64_t t = v.start;
  double e = 0.0;
  int prev = -1;
  for (int i : route) {
    if (i < 0 || i >= n || seen[static_cast<std::size_t>(i)] || !allows(v, i)) return false;
    if (prev >= 0 && !ordered(ri, prev, i)) return false;
    seen[static_cast<std::size_t>(i)] = 1;
    if (prev < 0) {
      t = completion(ri, t, v.first_time[static_cast<std::size_t>(i)], i);
      e += v.first_energy[static_cast<std::size_t>(i)];
    } else {
      const std::size_t hi = static_cast<std::size_t>(prev) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
      t = completion(ri, t, v.time[hi], i);
      e += v.energy[hi];
    }
    if (t > v.deadline || e > v.budget) return false;
    prev = i;
  }
  return true;
}

}  // namespace dta::solvers
