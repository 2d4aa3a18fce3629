// One simulation run (docs/model.md#simulation) of a scenario with one of the study's allocators, and its
// metrics (docs/model.md#metrics). A run is a pure function of (scenario, capability data, allocator,
// options, seed): no globals, safe to call concurrently on shared const inputs, and
// bit-identical on every call.
//
//   dta::SimOptions options;                       // the study's defaults
//   dta::RunResult r = dta::run(scenario, data, dta::AllocatorKind::Utility, options, seed);
//   if (r.metrics.reactivity) std::printf("%.2f\n", *r.metrics.reactivity);
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "model/capability_data.h"
#include "model/geometry.h"
#include "model/ids.h"
#include "model/scenario.h"
#include "model/utility.h"
#include "oracle/oracles.h"
#include "oracle/plan.h"
#include "sim/allocator.h"
#include "sim/message.h"

namespace dta {

// the oracle that plans for KS (docs/model.md#oracles): OracleKind is defined in oracle/oracles.h
const std::vector<NamedValue<OracleKind>>& oracle_kinds();
OracleKind parse_oracle(std::string_view name);
std::string_view to_string(OracleKind kind);

// hungarian: what the optimal instantaneous assignment optimises (docs/model.md#assignment-model); AssignmentCost
// is defined in oracle/models.h
const std::vector<NamedValue<AssignmentCost>>& assignment_costs();
AssignmentCost parse_assignment_cost(std::string_view name);
std::string_view to_string(AssignmentCost cost);

// where a task's reactivity counts from (docs/model.md#metrics)
enum class ReactivityOrigin : std::uint8_t {
  AppearTime,   // the time written in the command that introduced it (the default)
  AppearCycle,  // the cycle in which that command ran, ceil(time)
};
const std::vector<NamedValue<ReactivityOrigin>>& reactivity_origins();
ReactivityOrigin parse_reactivity_origin(std::string_view name);
std::string_view to_string(ReactivityOrigin origin);

struct SimOptions {
  UtilityParams utility;               // the utility function (weights, components, D_max, m, s)
  double default_speed = 1.0;          // distance per cycle of a robot whose scenario gives none, > 0
  double endurance = 1500.0;           // E: the distance a robot may travel in all, > 0
  int max_cycles = 10000;              // cycles 0 .. max_cycles - 1 are simulated, >= 1
  bool early_stop = true;              // skip cycles that provably change nothing (docs/model.md#ending-a-run)
  int cnp_auction_period = 10;         // CNP: cycles an auction stays open, >= 1
  int cnp_completion_timeout = 0;      // CNP: cycles after an award before the contractor re-auctions
                                       //   an uncompleted task; 0 = off (the study)
  int cnp_reopen_limit = -1;           // CNP: times an auction nobody took opens again, then the
                                       //   task is given up; -1 = no limit (the study)
  bool cnp_energy_check = true;        // CNP: robots bid only on tasks within their remaining energy
  bool transmitted_private = false;    // `transmitted to` tasks stay with that robot (no relay)
  double message_loss = 0.0;           // probability in [0, 1) that one delivery is dropped
  OracleKind oracle = OracleKind::FirstFit;  // KS: who plans
  double intent_margin = 0.0;          // uf-intent: a robot switches target only when the new
                                       //   utility exceeds the current one by more than this, >= 0
  AssignmentCost hungarian_cost = AssignmentCost::NegatedUtility;  // hungarian: -U(a,t) or distance
  int cbba_bundle_size = 5;            // cbba: L, the tasks a robot's bundle holds at most, >= 1
  double cbba_discount = 0.99;         // cbba: lambda, a task reached at cycle tau is worth lambda^tau
                                       //   times its reward, in (0, 1]
  // communication range (distance units), > 0; infinity = unlimited (the study). A message
  // between two robots is delivered only if they are within comm_range of each other; one between
  // a robot and a central party (broadcaster, contractor, oracle, planner, auctioneer; placed at
  // the centre of the scenario's area) only within central_range of the centre. Messages from the
  // user (transmitted tasks) always arrive. Undelivered ones are counted apart (see Metrics).
  double comm_range = std::numeric_limits<double>::infinity();
  double central_range = std::numeric_limits<double>::infinity();
  ReactivityOrigin reactivity_from = ReactivityOrigin::AppearTime;  // a metric's definition only
  // throws dta::Error naming the bad field
  void validate() const;
};

// what happened to one task
struct TaskRecord {
  TaskId id;
  int priority = 1;
  double appear_time = 0.0;              // as in the scenario (cycles)
  std::optional<int> appear_cycle;       // the cycle its step ran (nullopt: after the horizon)
  std::optional<int> start_cycle;        // the cycle the completing robot last took it as target
  std::optional<int> completion_cycle;   // the cycle it was completed
  std::optional<RobotId> completed_by;
  double distance = 0.0;                 // moved by the completing robot from start to completion
};

// what happened to one robot
struct RobotRecord {
  RobotId id;
  bool entered = false;         // its `enters` step ran within the horizon
  double distance_moved = 0.0;  // total over the run
  double energy_left = 0.0;     // E - distance_moved (E if it never entered)
  int tasks_completed = 0;
  bool failed = false;
};

// docs/model.md#metrics; per-task metrics are nullopt when no task was completed, pct_complete
// and fairness when the scenario has no task (0/0: neither 100% nor fair, just undefined)
struct Metrics {
  std::optional<double> reactivity;               // mean of start - appear (cycles; SimOptions::reactivity_from)
  std::optional<double> distance_per_task;        // mean of TaskRecord::distance
  std::optional<double> fleet_distance_per_task;  // total distance of all robots / completed
  std::optional<double> utility_achieved;         // mean of (1/p) / max(distance, 1)
  std::optional<double> pct_complete;             // 100 * completed / tasks
  std::optional<double> fairness;                 // the decision of docs/model.md#fairness, in [0, 1]
  std::int64_t messages = 0;                      // deliveries (docs/model.md#messages), dropped ones included
  std::array<std::int64_t, kMessageTypeCount> messages_by_type{};  // indexed by MessageType
  std::int64_t messages_dropped = 0;              // deliveries lost to the loss model
  std::int64_t messages_out_of_range = 0;         // sends to a recipient out of range: neither
                                                  //   delivered nor counted in `messages`
  int tasks_total = 0;                            // every task of the scenario, all sources
  int tasks_completed = 0;
  int cycles_run = 0;   // 1 + the last cycle in which anything happened (the world settled after)
};

struct RunResult {
  Metrics metrics;
  std::vector<TaskRecord> tasks;    // indexed by TaskId::value
  std::vector<RobotRecord> robots;  // indexed by RobotId::value
  int cycles_simulated = 0;         // cycles actually stepped (fewer with early stopping); not a metric
};

// the event log of a run, for `--trace` and replay views
enum class TraceKind : std::uint8_t {
  RobotEnters,      // robot, position
  RobotFails,       // robot, position
  TaskAppears,      // task, task position
  TaskGenerated,    // robot (the one that spotted it), task, task position
  TaskTransmitted,  // robot (the recipient), task, task position
  TargetSet,        // robot takes task as its target, robot position
  TargetCleared,    // robot has no target any more, robot position
  TaskCompleted,    // robot, task, position
  TaskAbsent,       // robot reached its target and found the task gone
  Move,             // robot's position after its move in this cycle
};
inline constexpr int kTraceKindCount = 10;
std::string_view to_string(TraceKind kind);

struct TraceEvent {
  int cycle = 0;
  TraceKind kind = TraceKind::Move;
  std::optional<RobotId> robot;
  std::optional<TaskId> task;
  Vec2 position;
};

// one delivery of a message (docs/model.md#messages counts each one), for replay views
struct MessageEvent {
  int cycle = 0;
  MessageType type = MessageType::TaskAnnounce;
  Address from;
  Address to;                  // this delivery's recipient: a robot or a central party
  std::optional<TaskId> task;  // the task it is about (none for a TaskList)
  bool dropped = false;        // lost to the loss model
};

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void on_event(const TraceEvent& event) = 0;
  // every delivery, as it happens; ignored unless a sink wants it
  virtual void on_message(const MessageEvent& /*message*/) {}
};

// Runs the scenario with the allocator. KS plans with options.oracle. Throws dta::Error on bad
// options (options.validate(), the utility parameters).
RunResult run(const Scenario& scenario, const CapabilityData& data, AllocatorKind allocator,
              const SimOptions& options, std::uint64_t seed, TraceSink* trace = nullptr);

// KS with a plan made elsewhere (any oracle); plan.robots.size() must equal the robot count.
RunResult run_with_plan(const Scenario& scenario, const CapabilityData& data, const Plan& plan,
                        const SimOptions& options, std::uint64_t seed, TraceSink* trace = nullptr);

// The profit (oracle/models.h units: tasks, or 60/p each) of the tasks a run completed: what a
// gap study counts for an allocator on a scenario, against the bounds in the same units.
std::int64_t completed_profit(const RunResult& run, ProfitKind profit);

}  // namespace dta
