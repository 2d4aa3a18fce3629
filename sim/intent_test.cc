// uf-intent: hand-worked runs (two robots, three tasks; the inertia margin), derived from the
// geometry and the order of docs/model.md#one-cycle (a robot d away with speed 1 moving from cycle s completes in
// cycle s + d), and properties on generated scenarios.
#include <gtest/gtest.h>

#include "model/error.h"
#include "sim/sim_test_util.h"

namespace dta {
namespace {

using testing::count;
using testing::data;

const CapabilitySet kBomb{Capability::Bomb};
const CapabilitySet kChemical{Capability::Chemical};

// R0 at x = 100 and R1 at x = 130 on y = 100. At cycle 0 T0 at x = 120 (20 from R0, 10 from
// R1) and T1 at x = 60 (40 from R0, 70 from R1); at cycle 50 T2 at x = 300.
Scenario two_robots_three_tasks() {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {130, 100}, kBomb, 1.0);
  b.task(0.0, {120, 100}, 1, kBomb);
  b.task(0.0, {60, 100}, 1, kBomb);
  b.task(50.0, {300, 100}, 1, kBomb);
  return b.build();
}

// cycle 0: R0 takes T0 and tells R1 (arrival 20); R1, arriving at 10, takes T0 too and tells
// R0 (arrival 10). Cycle 1: R0 (at 101, arrival 1 + 19 = 20 > 10) drops T0 for T1, 41 away,
// and tells R1 (arrival 42). R1 completes T0 at 10; R0 completes T1 at 1 + 41 = 42. Cycle 50:
// T2 appears, 240 from R0 (at 60), 180 from R1 (at 120): R0 claims it (arrival 290), then R1
// (arrival 230); at cycle 51 R0 (arrival 51 + 239 = 290) gives way. R1 completes T2 at 230.
TEST(UfIntent, HandWorkedTwoRobotsThreeTasks) {
  const RunResult r = run(two_robots_three_tasks(), data(), AllocatorKind::UtilityIntent, SimOptions{}, 1);
  for (const TaskRecord& t : r.tasks) ASSERT_TRUE(t.completion_cycle);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[0].completion_cycle, 0 + 10);
  EXPECT_EQ(*r.tasks[1].completed_by, RobotId{0});
  EXPECT_EQ(*r.tasks[1].start_cycle, 1);
  EXPECT_EQ(*r.tasks[1].completion_cycle, 1 + 41);
  EXPECT_DOUBLE_EQ(r.tasks[1].distance, 101.0 - 60.0);
  EXPECT_EQ(*r.tasks[2].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[2].completion_cycle, 50 + 180);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 1.0 + 41.0 + 1.0);
  EXPECT_DOUBLE_EQ(r.robots[1].distance_moved, 10.0 + 180.0);
  // three tasks announced to two robots; three completions to the broadcaster and the other
  // robot; intents: two at cycle 0, one at cycle 1, two at cycle 50
  EXPECT_EQ(count(r.metrics, MessageType::TaskAnnounce), 3 * 2);
  EXPECT_EQ(count(r.metrics, MessageType::TaskCompleted), 3 * 2);
  EXPECT_EQ(count(r.metrics, MessageType::Intent), 2 + 1 + 2);
  EXPECT_EQ(r.metrics.messages, 6 + 6 + 5);

  // UF on the same scenario: both chase T0 until R1 completes it in cycle 10 (after R0's move
  // to 111); R0 then takes T1, 51 away, in cycle 11: done at 62, 20 cycles later
  const RunResult uf = run(two_robots_three_tasks(), data(), AllocatorKind::Utility, SimOptions{}, 1);
  ASSERT_TRUE(uf.tasks[1].completion_cycle);
  EXPECT_EQ(*uf.tasks[1].completion_cycle, 11 + 51);
  EXPECT_EQ(count(uf.metrics, MessageType::Intent), 0);
}

// inertia: one bomb robot R0 at x = 100 (and a chemical robot far off, which only listens).
// T0 (priority 5) at x = 130 appears at 0; T1 (priority 1) at x = 110 at cycle 5, when R0 is at
// 105. T1's utility exceeds T0's by about w_p (1 - 1/5) = 0.136: margin 0 switches, margin 0.5
// keeps T0.
TEST(UfIntent, InertiaMargin) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {500, 500}, kChemical, 1.0);
  b.task(0.0, {130, 100}, 5, kBomb);
  b.task(5.0, {110, 100}, 1, kBomb);
  const Scenario s = b.build();
  const UtilityFunction f(UtilityParams{}, data());
  const double gain = (0.5 * f.proximity(5.0) + f.static_part(kBomb, kBomb, 1)) -
                      (0.5 * f.proximity(25.0) + f.static_part(kBomb, kBomb, 5));
  ASSERT_GT(gain, 0.0);
  ASSERT_LT(gain, 0.5);
  {
    // switches at 5 (T1 done at 5 + 5 = 10), then T0, 20 away, from cycle 10: done at 30;
    // intents for T0, T1, T0 again, each to the one other robot
    const RunResult r = run(s, data(), AllocatorKind::UtilityIntent, SimOptions{}, 1);
    EXPECT_EQ(*r.tasks[1].completion_cycle, 5 + 5);
    EXPECT_EQ(*r.tasks[0].completion_cycle, 10 + 20);
    EXPECT_EQ(count(r.metrics, MessageType::Intent), 3);
  }
  {
    SimOptions o;
    o.intent_margin = 0.5;
    // keeps T0 (done at 30), then T1, 20 away, from cycle 30: done at 50; intents T0, T1
    const RunResult r = run(s, data(), AllocatorKind::UtilityIntent, o, 1);
    EXPECT_EQ(*r.tasks[0].completion_cycle, 0 + 30);
    EXPECT_EQ(*r.tasks[1].completion_cycle, 30 + 20);
    EXPECT_EQ(count(r.metrics, MessageType::Intent), 2);
  }
  SimOptions bad;
  bad.intent_margin = -0.1;
  EXPECT_THROW(bad.validate(), Error);
}

// on generated scenarios (with fails, generated and transmitted tasks): targets and completions
// suit the robot, runs repeat bit-identically, and no planner message appears
TEST(UfIntent, PropertiesOnGeneratedScenarios) {
  Rng rng(41);
  testing::RandomScenarioOptions o;
  for (int k = 0; k < 8; ++k) {
    const Scenario s = testing::random_scenario(rng, o);
    testing::Recorder rec;
    const RunResult x = run(s, data(), AllocatorKind::UtilityIntent, SimOptions{}, 3, &rec);
    testing::expect_same(x, run(s, data(), AllocatorKind::UtilityIntent, SimOptions{}, 3));
    const UtilityFunction f(UtilityParams{}, data());
    for (const TraceEvent& e : rec.events) {
      if (e.kind != TraceKind::TargetSet && e.kind != TraceKind::TaskCompleted) continue;
      EXPECT_GT(f.suitability(s.robot(*e.robot).capabilities, s.task(*e.task).required), 0.0);
    }
    EXPECT_EQ(x.metrics.messages_by_type[static_cast<std::size_t>(index_of(MessageType::Assign))], 0);
  }
}

}  // namespace
}  // namespace dta
