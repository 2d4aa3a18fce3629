// The name tables of the sim layer, and option checks.
#include <cmath>
#include <string>

#include "model/error.h"
#include "sim/allocator.h"
#include "sim/message.h"
#include "sim/run.h"

namespace dta {

namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return std::string(s.substr(b, e - b));
}

}  // namespace

const std::vector<NamedValue<AllocatorKind>>& allocator_kinds() {
  static const std::vector<NamedValue<AllocatorKind>> table = {
      {AllocatorKind::Utility, {"uf", "UtilityMobileRobot"}, "utility function, re-decided every cycle (docs/model.md#utility-robot-uf)"},
      {AllocatorKind::Random, {"rs", "RandomMobileRobot"}, "random suitable known task, kept until done (docs/model.md#random-selection-rs)"},
      {AllocatorKind::ContractNet, {"cnp", "CNPMobileRobot"}, "contract net protocol with a central contractor"},
      {AllocatorKind::Knapsack, {"ks", "KnapSackMobileRobot"}, "plan made in advance by an oracle (docs/model.md#oracles)"},
      {AllocatorKind::UtilityIntent, {"uf-intent"}, "utility function plus a 'pursuing T' broadcast and an inertia margin"},
      {AllocatorKind::Greedy, {"greedy"}, "central sequential greedy by utility on every event (sim/planner.h)"},
      {AllocatorKind::Ssi, {"ssi"}, "sequential single-item auctions, cheapest-insertion bundles (sim/ssi.h)"},
      {AllocatorKind::Hungarian, {"hungarian"}, "central optimal instantaneous assignment on every event (sim/planner.h)"},
      {AllocatorKind::Cbba, {"cbba"}, "consensus-based bundle algorithm, decentralised bundles and consensus (sim/cbba.h)"},
  };
  return table;
}

AllocatorKind parse_allocator(std::string_view name) { return lookup_class_name(allocator_kinds(), name, "allocator"); }

std::vector<AllocatorKind> parse_allocator_list(std::string_view list) {
  std::vector<AllocatorKind> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    std::size_t comma = list.find(',', pos);
    if (comma == std::string_view::npos) comma = list.size();
    const std::string item = trim(list.substr(pos, comma - pos));
    if (item.empty()) throw Error("empty allocator name in '" + std::string(list) + "'");
    if (item == "all") {
      for (AllocatorKind k : kAllAllocators) out.push_back(k);
    } else {
      out.push_back(parse_allocator(item));
    }
    pos = comma + 1;
  }
  return out;
}

std::string_view to_string(AllocatorKind kind) { return name_of(allocator_kinds(), kind); }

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
  if (cnp_auction_period < 1) {
    throw Error("sim option cnp_auction_period = " + std::to_string(cnp_auction_period) + " must be at least 1");
  }
  if (cnp_completion_timeout < 0) {
    throw Error("sim option cnp_completion_timeout = " + std::to_string(cnp_completion_timeout) +
                " must be 0 (off) or positive");
  }
  if (!std::isfinite(intent_margin) || intent_margin < 0.0) {
    throw Error("sim option intent_margin = " + std::to_string(intent_margin) + " must be a number >= 0");
  }
  if (cbba_bundle_size < 1) {
    throw Error("sim option cbba_bundle_size = " + std::to_string(cbba_bundle_size) + " must be at least 1");
  }
  if (!std::isfinite(cbba_discount) || cbba_discount <= 0.0 || cbba_discount > 1.0) {
    throw Error("sim option cbba_discount = " + std::to_string(cbba_discount) + " must be in (0, 1]");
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
