// The time-stepped world of docs/model.md#one-cycle: an immutable scenario and one mutable run state (robots,
// tasks, the network, the coordinator and one agent per robot). run() in sim/run.h is the usual
// way in; this class also lets a caller stop at one robot's decision (`dta utility`).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "model/random.h"
#include "model/scenario.h"
#include "oracle/plan.h"
#include "sim/allocator_registry.h"
#include "sim/coordinators.h"
#include "sim/planner.h"
#include "sim/robot_api.h"
#include "sim/robot_policy.h"
#include "sim/run.h"

namespace dta {

class Simulation {
 public:
  // plan: KS only (nullptr: planned with options.oracle). Throws dta::Error on bad options.
  Simulation(const Scenario& scenario, const CapabilityData& data, AllocatorKind allocator,
             const SimOptions& options, std::uint64_t seed, TraceSink* trace = nullptr,
             const Plan* plan = nullptr);
  // a policy outside the registry (sim/robot_policy.h, docs/model.md#robot-policies); the
  // policy must outlive the simulation
  Simulation(const Scenario& scenario, const CapabilityData& data, RobotPolicy& policy,
             const SimOptions& options, std::uint64_t seed, TraceSink* trace = nullptr);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // every cycle to the horizon (skipping provably idle ones when options.early_stop), then
  // the records and metrics
  RunResult run();

  // Runs the cycles before `cycle` and, within it, the steps up to and including robot's
  // decision (step (b)), stopping before its move. The simulation cannot go on afterwards.
  // Throws dta::Error if cycle is outside the horizon or the robot is unknown.
  void run_to_decision(int cycle, RobotId robot);

  // the state of the world, for inspection
  const RobotAgent& agent(RobotId robot) const { return *agents_[idx(robot)]; }
  RobotSelf self(RobotId robot, int cycle) const;
  bool present(RobotId robot) const { return robots_[idx(robot)].present; }
  bool failed(RobotId robot) const { return robots_[idx(robot)].failed; }
  bool task_active(TaskId task) const { return task_active_[idx(task)] != 0; }
  const UtilityModel& utility_model() const { return model_; }
  const Plan& plan() const { return plan_; }

 private:
  struct RobotRun {
    bool present = false;
    bool failed = false;
    Vec2 position;
    double energy = 0.0;
    double speed = 1.0;
    double odometer = 0.0;        // distance moved so far
    std::optional<TaskId> target; // as of its last look
    int start_cycle = 0;          // when it last took that target
    double start_odometer = 0.0;
    int tasks_completed = 0;
  };

  // delivers messages within the cycle: counts each delivery, drops some if asked, hands the
  // rest to the recipient
  class Network final : public Outbox {
   public:
    explicit Network(Simulation* sim) : sim_(sim) {}
    void send(const Message& message) override { queue_.push_back(message); }
    void flush();

   private:
    void deliver_one(const Message& m, Party party, RobotId robot);
    // whether the range options let the message reach the recipient
    bool reaches(const Message& m, Party party, RobotId robot) const;
    Simulation* sim_;
    std::vector<Message> queue_;
  };

  // what the central planner reads of the fleet
  class Fleet final : public FleetView {
   public:
    explicit Fleet(const Simulation* sim) : sim_(sim) {}
    std::vector<PlanRobot> working_robots() const override;

   private:
    const Simulation* sim_;
  };

  Simulation(const Scenario& scenario, const CapabilityData& data, const AllocatorInfo& allocator,
             RobotPolicy* policy, const SimOptions& options, std::uint64_t seed, TraceSink* trace,
             const Plan* plan);

  static std::size_t idx(RobotId r) { return static_cast<std::size_t>(r.value); }
  static std::size_t idx(TaskId t) { return static_cast<std::size_t>(t.value); }

  void step(int cycle, std::optional<RobotId> stop_after);
  void run_event(const Event& event, int cycle);
  void activate(TaskId task, int cycle);
  void sync_target(RobotId robot, int cycle);
  // cbba: the working robots within comm range of robot, by id, itself excluded
  std::span<const RobotId> neighbours(RobotId robot);
  void emit(int cycle, TraceKind kind, std::optional<RobotId> robot, std::optional<TaskId> task, Vec2 position);
  TaskInfo info(TaskId task) const;
  RunResult result() const;

  const Scenario& scenario_;
  const AllocatorInfo* allocator_;  // what the allocator is and how to build it
  bool needs_neighbours_ = false;   // decisions are told RobotSelf::neighbours
  SimOptions options_;
  TraceSink* trace_;
  UtilityModel model_;
  Plan plan_;

  std::vector<RobotRun> robots_;
  std::vector<std::unique_ptr<RobotAgent>> agents_;
  std::vector<RobotId> present_;    // entered, in id order (failed ones too)
  std::vector<char> task_active_;
  std::vector<TaskRecord> task_records_;
  std::unique_ptr<Coordinator> coordinator_;
  Network network_;
  Fleet fleet_;
  int current_cycle_ = 0;

  // scenario steps: the cycle each runs in, and the next one due
  std::vector<int> event_cycle_;
  std::size_t next_event_ = 0;

  // messages
  std::array<std::int64_t, kMessageTypeCount> by_type_{};
  std::int64_t messages_ = 0;
  std::int64_t dropped_ = 0;
  std::int64_t out_of_range_ = 0;
  bool limited_range_ = false;      // comm_range or central_range is finite
  Vec2 centre_;                     // where the central parties are, for central_range
  std::vector<RobotId> neighbours_; // scratch of neighbours()
  Rng loss_rng_;

  // whether anything happened in the current cycle, and the last cycle it did
  bool activity_ = false;
  int last_active_ = -1;
  int cycles_simulated_ = 0;
  bool paused_ = false;
};

}  // namespace dta
