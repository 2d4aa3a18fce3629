// The robot side of the allocators: the decision logic as robot software would embed it.
// A RobotAgent holds what one robot knows (the tasks it heard of, its target, its plan or
// auctions); it is fed the messages delivered to it and its own state (position, energy),
// and answers with the task it pursues and the messages it sends. The simulator drives the
// same objects; examples/robot_api_example.cc drives one without it.
//
//   dta::UtilityModel model(params, data);             // shared, immutable
//   auto agent = dta::make_agent(dta::AllocatorKind::Utility, {RobotId{0}, caps, &model});
//   agent->receive(announce, outbox);                   // a task announcement arrives
//   agent->decide(self, outbox);                        // step (b) of docs/model.md#one-cycle
//   std::optional<dta::TaskId> t = agent->target();     // the task it pursues
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "model/capability.h"
#include "model/capability_data.h"
#include "model/geometry.h"
#include "model/ids.h"
#include "model/utility.h"
#include "sim/allocator.h"
#include "sim/message.h"

namespace dta {

// what a robot knows of itself at a decision
struct RobotSelf {
  Vec2 position;
  double energy = 0.0;  // distance it may still travel
  int cycle = 0;        // the current cycle
  double speed = 1.0;   // distance per cycle (uf-intent: when it would reach a task)
  // cbba: the working robots within communication range (SimOptions::comm_range), by id,
  // itself excluded (neighbour discovery is assumed free); empty for the other allocators
  std::span<const RobotId> neighbours{};
};

// The utility function with what every robot can share: an upper-bound table of the
// proximity term so a decision evaluates D(d) only for tasks that could still win. Immutable
// after construction; safe to share between robots and threads.
class UtilityModel {
 public:
  // throws dta::Error on bad parameters
  UtilityModel(const UtilityParams& params, const CapabilityData& data);

  const UtilityFunction& function() const { return function_; }
  double proximity_weight() const { return function_.params().weights.proximity; }
  double d_max() const { return function_.params().d_max; }
  // an upper bound of D(d), valid for 0 <= d <= D_max (D is non-increasing in d)
  double proximity_bound(double d) const;

 private:
  UtilityFunction function_;
  double step_ = 1.0;             // width of one table cell (distance units)
  std::vector<double> at_;        // at_[k]: the distance k * step_
  std::vector<double> bound_;     // bound_[k] = D(at_[k])
};

// the distance the simulator and the robots use: sqrt(dx^2 + dy^2)
inline double travel_distance(Vec2 a, Vec2 b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

struct AgentConfig {
  RobotId id;                          // the robot's own id
  CapabilitySet capabilities;          // what it carries
  const UtilityModel* utility = nullptr;  // UF, CNP (bids), and eligibility; must outlive the agent
  std::uint64_t seed = 0;              // RS: seed of its own random stream
  bool keep_transmitted = false;       // a task transmitted to it stays with it (no relay)
  double switch_margin = 0.0;          // uf-intent: switch target only for a utility gain above this
  int cbba_bundle_size = 5;            // cbba: tasks a bundle holds at most (SimOptions::cbba_bundle_size)
  double cbba_discount = 0.99;         // cbba: per-cycle discount of a task's reward (SimOptions::cbba_discount)
  bool cnp_energy_check = true;        // cnp: bid only on tasks within the remaining energy
};

class RobotAgent {
 public:
  virtual ~RobotAgent() = default;

  // a message delivered to this robot; replies (CNP accept / reject, relays) go to out at once
  virtual void receive(const Message& message, Outbox& out) = 0;
  // step (a) of docs/model.md#one-cycle: it stands at its target, the task is there and it suits: it
  // completes it, tells whom its protocol tells, and has no target any more
  virtual void complete(const RobotSelf& self, Outbox& out) = 0;
  // it stands at its target and finds the task gone: it forgets it
  virtual void task_absent(const RobotSelf& self) = 0;
  // step (b): decide, given the messages taken in so far; may send (CNP bids)
  virtual void decide(const RobotSelf& self, Outbox& out) = 0;
  // it spotted a task (a `generates` step): it knows it and announces it per its protocol
  virtual void generate(const TaskInfo& task, Outbox& out) = 0;
  // cbba: robot `peer`, within communication range, failed at `cycle` (its beacon stopped);
  // the other allocators ignore it
  virtual void peer_failed(RobotId, int) {}

  // the task it pursues, and where it is
  virtual std::optional<TaskId> target() const = 0;
  virtual std::optional<Vec2> target_position() const = 0;
  // the tasks it knows and believes active, by id
  virtual std::vector<TaskInfo> known_tasks() const = 0;
};

// one agent of the given allocator; throws dta::Error if config.utility is missing where needed
std::unique_ptr<RobotAgent> make_agent(AllocatorKind kind, const AgentConfig& config);

}  // namespace dta
