// An upper bound of the relaxed route model (the team orienteering problem of route_dp.h:
// release times, deadlines, energy budgets) by column generation, at any size, and the best
// plan made of the routes it generated; docs/model.md#route-bound-by-column-generation.
//
// Master (an LP over routes, solved by Clp's primal simplex, warm started):
//   max sum_r p(r) x_r  s.t.  sum of x over the routes serving node i <= 1   (every node),
//                             sum of x over the routes of vehicle k  <= 1   (every vehicle),
//                             x >= 0.
// Pricing, per vehicle: the route of largest reduced profit sum_{i in r} (p_i - pi_i), pi the
// node duals, by a labelling algorithm (one label per partial route: last node, completion
// time, energy, reduced profit, and an ng-memory of nodes it may not visit again). A label
// dominates another at the same node with no later time, no more energy, no smaller reduced
// profit and a memory that is a subset of the other's. With ng-neighbourhoods of `ng_size`
// nearest nodes the routes priced may revisit a node outside the neighbourhood: a relaxation,
// so the priced maximum is at least the best elementary route's and the bound stays valid
// (ng_size >= the node count: elementary pricing).
//
// The bound: for any multipliers lambda >= 0,
//   L(lambda) = sum_i lambda_i + sum_k max(0, max over routes r of k of sum_{i in r} (p_i -
//   lambda_i))
// is at least the model optimum. Every round evaluates it exactly in integers, lambda the node
// duals rounded to multiples of 1 / scale, so floating point only chooses the multipliers;
// a vehicle whose labelling stops at the label limit contributes a completion bound instead
// (the best reduced profits that fit its energy and time). A round, label or time limit thus
// still returns a valid bound: the smallest L of the rounds.
//
// Plan: the generated routes that are elementary and feasible (route_is_feasible), at most one
// per vehicle, no node twice, by a depth-first search over the vehicles; then every node left
// out is inserted where it fits (cheapest energy first). bound - plan_value certifies how far
// the plan can be from the optimum.
//
// Usage:
//   dta::solvers::RouteInstance ri = ...;              // as for solve_routes (any size)
//   dta::solvers::RouteCgResult r = dta::solvers::route_cg_bound(ri, {});
//   // r.bound >= the optimum >= r.plan_value; r.routes[k] vehicle k's route of the plan
//
// References: G. B. Dantzig, P. Wolfe, "Decomposition principle for linear programs",
// Operations Research 8 (1960) 101-111; S. Boussier, D. Feillet, M. Gendreau, "An exact
// algorithm for team orienteering problems", 4OR 5 (2007) 211-230; R. Baldacci, A. Mingozzi,
// R. Roberti, "New route relaxation and pricing strategies for the vehicle routing problem",
// Operations Research 59 (2011) 1269-1283 (ng-routes).
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/route_dp.h"

namespace dta::solvers {

struct RouteCgOptions {
  int max_rounds = 200;                   // master solves at most (0: the bound of lambda = 0 only)
  std::int64_t label_limit = 100'000;     // labels per vehicle and exact pricing, >= 1
  double time_limit_seconds = 0.0;        // wall time (0: none); results then depend on the machine
  int ng_size = 4;                        // ng-neighbourhood size, >= 1 (>= nodes: elementary)
  int columns_per_pricing = 5;            // positive routes a vehicle's pricing adds at most, >= 1
  std::int64_t pack_node_limit = 20'000;  // nodes of the plan's search over the columns, >= 1
  void validate() const;                  // throws dta::Error naming the bad field
};

enum class RouteCgStatus {
  Proven,  // bound == plan_value: the plan is optimal
  // no round can lower the bound: no route priced out (the LP value is the master's optimum
  // over all routes), or the bound is already the floor of the restricted master's value
  Converged,
  Limit,  // a round, label or time limit stopped it; the bound is valid, only looser
};

// "proven", "converged" or "limit"
const char* to_string(RouteCgStatus status);

struct RouteCgResult {
  RouteCgStatus status = RouteCgStatus::Converged;
  std::int64_t bound = 0;                // >= the optimum of the relaxed route model
  double lp_value = 0.0;                 // master LP value of the last round (0 before any)
  std::int64_t plan_value = 0;           // profit of the plan below (<= the optimum)
  std::vector<std::vector<int>> routes;  // per vehicle: the plan's nodes in order
  std::vector<std::vector<std::int64_t>> completion;  // per vehicle: each node's completion
  int rounds = 0;                                     // master solves
  std::int64_t columns = 0;                           // routes in the master
  std::int64_t labels = 0;       // labels created over all pricings (work measure)
  bool label_limit_hit = false;  // some pricing stopped at the label limit
  std::int64_t scale = 1;        // multipliers in units of 1 / scale of a profit
  double seconds = 0.0;          // wall time
};

// Throws dta::Error on a malformed instance (validate_shape of route_dp.h) or bad options.
RouteCgResult route_cg_bound(const RouteInstance& instance, const RouteCgOptions& options = {});

}  // namespace dta::solvers
