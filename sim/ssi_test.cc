// ssi: the cheapest insertion, a hand-worked run of two robots and three tasks (bids,
// awards, bundle order, completion cycles and message counts derived from the geometry and
// the order of docs/model.md#one-cycle), and properties on generated scenarios.
#include <gtest/gtest.h>

#include "sim/sim_test_util.h"
#include "sim/ssi.h"

namespace dta {
namespace {

using testing::count;
using testing::data;

const CapabilitySet kBomb{Capability::Bomb};

TEST(Ssi, CheapestInsertion) {
  const std::vector<TaskInfo> bundle = {TaskInfo{TaskId{0}, {110, 100}, 1, kBomb, 0.0},
                                        TaskInfo{TaskId{1}, {120, 100}, 1, kBomb, 0.0}};
  EXPECT_DOUBLE_EQ(route_length({100, 100}, bundle), 10.0 + 10.0);
  // at x = 190: first 90 + 80 - 10 = 160, between 80 + 70 - 10 = 140, last 70
  const Insertion end = cheapest_insertion({100, 100}, bundle, {190, 100});
  EXPECT_EQ(end.place, 2u);
  EXPECT_DOUBLE_EQ(end.cost, 70.0);
  // at x = 115, on the way: first 15 + 5 - 10 = 10, between 5 + 5 - 10 = 0, last 5
  const Insertion mid = cheapest_insertion({100, 100}, bundle, {115, 100});
  EXPECT_EQ(mid.place, 1u);
  EXPECT_DOUBLE_EQ(mid.cost, 0.0);
  const Insertion empty = cheapest_insertion({100, 100}, {}, {100, 130});
  EXPECT_EQ(empty.place, 0u);
  EXPECT_DOUBLE_EQ(empty.cost, 30.0);
}

// R0 at x = 100, R1 at x = 200 on y = 100; at cycle 0 T0 at x = 110, T1 at 120, T2 at 190.
// Cycle 0: the call for T0; R0 bids 10, R1 90. Cycle 1: T0 to R0 (bundle [T0]); the call for
// T1: R0 bids 10 (after T0), R1 80. Cycle 2: T1 to R0 ([T0, T1]); the call for T2: R0 (at 101)
// bids 70 (after T1), R1 10. Cycle 3: T2 to R1. R0 moves from cycle 1: T0 done at 1 + 10 = 11,
// T1 at 11 + 10 = 21; R1 from cycle 3: T2 done at 3 + 10 = 13.
TEST(Ssi, HandWorkedTwoRobotsThreeTasks) {
  const RunResult r = run(testing::two_robots_three_tasks(), data(), AllocatorKind::Ssi, SimOptions{}, 1);
  for (const TaskRecord& t : r.tasks) ASSERT_TRUE(t.completion_cycle);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{0});
  EXPECT_EQ(*r.tasks[0].start_cycle, 1);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 1 + 10);
  EXPECT_EQ(*r.tasks[1].completed_by, RobotId{0});
  EXPECT_EQ(*r.tasks[1].start_cycle, 11);
  EXPECT_EQ(*r.tasks[1].completion_cycle, 11 + 10);
  EXPECT_EQ(*r.tasks[2].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[2].completion_cycle, 3 + 10);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 20.0);
  EXPECT_DOUBLE_EQ(r.robots[1].distance_moved, 10.0);
  // three calls to two robots, two bids each, three awards, three completion reports
  EXPECT_EQ(count(r.metrics, MessageType::CallForProposals), 3 * 2);
  EXPECT_EQ(count(r.metrics, MessageType::Bid), 3 * 2);
  EXPECT_EQ(count(r.metrics, MessageType::Award), 3);
  EXPECT_EQ(count(r.metrics, MessageType::CompletionReport), 3);
  EXPECT_EQ(r.metrics.messages, 6 + 6 + 3 + 3);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, ((1 - 0) + (11 - 0) + (3 - 0)) / 3.0);
}

// on generated scenarios (fails, generated and transmitted tasks): runs repeat, every award
// goes to a suitable robot, and no task is completed twice
TEST(Ssi, PropertiesOnGeneratedScenarios) {
  Rng rng(43);
  testing::RandomScenarioOptions o;
  const UtilityFunction f(UtilityParams{}, data());
  for (int k = 0; k < 8; ++k) {
    const Scenario s = testing::random_scenario(rng, o);
    testing::Recorder rec;
    const RunResult x = run(s, data(), AllocatorKind::Ssi, SimOptions{}, 3, &rec);
    testing::expect_same(x, run(s, data(), AllocatorKind::Ssi, SimOptions{}, 3));
    std::vector<int> completions(s.tasks().size(), 0);
    for (const TraceEvent& e : rec.events) {
      if (e.kind == TraceKind::TaskCompleted) ++completions[static_cast<std::size_t>(e.task->value)];
      if (e.kind != TraceKind::TargetSet && e.kind != TraceKind::TaskCompleted) continue;
      EXPECT_GT(f.suitability(s.robot(*e.robot).capabilities, s.task(*e.task).required), 0.0);
    }
    for (int c : completions) EXPECT_LE(c, 1);
    // every completion is reported to the auctioneer
    EXPECT_EQ(count(x.metrics, MessageType::CompletionReport), x.metrics.tasks_completed);
  }
}

}  // namespace
}  // namespace dta
