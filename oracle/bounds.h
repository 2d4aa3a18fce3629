// Valid upper bounds on what any allocator, online or offline, completes in a scenario
// (docs/model.md#upper-bounds), in the profit units of oracle/models.h (tasks, or 60/p per task).
//
// - eligible: the profit of the tasks some robot is suitable for (nothing else can be done).
// - matching: a b-matching relaxation of the bound model. Robot j can complete at most k_j
//   tasks, k_j the most bound-model items allowed to j whose smallest weights fit its capacity;
//   the best set of (task, robot) pairs with each task once and robot j at most k_j times is
//   then a bound. Counted tasks: CSparse's maximum transversal on tasks x robot copies;
//   priority profits: a maximum-weight assignment (solvers/assignment.h) on the same graph.
//   Note that a plain matching (one task per robot) bounds only one moment (docs/model.md#assignment-model), never
//   a whole run; the copies are what makes it a bound on the run.
// - mkp: the bound model MKP (nearest-predecessor weights, rounded weights down and capacity
//   up) solved by solvers::solve_mkp; its proven upper bound (the optimum when Optimal).
// - lp: the LP relaxation of the same MKP through Ipopt, certified by weak duality
//   (solvers/lp_bound.h), rounded down (profits are integers). lp >= mkp optimum.
// - route: the relaxed offline optimum over routes (route_bound, oracle/oracles.h) when the
//   scenario is small.
// Chain on every scenario: lp >= mkp optimum >= route >= any allocator; matching >= mkp optimum.
//
//   dta::BoundOptions o;
//   dta::BoundReport b = dta::compute_bounds(scenario, utility, o);
//   double gap = b.best() > 0 ? (b.best() - achieved) / double(b.best()) : 0.0;
#pragma once

#include <cstdint>
#include <optional>

#include "model/scenario.h"
#include "model/utility.h"
#include "oracle/models.h"
#include "oracle/oracles.h"
#include "solvers/lp_bound.h"
#include "solvers/mkp.h"

namespace dta {

struct BoundOptions {
  OracleOptions oracle;             // profits, resolution, endurance, horizon, route limits
  solvers::MkpOptions mkp = {.node_limit = 2'000};  // bound-model MKP: solver limits (nodes, seconds)
  bool lp = true;                   // compute the Ipopt LP bound
  bool matching = true;             // compute the matching bound
  bool route = true;                // compute the route optimum when the scenario is small enough
  void validate() const;            // throws dta::Error naming the bad field
};

struct BoundReport {
  std::int64_t eligible = 0;              // profit of the tasks some robot suits
  std::optional<std::int64_t> matching;   // b-matching bound
  std::int64_t mkp = 0;                   // bound-model MKP: proven upper bound
  std::int64_t mkp_value = 0;             // bound-model MKP: best solution found (== mkp if proven)
  bool mkp_proven = false;                // the MKP solver finished (mkp is its optimum)
  std::int64_t mkp_nodes = 0;
  std::optional<double> lp;               // Ipopt LP bound (certified, real)
  std::optional<std::int64_t> route;      // offline optimum (small scenarios)
  // the smallest of the valid bounds above (lp rounded down)
  std::int64_t best() const;
  // the name of the bound that gives best(): "route", "mkp", "matching", "lp", "eligible"
  const char* best_name() const;
};

BoundReport compute_bounds(const Scenario& scenario, const UtilityFunction& utility, const BoundOptions& options);

// the matching bound alone (see the file comment)
std::int64_t matching_bound(const solvers::MkpInstance& bound_model);

}  // namespace dta
