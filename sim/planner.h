// The central planners of the literature's baselines (docs/model.md#allocators-beyond-the-study): `greedy` and `hungarian`.
//
// One central planner knows every active task and every working robot's position, energy and
// capabilities (a fleet-tracking assumption: position reports are not counted as messages).
// On every event - a task appears (or is relayed / generated), a robot reports a completion,
// a robot enters or fails - it re-plans at the next coordinator step (docs/model.md#one-cycle step 2, the
// same cycle for scenario steps, the next cycle for a completion made during the robots' turn)
// and tells each robot whose assignment changed. Robots follow their assignment and nothing
// else; an assignment replaces the previous one (pre-emption is allowed).
//
//   greedy:    repeatedly the (robot, task) pair of highest utility U(a,t) (docs/model.md#utility-function; ties to the
//              lower robot id, then the lower task id) among robots and tasks still free, until
//              no eligible pair (U > 0, suitable, within D_max and the robot's energy) is left.
//              Reference: the sequential greedy assignment of B. P. Gerkey and M. J. Mataric,
//              "A formal analysis and taxonomy of task allocation in multi-robot systems",
//              IJRR 23(9), 2004 (the "Greedy" ST-SR-IA algorithm).
//   hungarian: the linear assignment of docs/model.md#assignment-model solved exactly (solvers/assignment.h) over
//              robots x active tasks, eligible pairs only. Cost (SimOptions::hungarian_cost):
//              NegatedUtility ("utility", default) maximises the summed U(a,t) and lets a robot stay idle;
//              Distance ("distance") assigns as many pairs as possible, then the least summed distance.
//              Reference: H. W. Kuhn, "The Hungarian method for the assignment problem",
//              Naval Research Logistics Quarterly 2, 1955.
//
// Messages (docs/model.md#messages, each delivery to one recipient counts 1):
//   assign            planner -> the robot whose task changed (carries the task)
//   unassign          planner -> a robot that had a task and now has none
//   task_completed    robot -> planner, when it completes its task
//   task_announce     robot -> planner, a task it spotted (a `generates` step)
//   task_relay        robot -> planner, a task a user transmitted to it (always relayed)
// Parameters: SimOptions::hungarian_cost (default NegatedUtility); the utility function of SimOptions.
//
//   std::vector<dta::PlanRobot> robots = ...;  std::vector<dta::TaskInfo> tasks = ...;
//   std::vector<int> pick = dta::plan_greedy(robots, tasks, f);   // pick[i]: task index or -1
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "model/utility.h"
#include "sim/coordinators.h"
#include "sim/robot_api.h"
#include "sim/run.h"

namespace dta {

// a working robot as the planner sees it
struct PlanRobot {
  RobotId id;
  CapabilitySet capabilities;
  Vec2 position;
  double energy = 0.0;  // distance it may still travel
};

// U(a,t) of an eligible pair, nullopt if the pair is not eligible (or U <= 0)
std::optional<double> pair_utility(const UtilityFunction& f, const PlanRobot& robot, const TaskInfo& task);

// sequential greedy: result[i] is the index into tasks given to robots[i], or -1
std::vector<int> plan_greedy(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                             const UtilityFunction& f);
// the optimal linear assignment (docs/model.md#assignment-model) under the cost; result as plan_greedy's
std::vector<int> plan_optimal(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                              const UtilityFunction& f, AssignmentCost cost);
// the instantaneous objective: the summed U(a,t) of the assigned pairs
double assignment_utility(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                          const UtilityFunction& f, const std::vector<int>& pick);

// what the planner may read of the fleet: the robots present and not failed, in id order
class FleetView {
 public:
  virtual ~FleetView() = default;
  virtual std::vector<PlanRobot> working_robots() const = 0;
};

enum class PlanMethod { Greedy, Hungarian };

class CentralPlanner final : public Coordinator {
 public:
  // fleet and f must outlive the planner
  CentralPlanner(PlanMethod method, AssignmentCost cost, const FleetView* fleet, const UtilityFunction* f)
      : method_(method), cost_(cost), fleet_(fleet), f_(f) {}

  void task_appears(const TaskInfo& task, int cycle, Outbox& out) override;
  void robot_enters(RobotId robot, int cycle, Outbox& out) override;
  void robot_fails(RobotId robot, int cycle, Outbox& out) override;
  void receive(const Message& message, int cycle, Outbox& out) override;
  bool act(int cycle, Outbox& out) override;
  // it acts only on events, each of which marks the cycle active
  std::optional<int> next_wakeup(int) const override { return std::nullopt; }

  // re-plans done so far
  int plans() const { return plans_; }

 private:
  struct Given {
    RobotId robot;
    TaskId task;
  };
  void add(const TaskInfo& task);

  PlanMethod method_;
  AssignmentCost cost_;
  const FleetView* fleet_;
  const UtilityFunction* f_;
  std::vector<TaskInfo> active_;  // believed active, by id
  std::vector<TaskId> done_;      // reported complete, by id
  std::vector<Given> given_;      // the last assignment sent, by robot id
  bool dirty_ = false;            // an event since the last plan
  int plans_ = 0;
};

// The robot side of a central party at Party::Planner (the planner here, the auctioneer of
// sim/ssi.h): it relays every task transmitted to it (transmitted_private does not apply) and
// announces every task it generates to that party, and pursues the task current() names.
// Everything else it receives goes to take().
class CentralRobotAgent : public RobotAgent {
 public:
  explicit CentralRobotAgent(const AgentConfig& c) : config_(c) {}

  void receive(const Message& m, Outbox& out) final {
    if (m.type == MessageType::TaskTransmit) {
      out.send(to_center(MessageType::TaskRelay, m.task));
    } else {
      take(m);
    }
  }
  void generate(const TaskInfo& task, Outbox& out) final { out.send(to_center(MessageType::TaskAnnounce, task)); }
  std::optional<TaskId> target() const final {
    const TaskInfo* t = current();
    if (t == nullptr) return std::nullopt;
    return t->id;
  }
  std::optional<Vec2> target_position() const final {
    const TaskInfo* t = current();
    if (t == nullptr) return std::nullopt;
    return t->position;
  }

 protected:
  // a message from the central party (no reply goes out)
  virtual void take(const Message& m) = 0;
  // the task it pursues now, nullptr if none
  virtual const TaskInfo* current() const = 0;
  // a message from this robot to the central party
  Message to_center(MessageType type, const TaskInfo& task) const {
    return make_message(type, Address::of(config_.id), Address::planner(), task);
  }
  const AgentConfig& config() const { return config_; }

 private:
  AgentConfig config_;
};

// the robot side: follows assign / unassign, reports completions, relays what it learns
std::unique_ptr<RobotAgent> make_planned_agent(const AgentConfig& config);

}  // namespace dta
