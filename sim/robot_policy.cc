// The robot of a RobotPolicy (docs/model.md#robot-policies): the utility robot's knowledge and
// messages (announcements, completions, relays) around a decision made elsewhere.
#include "sim/robot_policy.h"

#include <algorithm>
#include <string>

#include "model/error.h"
#include "sim/allocator_registry.h"
#include "sim/coordinators.h"
#include "sim/simulation.h"

namespace dta {

std::string_view to_string(PolicyTaskStatus status) {
  switch (status) {
    case PolicyTaskStatus::Active:
      return "active";
    case PolicyTaskStatus::Completed:
      return "completed";
    case PolicyTaskStatus::Gone:
      return "gone";
  }
  return "?";
}

namespace {

// the types a decision may send (docs/model.md#robot-policies): each is about one task and
// carries one number; the others belong to protocols with central parties or lists
bool sendable(MessageType type) {
  return type == MessageType::TaskAnnounce || type == MessageType::TaskCompleted ||
         type == MessageType::Bid || type == MessageType::Intent;
}

class PolicyAgent final : public RobotAgent {
 public:
  PolicyAgent(const AgentConfig& c, RobotPolicy& policy) : config_(c), policy_(&policy) {}

  void receive(const Message& m, Outbox& out) override {
    const double value = m.type == MessageType::Intent ? m.arrival : m.utility;
    const TaskId about = m.type == MessageType::TaskList ? TaskId{-1} : m.task.id;
    inbox_.push_back(PolicyMessage{m.type, m.from, about, value});
    switch (m.type) {
      case MessageType::TaskAnnounce:
        learn(m.task);
        break;
      case MessageType::TaskCompleted:
        set_status(m.task.id, PolicyTaskStatus::Completed);
        break;
      case MessageType::TaskTransmit:
        learn(m.task);
        if (!config_.keep_transmitted)
          out.send(make(MessageType::TaskRelay, Address::broadcaster(), m.task, 0.0));
        break;
      case MessageType::Intent:
        if (m.from.party == Party::Robot) claim(m.from.robot, m.task.id);
        break;
      default:
        break;  // in the inbox only
    }
  }

  void complete(const RobotSelf&, Outbox& out) override {
    if (!target_) return;
    const TaskInfo done = find(*target_)->info;
    out.send(make(MessageType::TaskCompleted, Address::broadcaster(), done, 0.0));
    out.send(make(MessageType::TaskCompleted, Address::all_robots(), done, 0.0));
    set_status(done.id, PolicyTaskStatus::Completed);
  }

  void task_absent(const RobotSelf&) override {
    if (target_) set_status(*target_, PolicyTaskStatus::Gone);
  }

  void generate(const TaskInfo& task, Outbox& out) override {
    learn(task);
    out.send(make(MessageType::TaskAnnounce, Address::broadcaster(), task, 0.0));
    out.send(make(MessageType::TaskAnnounce, Address::all_robots(), task, 0.0));
  }

  void decide(const RobotSelf& self, Outbox& out) override {
    const PolicyView view{config_.id, config_.capabilities, self, target_, tasks_,
                          inbox_,     config_.utility};
    PolicyDecision d = policy_->decide(view);
    const std::string who = "robot policy: robot " + std::to_string(config_.id.value) +
                            " at cycle " + std::to_string(self.cycle) + ": ";
    if (d.target) {
      const PolicyTask* t = find(*d.target);
      if (t == nullptr || t->status != PolicyTaskStatus::Active) {
        throw Error(who + "target task " + std::to_string(d.target->value) +
                    " is not an active task of its view");
      }
    }
    for (const PolicySend& s : d.messages) {
      if (!sendable(s.type)) {
        throw Error(who + "cannot send a " + std::string(to_string(s.type)) +
                    " message (task_announce, task_completed, bid or intent)");
      }
      if (find(s.task) == nullptr) {
        throw Error(who + "message about task " + std::to_string(s.task.value) +
                    ", which is not in its view");
      }
      if (s.to && (*s.to == config_.id || s.to->value < 0)) {
        throw Error(who + "message to robot " + std::to_string(s.to->value) +
                    ", not another robot");
      }
    }
    inbox_.clear();
    target_ = d.target;
    for (const PolicySend& s : d.messages) {
      out.send(make(s.type, s.to ? Address::of(*s.to) : Address::all_robots(), find(s.task)->info,
                    s.value));
    }
  }

  std::optional<TaskId> target() const override { return target_; }
  std::optional<Vec2> target_position() const override {
    if (!target_) return std::nullopt;
    return find(*target_)->info.position;
  }
  std::vector<TaskInfo> known_tasks() const override {
    std::vector<TaskInfo> out;
    for (const PolicyTask& t : tasks_) {
      if (t.status == PolicyTaskStatus::Active) out.push_back(t.info);
    }
    return out;
  }

 private:
  Message make(MessageType type, Address to, const TaskInfo& task, double value) const {
    Message m = make_message(type, Address::of(config_.id), to, task);
    m.utility = value;
    m.arrival = value;
    return m;
  }

  std::vector<PolicyTask>::iterator lower(TaskId id) {
    return std::lower_bound(tasks_.begin(), tasks_.end(), id,
                            [](const PolicyTask& t, TaskId x) { return t.info.id < x; });
  }
  const PolicyTask* find(TaskId id) const {
    auto it = std::lower_bound(tasks_.begin(), tasks_.end(), id,
                               [](const PolicyTask& t, TaskId x) { return t.info.id < x; });
    return it != tasks_.end() && it->info.id == id ? &*it : nullptr;
  }

  // as the utility robot: a task heard of again after it was forgotten is active again
  void learn(const TaskInfo& task) {
    auto it = lower(task.id);
    if (it != tasks_.end() && it->info.id == task.id) {
      it->status = PolicyTaskStatus::Active;
      return;
    }
    PolicyTask t;
    t.info = task;
    t.suitable = config_.utility->function().suitability(config_.capabilities, task.required) > 0.0;
    tasks_.insert(it, t);
  }

  // completed or gone: no longer pursued, nor claimed; unknown ids are ignored
  void set_status(TaskId id, PolicyTaskStatus status) {
    auto it = lower(id);
    if (it != tasks_.end() && it->info.id == id && it->status == PolicyTaskStatus::Active) {
      it->status = status;
      it->claimed_by.reset();
    }
    if (target_ && *target_ == id) target_.reset();
  }

  // one claim per robot: its latest intent
  void claim(RobotId robot, TaskId task) {
    for (PolicyTask& t : tasks_) {
      if (t.claimed_by == robot) t.claimed_by.reset();
    }
    auto it = lower(task);
    if (it != tasks_.end() && it->info.id == task && it->status == PolicyTaskStatus::Active)
      it->claimed_by = robot;
  }

  AgentConfig config_;
  RobotPolicy* policy_;
  std::vector<PolicyTask> tasks_;  // by id
  std::vector<PolicyMessage> inbox_;
  std::optional<TaskId> target_;
};

}  // namespace

const AllocatorInfo& policy_allocator_info() {
  static const AllocatorInfo info{
      .kind = AllocatorKind::Utility,  // not used: a policy is not in the registry
      .name = "policy",
      .aliases = {},
      .label = "policy",
      .description = "a robot-side decision supplied by the caller",
      .reference = "docs/model.md#robot-policies",
      .options = {},
      .make_agent = nullptr,
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Broadcaster>();
      },
  };
  return info;
}

std::unique_ptr<RobotAgent> make_policy_agent(const AgentConfig& config, RobotPolicy& policy) {
  if (config.utility == nullptr) throw Error("make_agent: a policy robot needs a utility model");
  return std::make_unique<PolicyAgent>(config, policy);
}

RunResult run_policy(const Scenario& scenario, const CapabilityData& data, RobotPolicy& policy,
                     const SimOptions& options, std::uint64_t seed, TraceSink* trace) {
  Simulation sim(scenario, data, policy, options, seed, trace);
  return sim.run();
}

}  // namespace dta
