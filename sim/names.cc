// The name tables of the sim layer, and option checks (the allocators' names are the
// registry's, sim/allocator_registry.cc).
#include <cmath>
#include <string>

#include "model/error.h"
#include "sim/allocator_registry.h"
#include "sim/message.h"
#include "sim/run.h"

namespace dta {

const std::vector<NamedValue<OracleKind>>& oracle_kinds() {
  static const std::vector<NamedValue<OracleKind>> table = {
      {OracleKind::FirstFit, {"firstfit"}, "the study's greedy rounds over star weights (docs/model.md#oracles)"},
      {OracleKind::Exact, {"exact"}, "the star model solved to optimality (oracle/oracles.h)"},
      {OracleKind::Route, {"route"}, "the offline optimum over routes, small scenarios only (oracle/oracles.h)"},
  };
  return table;
}
OracleKind parse_oracle(std::string_view name) { return lookup_class_name(oracle_kinds(), name, "oracle"); }
std::string_view to_string(OracleKind kind) { return name_of(oracle_kinds(), kind); }

const std::vector<NamedValue<AssignmentCost>>& assignment_costs() {
  static const std::vector<NamedValue<AssignmentCost>> table = {
      {AssignmentCost::NegatedUtility, {"utility"}, "maximise the summed utility U(a,t); a robot may stay idle"},
      {AssignmentCost::Distance, {"distance"}, "as many pairs as possible, then the least summed distance"},
  };
  return table;
}
AssignmentCost parse_assignment_cost(std::string_view name) { return lookup_class_name(assignment_costs(), name, "assignment cost"); }
std::string_view to_string(AssignmentCost cost) { return name_of(assignment_costs(), cost); }

const std::vector<NamedValue<ReactivityOrigin>>& reactivity_origins() {
  static const std::vector<NamedValue<ReactivityOrigin>> table = {
      {ReactivityOrigin::AppearTime, {"time"}, "from the time written in the task's command"},
      {ReactivityOrigin::AppearCycle, {"cycle"}, "from the cycle in which that command ran"},
  };
  return table;
}
ReactivityOrigin parse_reactivity_origin(std::string_view name) {
  return lookup_class_name(reactivity_origins(), name, "reactivity origin");
}
std::string_view to_string(ReactivityOrigin origin) { return name_of(reactivity_origins(), origin); }

std::string_view to_string(MessageType type) {
  switch (type) {
    case MessageType::TaskAnnounce: return "task_announce";
    case MessageType::TaskCompleted: return "task_completed";
    case MessageType::TaskList: return "task_list";
    case MessageType::CallForProposals: return "call_for_proposals";
    case MessageType::Bid: return "bid";
    case MessageType::Award: return "award";
    case MessageType::Accept: return "accept";
    case MessageType::Reject: return "reject";
    case MessageType::Begin: return "begin";
    case MessageType::CompletionReport: return "completion_report";
    case MessageType::TaskTransmit: return "task_transmit";
    case MessageType::TaskRelay: return "task_relay";
    case MessageType::Cancel: return "cancel";
    case MessageType::Assign: return "assign";
    case MessageType::Unassign: return "unassign";
    case MessageType::Intent: return "intent";
    case MessageType::CbbaBids: return "cbba_bids";
  }
  return "?";
}

std::string_view to_string(TraceKind kind) {
  switch (kind) {
    case TraceKind::RobotEnters: return "enters";
    case TraceKind::RobotFails: return "fails";
    case TraceKind::TaskAppears: return "appears";
    case TraceKind::TaskGenerated: return "generated";
    case TraceKind::TaskTransmitted: return "transmitted";
    case TraceKind::TargetSet: return "target";
    case TraceKind::TargetCleared: return "no_target";
    case TraceKind::TaskCompleted: return "completed";
    case TraceKind::TaskAbsent: return "absent";
    case TraceKind::Move: return "move";
  }
  return "?";
}

void SimOptions::validate() const {
  utility.validate();
  if (!std::isfinite(default_speed) || default_speed <= 0.0) {
    throw Error("sim option default_speed = " + std::to_string(default_speed) + " must be a positive number");
  }
  if (!std::isfinite(endurance) || endurance <= 0.0) {
    throw Error("sim option endurance = " + std::to_string(endurance) + " must be a positive number");
  }
  if (max_cycles < 1) throw Error("sim option max_cycles = " + std::to_string(max_cycles) + " must be at least 1");
  // each allocator's own options, in the registry's order
  for (const AllocatorInfo& a : allocators()) {
    for (const AllocatorOption& o : a.options) {
      if (o.check != nullptr) o.check(*this);
    }
  }
  if (std::isnan(comm_range) || comm_range <= 0.0) {
    throw Error("sim option comm_range = " + std::to_string(comm_range) + " must be positive (infinity: unlimited)");
  }
  if (std::isnan(central_range) || central_range <= 0.0) {
    throw Error("sim option central_range = " + std::to_string(central_range) +
                " must be positive (infinity: unlimited)");
  }
  if (!std::isfinite(message_loss) || message_loss < 0.0 || message_loss >= 1.0) {
    throw Error("sim option message_loss = " + std::to_string(message_loss) + " must be in [0, 1)");
  }
}

}  // namespace dta
