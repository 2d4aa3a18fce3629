// The central planners (greedy, hungarian): hand-worked runs of two robots and three tasks
// (assignments, completion cycles and message counts derived from the geometry and the cycle order of
// docs/model.md#one-cycle), the plans against brute force, and hungarian never below greedy.
#include <gtest/gtest.h>

#include <functional>

#include "model/error.h"
#include "model/random.h"
#include "sim/planner.h"
#include "sim/sim_test_util.h"

namespace dta {
namespace {

using testing::count;
using testing::data;

const CapabilitySet kBomb{Capability::Bomb};
const CapabilitySet kChemical{Capability::Chemical};

const UtilityFunction& util() {
  static const UtilityFunction f(UtilityParams{}, data());
  return f;
}

TEST(Planner, NamesAndMessageTypes) {
  EXPECT_EQ(parse_allocator("greedy"), AllocatorKind::Greedy);
  EXPECT_EQ(parse_allocator("hungarian"), AllocatorKind::Hungarian);
  EXPECT_EQ(to_string(AllocatorKind::Hungarian), "hungarian");
  EXPECT_EQ(to_string(MessageType::Assign), "assign");
  EXPECT_EQ(to_string(MessageType::Unassign), "unassign");
  EXPECT_EQ(parse_assignment_cost("distance"), AssignmentCost::Distance);
  EXPECT_THROW(parse_assignment_cost("time"), Error);
  // "all" stays the study's four
  EXPECT_EQ(parse_allocator_list("all").size(), 4u);
}

// Two bomb robots on the line y = 100, R0 at x = 100 and R1 at x = 125; at cycle 0 T0 at x = 110
// (10 from R0, 15 from R1), T1 at x = 60 (40 from R0, 65 from R1), T2 at x = 200 needs a
// chemical sensor neither carries (never eligible). U falls with distance (same priority and
// capabilities), so greedy takes R0-T0 (10) first and R1-T1 (65) second, 75 in all; the
// optimum is R0-T1 + R1-T0 = 40 + 15 = 55.
Scenario two_robots_three_tasks() {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {125, 100}, kBomb, 1.0);
  b.task(0.0, {110, 100}, 1, kBomb);
  b.task(0.0, {60, 100}, 1, kBomb);
  b.task(0.0, {200, 100}, 1, kChemical);
  return b.build();
}

std::vector<PlanRobot> plan_robots() {
  return {PlanRobot{RobotId{0}, kBomb, {100, 100}, 1500.0}, PlanRobot{RobotId{1}, kBomb, {125, 100}, 1500.0}};
}
std::vector<TaskInfo> plan_tasks() {
  return {TaskInfo{TaskId{0}, {110, 100}, 1, kBomb, 0.0}, TaskInfo{TaskId{1}, {60, 100}, 1, kBomb, 0.0},
          TaskInfo{TaskId{2}, {200, 100}, 1, kChemical, 0.0}};
}

TEST(Planner, PlansOfTheHandWorkedCase) {
  const auto robots = plan_robots();
  const auto tasks = plan_tasks();
  EXPECT_FALSE(pair_utility(util(), robots[0], tasks[2]));
  EXPECT_EQ(plan_greedy(robots, tasks, util()), (std::vector<int>{0, 1}));
  EXPECT_EQ(plan_optimal(robots, tasks, util(), AssignmentCost::Distance), (std::vector<int>{1, 0}));
  // -U: the sigmoid is concave below D_max - m = 250, so the shorter pair of distances wins too
  const std::vector<int> opt = plan_optimal(robots, tasks, util(), AssignmentCost::NegatedUtility);
  EXPECT_EQ(opt, (std::vector<int>{1, 0}));
  const double s = util().static_part(kBomb, kBomb, 1);
  const double wd = UtilityParams{}.weights.proximity;
  EXPECT_DOUBLE_EQ(assignment_utility(robots, tasks, util(), opt),
                   (wd * util().proximity(40.0) + s) + (wd * util().proximity(15.0) + s));
  EXPECT_GT(assignment_utility(robots, tasks, util(), opt),
            assignment_utility(robots, tasks, util(), plan_greedy(robots, tasks, util())));
}

// greedy: cycle 0 assigns R0 -> T0 and R1 -> T1 (2 assigns). R0 completes T0 at cycle 10 (one
// task_completed to the planner); R1 has moved in cycles 0..10 to x = 114. Cycle 11 re-plans:
// T1 is 50 from R0 and 54 from R1, so R0 takes T1 (assign) and R1 is released (unassign).
// R0 completes T1 at 11 + 50 = 61 (task_completed). T2 is never taken.
TEST(Planner, GreedyHandWorked) {
  const RunResult r = run(two_robots_three_tasks(), data(), AllocatorKind::Greedy, SimOptions{}, 1);
  ASSERT_TRUE(r.tasks[0].completion_cycle);
  ASSERT_TRUE(r.tasks[1].completion_cycle);
  EXPECT_FALSE(r.tasks[2].completion_cycle);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{0});
  EXPECT_EQ(*r.tasks[0].completion_cycle, 0 + 10);
  EXPECT_EQ(*r.tasks[1].completed_by, RobotId{0});
  EXPECT_EQ(*r.tasks[1].start_cycle, 11);
  EXPECT_EQ(*r.tasks[1].completion_cycle, 11 + 50);
  EXPECT_DOUBLE_EQ(r.tasks[1].distance, 110.0 - 60.0);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 10.0 + 50.0);
  EXPECT_DOUBLE_EQ(r.robots[1].distance_moved, 11.0 * 1.0);
  EXPECT_EQ(count(r.metrics, MessageType::Assign), 2 + 1);
  EXPECT_EQ(count(r.metrics, MessageType::Unassign), 1);
  EXPECT_EQ(count(r.metrics, MessageType::TaskCompleted), 2);
  EXPECT_EQ(r.metrics.messages, 3 + 1 + 2);
  EXPECT_DOUBLE_EQ(*r.metrics.pct_complete, 100.0 * 2 / 3);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, ((0 - 0) + (11 - 0)) / 2.0);
}

// hungarian (distance): cycle 0 assigns R0 -> T1 (40) and R1 -> T0 (15): 2 assigns. R1
// completes T0 at cycle 15 and R0 T1 at cycle 40 (2 task_completed); the re-plans after them
// change nothing (T2 stays forbidden, nobody holds a task to withdraw). Utility cost: the same.
TEST(Planner, HungarianHandWorked) {
  for (AssignmentCost cost : {AssignmentCost::Distance, AssignmentCost::NegatedUtility}) {
    SCOPED_TRACE(std::string(to_string(cost)));
    SimOptions o;
    o.hungarian_cost = cost;
    const RunResult r = run(two_robots_three_tasks(), data(), AllocatorKind::Hungarian, o, 1);
    ASSERT_TRUE(r.tasks[0].completion_cycle);
    ASSERT_TRUE(r.tasks[1].completion_cycle);
    EXPECT_FALSE(r.tasks[2].completion_cycle);
    EXPECT_EQ(*r.tasks[0].completed_by, RobotId{1});
    EXPECT_EQ(*r.tasks[0].completion_cycle, 0 + 15);
    EXPECT_EQ(*r.tasks[1].completed_by, RobotId{0});
    EXPECT_EQ(*r.tasks[1].completion_cycle, 0 + 40);
    EXPECT_DOUBLE_EQ(*r.metrics.distance_per_task, (15.0 + 40.0) / 2);
    EXPECT_EQ(count(r.metrics, MessageType::Assign), 2);
    EXPECT_EQ(count(r.metrics, MessageType::Unassign), 0);
    EXPECT_EQ(count(r.metrics, MessageType::TaskCompleted), 2);
    EXPECT_EQ(r.metrics.messages, 2 + 0 + 2);
    EXPECT_DOUBLE_EQ(*r.metrics.reactivity, 0.0);
  }
}

// a robot that fails frees its task for the others: R0 takes T0 at cycle 0 and fails at cycle 5
// (at x = 105); the re-plan of cycle 5 gives T0 to R1, which has moved 5 towards T1 (to x = 120)
// and is now 10 from T0 and 60 from T1: greedy R1 -> T0 (assign). R1 completes T0 at 5 + 10 =
// 15; the re-plan of cycle 16 gives it T1, 50 away (assign), done at 16 + 50 = 66.
TEST(Planner, GreedyReassignsTheTaskOfAFailedRobot) {
  ScenarioBuilder b;
  const RobotId r0 = b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {125, 100}, kBomb, 1.0);
  b.task(0.0, {110, 100}, 1, kBomb);
  b.task(0.0, {60, 100}, 1, kBomb);
  b.task(0.0, {200, 100}, 1, kChemical);
  b.fails(5.0, r0);
  const RunResult r = run(b.build(), data(), AllocatorKind::Greedy, SimOptions{}, 1);
  ASSERT_TRUE(r.tasks[0].completion_cycle);
  ASSERT_TRUE(r.tasks[1].completion_cycle);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[0].completion_cycle, 5 + 10);
  EXPECT_EQ(*r.tasks[1].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[1].completion_cycle, 16 + 50);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 5.0);
  // cycle 0: two assigns; cycle 5: one (R1 -> T0; R0 failed hears nothing); cycle 16: one
  EXPECT_EQ(count(r.metrics, MessageType::Assign), 2 + 1 + 1);
  EXPECT_EQ(count(r.metrics, MessageType::Unassign), 0);
  EXPECT_EQ(count(r.metrics, MessageType::TaskCompleted), 2);
  EXPECT_EQ(r.metrics.messages, 4 + 2);
}

// a task transmitted to a robot is relayed to the planner and planned like an appearance
TEST(Planner, TransmittedTaskIsRelayedAndPlanned) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.transmitted(3.0, RobotId{0}, {120, 100}, 1, kBomb);
  const RunResult r = run(b.build(), data(), AllocatorKind::Hungarian, SimOptions{}, 1);
  ASSERT_TRUE(r.tasks[0].completion_cycle);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 3 + 20);
  EXPECT_EQ(count(r.metrics, MessageType::TaskTransmit), 1);
  EXPECT_EQ(count(r.metrics, MessageType::TaskRelay), 1);
  EXPECT_EQ(count(r.metrics, MessageType::Assign), 1);
  EXPECT_EQ(count(r.metrics, MessageType::TaskCompleted), 1);
  EXPECT_EQ(r.metrics.messages, 1 + 1 + 1 + 1);
}

// random small instances: a fleet of 1..4 robots and 0..5 tasks of random capabilities and
// positions
struct Instance {
  std::vector<PlanRobot> robots;
  std::vector<TaskInfo> tasks;
};
Instance random_instance(Rng& rng) {
  Instance in;
  const int n = 1 + static_cast<int>(rng.uniform_int(4));
  const int m = static_cast<int>(rng.uniform_int(6));
  auto caps = [&]() {
    CapabilitySet c;
    const std::uint64_t bits = 1 + rng.uniform_int((1u << kCapabilityCount) - 1);
    for (int k = 0; k < kCapabilityCount; ++k) {
      if (bits & (1u << k)) c.insert(static_cast<Capability>(k));
    }
    return c;
  };
  for (int i = 0; i < n; ++i) {
    in.robots.push_back(PlanRobot{RobotId{i}, caps(), {rng.uniform(0.0, 600.0), rng.uniform(0.0, 600.0)},
                                  rng.uniform(100.0, 1500.0)});
  }
  for (int j = 0; j < m; ++j) {
    in.tasks.push_back(TaskInfo{TaskId{j}, {rng.uniform(0.0, 600.0), rng.uniform(0.0, 600.0)},
                                1 + static_cast<int>(rng.uniform_int(5)), caps(), 0.0});
  }
  return in;
}

// the best summed utility over every partial injection robots -> tasks, by enumeration
double brute_force_best(const Instance& in) {
  std::vector<char> used(in.tasks.size(), 0);
  std::function<double(std::size_t)> go = [&](std::size_t i) -> double {
    if (i == in.robots.size()) return 0.0;
    double best = go(i + 1);  // robot i idle
    for (std::size_t j = 0; j < in.tasks.size(); ++j) {
      if (used[j]) continue;
      const std::optional<double> u = pair_utility(util(), in.robots[i], in.tasks[j]);
      if (!u) continue;
      used[j] = 1;
      best = std::max(best, *u + go(i + 1));
      used[j] = 0;
    }
    return best;
  };
  return go(0);
}

bool valid_pick(const Instance& in, const std::vector<int>& pick) {
  std::vector<char> used(in.tasks.size(), 0);
  for (std::size_t i = 0; i < pick.size(); ++i) {
    if (pick[i] < 0) continue;
    const auto j = static_cast<std::size_t>(pick[i]);
    if (used[j] || !pair_utility(util(), in.robots[i], in.tasks[j])) return false;
    used[j] = 1;
  }
  return true;
}

// hungarian (utility cost) reaches the brute-force optimum and is never below greedy
TEST(PlannerProperty, HungarianOptimalAndNeverWorseThanGreedy) {
  Rng rng(2024);
  int strictly_better = 0;
  for (int k = 0; k < 400; ++k) {
    const Instance in = random_instance(rng);
    const std::vector<int> g = plan_greedy(in.robots, in.tasks, util());
    const std::vector<int> h = plan_optimal(in.robots, in.tasks, util(), AssignmentCost::NegatedUtility);
    ASSERT_TRUE(valid_pick(in, g));
    ASSERT_TRUE(valid_pick(in, h));
    const double ug = assignment_utility(in.robots, in.tasks, util(), g);
    const double uh = assignment_utility(in.robots, in.tasks, util(), h);
    EXPECT_NEAR(uh, brute_force_best(in), 1e-9);
    EXPECT_GE(uh, ug - 1e-9);
    if (uh > ug + 1e-9) ++strictly_better;
    // greedy is maximal: no free robot and free task form an eligible pair
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g[i] >= 0) continue;
      for (std::size_t j = 0; j < in.tasks.size(); ++j) {
        if (std::find(g.begin(), g.end(), static_cast<int>(j)) != g.end()) continue;
        EXPECT_FALSE(pair_utility(util(), in.robots[i], in.tasks[j]));
      }
    }
  }
  // the property is not vacuous: greedy is sometimes strictly worse
  EXPECT_GT(strictly_better, 0);
}

// the distance cost assigns as many pairs as possible (the maximum matching of eligible pairs)
TEST(PlannerProperty, HungarianDistanceAssignsAMaximumMatching) {
  Rng rng(77);
  for (int k = 0; k < 300; ++k) {
    const Instance in = random_instance(rng);
    const std::vector<int> h = plan_optimal(in.robots, in.tasks, util(), AssignmentCost::Distance);
    ASSERT_TRUE(valid_pick(in, h));
    // the largest matching, by enumeration
    std::vector<char> used(in.tasks.size(), 0);
    std::function<int(std::size_t)> go = [&](std::size_t i) -> int {
      if (i == in.robots.size()) return 0;
      int best = go(i + 1);
      for (std::size_t j = 0; j < in.tasks.size(); ++j) {
        if (used[j] || !pair_utility(util(), in.robots[i], in.tasks[j])) continue;
        used[j] = 1;
        best = std::max(best, 1 + go(i + 1));
        used[j] = 0;
      }
      return best;
    };
    const auto assigned = static_cast<int>(std::count_if(h.begin(), h.end(), [](int c) { return c >= 0; }));
    EXPECT_EQ(assigned, go(0));
  }
}

// on generated scenarios both planners run, repeat bit-identically, and never double-complete
TEST(PlannerProperty, RunsRepeatOnGeneratedScenarios) {
  Rng rng(31);
  testing::RandomScenarioOptions o;
  for (int k = 0; k < 6; ++k) {
    const Scenario s = testing::random_scenario(rng, o);
    for (AllocatorKind a : {AllocatorKind::Greedy, AllocatorKind::Hungarian}) {
      const RunResult x = run(s, data(), a, SimOptions{}, 5);
      testing::expect_same(x, run(s, data(), a, SimOptions{}, 5));
      EXPECT_LE(x.metrics.tasks_completed, x.metrics.tasks_total);
    }
  }
}

}  // namespace
}  // namespace dta
