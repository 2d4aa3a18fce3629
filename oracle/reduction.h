// The reduction of docs/model.md#knapsack-view made concrete: a 0-1 multiple knapsack instance becomes a scenario
// whose star model is that instance, so solving the scenario with the `exact` oracle solves
// the MKP (the allocation problem is at least as hard as the MKP).
//
// Construction: every robot (one per knapsack, capability BOMB) enters at time 0 at the base
// (0, 0); item i becomes a BOMB task appearing at time 0 at (w_i, 0), so its star weight is
// exactly w_i for every robot; robot j's capacity is c_j (ModelOptions::capacities; the
// simulator has one endurance for all, so the capacities travel beside the scenario).
// Profits: equal profits map to ProfitKind::Count; profits in {60, 30, 20, 15, 12} map to the
// priorities 1..5 under ProfitKind::Priority (profit 60/p). Instances with assignment
// restrictions or other profits are rejected with dta::Error.
//
//   dta::ReducedScenario r = dta::scenario_from_mkp(mkp);
//   dta::OracleResult o = dta::oracle_exact(r.scenario, utility, r.options);
//   // o.objective == solve_mkp(mkp).value (times the common profit under Count)
#pragma once

#include "model/scenario.h"
#include "oracle/oracles.h"
#include "solvers/gap.h"
#include "solvers/problems.h"

namespace dta {

struct ReducedScenario {
  Scenario scenario;
  OracleOptions options;      // profit kind, resolution 1, the per-robot capacities
  std::int64_t profit_unit = 1;  // Count: the instance's common profit (objective * unit = MKP value)
};

ReducedScenario scenario_from_mkp(const solvers::MkpInstance& instance);

}  // namespace dta
