// Hand-worked runs of the four allocators: completion cycles, distances, energy and message
// counts derived from the geometry and the order of docs/model.md#one-cycle. A robot that is d away from its
// target with speed 1 moves in cycles s .. s + ceil(d) - 1 (the last move may be short), stands
// on the task after cycle s + ceil(d) - 1 and completes it at the start of its turn in cycle
// s + ceil(d). So a robot present when a task appears at cycle a, 30 away, completes it in
// cycle a + 30: the "+ 1" of arriving-then-completing is the cycle of the first move.
#include <gtest/gtest.h>

#include <cmath>

#include "oracle/firstfit.h"
#include "sim/sim_test_util.h"

namespace dta {
namespace {

using testing::count;
using testing::data;
using testing::Recorder;

const CapabilitySet kBomb{Capability::Bomb};
const CapabilitySet kChemical{Capability::Chemical};

// one robot, one task 30 away appearing at cycle 2
TEST(SimBroadcast, OneRobotOneTaskCompletesAtAppearPlusDistance) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(2.0, {130, 100}, 1, kBomb);
  const Scenario s = b.build();
  for (AllocatorKind k : {AllocatorKind::Utility, AllocatorKind::Random, AllocatorKind::Knapsack}) {
    SCOPED_TRACE(std::string(to_string(k)));
    const RunResult r = run(s, data(), k, SimOptions{}, 1);
    const TaskRecord& t = r.tasks[0];
    ASSERT_TRUE(t.completion_cycle);
    EXPECT_EQ(*t.appear_cycle, 2);
    EXPECT_EQ(*t.start_cycle, 2);
    EXPECT_EQ(*t.completion_cycle, 2 + 30);
    EXPECT_EQ(*t.completed_by, RobotId{0});
    EXPECT_DOUBLE_EQ(t.distance, 30.0);
    EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 30.0);
    EXPECT_DOUBLE_EQ(r.robots[0].energy_left, 1500.0 - 30.0);
    EXPECT_EQ(r.robots[0].tasks_completed, 1);
    EXPECT_DOUBLE_EQ(*r.metrics.reactivity, 2.0 - 2.0);
    EXPECT_DOUBLE_EQ(*r.metrics.distance_per_task, 30.0);
    EXPECT_DOUBLE_EQ(*r.metrics.fleet_distance_per_task, 30.0 / 1);
    EXPECT_DOUBLE_EQ(*r.metrics.utility_achieved, (1.0 / 1) / 30.0);
    EXPECT_DOUBLE_EQ(*r.metrics.pct_complete, 100.0 * 1 / 1);
    EXPECT_DOUBLE_EQ(*r.metrics.fairness, (1.0 - 0.0) / 1.0);
    EXPECT_EQ(r.metrics.cycles_run, 32 + 1);
    // the announcement to the one robot, the completion to the broadcaster (no other robot);
    // KS also the oracle's list
    const std::int64_t lists = k == AllocatorKind::Knapsack ? 1 : 0;
    EXPECT_EQ(count(r.metrics, MessageType::TaskAnnounce), 1);
    EXPECT_EQ(count(r.metrics, MessageType::TaskCompleted), 1);
    EXPECT_EQ(count(r.metrics, MessageType::TaskList), lists);
    EXPECT_EQ(r.metrics.messages, 1 + 1 + lists);
  }
}

// a robot entering after the task hears of it from the broadcaster on entry (one message)
TEST(SimUF, EnteringRobotGetsActiveTasks) {
  ScenarioBuilder b;
  b.task(2.0, {130, 100}, 1, kBomb);
  b.robot(5.0, {100, 100}, kBomb, 1.0);
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_EQ(*r.tasks[0].start_cycle, 5);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 5 + 30);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, 5.0 - 2.0);
  // at cycle 2 nobody is present (0 messages); on entry 1; the completion 1
  EXPECT_EQ(count(r.metrics, MessageType::TaskAnnounce), 0 + 1);
  EXPECT_EQ(r.metrics.messages, 1 + 1);
}

// a step at time 2.5 runs in cycle 3; reactivity counts from the appear time itself
TEST(SimUF, FractionalAppearTimeRunsInTheNextCycle) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(2.5, {130, 100}, 1, kBomb);
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_EQ(*r.tasks[0].appear_cycle, 3);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 3 + 30);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, 3 - 2.5);
}

// with reactivity counted from the appear cycle the same run has reactivity 0: the robot took
// the task in the cycle its command ran (docs/model.md#metrics)
TEST(SimUF, ReactivityFromTheAppearCycle) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(2.5, {130, 100}, 1, kBomb);
  SimOptions o;
  o.reactivity_from = ReactivityOrigin::AppearCycle;
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, o, 1);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, 3 - 3);
  EXPECT_EQ(parse_reactivity_origin("cycle"), ReactivityOrigin::AppearCycle);
  EXPECT_EQ(to_string(ReactivityOrigin::AppearTime), "time");
  EXPECT_THROW(parse_reactivity_origin("start"), Error);
}

// the speed of a robot whose scenario gives none is the configured default
TEST(SimUF, DefaultSpeedApplies) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb);
  b.task(2.0, {130, 100}, 1, kBomb);
  SimOptions o;
  o.default_speed = 2.0;
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, o, 1);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 2 + 30 / 2);
}

// UF pre-empts for a closer task; the start of a task is the cycle it last became the target
TEST(SimUF, PreemptionAndStartTime) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(0.0, {300, 100}, 1, kBomb);  // T0, 200 away
  b.task(5.0, {110, 100}, 1, kBomb);  // T1: at cycle 5 the robot is at 105, 5 away (T0 195)
  Recorder rec;
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, SimOptions{}, 1, &rec);
  // T1: taken at 5, reached after cycle 9, completed at 10, 5 moved for it
  EXPECT_EQ(*r.tasks[1].start_cycle, 5);
  EXPECT_EQ(*r.tasks[1].completion_cycle, 5 + 5);
  EXPECT_DOUBLE_EQ(r.tasks[1].distance, 5.0);
  // T0: taken again at 10 from 110, 190 away: completed at 10 + 190
  EXPECT_EQ(*r.tasks[0].start_cycle, 10);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 10 + 190);
  EXPECT_DOUBLE_EQ(r.tasks[0].distance, 190.0);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 5 + 5 + 190.0);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, ((5 - 5) + (10 - 0)) / 2.0);
  EXPECT_DOUBLE_EQ(*r.metrics.distance_per_task, (5 + 190) / 2.0);
  EXPECT_DOUBLE_EQ(*r.metrics.fleet_distance_per_task, 200.0 / 2);
  EXPECT_DOUBLE_EQ(*r.metrics.utility_achieved, (1.0 / 5 + 1.0 / 190) / 2);
  EXPECT_EQ(r.metrics.messages, 2 + 2);
  // the targets in order: T0 at 0, T1 at 5, T0 at 10
  std::vector<std::pair<int, int>> targets;
  for (const TraceEvent& e : rec.events) {
    if (e.kind == TraceKind::TargetSet) targets.push_back({e.cycle, e.task->value});
  }
  EXPECT_EQ(targets, (std::vector<std::pair<int, int>>{{0, 0}, {5, 1}, {10, 0}}));
}

// energy: UF does not take a task beyond its energy, RS does (and stops when empty), KS's
// oracle does not plan it (star weight 30 > capacity 20)
TEST(SimEnergy, EachAllocatorAgainstAnOutOfEnergyTask) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(0.0, {130, 100}, 1, kBomb);
  const Scenario s = b.build();
  SimOptions o;
  o.endurance = 20.0;
  const RunResult uf = run(s, data(), AllocatorKind::Utility, o, 1);
  EXPECT_EQ(uf.metrics.tasks_completed, 0);
  EXPECT_DOUBLE_EQ(uf.robots[0].distance_moved, 0.0);
  EXPECT_DOUBLE_EQ(uf.robots[0].energy_left, 20.0);
  EXPECT_FALSE(uf.metrics.reactivity);
  EXPECT_FALSE(uf.metrics.distance_per_task);
  EXPECT_FALSE(uf.metrics.fleet_distance_per_task);
  EXPECT_FALSE(uf.metrics.utility_achieved);
  EXPECT_DOUBLE_EQ(*uf.metrics.pct_complete, 0.0);

  const RunResult rs = run(s, data(), AllocatorKind::Random, o, 1);
  EXPECT_EQ(rs.metrics.tasks_completed, 0);
  EXPECT_DOUBLE_EQ(rs.robots[0].distance_moved, 20.0);
  EXPECT_DOUBLE_EQ(rs.robots[0].energy_left, 0.0);

  const RunResult ks = run(s, data(), AllocatorKind::Knapsack, o, 1);
  EXPECT_DOUBLE_EQ(ks.robots[0].distance_moved, 0.0);
  EXPECT_EQ(count(ks.metrics, MessageType::TaskList), 1);
}

// a task at the robot's own position: distance 0, floored at 1 in utility achieved
TEST(SimMetrics, UtilityAchievedFloorsDistanceAtOne) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(0.0, {100, 100}, 2, kBomb);
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 1);
  EXPECT_DOUBLE_EQ(r.tasks[0].distance, 0.0);
  EXPECT_DOUBLE_EQ(*r.metrics.utility_achieved, (1.0 / 2) / 1.0);
}

// fairness: T1 (p 2) is completed while T0 (p 1, nobody can do it) is active and never done:
// inverted. T2 (p 1) is not (nothing is strictly more important).
TEST(SimMetrics, FairnessCountsInvertedTasks) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(0.0, {105, 100}, 1, kChemical);
  b.task(0.0, {110, 100}, 2, kBomb);
  b.task(0.0, {300, 100}, 1, kBomb);
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, SimOptions{}, 1);
  ASSERT_EQ(r.metrics.tasks_completed, 2);
  EXPECT_DOUBLE_EQ(*r.metrics.fairness, ((1.0 / 2 + 1.0) - 1.0 / 2) / (1.0 + 1.0 / 2 + 1.0));
  EXPECT_DOUBLE_EQ(*r.metrics.pct_complete, 100.0 * 2 / 3);
}

// with no task, % complete and fairness are 0/0: undefined, as the per-task metrics are (not
// 100% and fair, which would rank an empty scenario above every real one)
TEST(SimMetrics, NoTasksLeavesEveryRatioUndefined) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  const Scenario s = b.build();
  for (AllocatorKind k :
       {AllocatorKind::Utility, AllocatorKind::Random, AllocatorKind::ContractNet, AllocatorKind::Knapsack}) {
    SCOPED_TRACE(std::string(to_string(k)));
    const RunResult r = run(s, data(), k, SimOptions{}, 1);
    EXPECT_EQ(r.metrics.tasks_total, 0);
    EXPECT_EQ(r.metrics.tasks_completed, 0);
    EXPECT_FALSE(r.metrics.pct_complete) << *r.metrics.pct_complete;
    EXPECT_FALSE(r.metrics.fairness) << *r.metrics.fairness;
    EXPECT_FALSE(r.metrics.reactivity);
    EXPECT_FALSE(r.metrics.distance_per_task);
    EXPECT_FALSE(r.metrics.fleet_distance_per_task);
    EXPECT_FALSE(r.metrics.utility_achieved);
  }
  const RunResult r = run(s, data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_EQ(r.metrics.messages, 0);
  EXPECT_EQ(r.metrics.cycles_run, 0 + 1);  // the entry at cycle 0 was the last thing that happened
  EXPECT_LT(r.cycles_simulated, SimOptions{}.max_cycles);
}

// a task that never appears (after the horizon) is still a task of the scenario: 0% complete and
// fairness 0, both defined
TEST(SimMetrics, TaskAfterTheHorizonIsDefinedAndNotComplete) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(50.0, {110, 100}, 1, kBomb);
  SimOptions o;
  o.max_cycles = 10;
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, o, 1);
  EXPECT_FALSE(r.tasks[0].appear_cycle);
  ASSERT_TRUE(r.metrics.pct_complete);
  EXPECT_DOUBLE_EQ(*r.metrics.pct_complete, 0.0);
  ASSERT_TRUE(r.metrics.fairness);
  EXPECT_DOUBLE_EQ(*r.metrics.fairness, 0.0);
}

// ---------------------------------------------------------------------------------------------
// CNP

// the auction opens at 2 and closes at 2 + 10: award, accept, begin; the task is then 30 away
TEST(SimCNP, OneRobotOneTask) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(2.0, {130, 100}, 1, kBomb);
  const RunResult r = run(b.build(), data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  EXPECT_EQ(*r.tasks[0].start_cycle, 2 + 10);
  EXPECT_EQ(*r.tasks[0].completion_cycle, 2 + 10 + 30);
  EXPECT_DOUBLE_EQ(*r.metrics.reactivity, 10.0);
  for (MessageType t : {MessageType::CallForProposals, MessageType::Bid, MessageType::Award, MessageType::Accept,
                        MessageType::Begin, MessageType::CompletionReport}) {
    EXPECT_EQ(count(r.metrics, t), 1) << to_string(t);
  }
  EXPECT_EQ(r.metrics.messages, 6);
}

// two auctions close together: T0 goes to R0; R0 is the best bidder for T1 too but now busy, so
// it rejects and the award goes to the next bidder R1
TEST(SimCNP, BusyRobotRejectsAndNextBidderWins) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {300, 100}, kBomb, 1.0);
  b.task(2.0, {110, 100}, 1, kBomb);  // 10 from R0, 190 from R1
  b.task(2.0, {120, 100}, 1, kBomb);  // 20 from R0, 180 from R1
  const RunResult r = run(b.build(), data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{0});
  EXPECT_EQ(*r.tasks[0].completion_cycle, 12 + 10);
  EXPECT_EQ(*r.tasks[1].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[1].start_cycle, 12);
  EXPECT_EQ(*r.tasks[1].completion_cycle, 12 + 180);
  EXPECT_EQ(count(r.metrics, MessageType::CallForProposals), 2 * 2);
  EXPECT_EQ(count(r.metrics, MessageType::Bid), 2 * 2);
  EXPECT_EQ(count(r.metrics, MessageType::Award), 1 + 2);
  EXPECT_EQ(count(r.metrics, MessageType::Accept), 2);
  EXPECT_EQ(count(r.metrics, MessageType::Reject), 1);
  EXPECT_EQ(count(r.metrics, MessageType::Begin), 2);
  EXPECT_EQ(count(r.metrics, MessageType::CompletionReport), 2);
  EXPECT_EQ(r.metrics.messages, 4 + 4 + 3 + 2 + 1 + 2 + 2);
}

// nobody can take T0 (CHEMICAL): it is re-announced every period to the horizon. Openings at
// 2, 12, ..., the last <= H - 1; R1 enters at 5 and gets the call of the open auction
TEST(SimCNP, UnassignableTaskIsReannouncedEveryPeriod) {
  for (int horizon : {100, 1000, 1003}) {
    for (bool early : {true, false}) {
      ScenarioBuilder b;
      b.robot(0.0, {100, 100}, kBomb, 1.0);
      b.task(2.0, {110, 100}, 1, kChemical);
      b.robot(5.0, {200, 100}, kBomb, 1.0);
      SimOptions o;
      o.max_cycles = horizon;
      o.early_stop = early;
      const RunResult r = run(b.build(), data(), AllocatorKind::ContractNet, o, 1);
      const int openings = (horizon - 1 - 2) / 10 + 1;
      const int last_opening = 2 + 10 * (openings - 1);
      // first opening: R0 only; R1 on entry; every re-opening: both
      EXPECT_EQ(count(r.metrics, MessageType::CallForProposals), 1 + 1 + 2 * (openings - 1)) << horizon;
      EXPECT_EQ(r.metrics.messages, 1 + 1 + 2 * (openings - 1));
      EXPECT_EQ(r.metrics.cycles_run, last_opening + 1);
      if (early) {
        EXPECT_LT(r.cycles_simulated, horizon / 2);
      }
    }
  }
}

// a robot entering mid-auction gets the call, bids in that period and wins (it is closer)
TEST(SimCNP, RobotEnteringMidAuctionBidsAndWins) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(2.0, {400, 100}, 1, kBomb);  // 300 from R0: eligible, R0 bids at 2
  b.robot(5.0, {390, 100}, kBomb, 1.0);  // 10 away, bids at 5
  const RunResult r = run(b.build(), data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[0].completion_cycle, 12 + 10);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 0.0);
  EXPECT_EQ(count(r.metrics, MessageType::CallForProposals), 2);
  EXPECT_EQ(count(r.metrics, MessageType::Bid), 2);
  EXPECT_EQ(r.metrics.messages, 2 + 2 + 1 + 1 + 1 + 1);
}

// the winner fails on the way: without a completion timeout the task is lost; with one the
// contractor withdraws the award (a cancel to the failed robot) and auctions it again
TEST(SimCNP, FailedWinnerAndCompletionTimeout) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {100, 200}, kBomb, 1.0);
  b.task(0.0, {130, 100}, 1, kBomb);  // 30 from R0, sqrt(30^2 + 100^2) from R1
  b.fails(15.0, RobotId{0});
  const Scenario s = b.build();
  const RunResult lost = run(s, data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  EXPECT_EQ(lost.metrics.tasks_completed, 0);
  EXPECT_DOUBLE_EQ(lost.robots[0].distance_moved, 5.0);  // cycles 10..14
  EXPECT_TRUE(lost.robots[0].failed);
  EXPECT_EQ(lost.metrics.messages, 2 + 2 + 1 + 1 + 1);

  SimOptions o;
  o.cnp_completion_timeout = 150;  // longer than R1's trip, so only the failed award times out
  const RunResult again = run(s, data(), AllocatorKind::ContractNet, o, 1);
  ASSERT_EQ(again.metrics.tasks_completed, 1);
  EXPECT_EQ(*again.tasks[0].completed_by, RobotId{1});
  // begun at 10, withdrawn at 10 + 150, re-auctioned until 160 + 10, then ceil(104.4) = 105 cycles
  EXPECT_EQ(*again.tasks[0].start_cycle, 10 + 150 + 10);
  EXPECT_EQ(*again.tasks[0].completion_cycle,
            10 + 150 + 10 + static_cast<int>(std::ceil(std::sqrt(30.0 * 30.0 + 100.0 * 100.0))));
  EXPECT_EQ(count(again.metrics, MessageType::Cancel), 1);
  EXPECT_EQ(count(again.metrics, MessageType::CallForProposals), 2 + 2);
  EXPECT_EQ(count(again.metrics, MessageType::Bid), 2 + 1);  // the failed robot does not bid
  EXPECT_EQ(again.metrics.messages, 4 + 3 + 2 + 2 + 2 + 1 + 1);
}

// the awarded robot failed after it bid: it answers nothing, no reject is sent or counted, and
// the award moves to the next bidder in the same cycle (docs/model.md#contract-net-protocol-cnp)
TEST(SimCNP, AwardToAFailedBidderMovesOnWithoutAReject) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {100, 200}, kBomb, 1.0);
  b.task(0.0, {130, 100}, 1, kBomb);  // both bid at 0; R0's bid is the higher
  b.fails(5.0, RobotId{0});           // before the close at 10
  const RunResult r = run(b.build(), data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  ASSERT_EQ(r.metrics.tasks_completed, 1);
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[0].start_cycle, 10);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 0.0);
  EXPECT_EQ(count(r.metrics, MessageType::Bid), 2);
  EXPECT_EQ(count(r.metrics, MessageType::Reject), 0);
  EXPECT_EQ(count(r.metrics, MessageType::Accept), 1);
  // the contractor does not know of the failure: its award to R0 is sent and counted
  EXPECT_EQ(count(r.metrics, MessageType::Award), 2);
  EXPECT_EQ(count(r.metrics, MessageType::Begin), 1);
}

// an auction nobody takes opens again at most cnp_reopen_limit times, then the task is given up:
// T0 (CHEMICAL) opens at 2 (a call to R0; R1 gets it on entry at 5), then every 10 cycles
TEST(SimCNP, ReopenLimitGivesUpATaskNobodyTakes) {
  for (int limit : {0, 1, 3}) {
    ScenarioBuilder b;
    b.robot(0.0, {100, 100}, kBomb, 1.0);
    b.task(2.0, {110, 100}, 1, kChemical);
    b.robot(5.0, {200, 100}, kBomb, 1.0);
    SimOptions o;
    o.cnp_reopen_limit = limit;
    const RunResult r = run(b.build(), data(), AllocatorKind::ContractNet, o, 1);
    EXPECT_EQ(count(r.metrics, MessageType::CallForProposals), 1 + 1 + 2 * limit) << limit;
    EXPECT_EQ(r.metrics.messages, 1 + 1 + 2 * limit) << limit;
    // the last opening (at 2 + 10 limit) is the last thing that happens after R1's entry at 5;
    // giving the task up sends nothing
    EXPECT_EQ(r.metrics.cycles_run, std::max(5, 2 + 10 * limit) + 1) << limit;
  }
  SimOptions bad;
  bad.cnp_reopen_limit = -2;
  EXPECT_THROW(bad.validate(), Error);
}

// a task beyond a robot's remaining energy: with the check (the default) it never bids; with
// cnp_energy_check off it bids, wins, sets off and stops when its energy runs out
TEST(SimCNP, BidEnergyCheck) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.task(0.0, {200, 100}, 1, kBomb);  // 100 away
  SimOptions o;
  o.endurance = 60.0;
  o.max_cycles = 300;
  const RunResult checked = run(b.build(), data(), AllocatorKind::ContractNet, o, 1);
  EXPECT_EQ(count(checked.metrics, MessageType::Bid), 0);
  EXPECT_DOUBLE_EQ(checked.robots[0].distance_moved, 0.0);
  o.cnp_energy_check = false;
  const RunResult ignored = run(b.build(), data(), AllocatorKind::ContractNet, o, 1);
  EXPECT_EQ(count(ignored.metrics, MessageType::Bid), 1);
  EXPECT_EQ(count(ignored.metrics, MessageType::Begin), 1);
  EXPECT_EQ(ignored.metrics.tasks_completed, 0);
  EXPECT_DOUBLE_EQ(ignored.robots[0].distance_moved, 60.0);
  EXPECT_DOUBLE_EQ(ignored.robots[0].energy_left, 0.0);
}

// ---------------------------------------------------------------------------------------------
// the five events (docs/model.md#events)

Scenario two_robots_and(const std::function<void(ScenarioBuilder&)>& add) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {300, 100}, kBomb, 1.0);
  add(b);
  return b.build();
}

TEST(SimEvents, GeneratedTaskIsAnnouncedByTheRobot) {
  const Scenario s = two_robots_and([](ScenarioBuilder& b) { b.generated(1.0, RobotId{0}, {120, 100}, 1, kBomb); });
  // UF: to the broadcaster and R1 (2); both chase it, R0 (20 away) completes at 1 + 20 and tells
  // the broadcaster and R1 (2) before R1 moves in that cycle: R1 moved in cycles 1..20
  const RunResult uf = run(s, data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_EQ(*uf.tasks[0].completed_by, RobotId{0});
  EXPECT_EQ(*uf.tasks[0].completion_cycle, 1 + 20);
  EXPECT_DOUBLE_EQ(uf.robots[1].distance_moved, 20.0);
  EXPECT_DOUBLE_EQ(*uf.metrics.fleet_distance_per_task, (20.0 + 20.0) / 1);
  EXPECT_EQ(count(uf.metrics, MessageType::TaskAnnounce), 2);
  EXPECT_EQ(uf.metrics.messages, 2 + 2);
  // CNP: to the contractor (1), calls to both (2), both bid (2), award, accept, begin at 11
  const RunResult cnp = run(s, data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  EXPECT_EQ(*cnp.tasks[0].completion_cycle, 11 + 20);
  EXPECT_EQ(cnp.metrics.messages, 1 + 2 + 2 + 3 + 1);
}

TEST(SimEvents, TransmittedTaskIsRelayedOrKeptPrivate) {
  const Scenario s =
      two_robots_and([](ScenarioBuilder& b) { b.transmitted(1.0, RobotId{1}, {300, 120}, 1, kBomb); });
  // relayed: transmit (1), relay (1), the broadcaster announces it to both (2); R1 (20 away)
  // completes at 21; R0 acts before R1 so it moved in cycles 1..21
  const RunResult uf = run(s, data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_EQ(*uf.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*uf.tasks[0].completion_cycle, 1 + 20);
  EXPECT_DOUBLE_EQ(uf.robots[0].distance_moved, 21.0);
  EXPECT_EQ(count(uf.metrics, MessageType::TaskTransmit), 1);
  EXPECT_EQ(count(uf.metrics, MessageType::TaskRelay), 1);
  EXPECT_EQ(uf.metrics.messages, 1 + 1 + 2 + 2);
  // private: only R1 knows; R0 never moves
  SimOptions priv;
  priv.transmitted_private = true;
  const RunResult p = run(s, data(), AllocatorKind::Utility, priv, 1);
  EXPECT_EQ(*p.tasks[0].completion_cycle, 1 + 20);
  EXPECT_DOUBLE_EQ(p.robots[0].distance_moved, 0.0);
  EXPECT_EQ(p.metrics.messages, 1 + 2);
  // CNP private: R1 takes it itself at once; relayed: auctioned, begun at 11
  const RunResult cp = run(s, data(), AllocatorKind::ContractNet, priv, 1);
  EXPECT_EQ(*cp.tasks[0].start_cycle, 1);
  EXPECT_EQ(*cp.tasks[0].completion_cycle, 1 + 20);
  EXPECT_EQ(cp.metrics.messages, 1 + 1);
  const RunResult cr = run(s, data(), AllocatorKind::ContractNet, SimOptions{}, 1);
  EXPECT_EQ(*cr.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*cr.tasks[0].completion_cycle, 11 + 20);
  EXPECT_EQ(cr.metrics.messages, 1 + 1 + 2 + 2 + 3 + 1);
}

TEST(SimEvents, FailedRobotStopsSilentlyItsTaskStaysActive) {
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, kBomb, 1.0);
  b.robot(0.0, {230, 100}, kBomb, 1.0);
  b.task(0.0, {130, 100}, 1, kBomb);  // 30 from R0, 100 from R1
  b.fails(5.0, RobotId{0});
  const RunResult r = run(b.build(), data(), AllocatorKind::Utility, SimOptions{}, 1);
  EXPECT_TRUE(r.robots[0].failed);
  EXPECT_DOUBLE_EQ(r.robots[0].distance_moved, 5.0);  // cycles 0..4
  EXPECT_EQ(*r.tasks[0].completed_by, RobotId{1});
  EXPECT_EQ(*r.tasks[0].completion_cycle, 0 + 100);
  // announce to both (2); the completion to the broadcaster and R0 (entered, failed: nobody knows)
  EXPECT_EQ(r.metrics.messages, 2 + 2);
}

}  // namespace
}  // namespace dta
