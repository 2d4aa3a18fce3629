// Robot policies (sim/robot_policy.h): a policy written against the view reproduces the utility
// robot exactly; its messages are counted and delivered as every message is; bad decisions are
// errors naming the robot and cycle.
#include "sim/robot_policy.h"

#include <gtest/gtest.h>

#include <string>

#include "model/error.h"
#include "sim/sim_test_util.h"
#include "sim/simulation.h"

namespace dta {
namespace {

using testing::data;

// docs/model.md#utility-robot-uf written as a policy: the active known task of highest U > 0,
// ties (within the tolerance) to the lower id
class UfPolicy final : public RobotPolicy {
 public:
  PolicyDecision decide(const PolicyView& v) override {
    ++decisions;
    const UtilityFunction& f = v.utility->function();
    PolicyDecision d;
    double best = 0.0;
    for (const PolicyTask& t : v.tasks) {
      if (t.status != PolicyTaskStatus::Active || !t.suitable) continue;
      const double dist = travel_distance(v.self.position, t.info.position);
      if (!(dist <= f.params().d_max) || !(dist <= v.self.energy)) continue;
      const double u = f.params().weights.proximity * f.proximity(dist) +
                       f.static_part(v.capabilities, t.info.required, t.info.priority);
      if (d.target ? u > best + kUtilityTieTolerance : u > 0.0) {
        d.target = t.info.id;
        best = u;
      }
    }
    return d;
  }
  long decisions = 0;
};

TEST(RobotPolicy, UtilityPolicyEqualsUf) {
  Rng rng(2024);
  for (int k = 0; k < 60; ++k) {
    testing::RandomScenarioOptions o;
    o.robots = 1 + k % 6;
    o.tasks = 5 + k % 25;
    o.homogeneous = k % 4 == 0;
    const Scenario s = testing::random_scenario(rng, o);
    SimOptions options;
    options.message_loss = k % 3 == 0 ? 0.1 : 0.0;
    options.transmitted_private = k % 5 == 0;
    testing::Recorder built_in_trace, policy_trace;
    const RunResult a = run(s, data(), AllocatorKind::Utility, options, 7, &built_in_trace);
    UfPolicy policy;
    const RunResult b = run_policy(s, data(), policy, options, 7, &policy_trace);
    SCOPED_TRACE("scenario " + std::to_string(k));
    testing::expect_same(a, b);
    EXPECT_EQ(testing::hash_run(a, built_in_trace.events),
              testing::hash_run(b, policy_trace.events));
    if (a.metrics.tasks_completed > 0) {
      EXPECT_GT(policy.decisions, 0);
    }
  }
}

// every robot chases the lowest active id and tells the others with an intent; the others skip
// a task claimed by someone else
class ClaimPolicy final : public RobotPolicy {
 public:
  PolicyDecision decide(const PolicyView& v) override {
    PolicyDecision d;
    for (const PolicyTask& t : v.tasks) {
      if (t.status != PolicyTaskStatus::Active || !t.suitable) continue;
      if (t.claimed_by && *t.claimed_by != v.robot) {
        ++skipped_claims;
        continue;
      }
      d.target = t.info.id;
      break;
    }
    if (d.target && d.target != v.target)
      d.messages.push_back(PolicySend{MessageType::Intent, std::nullopt, *d.target, 3.5});
    for (const PolicyMessage& m : v.inbox) {
      if (m.type == MessageType::Intent) {
        ++intents_heard;
        EXPECT_EQ(3.5, m.value);
        EXPECT_EQ(Party::Robot, m.from.party);
      }
    }
    return d;
  }
  int skipped_claims = 0;
  int intents_heard = 0;
};

TEST(RobotPolicy, MessagesAreCountedAndDelivered) {
  const Scenario s = testing::two_robots_three_tasks();
  ClaimPolicy policy;
  const RunResult r = run_policy(s, data(), policy, SimOptions{}, 1);
  const Metrics& m = r.metrics;
  // each intent goes to the one other robot; every delivery counts
  EXPECT_GT(testing::count(m, MessageType::Intent), 0);
  EXPECT_EQ(policy.intents_heard, testing::count(m, MessageType::Intent));
  EXPECT_GT(policy.skipped_claims, 0);
  EXPECT_EQ(3, m.tasks_completed);
  std::int64_t sum = 0;
  for (std::int64_t c : m.messages_by_type) sum += c;
  EXPECT_EQ(m.messages, sum);
  // the utility robot's own messages are there too: 3 announcements to 2 robots, completions
  EXPECT_EQ(6, testing::count(m, MessageType::TaskAnnounce));
  EXPECT_EQ(6, testing::count(m, MessageType::TaskCompleted));
}

class FixedPolicy final : public RobotPolicy {
 public:
  explicit FixedPolicy(PolicyDecision d) : d_(std::move(d)) {}
  PolicyDecision decide(const PolicyView&) override { return d_; }

 private:
  PolicyDecision d_;
};

std::string error_of(RobotPolicy& policy) {
  try {
    run_policy(testing::two_robots_three_tasks(), data(), policy, SimOptions{}, 1);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RobotPolicy, BadDecisionsAreErrors) {
  FixedPolicy unknown(PolicyDecision{TaskId{9}, {}});
  EXPECT_EQ("robot policy: robot 0 at cycle 0: target task 9 is not an active task of its view",
            error_of(unknown));
  FixedPolicy list_type(PolicyDecision{
      std::nullopt, {PolicySend{MessageType::TaskList, std::nullopt, TaskId{0}, 0}}});
  EXPECT_EQ(
      "robot policy: robot 0 at cycle 0: cannot send a task_list message (task_announce, "
      "task_completed, "
      "bid or intent)",
      error_of(list_type));
  FixedPolicy unknown_task(
      PolicyDecision{std::nullopt, {PolicySend{MessageType::Bid, std::nullopt, TaskId{7}, 0}}});
  EXPECT_EQ("robot policy: robot 0 at cycle 0: message about task 7, which is not in its view",
            error_of(unknown_task));
  FixedPolicy to_self(
      PolicyDecision{std::nullopt, {PolicySend{MessageType::Bid, RobotId{0}, TaskId{0}, 0}}});
  EXPECT_EQ("robot policy: robot 0 at cycle 0: message to robot 0, not another robot",
            error_of(to_self));
}

// a task completed by another robot shows as completed in the view, one found gone as gone
TEST(RobotPolicy, ViewKeepsCompletedTasks) {
  class Watch final : public RobotPolicy {
   public:
    PolicyDecision decide(const PolicyView& v) override {
      PolicyDecision d;
      for (const PolicyTask& t : v.tasks) {
        if (t.status == PolicyTaskStatus::Completed) ++completed_seen;
        if (t.status == PolicyTaskStatus::Active && t.suitable && !d.target) d.target = t.info.id;
      }
      return d;
    }
    int completed_seen = 0;
  } watch;
  const RunResult r = run_policy(testing::two_robots_three_tasks(), data(), watch, SimOptions{}, 1);
  EXPECT_EQ(3, r.metrics.tasks_completed);
  EXPECT_GT(watch.completed_seen, 0);
}

}  // namespace
}  // namespace dta
