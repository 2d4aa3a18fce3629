// Messages between robots and the central parties (broadcaster, CNP contractor, oracle, user,
// planner),
// the unit docs/model.md#messages counts: every delivery to one recipient counts 1.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "model/capability.h"
#include "model/geometry.h"
#include "model/ids.h"

namespace dta {

enum class MessageType : std::uint8_t {
  TaskAnnounce,      // a task exists (broadcaster -> robots; a robot that generated a task -> all)
  TaskCompleted,     // a robot completed a task (robot -> broadcaster and every other robot)
  TaskList,          // KS: the oracle hands a robot its plan (one per robot)
  CallForProposals,  // CNP: an auction is open (contractor -> every robot present)
  Bid,               // CNP: robot -> contractor, carrying its utility
  Award,             // CNP: contractor -> the best bidder
  Accept,            // CNP: robot -> contractor, it was still idle
  Reject,            // CNP: robot -> contractor, it is no longer idle
  Begin,             // CNP: contractor -> robot, take the task
  CompletionReport,  // CNP: robot -> contractor
  TaskTransmit,      // a user sends a task to one robot
  TaskRelay,         // that robot relays it to the broadcaster / contractor
  Cancel,            // CNP with a completion timeout: the contractor withdraws an award that timed out
  Assign,            // greedy, hungarian: planner -> one robot, pursue this task (replaces any other)
  Unassign,          // greedy, hungarian: planner -> one robot, drop your task, none for you now
  Intent,            // uf-intent: "pursuing T", robot -> every other robot, when it takes a new target
  CbbaBids,          // cbba: a robot's winning-bid lists (winners, bids, timestamps), robot -> its neighbours
};
inline constexpr int kMessageTypeCount = 17;

// names as printed in reports ("task_announce", ...), indexed by the enum value
std::string_view to_string(MessageType type);
inline constexpr int index_of(MessageType type) { return static_cast<int>(type); }

// who sends or receives a message
enum class Party : std::uint8_t {
  Robot,        // the robot named by Address::robot
  AllRobots,    // as a destination: every robot present (entered, failed ones too) except the sender
  Broadcaster,  // the task broadcaster (UF, RS, KS)
  Contractor,   // the CNP contractor
  Oracle,       // the KS oracle
  User,         // a user transmitting a task
  Planner,      // the central planner of greedy and hungarian (sim/planner.h), the ssi auctioneer
};

struct Address {
  Party party = Party::Robot;
  RobotId robot;  // meaningful only when party == Robot
  static Address of(RobotId id) { return {Party::Robot, id}; }
  static Address all_robots() { return {Party::AllRobots, {}}; }
  static Address broadcaster() { return {Party::Broadcaster, {}}; }
  static Address contractor() { return {Party::Contractor, {}}; }
  static Address oracle() { return {Party::Oracle, {}}; }
  static Address user() { return {Party::User, {}}; }
  static Address planner() { return {Party::Planner, {}}; }
};

// what a message says about a task: the full description, as a real message would carry it
struct TaskInfo {
  TaskId id;
  Vec2 position;
  int priority = 1;          // 1..5, 1 the most important
  CapabilitySet required;    // capabilities the task needs
  double appear_time = 0.0;  // cycles
};

// cbba: one task's entry of a robot's winning-bid list, as a cbba_bids message carries it
struct CbbaBid {
  TaskInfo task;        // the full description (a receiver may not have heard of the task)
  RobotId winner{-1};   // who the sender believes wins it; value -1: nobody
  double bid = 0.0;     // the winning bid the sender believes (a score, SimOptions::cbba_discount)
};

struct Message {
  MessageType type = MessageType::TaskAnnounce;
  Address from;
  Address to;
  TaskInfo task;                       // the task the message is about (every type but TaskList)
  double utility = 0.0;                // Bid: the bidder's utility U(a,t)
  int deadline = 0;                    // CallForProposals: the cycle the auction closes
  double arrival = 0.0;                // Intent: the cycle (fractional) the sender expects to reach the task
  std::span<const TaskId> task_list;   // TaskList: the robot's plan (KS takes it in the order tasks appear)
  // CbbaBids: the sender's lists, valid only while the message is delivered (copy to keep)
  std::span<const CbbaBid> bids;       // one entry per task it knows and believes active, by id
  std::span<const double> heard;       // heard[k]: the latest cycle of information from robot k
                                       //   (-infinity: none), indexed by RobotId::value
  std::span<const TaskId> done;        // the tasks it knows completed, by id
  // CbbaBids, optional: owns what the three spans point to, immutable; a receiver holding it may
  // keep the spans instead of copying them
  std::shared_ptr<const void> lists_owner;
};

// a message of `type` about `task` (the other fields at their defaults)
inline Message make_message(MessageType type, Address from, Address to, const TaskInfo& task) {
  Message m;
  m.type = type;
  m.from = from;
  m.to = to;
  m.task = task;
  return m;
}

// where robots and coordinators put the messages they send; the simulator's network delivers
// them within the same cycle (zero latency)
class Outbox {
 public:
  virtual ~Outbox() = default;
  virtual void send(const Message& message) = 0;
};

}  // namespace dta
