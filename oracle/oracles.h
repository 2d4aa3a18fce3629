// The oracles of docs/model.md#oracles: plans for the KS robot, made from the whole scenario in advance.
//
// - firstfit: the study's greedy rounds over star weights (oracle/firstfit.h).
// - exact: the star model (oracle/models.h) solved to optimality by solvers::solve_gap (the
//   MKP solver first when every robot starts at one point), started from firstfit's plan when
//   it fits the rounded model; with every robot at one point (the MKP form) the solver's tasks
//   are dealt again by firstfit's rounds when they all fit that way (the same optimum; the MKP
//   solver packs the first robots, the rounds spread the tasks over the robots);
//   status Optimal is the proof (the branch and bound closed every node); on a node limit (OracleOptions::exact) the status is Feasible, the plan the best
//   found (never worse than firstfit's) and upper_bound the solver's bound of the open nodes.
// - route: the true offline optimum of small instances (solvers/route_dp.h): robot j enters
//   at cycle e_j = ceil(enter time) at its entry point and moves v per cycle; with the cycle
//   order of docs/model.md#one-cycle a task appearing at cycle a can be completed at cycle a + 1 at the
//   earliest, a first task at distance d at e_j + max(1, ceil(d / v)), a task at distance d
//   after the previous one's completion at c at c + max(1, ceil(d / v)); every completion at
//   cycle <= max_cycles - 1 and before the robot fails; the distance travelled at most its
//   endurance; only suitable robots. Waiting is free (a robot may wait at a task's point for
//   it to appear). This relaxed optimum (route_bound) is an upper bound on what any allocator
//   completes in the simulator. The route oracle's plan solves the same DP under what the KS
//   robot does with a list (RouteSemantics::KsExecutable): it takes its tasks in the order
//   they appeared and sets off for one only once it has appeared (completion at
//   max(c_prev, a) + max(1, ceil(d / v)), a the appear cycle), so the KS robot realises the
//   plan's value, and no list does better under KS. Limit: RouteLimits (default 14 tasks and
//   3 robots); beyond it the route oracle is an error.
//
//   dta::OracleOptions o;  o.model.endurance = 1500.0;
//   dta::OracleResult r = dta::make_oracle_plan(dta::OracleKind::Exact, scenario, utility, o);
//   // r.plan for run_with_plan; r.objective; r.status == Optimal proves it
//
// References: docs/model.md#models-oracles-and-bounds; solvers/gap.h, solvers/mkp.h, solvers/route_dp.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "model/scenario.h"
#include "model/utility.h"
#include "oracle/models.h"
#include "oracle/plan.h"
#include "solvers/gap.h"
#include "solvers/route_dp.h"

namespace dta {

// the oracle that plans for KS (docs/model.md#oracles); names in sim/names.cc (oracle_kinds)
enum class OracleKind {
  FirstFit,  // firstfit: the study's greedy rounds over star weights
  Exact,     // exact: the star model solved to optimality
  Route,     // route: the offline optimum over routes (small instances)
};

struct RouteLimits {
  int max_tasks = 14;   // the route oracle refuses scenarios with more tasks (<= 16)
  int max_robots = 3;   // ... or more robots (<= 8)
  void validate() const;  // throws dta::Error naming the bad field
};

struct OracleOptions {
  ModelOptions model;            // profits, rounding resolution, endurance
  // exact: solver limits (node limits, not time limits, keep results deterministic); the MKP
  // solver's nodes (central starts: uniform weights) cost ~1000 times the GAP search's (100
  // tasks: ~2 ms against ~2 us)
  solvers::GapOptions exact = {.node_limit = 500'000, .mkp = {.node_limit = 200}};
  RouteLimits route;             // route: the size limit
  int max_cycles = 10000;        // route: the horizon (cycles 0 .. max_cycles - 1), >= 1
  double default_speed = 1.0;    // route: speed of robots whose scenario gives none, > 0
  void validate() const;         // throws dta::Error naming the bad field
};

struct OracleResult {
  Plan plan;                                 // one list per robot, tasks in the order to do them
  std::int64_t objective = 0;                // the plan's profit (task_profit per task)
  std::optional<std::int64_t> upper_bound;   // proven bound on the model optimum (exact, route)
  solvers::SolveStatus status = solvers::SolveStatus::Feasible;  // Optimal: proven optimal
  std::int64_t nodes = 0;                    // search effort (B&B nodes, route labels)
  double seconds = 0.0;                      // wall time
  bool solved_as_mkp = false;                // exact: the star weights did not depend on the robot
};

// the plan of `kind`; throws dta::Error on bad options or (route) a scenario beyond the limit
OracleResult make_oracle_plan(OracleKind kind, const Scenario& scenario, const UtilityFunction& utility,
                              const OracleOptions& options);

OracleResult oracle_firstfit(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options);
OracleResult oracle_exact(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options);
OracleResult oracle_route(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options);

// true if the route oracle takes the scenario under `limits`
bool route_oracle_applies(const Scenario& scenario, const RouteLimits& limits);

enum class RouteSemantics {
  Relaxed,       // free order, robots may wait at a task's point for it to appear: a bound
  KsExecutable,  // tasks in the order they appeared, leaving only once one has appeared: KS plans
};

// the route model of the scenario (see the file comment), of any size; for tests, `dta gap` and
// the column generation bound (solvers/route_cg.h)
solvers::RouteInstance route_model(const Scenario& scenario, const UtilityFunction& utility,
                                   const OracleOptions& options, RouteSemantics semantics);

// the relaxed offline optimum (an upper bound on every allocator); throws beyond the limit
std::int64_t route_bound(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options);

}  // namespace dta
