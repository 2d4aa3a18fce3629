// Allocators outside the registry (docs/model.md#robot-policies): a RobotPolicy supplies only the
// robot-side decision; the simulator runs it in the cycle of every allocator, with the
// broadcaster and the knowledge of the utility robot (announcements, completions, relays), so
// its metrics and message counts mean what they mean for the built-in allocators.
//
//   struct Nearest final : dta::RobotPolicy {
//     dta::PolicyDecision decide(const dta::PolicyView& view) override {
//       dta::PolicyDecision d;  // no target unless one is chosen
//       for (const dta::PolicyTask& t : view.tasks) ...   // pick t.info.id into d.target
//       return d;
//     }
//   };
//   Nearest policy;
//   dta::RunResult r = dta::run_policy(scenario, data, policy, options, seed);
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "model/capability_data.h"
#include "model/scenario.h"
#include "sim/message.h"
#include "sim/robot_api.h"
#include "sim/run.h"

namespace dta {

struct AllocatorInfo;  // sim/allocator_registry.h

// what a robot believes of a task it heard of
enum class PolicyTaskStatus : std::uint8_t {
  Active,     // to be done, as far as it knows
  Completed,  // it completed it, or heard it was completed
  Gone,       // it reached the task and found it no longer there
};
std::string_view to_string(PolicyTaskStatus status);

// one task in a robot's view, sorted by id; every task it ever heard of stays in the list
struct PolicyTask {
  TaskInfo info;          // position, priority, required capabilities, appear time
  bool suitable = false;  // S(a,t) > 0 for this robot (docs/model.md#suitability)
  PolicyTaskStatus status = PolicyTaskStatus::Active;
  std::optional<RobotId> claimed_by;  // the robot whose latest `intent` named it, until completed
};

// one message delivered to the robot since its previous decision
struct PolicyMessage {
  MessageType type = MessageType::TaskAnnounce;
  Address from;
  TaskId task;         // the task it is about (none for a task_list: value -1)
  double value = 0.0;  // bid: the utility; intent: the arrival cycle; else what the sender put
};

// a message the decision sends: to one robot or (no `to`) every other robot present, counted
// and delivered as every message is (docs/model.md#messages); `task` must be in the sender's view
struct PolicySend {
  MessageType type = MessageType::Intent;  // task_announce, task_completed, bid or intent
  std::optional<RobotId> to;
  TaskId task;
  double value = 0.0;
};

// what a decision sees; the spans are valid only during the call
struct PolicyView {
  RobotId robot;
  CapabilitySet capabilities;
  RobotSelf self;                        // position, energy, cycle, speed (and neighbours if asked)
  std::optional<TaskId> target;          // the task it pursued after its previous decision
  std::span<const PolicyTask> tasks;     // every task it heard of, by id
  std::span<const PolicyMessage> inbox;  // delivered since its previous decision, in order
  const UtilityModel* utility = nullptr;  // the run's utility function
};

struct PolicyDecision {
  std::optional<TaskId> target;  // an Active task of the view, or none (stay still)
  std::vector<PolicySend> messages;
};

// The decision of every robot of a run: one object serves them all, called in the order of
// docs/model.md#one-cycle (cycles, then robots by id). Not called concurrently.
class RobotPolicy {
 public:
  virtual ~RobotPolicy() = default;
  // step (b) of docs/model.md#one-cycle for view.robot; may throw (the run is abandoned)
  virtual PolicyDecision decide(const PolicyView& view) = 0;
  // whether views carry RobotSelf::neighbours (the working robots within comm range)
  virtual bool wants_neighbours() const { return false; }
};

// the registry-style description of a policy run: the broadcaster, no plan
const AllocatorInfo& policy_allocator_info();

// one robot's agent running `policy` (which must outlive it); throws dta::Error if
// config.utility is missing. A decision naming a task that is not Active in its view, or a
// message of another type or about an unknown task, throws dta::Error.
std::unique_ptr<RobotAgent> make_policy_agent(const AgentConfig& config, RobotPolicy& policy);

// run() of sim/run.h with a policy instead of a registered allocator
RunResult run_policy(const Scenario& scenario, const CapabilityData& data, RobotPolicy& policy,
                     const SimOptions& options, std::uint64_t seed, TraceSink* trace = nullptr);

}  // namespace dta
