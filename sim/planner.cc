#include "sim/planner.h"

#include <algorithm>

#include "model/error.h"
#include "solvers/assignment.h"

namespace dta {

namespace {

bool by_id(const TaskInfo& a, TaskId b) { return a.id < b; }

}  // namespace

// ---------------------------------------------------------------------------------------------
// the plans

std::optional<double> pair_utility(const UtilityFunction& f, const PlanRobot& robot, const TaskInfo& task) {
  const double d = travel_distance(robot.position, task.position);
  const UtilityTerms t = f.evaluate(robot.capabilities, task.required, task.priority, d, robot.energy);
  if (t.eligibility != Eligibility::Eligible || !(t.total > 0.0)) return std::nullopt;
  return t.total;
}

std::vector<int> plan_greedy(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                             const UtilityFunction& f) {
  const std::size_t n = robots.size(), m = tasks.size();
  std::vector<std::optional<double>> u(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) u[i * m + j] = pair_utility(f, robots[i], tasks[j]);
  }
  std::vector<int> pick(n, -1);
  std::vector<char> robot_free(n, 1), task_free(m, 1);
  // one pair per round: the highest utility; ties to the lower robot id, then the lower task id
  // (robots and tasks come in id order, so a strict improvement beyond the tolerance is needed)
  for (;;) {
    std::optional<std::size_t> bi, bj;
    double best = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!robot_free[i]) continue;
      for (std::size_t j = 0; j < m; ++j) {
        const std::optional<double>& v = u[i * m + j];
        if (!task_free[j] || !v) continue;
        if (!bi || *v > best + kUtilityTieTolerance) {
          bi = i;
          bj = j;
          best = *v;
        }
      }
    }
    if (!bi) break;
    pick[*bi] = static_cast<int>(*bj);
    robot_free[*bi] = 0;
    task_free[*bj] = 0;
  }
  return pick;
}

std::vector<int> plan_optimal(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                              const UtilityFunction& f, AssignmentCost cost) {
  const int n = static_cast<int>(robots.size()), m = static_cast<int>(tasks.size());
  std::vector<int> pick(robots.size(), -1);
  if (n == 0 || m == 0) return pick;
  // columns: the tasks, then one "idle" column per robot so that every robot may stay free
  solvers::AssignmentInstance lap;
  lap.rows = n;
  lap.cols = m + n;
  lap.cost.assign(static_cast<std::size_t>(lap.rows) * static_cast<std::size_t>(lap.cols), 0.0);
  lap.forbidden.assign(lap.cost.size(), false);
  double total_distance = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * static_cast<std::size_t>(lap.cols) + static_cast<std::size_t>(j);
      const std::optional<double> v = pair_utility(f, robots[static_cast<std::size_t>(i)], tasks[static_cast<std::size_t>(j)]);
      if (!v) {
        lap.forbidden[k] = true;
        continue;
      }
      if (cost == AssignmentCost::NegatedUtility) {
        lap.cost[k] = -*v;
      } else {
        lap.cost[k] = travel_distance(robots[static_cast<std::size_t>(i)].position, tasks[static_cast<std::size_t>(j)].position);
        total_distance += lap.cost[k];
      }
    }
  }
  // idle costs 0 against -U < 0; against distances, more than every distance together, so the
  // most pairs come first and the least distance second
  const double idle = cost == AssignmentCost::NegatedUtility ? 0.0 : 1.0 + total_distance;
  for (int i = 0; i < n; ++i) {
    for (int j = m; j < m + n; ++j) {
      lap.cost[static_cast<std::size_t>(i) * static_cast<std::size_t>(lap.cols) + static_cast<std::size_t>(j)] = idle;
    }
  }
  const solvers::AssignmentResult r = solvers::solve_assignment(lap);
  // Feasible (optimality not certified in floating point) still gives a complete assignment
  if (r.status == solvers::SolveStatus::Infeasible) throw Error("hungarian: the assignment with idle columns is always feasible");
  for (int i = 0; i < n; ++i) {
    const int c = r.row_to_col[static_cast<std::size_t>(i)];
    pick[static_cast<std::size_t>(i)] = c < m ? c : -1;
  }
  return pick;
}

double assignment_utility(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                          const UtilityFunction& f, const std::vector<int>& pick) {
  double sum = 0.0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (pick[i] < 0) continue;
    if (const std::optional<double> v = pair_utility(f, robots[i], tasks[static_cast<std::size_t>(pick[i])])) sum += *v;
  }
  return sum;
}

// ---------------------------------------------------------------------------------------------
// the planner

void CentralPlanner::add(const TaskInfo& task) {
  if (std::binary_search(done_.begin(), done_.end(), task.id)) return;
  auto it = std::lower_bound(active_.begin(), active_.end(), task.id, by_id);
  if (it != active_.end() && it->id == task.id) return;
  active_.insert(it, task);
  dirty_ = true;
}

void CentralPlanner::task_appears(const TaskInfo& task, int, Outbox&) { add(task); }

void CentralPlanner::robot_enters(RobotId, int, Outbox&) { dirty_ = true; }

void CentralPlanner::robot_fails(RobotId robot, int, Outbox&) {
  // a failed robot hears nothing more; its task is free again
  std::erase_if(given_, [&](const Given& g) { return g.robot == robot; });
  dirty_ = true;
}

void CentralPlanner::receive(const Message& m, int, Outbox&) {
  switch (m.type) {
    case MessageType::TaskCompleted: {
      auto it = std::lower_bound(active_.begin(), active_.end(), m.task.id, by_id);
      if (it != active_.end() && it->id == m.task.id) active_.erase(it);
      auto d = std::lower_bound(done_.begin(), done_.end(), m.task.id);
      if (d == done_.end() || *d != m.task.id) done_.insert(d, m.task.id);
      // the robot has no task any more: nothing to withdraw from it
      std::erase_if(given_, [&](const Given& g) { return g.task == m.task.id; });
      dirty_ = true;
      break;
    }
    case MessageType::TaskAnnounce:  // a robot generated it
    case MessageType::TaskRelay:     // transmitted to a robot, relayed
      add(m.task);
      break;
    default:
      break;
  }
}

bool CentralPlanner::act(int, Outbox& out) {
  if (!dirty_) return false;
  dirty_ = false;
  ++plans_;
  const std::vector<PlanRobot> robots = fleet_->working_robots();
  const std::vector<int> pick =
      method_ == PlanMethod::Greedy ? plan_greedy(robots, active_, *f_) : plan_optimal(robots, active_, *f_, cost_);
  // tell the robots whose assignment changed, in id order
  std::vector<Given> next;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotId r = robots[i].id;
    auto old = std::find_if(given_.begin(), given_.end(), [&](const Given& g) { return g.robot == r; });
    if (pick[i] >= 0) {
      const TaskInfo& t = active_[static_cast<std::size_t>(pick[i])];
      next.push_back({r, t.id});
      if (old == given_.end() || old->task != t.id) out.send(make_message(MessageType::Assign, Address::planner(), Address::of(r), t));
    } else if (old != given_.end()) {
      TaskInfo t;
      t.id = old->task;
      for (const TaskInfo& a : active_) {
        if (a.id == old->task) t = a;
      }
      out.send(make_message(MessageType::Unassign, Address::planner(), Address::of(r), t));
    }
  }
  given_ = std::move(next);
  return false;
}

// ---------------------------------------------------------------------------------------------
// the robot side

namespace {

class PlannedAgent final : public CentralRobotAgent {
 public:
  explicit PlannedAgent(const AgentConfig& c) : CentralRobotAgent(c) {}

  void complete(const RobotSelf&, Outbox& out) override {
    if (!target_) return;
    out.send(to_center(MessageType::TaskCompleted, *target_));
    target_.reset();
  }
  void task_absent(const RobotSelf&) override { target_.reset(); }
  void decide(const RobotSelf&, Outbox&) override {}
  std::vector<TaskInfo> known_tasks() const override {
    if (!target_) return {};
    return {*target_};
  }

 private:
  void take(const Message& m) override {
    switch (m.type) {
      case MessageType::Assign:
        target_ = m.task;
        break;
      case MessageType::Unassign:
        if (target_ && target_->id == m.task.id) target_.reset();
        break;
      default:
        break;
    }
  }
  const TaskInfo* current() const override { return target_ ? &*target_ : nullptr; }

  std::optional<TaskInfo> target_;  // the task assigned
};

}  // namespace

std::unique_ptr<RobotAgent> make_planned_agent(const AgentConfig& config) { return std::make_unique<PlannedAgent>(config); }

}  // namespace dta
