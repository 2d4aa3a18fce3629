// The bound chain of docs/model.md#upper-bounds on thousands of generated scenarios, against the simulator:
//   LP bound >= bound-model MKP optimum >= route optimum (when computed) >= what any allocator
//   completed (UF, RS, CNP, KS with each oracle), and the exact star plan >= firstfit on the
//   star model. A failure here means a bound that does not bound the simulator: fix the model.
#include <gtest/gtest.h>

#include "model/capability_data.h"
#include "model/generator.h"
#include "oracle/bounds.h"
#include "oracle/oracles.h"
#include "sim/run.h"
#include "tests/sample_scale.h"

namespace dta {
namespace {

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

TEST(GapProperty, BoundChainHoldsOnGeneratedScenarios) {
  const UtilityFunction utility(UtilityParams{}, data());
  const GeneratorFamily families[] = {
      {CapabilityMode::Single, Capability::Bomb, false, Area{}},
      {CapabilityMode::Any, Capability::Bomb, false, Area{}},
      {CapabilityMode::Any, Capability::Bomb, true, Area{}},
      {CapabilityMode::Multi, Capability::Bomb, false, Area{}},
  };
  int scenarios = 0, with_route = 0, with_lp = 0, route_plans = 0, route_realised = 0;
  // 2000 (a quarter under the sanitizers: tests/sample_scale.h); the sizes cycle every 144
  const int cases = testing_support::scaled_cases(2000, 144);
  for (int index = 0; index < cases; ++index) {
    const GeneratorFamily& fam = families[index % 4];
    // up to 12 tasks and 3 robots, so the route optimum is computed on most
    const ScenarioKey key{fam, 1 + (index / 4) % 12, 1 + (index / 48) % 3, index};
    const Scenario s = generate_scenario(key, 11, data());
    BoundOptions bo;
    bo.oracle.model.profit = index % 2 == 0 ? ProfitKind::Count : ProfitKind::Priority;
    // the short horizons make appear times and the horizon bind
    SimOptions sim;
    sim.max_cycles = index % 3 == 0 ? 1500 : 10000;
    sim.endurance = index % 5 == 0 ? 600.0 : 1500.0;
    bo.oracle.model.endurance = sim.endurance;
    bo.oracle.max_cycles = sim.max_cycles;
    bo.lp = index % 8 == 1 || index % 8 == 2;  // Ipopt on a quarter of them (it is the slow part)
    const BoundReport b = compute_bounds(s, utility, bo);
    const std::string where = fam.name() + " tasks " + std::to_string(key.tasks) + " robots " +
                              std::to_string(key.robots) + " index " + std::to_string(index);
    ASSERT_TRUE(b.mkp_proven) << where;
    if (b.lp) {
      ASSERT_GE(*b.lp + 1e-6, static_cast<double>(b.mkp)) << where;
      ++with_lp;
    }
    ASSERT_GE(*b.matching, b.mkp) << where;
    ASSERT_GE(b.eligible, *b.matching) << where;
    std::int64_t top = b.mkp;
    if (b.route) {
      ASSERT_GE(b.mkp, *b.route) << where;
      top = *b.route;
      ++with_route;
    }
    // every allocator, and KS with every oracle that applies
    for (AllocatorKind a : {AllocatorKind::Utility, AllocatorKind::Random, AllocatorKind::ContractNet}) {
      ASSERT_LE(completed_profit(run(s, data(), a, sim, 5), bo.oracle.model.profit), top) << where << " " << to_string(a);
    }
    for (OracleKind o : {OracleKind::FirstFit, OracleKind::Exact, OracleKind::Route}) {
      if (o == OracleKind::Route && !b.route) continue;
      const OracleResult plan = make_oracle_plan(o, s, utility, bo.oracle);
      const std::int64_t v = completed_profit(run_with_plan(s, data(), plan.plan, sim, 5), bo.oracle.model.profit);
      ASSERT_LE(v, top) << where << " ks-" << to_string(o);
      // KS completes at most what its plan holds
      ASSERT_LE(v, plan.objective) << where << " ks-" << to_string(o);
      if (o == OracleKind::Route) {
        // the KS-executable optimum is at most the relaxed one, and KS realises it
        ASSERT_LE(plan.objective, *b.route) << where;
        if (v == plan.objective) ++route_realised;
        ++route_plans;
      }
    }
    // the exact star plan against firstfit on the star model
    const OracleResult ff = oracle_firstfit(s, utility, bo.oracle);
    const OracleResult ex = oracle_exact(s, utility, bo.oracle);
    ASSERT_EQ(solvers::SolveStatus::Optimal, ex.status) << where;
    const solvers::GapInstance star = star_model(s, utility, bo.oracle.model);
    std::vector<int> a(s.tasks().size(), -1);
    for (std::size_t j = 0; j < ff.plan.robots.size(); ++j) {
      for (TaskId t : ff.plan.robots[j]) a[static_cast<std::size_t>(t.value)] = static_cast<int>(j);
    }
    if (solvers::gap_is_feasible(star, a)) {
      ASSERT_GE(ex.objective, ff.objective) << where;
    }
    ++scenarios;
  }
  EXPECT_EQ(cases, scenarios);
  EXPECT_GT(with_route, cases * 3 / 4);
  EXPECT_GT(with_lp, cases * 9 / 40);
  // KS runs a route plan as the model says (floating-point moves may cost a cycle, rarely)
  EXPECT_GE(route_realised, route_plans * 99 / 100) << route_realised << " of " << route_plans;
}

}  // namespace
}  // namespace dta
