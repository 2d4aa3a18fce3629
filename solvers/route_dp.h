// Team orienteering with release times, deadlines and energy budgets, solved exactly by
// dynamic programming over subsets of the nodes (small instances only).
//
// Problem: n nodes with profits p_i >= 0 and release times r_i; m vehicles. Vehicle k may
// serve only the nodes it allows; it starts at time s_k, serving node i first completes at
//   t = max(s_k + T0_k[i], r_i)
// and serving i right after node h completes at t = max(t_h + T_k[h][i], r_i) (or, with
// wait_then_travel, at max(s_k, r_i) + T0_k[i] and max(t_h, r_i) + T_k[h][i]; optionally in a
// fixed order of ranks only). It spends energy
// E0_k[i] on its first leg and E_k[h][i] afterwards, at most its budget B_k in all, and every
// completion is at most its deadline D_k. Each node is served at most once. Maximise the
// profit served. Times are integers (cycles), energies reals; the triangle inequality is not
// assumed.
//
// Method: for each vehicle, a DP over (set of nodes served, last node) keeping the Pareto set
// of (completion time, energy used) — both smaller is better, so dominated labels are dropped;
// then the best disjoint union of one feasible set per vehicle by subset convolution,
//   H_k(U) = max over T subset of U, T feasible for k, of H_{k-1}(U \ T) + p(T).
// Complexity: O(m n^2 2^n L) for the labels (L the Pareto size, small in practice) and
// O(m 3^n) for the convolution; O(m 2^n) memory plus the labels. Limits: n <= 16, m <= 8.
//
// Usage:
//   dta::solvers::RouteInstance ri;  ri.profits = {1, 1}; ri.release = {0, 0};
//   ri.vehicles.push_back(vehicle);   // start, deadline, budget, legs (see RouteVehicle)
//   dta::solvers::RouteResult r = dta::solvers::solve_routes(ri);   // r.value, r.routes[k]
//
// Reference: the Held-Karp subset DP (M. Held, R. M. Karp, "A dynamic programming approach to
// sequencing problems", J. SIAM 10 (1962) 196-210) with resource labels as in I. Dumitrescu,
// N. Boland, "Improved preprocessing, labeling and scaling algorithms for the weight-
// constrained shortest path problem", Networks 42 (2003) 135-153.
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/problems.h"

namespace dta::solvers {

struct RouteVehicle {
  std::int64_t start = 0;                   // s_k: time it is ready
  std::int64_t deadline = 0;                // D_k: the latest completion time
  double budget = 0.0;                      // B_k: energy it may spend, >= 0
  std::vector<bool> allowed;                // per node: it may serve it; empty: all
  std::vector<std::int64_t> first_time;     // T0_k[i] >= 0, per node
  std::vector<double> first_energy;         // E0_k[i] >= 0, per node
  std::vector<std::int64_t> time;           // T_k[h][i] >= 0, row-major n x n
  std::vector<double> energy;               // E_k[h][i] >= 0, row-major n x n
};

struct RouteInstance {
  std::vector<std::int64_t> profits;  // p_i >= 0
  std::vector<std::int64_t> release;  // r_i: the earliest completion time of node i (see below)
  std::vector<RouteVehicle> vehicles;
  // wait_then_travel: a vehicle sets off for node i only once it is released, so the
  // completion is t = max(t_prev, r_i) + T (first leg: max(s_k, r_i) + T0) instead of
  // max(t_prev + T, r_i); r_i is then the release of the order to go, not of the completion
  bool wait_then_travel = false;
  // optional rank per node: every route serves its nodes in increasing rank (empty: any order)
  std::vector<int> order;
  int nodes() const { return static_cast<int>(profits.size()); }
};

struct RouteResult {
  SolveStatus status = SolveStatus::Optimal;  // always Optimal (the DP is exact)
  std::int64_t value = 0;                     // profit served
  std::vector<std::vector<int>> routes;       // per vehicle: its nodes in the order served
  std::vector<std::vector<std::int64_t>> completion;  // per vehicle: completion time of each
  std::int64_t labels = 0;                    // Pareto labels created (work measure)
  double seconds = 0.0;                       // wall time
};

inline constexpr int kRouteMaxNodes = 16;
inline constexpr int kRouteMaxVehicles = 8;

// Throws dta::Error on a malformed instance (sizes, negative values, NaN) or one beyond the
// limits above.
void validate(const RouteInstance& instance);
// The same checks of a well-formed instance without the DP's size limits (for solvers that
// take any size, route_cg.h).
void validate_shape(const RouteInstance& instance);

RouteResult solve_routes(const RouteInstance& instance);

// True if the vehicle may serve `route` in that order (allowed nodes, none twice, within its
// deadline and budget); for tests and callers checking a route.
bool route_is_feasible(const RouteInstance& instance, int vehicle, const std::vector<int>& route);

}  // namespace dta::solvers
