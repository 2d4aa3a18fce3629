#include "oracle/oracles.h"

#include <gtest/gtest.h>

#include "model/capability_data.h"
#include "model/error.h"
#include "model/generator.h"
#include "model/random.h"
#include "oracle/bounds.h"
#include "oracle/reduction.h"
#include "sim/scenario_builder.h"
#include "solvers/instance_generator.h"
#include "solvers/mkp.h"

namespace dta {
namespace {

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}
const UtilityFunction& utility() {
  static const UtilityFunction f(UtilityParams{}, data());
  return f;
}

// an MKP of a standard class with profits replaced: all 1, or 60/p for random priorities p
solvers::MkpInstance reducible_mkp(solvers::InstanceClass c, int n, int m, bool priority, std::uint64_t seed) {
  solvers::GeneratorOptions g;
  g.instance_class = c;
  g.n = n;
  g.m = m;
  g.range = 100;
  g.seed = seed;
  solvers::MkpInstance mkp = solvers::generate_mkp(g);
  Rng rng(seed);
  for (std::int64_t& p : mkp.profits) {
    p = priority ? task_profit(ProfitKind::Priority, 1 + static_cast<int>(rng.uniform_int(5))) : 1;
  }
  return mkp;
}

// SPEC 7.1's reduction: the exact oracle on the scenario of an MKP returns the MKP optimum
TEST(Reduction, ExactOracleSolvesTheMkpOfItsScenario) {
  const solvers::InstanceClass classes[] = {solvers::InstanceClass::Uncorrelated, solvers::InstanceClass::WeaklyCorrelated,
                                            solvers::InstanceClass::StronglyCorrelated,
                                            solvers::InstanceClass::InverseStronglyCorrelated,
                                            solvers::InstanceClass::SubsetSum};
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    for (solvers::InstanceClass c : classes) {
      const bool priority = seed % 2 == 0;
      const int n = 4 + static_cast<int>(seed % 9);
      const int m = 1 + static_cast<int>(seed % 3);
      const solvers::MkpInstance mkp = reducible_mkp(c, n, m, priority, seed);
      const ReducedScenario red = scenario_from_mkp(mkp);
      const OracleResult o = oracle_exact(red.scenario, utility(), red.options);
      const solvers::MkpResult direct = solvers::solve_mkp(mkp);
      ASSERT_EQ(solvers::SolveStatus::Optimal, o.status);
      ASSERT_TRUE(o.solved_as_mkp);
      ASSERT_EQ(direct.value, o.objective * red.profit_unit) << "seed " << seed;
      if (n <= 10) {
        ASSERT_EQ(solvers::solve_mkp_dp(mkp).value, direct.value);
      }
      check_plan(o.plan, red.scenario);
      ++checked;
    }
  }
  EXPECT_EQ(40 * 5, checked);
}

TEST(Reduction, RejectsWhatDoesNotMap) {
  solvers::MkpInstance mkp;
  mkp.profits = {1, 7};
  mkp.weights = {1, 2};
  mkp.capacities = {3};
  EXPECT_THROW(scenario_from_mkp(mkp), Error);  // 7 is no 60/p
  mkp.profits = {1, 1};
  mkp.allowed = {{true}, {false}};
  EXPECT_THROW(scenario_from_mkp(mkp), Error);  // restrictions
}

// the exact star plan is never worse than firstfit on the star model
TEST(Oracles, ExactAtLeastFirstFitOnGeneratedScenarios) {
  int compared = 0;
  for (CapabilityMode mode : {CapabilityMode::Single, CapabilityMode::Any, CapabilityMode::Multi}) {
    for (bool central : {false, true}) {
      GeneratorFamily fam{mode, Capability::Bomb, central, Area{}};
      for (int index = 0; index < 25; ++index) {
        const ScenarioKey key{fam, 3 + index % 12, 1 + index % 4, index};
        const Scenario s = generate_scenario(key, 7, data());
        for (ProfitKind p : {ProfitKind::Count, ProfitKind::Priority}) {
          OracleOptions o;
          o.model.profit = p;
          o.model.endurance = 1500.0;
          const OracleResult ff = oracle_firstfit(s, utility(), o);
          const OracleResult ex = oracle_exact(s, utility(), o);
          ASSERT_EQ(solvers::SolveStatus::Optimal, ex.status);
          check_plan(ex.plan, s);
          // the exact plan fits the real endurance in star weights
          for (std::size_t j = 0; j < s.robots().size(); ++j) {
            double load = 0.0;
            for (TaskId t : ex.plan.robots[j]) load += distance(s.robots()[j].position, s.task(t).position);
            ASSERT_LE(load, o.model.endurance + 1e-9);
          }
          // firstfit's plan, in the rounded-up model, is a solution the exact solver saw
          const solvers::GapInstance g = star_model(s, utility(), o.model);
          std::vector<int> a(s.tasks().size(), -1);
          for (std::size_t j = 0; j < ff.plan.robots.size(); ++j) {
            for (TaskId t : ff.plan.robots[j]) a[static_cast<std::size_t>(t.value)] = static_cast<int>(j);
          }
          if (solvers::gap_is_feasible(g, a)) {
            ASSERT_GE(ex.objective, ff.objective) << fam.name() << " " << index;
            ++compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 250);
}

TEST(Oracles, RouteOracleChainsTasksTheStarModelCannot) {
  // robot at (0, 0), endurance 120: tasks at (50, 0) and (100, 0) cost 50 + 100 in star weights
  // but 50 + 50 along the route
  ScenarioBuilder b;
  b.robot(0, {0, 0}, {Capability::Bomb});
  b.task(0, {50, 0}, 1, {Capability::Bomb});
  b.task(0, {100, 0}, 1, {Capability::Bomb});
  const Scenario s = b.build();
  OracleOptions o;
  o.model.endurance = 120.0;
  const OracleResult route = oracle_route(s, utility(), o);
  EXPECT_EQ(1 + 1, route.objective);
  EXPECT_EQ((std::vector<TaskId>{TaskId{0}, TaskId{1}}), route.plan.robots[0]);
  EXPECT_EQ(1, oracle_exact(s, utility(), o).objective);
  // a horizon of 100 cycles: the first completes at cycle 50, the second at 100 > 99
  o.max_cycles = 100;
  EXPECT_EQ(1, oracle_route(s, utility(), o).objective);
  o.max_cycles = 101;
  EXPECT_EQ(1 + 1, oracle_route(s, utility(), o).objective);
}

TEST(Oracles, RouteOracleLimitIsAClearError) {
  ScenarioBuilder b;
  b.robot(0, {0, 0}, {Capability::Bomb});
  for (int i = 0; i < 15; ++i) b.task(0, {10.0 * i, 0}, 1, {Capability::Bomb});
  const Scenario s = b.build();
  OracleOptions o;
  try {
    oracle_route(s, utility(), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at most 14 tasks"), std::string::npos) << e.what();
  }
}

// the exact oracle stopped by its node limit says so: status Feasible, a plan at least as good
// as firstfit's (the search starts from it), and an upper bound at least the proven optimum
TEST(Oracles, ExactOracleLimitIsReportedHonestly) {
  int stopped = 0;
  for (bool central : {false, true}) {
    GeneratorFamily fam{CapabilityMode::Any, Capability::Bomb, central, Area{}};
    for (int index = 0; index < 12; ++index) {
      const ScenarioKey key{fam, 30, 3, index};
      const Scenario s = generate_scenario(key, 19, data());
      OracleOptions full;
      const OracleResult best = oracle_exact(s, utility(), full);
      ASSERT_EQ(solvers::SolveStatus::Optimal, best.status);
      OracleOptions o;
      o.exact.node_limit = 1;
      o.exact.mkp.node_limit = 1;
      o.exact.lagrangian_iterations = 0;
      o.exact.integer_iterations = 0;
      const OracleResult r = oracle_exact(s, utility(), o);
      check_plan(r.plan, s);
      ASSERT_TRUE(r.upper_bound.has_value());
      ASSERT_GE(*r.upper_bound, best.objective) << index;
      ASSERT_LE(r.objective, best.objective) << index;
      // firstfit's plan, when it fits the rounded star model, is where the search started
      const OracleResult ff = oracle_firstfit(s, utility(), o);
      std::vector<int> a(s.tasks().size(), -1);
      for (std::size_t j = 0; j < ff.plan.robots.size(); ++j) {
        for (TaskId t : ff.plan.robots[j]) a[static_cast<std::size_t>(t.value)] = static_cast<int>(j);
      }
      if (solvers::gap_is_feasible(star_model(s, utility(), o.model), a)) {
        ASSERT_GE(r.objective, ff.objective) << index;
      }
      if (r.status == solvers::SolveStatus::Feasible) {
        ++stopped;
      } else {
        ASSERT_EQ(best.objective, r.objective) << index;
      }
    }
  }
  // the limit stopped a good share of them (central starts often close at the MKP root)
  EXPECT_GE(stopped, 6);
}

// solver-side chain on generated scenarios: lp >= mkp >= route, matching >= mkp
TEST(Bounds, ChainHoldsWithoutTheSimulator) {
  for (int index = 0; index < 60; ++index) {
    GeneratorFamily fam{index % 2 ? CapabilityMode::Any : CapabilityMode::Single, Capability::Bomb, index % 3 == 0, Area{}};
    const ScenarioKey key{fam, 2 + index % 10, 1 + index % 3, index};
    const Scenario s = generate_scenario(key, 3, data());
    BoundOptions o;
    o.oracle.model.profit = index % 4 < 2 ? ProfitKind::Count : ProfitKind::Priority;
    const BoundReport b = compute_bounds(s, utility(), o);
    ASSERT_TRUE(b.mkp_proven);
    ASSERT_TRUE(b.lp && b.matching && b.route);
    ASSERT_GE(*b.lp + 1e-6, static_cast<double>(b.mkp));
    ASSERT_GE(*b.matching, b.mkp);
    ASSERT_GE(b.eligible, *b.matching);
    ASSERT_GE(b.mkp, *b.route);
    ASSERT_EQ(*b.route, b.best());
  }
}

}  // namespace
}  // namespace dta
