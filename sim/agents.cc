// The robot-side decision logic of the study's four allocators (docs/model.md#utility-robot-uf to #knapsack-robot-ks) and uf-intent;
// greedy's and hungarian's robots are in sim/planner.cc.
#include <algorithm>
#include <cmath>
#include <limits>

#include "model/error.h"
#include "model/random.h"
#include "sim/agents.h"
#include "sim/allocator_registry.h"
#include "sim/robot_api.h"

namespace dta {

// ---------------------------------------------------------------------------------------------
// the shared utility model: a table of D at distances k * step, D non-increasing, so D(d) <=
// bound_[k] for at_[k] <= d
UtilityModel::UtilityModel(const UtilityParams& params, const CapabilityData& data) : function_(params, data) {
  constexpr int kCells = 512;
  step_ = params.d_max / kCells;
  at_.resize(kCells + 1);
  bound_.resize(kCells + 1);
  for (int k = 0; k <= kCells; ++k) {
    at_[static_cast<std::size_t>(k)] = static_cast<double>(k) * step_;
    bound_[static_cast<std::size_t>(k)] = function_.proximity(at_[static_cast<std::size_t>(k)]);
  }
}

double UtilityModel::proximity_bound(double d) const {
  if (!(d > 0.0)) return bound_.front();
  auto k = static_cast<std::size_t>(d / step_);
  if (k >= at_.size()) k = at_.size() - 1;
  // the cell must start at or below d (rounding of the division may overshoot)
  while (k > 0 && at_[k] > d) --k;
  return bound_[k];
}

namespace {

constexpr int kPriorityLevels = 5;
constexpr int kCapabilityMasks = 1 << kCapabilityCount;

// the part of U that does not change over a run for one robot: w_p P + w_s S + w_r R and
// whether the robot suits the task, memoised by (task capabilities, priority)
class StaticUtility {
 public:
  StaticUtility(const UtilityModel* model, CapabilitySet robot) : model_(model), robot_(robot) {}

  struct Entry {
    double value = 0.0;     // w_p P + w_s S + w_r R
    bool suitable = false;  // S > 0
  };

  Entry get(CapabilitySet task, int priority) {
    const int p = std::clamp(priority, 1, kPriorityLevels);
    const std::size_t key = static_cast<std::size_t>(task.bits()) * kPriorityLevels + static_cast<std::size_t>(p - 1);
    if (memo_.empty()) memo_.assign(static_cast<std::size_t>(kCapabilityMasks) * kPriorityLevels, Cell{});
    Cell& c = memo_[key];
    if (!c.filled) {
      const UtilityFunction& f = model_->function();
      c.entry.suitable = f.suitability(robot_, task) > 0.0;
      c.entry.value = c.entry.suitable ? f.static_part(robot_, task, priority) : 0.0;
      c.filled = true;
    }
    return c.entry;
  }

 private:
  struct Cell {
    Entry entry;
    bool filled = false;
  };
  const UtilityModel* model_;
  CapabilitySet robot_;
  std::vector<Cell> memo_;
};

// a task the robot knows, with its static utility
struct Known {
  TaskInfo info;
  double static_u = 0.0;
  bool suitable = false;  // false also when gone
  bool gone = false;      // forgotten, not yet compacted away: every scan skips it as unsuitable
};

bool eligible_distance(const UtilityModel& m, double d, double energy) { return d <= m.d_max() && d <= energy; }

// the order tasks appeared in: appear time, then id (KS, docs/model.md#knapsack-robot-ks)
bool appears_before(const TaskInfo& a, const TaskInfo& b) {
  return a.appear_time != b.appear_time ? a.appear_time < b.appear_time : a.id < b.id;
}

// ---------------------------------------------------------------------------------------------
// what the broadcaster-based robots (UF, RS, KS) share: the known tasks in id order, the target,
// announcements and completions
class BroadcastAgent : public RobotAgent {
 public:
  explicit BroadcastAgent(const AgentConfig& c) : config_(c), static_(c.utility, c.capabilities) {}

  void receive(const Message& m, Outbox& out) override {
    switch (m.type) {
      case MessageType::TaskAnnounce:
        learn(m.task);
        break;
      case MessageType::TaskCompleted:
        forget(m.task.id);
        break;
      case MessageType::TaskTransmit:
        learn(m.task);
        if (!config_.keep_transmitted) {
          out.send(make(MessageType::TaskRelay, Address::broadcaster(), m.task));
        }
        break;
      case MessageType::TaskList:
        on_task_list(m.task_list);
        break;
      default:
        break;  // not part of this protocol
    }
  }

  void complete(const RobotSelf&, Outbox& out) override {
    if (!target_) return;
    const TaskInfo done = known_[static_cast<std::size_t>(*target_index())].info;
    // the broadcaster and every other robot that has entered
    out.send(make(MessageType::TaskCompleted, Address::broadcaster(), done));
    out.send(make(MessageType::TaskCompleted, Address::all_robots(), done));
    forget(done.id);
  }

  void task_absent(const RobotSelf&) override {
    if (target_) forget(*target_);
  }

  void generate(const TaskInfo& task, Outbox& out) override {
    learn(task);
    out.send(make(MessageType::TaskAnnounce, Address::broadcaster(), task));
    out.send(make(MessageType::TaskAnnounce, Address::all_robots(), task));
  }

  std::optional<TaskId> target() const override { return target_; }
  std::optional<Vec2> target_position() const override {
    if (!target_) return std::nullopt;
    return known_[static_cast<std::size_t>(*target_index())].info.position;
  }
  std::vector<TaskInfo> known_tasks() const override {
    std::vector<TaskInfo> out;
    out.reserve(known_.size());
    for (const Known& k : known_) {
      if (!k.gone) out.push_back(k.info);
    }
    return out;
  }

 protected:
  virtual void on_task_list(std::span<const TaskId>) {}

  Message make(MessageType type, Address to, const TaskInfo& task) const {
    Message m;
    m.type = type;
    m.from = Address::of(config_.id);
    m.to = to;
    m.task = task;
    return m;
  }

  // position of a task id in known_ (sorted by id), or nullopt
  std::optional<std::ptrdiff_t> index_of_task(TaskId id) const {
    auto it = std::lower_bound(known_.begin(), known_.end(), id,
                               [](const Known& k, TaskId t) { return k.info.id < t; });
    if (it == known_.end() || it->info.id != id || it->gone) return std::nullopt;
    return it - known_.begin();
  }
  std::optional<std::ptrdiff_t> target_index() const { return target_ ? index_of_task(*target_) : std::nullopt; }

  void learn(const TaskInfo& task) {
    auto it = std::lower_bound(known_.begin(), known_.end(), task.id,
                               [](const Known& k, TaskId t) { return k.info.id < t; });
    if (it != known_.end() && it->info.id == task.id && !it->gone) return;
    const StaticUtility::Entry e = static_.get(task.required, task.priority);
    if (it != known_.end() && it->info.id == task.id) {
      // forgotten and heard of again: back in its place
      *it = Known{task, e.value, e.suitable, false};
      --gone_;
      return;
    }
    known_.insert(it, Known{task, e.value, e.suitable, false});
  }

  // Erasing from the middle of known_ moved the rest of it at every completion heard (quadratic in
  // the tasks); a forgotten task is marked gone instead, and the gone ones are compacted away once
  // they are an eighth of the list. The order of the others, which every scan follows, is unchanged.
  void forget(TaskId id) {
    if (auto i = index_of_task(id)) {
      Known& k = known_[static_cast<std::size_t>(*i)];
      k.gone = true;
      k.suitable = false;
      ++gone_;
      if (gone_ * 8 > known_.size()) {
        std::erase_if(known_, [](const Known& x) { return x.gone; });
        gone_ = 0;
      }
    }
    if (target_ && *target_ == id) target_.reset();
  }

  AgentConfig config_;
  StaticUtility static_;
  std::vector<Known> known_;  // sorted by id; some may be gone (see forget)
  std::size_t gone_ = 0;      // how many of known_ are gone
  std::optional<TaskId> target_;
};

// UF (docs/model.md#utility-robot-uf): every cycle, the known task of highest utility, U > 0, ties to the lower id;
// pre-emption allowed
class UtilityAgent final : public BroadcastAgent {
 public:
  explicit UtilityAgent(const AgentConfig& c) : BroadcastAgent(c) {}

  void decide(const RobotSelf& self, Outbox&) override {
    const UtilityModel& m = *config_.utility;
    const double wd = m.proximity_weight();
    const UtilityFunction& f = m.function();
    // scan in id order; a later task replaces the best only if it is better by more than the
    // tie tolerance, so the running best never falls and a task whose upper bound cannot beat
    // it is skipped without evaluating D
    std::optional<TaskId> best;
    double best_u = 0.0;
    for (const Known& k : known_) {
      if (!k.suitable) continue;
      const double d = travel_distance(self.position, k.info.position);
      if (!eligible_distance(m, d, self.energy)) continue;
      const double bound = wd * m.proximity_bound(d) + k.static_u;
      if (best ? !(bound > best_u + kUtilityTieTolerance) : !(bound > 0.0)) continue;
      const double u = wd * f.proximity(d) + k.static_u;
      if (best ? u > best_u + kUtilityTieTolerance : u > 0.0) {
        best = k.info.id;
        best_u = u;
      }
    }
    target_ = best;
  }
};

// uf-intent (docs/model.md#allocators-beyond-the-study): the utility robot plus one short message against the follow-the-leader
// effect (several robots chasing one task). When it takes a new target it broadcasts
// "pursuing T" (an intent, to every other robot present) with the cycle it expects to reach T,
// cycle + d / speed. A robot does not pursue a task claimed by another robot that would reach
// it sooner (equal arrival: the lower id keeps it); a claim holds until the task is reported
// completed, the claimant announces another target, or more than a cycle has passed since its
// arrival (the claimant failed or ran out of energy). Inertia: it keeps a target it may still pursue unless
// another task's utility exceeds the current one by more than AgentConfig::switch_margin
// (SimOptions::intent_margin, default 0: switch on any strict gain; ties keep the target).
// Messages: those of UF (task_announce, task_completed, task_relay) plus intent, robot -> every
// other robot present. A robot that enters late does not hear the claims made before it came.
class UtilityIntentAgent final : public BroadcastAgent {
 public:
  explicit UtilityIntentAgent(const AgentConfig& c) : BroadcastAgent(c) {}

  void receive(const Message& m, Outbox& out) override {
    if (m.type == MessageType::Intent) {
      if (m.from.party != Party::Robot) return;
      // one claim per robot: its newest target
      std::erase_if(claims_, [&](const Claim& k) { return k.robot == m.from.robot; });
      claims_.push_back(Claim{m.task.id, m.from.robot, m.arrival});
      return;
    }
    if (m.type == MessageType::TaskCompleted) {
      std::erase_if(claims_, [&](const Claim& k) { return k.task == m.task.id; });
    }
    BroadcastAgent::receive(m, out);
  }

  void decide(const RobotSelf& self, Outbox& out) override {
    const UtilityModel& m = *config_.utility;
    const double now = static_cast<double>(self.cycle);
    const double speed = self.speed > 0.0 ? self.speed : 1.0;
    // stale claims (more than a cycle past their arrival, with no completion heard) no longer count
    std::erase_if(claims_, [&](const Claim& k) { return k.arrival + 1.0 < now; });
    const std::optional<TaskId> before = target_;
    std::optional<TaskId> best;
    double best_u = 0.0;
    std::optional<double> current_u;
    for (const Known& k : known_) {
      if (!k.suitable) continue;
      const double d = travel_distance(self.position, k.info.position);
      if (!eligible_distance(m, d, self.energy)) continue;
      if (beaten(k.info.id, now + d / speed)) continue;
      const double u = m.proximity_weight() * m.function().proximity(d) + k.static_u;
      if (!(u > 0.0)) continue;
      if (target_ && *target_ == k.info.id) current_u = u;
      if (!best || u > best_u + kUtilityTieTolerance) {
        best = k.info.id;
        best_u = u;
      }
    }
    // inertia: the current target stays unless the best beats it by more than the margin
    if (current_u && !(best_u > *current_u + config_.switch_margin + kUtilityTieTolerance)) {
      best = target_;
    }
    target_ = best;
    if (target_ && target_ != before) {
      const Known& k = known_[static_cast<std::size_t>(*target_index())];
      Message intent = make(MessageType::Intent, Address::all_robots(), k.info);
      intent.arrival = now + travel_distance(self.position, k.info.position) / speed;
      out.send(intent);
    }
  }

 private:
  struct Claim {
    TaskId task;
    RobotId robot;
    double arrival = 0.0;  // the cycle the claimant expects to reach the task
  };
  // another robot claims the task and would reach it before `mine` (ties: the lower id)
  bool beaten(TaskId task, double mine) const {
    for (const Claim& k : claims_) {
      if (k.task != task || k.robot == config_.id) continue;
      if (k.arrival < mine - kUtilityTieTolerance) return true;
      if (!(k.arrival > mine + kUtilityTieTolerance) && k.robot < config_.id) return true;
    }
    return false;
  }
  std::vector<Claim> claims_;  // one per robot, the latest it announced
};

// RS (docs/model.md#random-selection-rs): with no target, a uniformly random known task it suits; kept until done
class RandomAgent final : public BroadcastAgent {
 public:
  explicit RandomAgent(const AgentConfig& c) : BroadcastAgent(c), rng_(c.seed) {}

  void decide(const RobotSelf&, Outbox&) override {
    if (target_) return;
    std::uint64_t n = 0;
    for (const Known& k : known_) n += k.suitable ? 1 : 0;
    if (n == 0) return;
    std::uint64_t pick = rng_.uniform_int(n);
    for (const Known& k : known_) {
      if (!k.suitable) continue;
      if (pick == 0) {
        target_ = k.info.id;
        return;
      }
      --pick;
    }
  }

 private:
  Rng rng_;
};

// KS (docs/model.md#knapsack-robot-ks): with no target, the first task of its plan in the order tasks appeared
// (appear time, then id) that it knows has appeared and is still active; never a task off the
// plan; no pre-emption
class KnapsackAgent final : public BroadcastAgent {
 public:
  explicit KnapsackAgent(const AgentConfig& c) : BroadcastAgent(c) {}

  void decide(const RobotSelf&, Outbox&) override {
    if (target_) return;
    // the plan's tasks it knows of, the one that appeared first (the order the route oracle's
    // KS form serves them in, oracle/oracles.cc route_model)
    const TaskInfo* first = nullptr;
    for (TaskId t : plan_) {
      const std::optional<std::ptrdiff_t> i = index_of_task(t);
      if (!i) continue;
      const TaskInfo& info = known_[static_cast<std::size_t>(*i)].info;
      if (first == nullptr || appears_before(info, *first)) first = &info;
    }
    if (first != nullptr) target_ = first->id;
  }

 protected:
  void on_task_list(std::span<const TaskId> list) override {
    plan_.assign(list.begin(), list.end());
  }

 private:
  std::vector<TaskId> plan_;
};

// ---------------------------------------------------------------------------------------------
// CNP (docs/model.md#contract-net-protocol-cnp): bids its utility into open auctions while idle, takes a task only when the
// contractor begins it, and holds it until done
class ContractNetAgent final : public RobotAgent {
 public:
  explicit ContractNetAgent(const AgentConfig& c) : config_(c), static_(c.utility, c.capabilities) {}

  void receive(const Message& m, Outbox& out) override {
    switch (m.type) {
      case MessageType::CallForProposals: {
        // a fresh opening: one bid allowed again
        Call* call = find_call(m.task.id);
        if (call == nullptr) {
          const StaticUtility::Entry e = static_.get(m.task.required, m.task.priority);
          const auto at = std::lower_bound(call_ids_.begin(), call_ids_.end(), m.task.id) - call_ids_.begin();
          calls_.insert(calls_.begin() + at, Call{Known{m.task, e.value, e.suitable, false}, m.deadline, false, 0});
          call_ids_.insert(call_ids_.begin() + at, m.task.id);
        } else {
          call->deadline = m.deadline;
          call->bid = false;
          call->checked = 0;
        }
        break;
      }
      case MessageType::Award: {
        const bool idle = !target_ && !pending_;
        Message reply = make(idle ? MessageType::Accept : MessageType::Reject, Address::contractor(), m.task);
        if (idle) pending_ = m.task;
        out.send(reply);
        break;
      }
      case MessageType::Begin:
        if (pending_ && pending_->id == m.task.id) {
          target_ = *pending_;
          pending_.reset();
          erase_call(m.task.id);
        }
        break;
      case MessageType::Cancel:
        if (target_ && target_->id == m.task.id) target_.reset();
        break;
      case MessageType::TaskTransmit:
        if (config_.keep_transmitted) {
          const StaticUtility::Entry e = static_.get(m.task.required, m.task.priority);
          own_.push_back(Known{m.task, e.value, e.suitable, false});
        } else {
          out.send(make(MessageType::TaskRelay, Address::contractor(), m.task));
        }
        break;
      default:
        break;
    }
  }

  void complete(const RobotSelf&, Outbox& out) override {
    if (!target_) return;
    out.send(make(MessageType::CompletionReport, Address::contractor(), *target_));
    drop_own(target_->id);
    target_.reset();
  }

  void task_absent(const RobotSelf&) override {
    if (!target_) return;
    drop_own(target_->id);
    target_.reset();
  }

  void generate(const TaskInfo& task, Outbox& out) override {
    out.send(make(MessageType::TaskAnnounce, Address::contractor(), task));
  }

  void decide(const RobotSelf& self, Outbox& out) override {
    // an award accepted but not begun within its cycle has lapsed
    pending_.reset();
    if (target_) return;
    const UtilityModel& m = *config_.utility;
    // a task kept privately (transmitted to it) comes first
    for (const Known& k : own_) {
      if (k.suitable && eligible_distance(m, travel_distance(self.position, k.info.position), self.energy)) {
        target_ = k.info;
        return;
      }
    }
    // where it stands and what energy it has decide eligibility; a call checked since they last
    // changed (and not re-opened since) needs no second look
    if (!(self.position == seen_position_) || self.energy != seen_energy_) {
      seen_position_ = self.position;
      seen_energy_ = self.energy;
      ++version_;
    }
    // drop calls whose auction has closed; one bid per opening, in the first cycle of the
    // period it is idle and the task eligible
    std::size_t keep = 0;
    for (std::size_t i = 0; i < calls_.size(); ++i) {
      Call& c = calls_[i];
      if (c.deadline <= self.cycle) continue;
      if (!c.bid && c.known.suitable && c.checked != version_) {
        c.checked = version_;
        const double d = travel_distance(self.position, c.known.info.position);
        // with the energy check off a robot bids on a task it cannot reach, and stops on the way
        const double energy = config_.cnp_energy_check ? self.energy : std::numeric_limits<double>::infinity();
        if (eligible_distance(m, d, energy)) {
          Message bid = make(MessageType::Bid, Address::contractor(), c.known.info);
          bid.utility = m.proximity_weight() * m.function().proximity(d) + c.known.static_u;
          bid.deadline = c.deadline;
          out.send(bid);
          c.bid = true;
        }
      }
      if (keep != i) {
        calls_[keep] = c;
        call_ids_[keep] = call_ids_[i];
      }
      ++keep;
    }
    calls_.resize(keep);
    call_ids_.resize(keep);
  }

  std::optional<TaskId> target() const override {
    if (!target_) return std::nullopt;
    return target_->id;
  }
  std::optional<Vec2> target_position() const override {
    if (!target_) return std::nullopt;
    return target_->position;
  }
  std::vector<TaskInfo> known_tasks() const override {
    std::vector<TaskInfo> out;
    if (target_) out.push_back(*target_);
    for (const Call& c : calls_) out.push_back(c.known.info);
    for (const Known& k : own_) out.push_back(k.info);
    std::sort(out.begin(), out.end(), [](const TaskInfo& a, const TaskInfo& b) { return a.id < b.id; });
    out.erase(std::unique(out.begin(), out.end(), [](const TaskInfo& a, const TaskInfo& b) { return a.id == b.id; }),
              out.end());
    return out;
  }

 private:
  struct Call {
    Known known;
    int deadline = 0;             // the cycle its auction closes
    bool bid = false;             // bid in this opening
    std::uint64_t checked = 0;    // the version_ at which it was last found not eligible
  };

  Message make(MessageType type, Address to, const TaskInfo& task) const {
    Message m;
    m.type = type;
    m.from = Address::of(config_.id);
    m.to = to;
    m.task = task;
    return m;
  }
  Call* find_call(TaskId id) {
    // by the ids alone: a search that stays within a few cache lines
    auto it = std::lower_bound(call_ids_.begin(), call_ids_.end(), id);
    return (it != call_ids_.end() && *it == id) ? &calls_[static_cast<std::size_t>(it - call_ids_.begin())] : nullptr;
  }
  void erase_call(TaskId id) {
    auto it = std::lower_bound(call_ids_.begin(), call_ids_.end(), id);
    if (it == call_ids_.end() || *it != id) return;
    calls_.erase(calls_.begin() + (it - call_ids_.begin()));
    call_ids_.erase(it);
  }
  void drop_own(TaskId id) {
    std::erase_if(own_, [&](const Known& k) { return k.info.id == id; });
  }

  AgentConfig config_;
  StaticUtility static_;
  std::vector<Call> calls_;            // open auctions it heard of, by task id
  std::vector<TaskId> call_ids_;       // calls_[k].known.info.id, for the searches
  std::vector<Known> own_;             // tasks transmitted to it and kept (private option)
  std::optional<TaskInfo> target_;     // the task begun
  std::optional<TaskInfo> pending_;    // accepted this cycle, waiting for begin
  Vec2 seen_position_{-1.0, -1.0};     // position and energy at the last look at the calls
  double seen_energy_ = -1.0;
  std::uint64_t version_ = 0;          // bumped when they change
};

}  // namespace

std::unique_ptr<RobotAgent> make_utility_agent(const AgentConfig& config) { return std::make_unique<UtilityAgent>(config); }
std::unique_ptr<RobotAgent> make_random_agent(const AgentConfig& config) { return std::make_unique<RandomAgent>(config); }
std::unique_ptr<RobotAgent> make_contract_net_agent(const AgentConfig& config) {
  return std::make_unique<ContractNetAgent>(config);
}
std::unique_ptr<RobotAgent> make_knapsack_agent(const AgentConfig& config) {
  return std::make_unique<KnapsackAgent>(config);
}
std::unique_ptr<RobotAgent> make_intent_agent(const AgentConfig& config) {
  return std::make_unique<UtilityIntentAgent>(config);
}

std::unique_ptr<RobotAgent> make_agent(AllocatorKind kind, const AgentConfig& config) {
  const AllocatorInfo& allocator = allocator_info(kind);
  // every robot needs the model: UF and CNP for utilities, RS and KS for suitability
  if (config.utility == nullptr) {
    throw Error("make_agent: the " + std::string(allocator.name) + " robot needs a utility model");
  }
  return allocator.make_agent(config);
}

}  // namespace dta
