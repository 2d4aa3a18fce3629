#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "model/error.h"
#include "model/seed_streams.h"

namespace dta {

namespace {

// the cycle a step at time t runs in: the first k >= t (beyond the horizon: never)
int event_cycle(double time, int max_cycles) {
  const double c = std::ceil(time);
  if (!(c < static_cast<double>(max_cycles))) return max_cycles;
  return static_cast<int>(c);
}

}  // namespace

Simulation::Simulation(const Scenario& scenario, const CapabilityData& data, AllocatorKind allocator,
                       const SimOptions& options, std::uint64_t seed, TraceSink* trace, const Plan* plan)
    : Simulation(scenario, data, allocator_info(allocator), nullptr, options, seed, trace, plan) {}

Simulation::Simulation(const Scenario& scenario, const CapabilityData& data, RobotPolicy& policy,
                       const SimOptions& options, std::uint64_t seed, TraceSink* trace)
    : Simulation(scenario, data, policy_allocator_info(), &policy, options, seed, trace, nullptr) {}

Simulation::Simulation(const Scenario& scenario, const CapabilityData& data,
                       const AllocatorInfo& allocator, RobotPolicy* policy,
                       const SimOptions& options, std::uint64_t seed, TraceSink* trace,
                       const Plan* plan)
    : scenario_(scenario),
      allocator_(&allocator),
      needs_neighbours_(policy != nullptr ? policy->wants_neighbours()
                                          : allocator.needs_neighbours),
      options_(options),
      trace_(trace),
      model_(options.utility, data),
      network_(this),
      fleet_(this),
      loss_rng_(derive_seed(seed, {seed_streams::kLoss, 0})) {
  options_.validate();
  const std::size_t n_robots = scenario.robots().size();
  const std::size_t n_tasks = scenario.tasks().size();

  // an allocator that plans ahead (KS): the plan, given or made now (its oracle sees the whole
  // scenario)
  if (allocator_->make_plan != nullptr) {
    if (plan != nullptr) {
      check_plan(*plan, scenario);
      plan_ = *plan;
    } else {
      plan_ = allocator_->make_plan(scenario, model_.function(), options_);
    }
  }

  robots_.resize(n_robots);
  agents_.reserve(n_robots);
  for (const Robot& r : scenario.robots()) {
    AgentConfig c;
    c.id = r.id;
    c.capabilities = r.capabilities;
    c.utility = &model_;
    c.seed = derive_seed(seed, {static_cast<std::uint64_t>(r.id.value)});
    c.keep_transmitted = options_.transmitted_private;
    if (allocator_->configure_agent != nullptr) allocator_->configure_agent(c, options_);
    agents_.push_back(policy != nullptr ? make_policy_agent(c, *policy)
                                        : make_agent(allocator.kind, c));
  }
  present_.reserve(n_robots);
  limited_range_ = std::isfinite(options_.comm_range) || std::isfinite(options_.central_range);
  centre_ = Vec2{scenario.area().width / 2.0, scenario.area().height / 2.0};
  task_active_.assign(n_tasks, 0);
  task_records_.resize(n_tasks);
  for (const Task& t : scenario.tasks()) {
    TaskRecord& rec = task_records_[idx(t.id)];
    rec.id = t.id;
    rec.priority = t.priority;
    rec.appear_time = t.appear_time;
  }
  coordinator_ = allocator_->make_coordinator(CoordinatorContext{options_, &fleet_, &model_.function()});
  event_cycle_.reserve(scenario.events().size());
  for (const Event& e : scenario.events()) event_cycle_.push_back(event_cycle(e.time, options_.max_cycles));
}

TaskInfo Simulation::info(TaskId task) const {
  const Task& t = scenario_.task(task);
  return TaskInfo{t.id, t.position, t.priority, t.required, t.appear_time};
}

std::vector<PlanRobot> Simulation::Fleet::working_robots() const {
  std::vector<PlanRobot> out;
  for (RobotId id : sim_->present_) {
    const RobotRun& r = sim_->robots_[idx(id)];
    if (r.failed) continue;
    out.push_back(PlanRobot{id, sim_->scenario_.robot(id).capabilities, r.position, r.energy});
  }
  return out;
}

std::span<const RobotId> Simulation::neighbours(RobotId robot) {
  neighbours_.clear();
  const RobotRun& me = robots_[idx(robot)];
  for (RobotId id : present_) {
    const RobotRun& r = robots_[idx(id)];
    if (id == robot || r.failed) continue;
    if (travel_distance(me.position, r.position) <= options_.comm_range) neighbours_.push_back(id);
  }
  return neighbours_;
}

RobotSelf Simulation::self(RobotId robot, int cycle) const {
  const RobotRun& r = robots_[idx(robot)];
  return RobotSelf{r.position, r.energy, cycle, r.speed};
}

void Simulation::emit(int cycle, TraceKind kind, std::optional<RobotId> robot, std::optional<TaskId> task,
                      Vec2 position) {
  if (trace_ != nullptr) trace_->on_event(TraceEvent{cycle, kind, robot, task, position});
}

// ---------------------------------------------------------------------------------------------
// the network

void Simulation::Network::flush() {
  // delivering may queue replies; they are delivered in the same pass (zero latency)
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const Message m = queue_[head];
    switch (m.to.party) {
      case Party::Robot:
        deliver_one(m, Party::Robot, m.to.robot);
        break;
      case Party::AllRobots:
        // every robot present except the sender, in id order
        for (std::size_t i = 0; i < sim_->present_.size(); ++i) {
          const RobotId r = sim_->present_[i];
          if (m.from.party == Party::Robot && m.from.robot == r) continue;
          deliver_one(m, Party::Robot, r);
        }
        break;
      default:
        deliver_one(m, m.to.party, {});
        break;
    }
  }
  queue_.clear();
}

bool Simulation::Network::reaches(const Message& m, Party party, RobotId robot) const {
  const Simulation& s = *sim_;
  if (m.from.party == Party::User) return true;
  // where one end of the message is: a robot's position, or nullopt for a central party
  auto where = [&](Party p, RobotId r) -> std::optional<Vec2> {
    if (p != Party::Robot) return std::nullopt;
    if (r.value < 0 || s.idx(r) >= s.robots_.size()) return std::nullopt;
    return s.robots_[s.idx(r)].position;
  };
  const std::optional<Vec2> a = where(m.from.party, m.from.robot);
  const std::optional<Vec2> b = where(party, robot);
  if (a && b) return travel_distance(*a, *b) <= s.options_.comm_range;
  if (a) return travel_distance(*a, s.centre_) <= s.options_.central_range;
  if (b) return travel_distance(*b, s.centre_) <= s.options_.central_range;
  return true;  // between two central parties
}

void Simulation::Network::deliver_one(const Message& m, Party party, RobotId robot) {
  Simulation& s = *sim_;
  if (s.limited_range_ && !reaches(m, party, robot)) {
    ++s.out_of_range_;
    s.activity_ = true;
    return;
  }
  ++s.messages_;
  ++s.by_type_[static_cast<std::size_t>(index_of(m.type))];
  s.activity_ = true;
  const bool lost = s.options_.message_loss > 0.0 && s.loss_rng_.bernoulli(s.options_.message_loss);
  if (s.trace_ != nullptr) {
    const std::optional<TaskId> task = m.type == MessageType::TaskList ? std::nullopt : std::optional<TaskId>(m.task.id);
    s.trace_->on_message(MessageEvent{s.current_cycle_, m.type, m.from, Address{party, robot}, task, lost});
  }
  if (lost) {
    ++s.dropped_;
    return;
  }
  switch (party) {
    case Party::Robot: {
      if (robot.value < 0 || s.idx(robot) >= s.robots_.size()) return;
      const RobotRun& r = s.robots_[s.idx(robot)];
      // not there yet, or failed: nobody takes it in
      if (!r.present || r.failed) return;
      s.agents_[s.idx(robot)]->receive(m, *this);
      return;
    }
    case Party::Broadcaster:
    case Party::Contractor:
    case Party::Planner:
      s.coordinator_->receive(m, s.current_cycle_, *this);
      return;
    default:
      return;
  }
}

// ---------------------------------------------------------------------------------------------
// scenario steps (docs/model.md#scenario-files, #events)

void Simulation::activate(TaskId task, int cycle) {
  task_active_[idx(task)] = 1;
  task_records_[idx(task)].appear_cycle = cycle;
}

void Simulation::run_event(const Event& event, int cycle) {
  activity_ = true;
  std::visit(
      [&](const auto& body) {
        using T = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<T, RobotEnters>) {
          const Robot& robot = scenario_.robot(body.robot);
          RobotRun& r = robots_[idx(body.robot)];
          if (r.present) return;
          r.present = true;
          r.position = robot.position;
          r.energy = options_.endurance;
          r.speed = robot.speed.value_or(options_.default_speed);
          present_.insert(std::upper_bound(present_.begin(), present_.end(), body.robot), body.robot);
          emit(cycle, TraceKind::RobotEnters, body.robot, std::nullopt, r.position);
          // planned ahead (KS): the oracle hands it its list
          if (allocator_->make_plan != nullptr) {
            Message list;
            list.type = MessageType::TaskList;
            list.from = Address::oracle();
            list.to = Address::of(body.robot);
            list.task_list = plan_.robots[idx(body.robot)];
            network_.send(list);
          }
          coordinator_->robot_enters(body.robot, cycle, network_);
        } else if constexpr (std::is_same_v<T, TaskAppears>) {
          activate(body.task, cycle);
          emit(cycle, TraceKind::TaskAppears, std::nullopt, body.task, scenario_.task(body.task).position);
          coordinator_->task_appears(info(body.task), cycle, network_);
        } else if constexpr (std::is_same_v<T, TaskGenerated>) {
          activate(body.task, cycle);
          emit(cycle, TraceKind::TaskGenerated, body.by, body.task, scenario_.task(body.task).position);
          const RobotRun& r = robots_[idx(body.by)];
          // a robot not there (or failed) spots nothing: the task exists, nobody hears of it
          if (r.present && !r.failed) agents_[idx(body.by)]->generate(info(body.task), network_);
        } else if constexpr (std::is_same_v<T, RobotFails>) {
          RobotRun& r = robots_[idx(body.robot)];
          if (!r.present || r.failed) return;
          r.failed = true;
          emit(cycle, TraceKind::RobotFails, body.robot, std::nullopt, r.position);
          // the working robots within range notice (cbba voids its claims; others ignore it)
          for (RobotId other : neighbours(body.robot)) agents_[idx(other)]->peer_failed(body.robot, cycle);
          coordinator_->robot_fails(body.robot, cycle, network_);
        } else if constexpr (std::is_same_v<T, TaskTransmitted>) {
          activate(body.task, cycle);
          emit(cycle, TraceKind::TaskTransmitted, body.to, body.task, scenario_.task(body.task).position);
          Message m;
          m.type = MessageType::TaskTransmit;
          m.from = Address::user();
          m.to = Address::of(body.to);
          m.task = info(body.task);
          network_.send(m);
        }
      },
      event.body);
  network_.flush();
}

// ---------------------------------------------------------------------------------------------
// one cycle (docs/model.md#one-cycle)

// records a change of the robot's target: the start of a task is the cycle it last became target
void Simulation::sync_target(RobotId robot, int cycle) {
  RobotRun& r = robots_[idx(robot)];
  const std::optional<TaskId> now = agents_[idx(robot)]->target();
  if (now == r.target) return;
  r.target = now;
  r.start_cycle = cycle;
  r.start_odometer = r.odometer;
  activity_ = true;
  emit(cycle, now ? TraceKind::TargetSet : TraceKind::TargetCleared, robot, now, r.position);
}

void Simulation::step(int cycle, std::optional<RobotId> stop_after) {
  current_cycle_ = cycle;
  activity_ = false;

  // 1. the scenario steps due, in file order
  while (next_event_ < event_cycle_.size() && event_cycle_[next_event_] <= cycle) {
    run_event(scenario_.events()[next_event_], cycle);
    ++next_event_;
  }

  // 2. the coordinator (CNP closes auctions one award at a time)
  while (coordinator_->act(cycle, network_)) network_.flush();
  network_.flush();

  // 3. robots in id order
  for (std::size_t i = 0; i < present_.size(); ++i) {
    const RobotId id = present_[i];
    RobotRun& r = robots_[idx(id)];
    if (r.failed) continue;
    RobotAgent& agent = *agents_[idx(id)];
    sync_target(id, cycle);

    // (a) completing: at its target, the task still active and it suits
    if (r.target) {
      const TaskId t = *r.target;
      const Task& task = scenario_.task(t);
      if (r.position == task.position) {
        if (task_active_[idx(t)] &&
            model_.function().suitability(scenario_.robot(id).capabilities, task.required) > 0.0) {
          task_active_[idx(t)] = 0;
          TaskRecord& rec = task_records_[idx(t)];
          rec.completion_cycle = cycle;
          rec.start_cycle = r.start_cycle;
          rec.completed_by = id;
          rec.distance = r.odometer - r.start_odometer;
          ++r.tasks_completed;
          activity_ = true;
          emit(cycle, TraceKind::TaskCompleted, id, t, r.position);
          agent.complete(self(id, cycle), network_);
          network_.flush();
        } else if (!task_active_[idx(t)]) {
          activity_ = true;
          emit(cycle, TraceKind::TaskAbsent, id, t, r.position);
          agent.task_absent(self(id, cycle));
        }
      }
    }

    // (b) deciding, with the messages delivered so far
    RobotSelf me = self(id, cycle);
    if (needs_neighbours_) me.neighbours = neighbours(id);
    agent.decide(me, network_);
    network_.flush();
    sync_target(id, cycle);
    if (stop_after && *stop_after == id) {
      paused_ = true;
      return;
    }

    // (c) moving min(v, distance, energy) straight towards the target
    if (r.target) {
      const Vec2 goal = scenario_.task(*r.target).position;
      const double d = travel_distance(r.position, goal);
      const double move = std::min({r.speed, d, r.energy});
      if (move > 0.0) {
        if (move == d) {
          r.position = goal;
        } else {
          const double f = move / d;
          r.position = Vec2{r.position.x + (goal.x - r.position.x) * f, r.position.y + (goal.y - r.position.y) * f};
        }
        r.energy = std::max(0.0, r.energy - move);
        r.odometer += move;
        activity_ = true;
        emit(cycle, TraceKind::Move, id, r.target, r.position);
      }
    }
  }
  if (activity_) last_active_ = cycle;
}

RunResult Simulation::run() {
  if (paused_ || cycles_simulated_ > 0) throw Error("simulation: run() may be called once, on a fresh simulation");
  const int horizon = options_.max_cycles;
  int cycle = 0;
  while (cycle < horizon) {
    step(cycle, std::nullopt);
    ++cycles_simulated_;
    if (options_.early_stop && !activity_) {
      // A cycle in which nothing happened (no step, no message, no move, no new target) leaves
      // the world and every robot's knowledge as they were, so each following cycle is the
      // same until a scenario step is due or the coordinator's own timer fires (a CNP auction
      // closing or re-opening, a completion timeout): skip to the first of those.
      int next = next_event_ < event_cycle_.size() ? event_cycle_[next_event_] : horizon;
      if (const std::optional<int> wake = coordinator_->next_wakeup(cycle)) next = std::min(next, *wake);
      cycle = std::max(next, cycle + 1);
      continue;
    }
    ++cycle;
  }
  current_cycle_ = horizon;
  return result();
}

void Simulation::run_to_decision(int cycle, RobotId robot) {
  if (cycle < 0 || cycle >= options_.max_cycles) {
    throw Error("time " + std::to_string(cycle) + " is outside the horizon 0.." + std::to_string(options_.max_cycles - 1));
  }
  if (robot.value < 0 || idx(robot) >= robots_.size()) {
    throw Error("robot number " + std::to_string(robot.value) + " is not in the scenario");
  }
  if (paused_) throw Error("simulation: already stopped at a decision");
  for (int k = 0; k < cycle; ++k) {
    step(k, std::nullopt);
    ++cycles_simulated_;
  }
  step(cycle, robot);
  ++cycles_simulated_;
}

}  // namespace dta
