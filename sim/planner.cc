#include "sim/planner.h"

#include <algorithm>
#include <limits>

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

namespace {

// pair_utility for many pairs: the same terms and the same sum (docs/model.md#utility-function),
// with S(a,t) and R(a,t) worked out once per pair of capability sets, and D(d) only for a pair
// that is suitable and within reach
class PairUtilities {
 public:
  explicit PairUtilities(const UtilityFunction& f) : f_(f), slot_(kSets * kSets, -1) {}

  std::optional<double> operator()(const PlanRobot& robot, const TaskInfo& task) {
    const Terms& s = terms(robot.capabilities, task.required);
    const UtilityParams& p = f_.params();
    if (!(s.suitability > 0.0)) return std::nullopt;
    const double d = travel_distance(robot.position, task.position);
    if (!(d <= p.d_max) || !(d <= robot.energy)) return std::nullopt;
    const UtilityWeights& w = p.weights;
    const double total = w.proximity * f_.proximity(d) +
                         (w.priority * f_.priority(task.priority) + w.suitability * s.suitability + w.rarity * s.rarity);
    if (!(total > 0.0)) return std::nullopt;
    return total;
  }

 private:
  static constexpr std::size_t kSets = 128;  // CapabilitySet holds 7 bits
  struct Terms {
    double suitability = 0.0;
    double rarity = 0.0;
  };
  const Terms& terms(CapabilitySet robot, CapabilitySet task) {
    int& k = slot_[static_cast<std::size_t>(robot.bits()) * kSets + task.bits()];
    if (k < 0) {
      k = static_cast<int>(terms_.size());
      terms_.push_back(Terms{f_.suitability(robot, task), f_.rarity(robot, task)});
    }
    return terms_[static_cast<std::size_t>(k)];
  }

  const UtilityFunction& f_;
  std::vector<int> slot_;  // [robot bits * 128 + task bits]: index into terms_, -1 not yet
  std::vector<Terms> terms_;
};

// The utilities of the eligible pairs (ineligible: -infinity) with block maxima, for finding the
// first pair in scan order (robot, then task) whose utility exceeds a threshold, among the
// robots and tasks still free. A taken task is struck out lazily: the maxima may overstate the
// free pairs' (never understate), and a search that meets a taken task strikes it and goes on.
class GreedyTable {
 public:
  static constexpr double kNone = -std::numeric_limits<double>::infinity();
  static constexpr std::size_t kBlock = 64;  // tasks per block of a row, rows per block of rows

  GreedyTable(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks, const UtilityFunction& f)
      : n_(robots.size()), m_(tasks.size()), blocks_((m_ + kBlock - 1) / kBlock),
        u_(n_ * m_, kNone), block_max_(n_ * blocks_, kNone), row_max_(n_, kNone),
        rows_max_((n_ + kBlock - 1) / kBlock, kNone), task_free_(m_, 1) {
    PairUtilities utility(f);
    for (std::size_t i = 0; i < n_; ++i) {
      for (std::size_t j = 0; j < m_; ++j) {
        if (const std::optional<double> v = utility(robots[i], tasks[j])) u_[i * m_ + j] = *v;
      }
      for (std::size_t b = 0; b < blocks_; ++b) refresh_block(i, b);
      refresh_row(i);
    }
    for (std::size_t rb = 0; rb < rows_max_.size(); ++rb) refresh_rows(rb);
  }

  // the first free pair after (i, j) in scan order with utility > thr (i == n: from the start)
  bool next(double thr, std::size_t& i, std::size_t& j) {
    if (i < n_ && row_max_[i] > thr) {
      if (const std::optional<std::size_t> k = first_in_row(i, j + 1, thr)) {
        j = *k;
        return true;
      }
    }
    for (std::size_t r = i < n_ ? i + 1 : 0; r < n_; ++r) {
      if (r % kBlock == 0 && !(rows_max_[r / kBlock] > thr)) {
        r += kBlock - 1;
        continue;
      }
      if (!(row_max_[r] > thr)) continue;
      if (const std::optional<std::size_t> k = first_in_row(r, 0, thr)) {
        i = r;
        j = *k;
        return true;
      }
    }
    return false;
  }

  double at(std::size_t i, std::size_t j) const { return u_[i * m_ + j]; }

  void take(std::size_t i, std::size_t j) {
    task_free_[j] = 0;
    row_max_[i] = kNone;  // the robot is no longer free
    refresh_rows(i / kBlock);
  }

 private:
  std::optional<std::size_t> first_in_row(std::size_t i, std::size_t from, double thr) {
    double* row = &u_[i * m_];
    bool struck = false;
    std::optional<std::size_t> found;
    for (std::size_t b = from / kBlock; b < blocks_ && !found; ++b) {
      if (!(block_max_[i * blocks_ + b] > thr)) continue;
      bool struck_here = false;
      const std::size_t end = std::min(m_, (b + 1) * kBlock);
      for (std::size_t j = std::max(from, b * kBlock); j < end; ++j) {
        if (!(row[j] > thr)) continue;
        if (task_free_[j]) {
          found = j;
          break;
        }
        row[j] = kNone;
        struck_here = true;
      }
      if (struck_here) {
        refresh_block(i, b);
        struck = true;
      }
    }
    if (struck) {
      refresh_row(i);
      refresh_rows(i / kBlock);
    }
    return found;
  }
  void refresh_block(std::size_t i, std::size_t b) {
    double mx = kNone;
    const std::size_t end = std::min(m_, (b + 1) * kBlock);
    for (std::size_t j = b * kBlock; j < end; ++j) mx = std::max(mx, u_[i * m_ + j]);
    block_max_[i * blocks_ + b] = mx;
  }
  void refresh_row(std::size_t i) {
    double mx = kNone;
    for (std::size_t b = 0; b < blocks_; ++b) mx = std::max(mx, block_max_[i * blocks_ + b]);
    row_max_[i] = mx;
  }
  void refresh_rows(std::size_t rb) {
    double mx = kNone;
    const std::size_t end = std::min(n_, (rb + 1) * kBlock);
    for (std::size_t r = rb * kBlock; r < end; ++r) mx = std::max(mx, row_max_[r]);
    rows_max_[rb] = mx;
  }

  std::size_t n_, m_, blocks_;
  std::vector<double> u_;          // u_[i * m + j]: U of the pair, kNone if not eligible (or struck)
  std::vector<double> block_max_;  // [i * blocks + b]: the maximum of row i's block b
  std::vector<double> row_max_;    // of each row; kNone once the robot is taken
  std::vector<double> rows_max_;   // of each block of rows
  std::vector<char> task_free_;
};

}  // namespace

std::vector<int> plan_greedy(const std::vector<PlanRobot>& robots, const std::vector<TaskInfo>& tasks,
                             const UtilityFunction& f) {
  const std::size_t n = robots.size();
  std::vector<int> pick(n, -1);
  if (n == 0 || tasks.empty()) return pick;
  GreedyTable table(robots, tasks, f);
  // One pair per round: the highest utility; ties to the lower robot id, then the lower task id
  // (robots and tasks come in id order, so a strict improvement beyond the tolerance is needed).
  // That is a scan in (robot, task) order keeping the first pair and replacing it by a later one
  // only if it is higher by more than the tolerance: the pair kept is found by jumping from one
  // replacement to the next, the first later pair above the kept utility plus the tolerance.
  for (;;) {
    std::size_t bi = n, bj = 0;
    if (!table.next(GreedyTable::kNone, bi, bj)) break;
    for (std::size_t i = bi, j = bj; table.next(table.at(bi, bj) + kUtilityTieTolerance, i, j);) {
      bi = i;
      bj = j;
    }
    pick[bi] = static_cast<int>(bj);
    table.take(bi, bj);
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
  PairUtilities utility(f);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      const std::size_t k = static_cast<std::size_t>(i) * static_cast<std::size_t>(lap.cols) + static_cast<std::size_t>(j);
      const std::optional<double> v = utility(robots[static_cast<std::size_t>(i)], tasks[static_cast<std::size_t>(j)]);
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
