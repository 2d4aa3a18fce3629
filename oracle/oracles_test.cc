#include "oracle/oracles.h"

#include <gtest/gtest.h>

#include <algorithm>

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

// the reduction of docs/model.md#knapsack-view: the exact oracle on the scenario of an MKP returns the MKP optimum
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

// with every robot at one point the exact plan's tasks are dealt by firstfit's rounds: the MKP
// solver's optimum packs the first robots, where the real route (task to task) is longer than
// the star weights, while the rounds give each robot one task a round
TEST(Oracles, ExactDealsItsTasksLikeFirstFitFromOnePoint) {
  // three robots at (400, 300), tasks 100 away left, up and right: each fits any robot
  ScenarioBuilder b;
  for (int j = 0; j < 3; ++j) b.robot(0, {400, 300}, {Capability::Bomb});
  b.task(0, {300, 300}, 1, {Capability::Bomb});
  b.task(0, {400, 400}, 1, {Capability::Bomb});
  b.task(0, {500, 300}, 1, {Capability::Bomb});
  const Scenario s = b.build();
  OracleOptions o;
  o.model.endurance = 1500.0;
  const OracleResult ff = oracle_firstfit(s, utility(), o);
  ASSERT_EQ((std::vector<TaskId>{TaskId{0}}), ff.plan.robots[0]);
  ASSERT_EQ((std::vector<TaskId>{TaskId{1}}), ff.plan.robots[1]);
  ASSERT_EQ((std::vector<TaskId>{TaskId{2}}), ff.plan.robots[2]);
  const OracleResult ex = oracle_exact(s, utility(), o);
  EXPECT_EQ(solvers::SolveStatus::Optimal, ex.status);
  EXPECT_TRUE(ex.solved_as_mkp);
  EXPECT_EQ(1 + 1 + 1, ex.objective);
  EXPECT_EQ(ff.plan.robots, ex.plan.robots);
  // endurance 150: still one task each
  o.model.endurance = 150.0;
  EXPECT_EQ(oracle_firstfit(s, utility(), o).plan.robots, oracle_exact(s, utility(), o).plan.robots);

  // two robots at (400, 300), endurance 100, tasks 70, 30, 50 and 50 away: the optimum is all
  // four (70 + 30, 50 + 50); firstfit's rounds deal 70 and 30, then 50 to the robot with 70 left,
  // and the last 50 fits neither (30 and 20 left), so the solver's deal is kept
  ScenarioBuilder two;
  for (int j = 0; j < 2; ++j) two.robot(0, {400, 300}, {Capability::Bomb});
  two.task(0, {330, 300}, 1, {Capability::Bomb});
  two.task(0, {400, 330}, 1, {Capability::Bomb});
  two.task(0, {450, 300}, 1, {Capability::Bomb});
  two.task(0, {400, 250}, 1, {Capability::Bomb});
  const Scenario s2 = two.build();
  o.model.endurance = 100.0;
  EXPECT_EQ(1 + 1 + 1, oracle_firstfit(s2, utility(), o).objective);
  const OracleResult ex2 = oracle_exact(s2, utility(), o);
  EXPECT_EQ(1 + 1 + 1 + 1, ex2.objective);
  check_plan(ex2.plan, s2);
  ASSERT_EQ(2u, ex2.plan.robots.size());
  EXPECT_EQ(2u, ex2.plan.robots[0].size());
  EXPECT_EQ(2u, ex2.plan.robots[1].size());
  for (const std::vector<TaskId>& list : ex2.plan.robots) {
    double load = 0.0;
    for (TaskId t : list) load += distance(s2.robots()[0].position, s2.task(t).position);
    EXPECT_LE(load, 100.0 + 1e-9);
  }
}

// on generated central scenarios (every robot at the centre): when the exact plan takes
// firstfit's tasks it is firstfit's plan (the same rounds over the same tasks)
TEST(Oracles, ExactPlanFromTheCentreIsDealtByRounds) {
  int same_tasks = 0, other_tasks = 0;
  for (CapabilityMode mode : {CapabilityMode::Any, CapabilityMode::Multi}) {
    GeneratorFamily fam{mode, Capability::Bomb, true, Area{}};
    for (int index = 0; index < 40; ++index) {
      // 2 to 24 tasks, 2 to 5 robots: firstfit is optimal on the small ones, not on the large
      const ScenarioKey key{fam, 2 + (index % 12) * 2, 2 + index % 4, index};
      const Scenario s = generate_scenario(key, 11, data());
      OracleOptions o;
      const OracleResult ff = oracle_firstfit(s, utility(), o);
      const OracleResult ex = oracle_exact(s, utility(), o);
      ASSERT_TRUE(ex.solved_as_mkp);
      ASSERT_GE(ex.objective, ff.objective);
      check_plan(ex.plan, s);
      std::vector<TaskId> ff_tasks, ex_tasks;
      for (const auto& l : ff.plan.robots) ff_tasks.insert(ff_tasks.end(), l.begin(), l.end());
      for (const auto& l : ex.plan.robots) ex_tasks.insert(ex_tasks.end(), l.begin(), l.end());
      std::sort(ff_tasks.begin(), ff_tasks.end());
      std::sort(ex_tasks.begin(), ex_tasks.end());
      if (ff_tasks == ex_tasks) {
        ASSERT_EQ(ff.plan.robots, ex.plan.robots) << fam.name() << " " << index;
        ++same_tasks;
      } else {
        ++other_tasks;
      }
    }
  }
  EXPECT_GT(same_tasks, 30);
  EXPECT_GT(other_tasks, 0);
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
