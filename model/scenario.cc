#include "model/scenario.h"

#include <cmath>
#include <cstdio>

#include "model/error.h"
#include "model/format.h"

namespace dta {

namespace {

std::string robot_name(RobotId id) { return "UAV<" + std::to_string(id.value) + ">"; }
std::string task_name(TaskId id) { return "T<" + std::to_string(id.value) + ">"; }

void check_point(const std::string& who, Vec2 p, const Area& area) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error(who + ": position is not finite");
  if (!area.contains(p)) {
    throw Error(who + ": position (" + number_17g(p.x) + ", " + number_17g(p.y) + ") is outside the area [0, " +
                number_17g(area.width) + "] x [0, " + number_17g(area.height) + "]");
  }
}

void check_robot(const Robot& r, const Area& area) {
  const std::string who = "robot " + robot_name(r.id);
  check_point(who, r.position, area);
  if (!std::isfinite(r.heading) || r.heading < 0.0 || r.heading >= 360.0) {
    throw Error(who + ": heading " + number_17g(r.heading) + " is outside [0, 360)");
  }
  if (r.speed && !(*r.speed >= kMinSpeed && *r.speed <= kMaxSpeed)) {
    throw Error(who + ": speed " + number_17g(*r.speed) + " is outside [" + number_g(kMinSpeed) + ", " + number_g(kMaxSpeed) + "]");
  }
  if (r.capabilities.empty()) throw Error(who + ": needs at least one capability");
  if (r.rank < 0) throw Error(who + ": rank " + std::to_string(r.rank) + " is negative");
  if (!(r.enter_time >= 0.0 && r.enter_time <= kMaxScenarioTime))
    throw Error(who + ": enter time must be in [0, " + number_g(kMaxScenarioTime) + "]");
}

void check_task(const Task& t, const Area& area) {
  const std::string who = "task " + task_name(t.id);
  check_point(who, t.position, area);
  if (t.priority < 1 || t.priority > 5) {
    throw Error(who + ": priority " + std::to_string(t.priority) + " is outside 1..5");
  }
  if (t.required.empty()) throw Error(who + ": requires at least one capability");
  if (!(t.appear_time >= 0.0 && t.appear_time <= kMaxScenarioTime))
    throw Error(who + ": appear time must be in [0, " + number_g(kMaxScenarioTime) + "]");
}

}  // namespace

Scenario::Scenario(Area area, std::vector<Robot> robots, std::vector<Task> tasks,
                   std::vector<Event> events)
    : area_(area),
      robots_(std::move(robots)),
      tasks_(std::move(tasks)),
      events_(std::move(events)) {
  // the area
  const auto side_ok = [](double side) { return side >= kMinAreaSide && side <= kMaxAreaSide; };
  if (!side_ok(area_.width) || !side_ok(area_.height)) {
    throw Error("scenario area " + number_17g(area_.width) + " x " + number_17g(area_.height) + " must have a width and height in [" +
                number_g(kMinAreaSide) + ", " + number_g(kMaxAreaSide) + "]");
  }
  // dense ids in order, and each value in range
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].id.value != static_cast<std::int32_t>(i)) {
      throw Error("robot number " + std::to_string(i) + " has id " + robot_name(robots_[i].id) +
                  ", expected " + robot_name(RobotId{static_cast<std::int32_t>(i)}) +
                  " (ids are dense and in order)");
    }
    check_robot(robots_[i], area_);
  }
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (tasks_[i].id.value != static_cast<std::int32_t>(i)) {
      throw Error("task number " + std::to_string(i) + " has id " + task_name(tasks_[i].id) +
                  ", expected " + task_name(TaskId{static_cast<std::int32_t>(i)}) +
                  " (ids are dense and in order)");
    }
    check_task(tasks_[i], area_);
  }

  // the events: times, the order robots enter and tasks are introduced, and who may act
  enum class State { Absent, Present, Failed };
  std::vector<State> robot_state(robots_.size(), State::Absent);
  std::size_t robots_entered = 0;
  std::size_t tasks_introduced = 0;
  double last_time = 0.0;
  auto robot_ok = [&](RobotId id, const std::string& what) -> std::size_t {
    if (id.value < 0 || static_cast<std::size_t>(id.value) >= robots_.size()) {
      throw Error(what + ": robot " + robot_name(id) + " does not exist");
    }
    return static_cast<std::size_t>(id.value);
  };
  auto introduce = [&](TaskId id, double time, const std::string& what) {
    if (id.value < 0 || static_cast<std::size_t>(id.value) >= tasks_.size()) {
      throw Error(what + ": task " + task_name(id) + " does not exist");
    }
    if (static_cast<std::size_t>(id.value) != tasks_introduced) {
      if (static_cast<std::size_t>(id.value) < tasks_introduced) {
        throw Error(what + ": task id " + task_name(id) + " is already used");
      }
      throw Error(what + ": task " + task_name(id) + " out of order, expected " +
                  task_name(TaskId{static_cast<std::int32_t>(tasks_introduced)}) +
                  " (task ids are dense, in order)");
    }
    if (tasks_[tasks_introduced].appear_time != time) {
      throw Error(what + ": task " + task_name(id) + " has appear time " +
                  number_17g(tasks_[tasks_introduced].appear_time) + " but its command is at time " +
                  number_17g(time));
    }
    ++tasks_introduced;
  };
  for (std::size_t e = 0; e < events_.size(); ++e) {
    const Event& ev = events_[e];
    const std::string what = "event " + std::to_string(e) + " (time " + number_17g(ev.time) + ")";
    if (!(ev.time >= 0.0 && ev.time <= kMaxScenarioTime))
      throw Error(what + ": time must be in [0, " + number_g(kMaxScenarioTime) + "]");
    if (ev.time < last_time) {
      throw Error(what + ": time goes back (the previous command is at time " + number_17g(last_time) +
                  ")");
    }
    last_time = ev.time;
    if (const auto* enters = std::get_if<RobotEnters>(&ev.body)) {
      std::size_t r = robot_ok(enters->robot, what);
      if (robot_state[r] != State::Absent)
        throw Error(what + ": robot id " + robot_name(enters->robot) + " enters twice");
      if (r != robots_entered) {
        throw Error(what + ": robot " + robot_name(enters->robot) + " out of order, expected " +
                    robot_name(RobotId{static_cast<std::int32_t>(robots_entered)}) +
                    " (robot ids are dense, in order)");
      }
      if (robots_[r].enter_time != ev.time) {
        throw Error(what + ": robot " + robot_name(enters->robot) + " has enter time " +
                    number_17g(robots_[r].enter_time) + " but its command is at time " + number_17g(ev.time));
      }
      robot_state[r] = State::Present;
      ++robots_entered;
    } else if (const auto* appears = std::get_if<TaskAppears>(&ev.body)) {
      introduce(appears->task, ev.time, what);
    } else if (const auto* generated = std::get_if<TaskGenerated>(&ev.body)) {
      std::size_t r = robot_ok(generated->by, what);
      if (robot_state[r] == State::Absent) {
        throw Error(what + ": robot " + robot_name(generated->by) +
                    " generates a task before it enters");
      }
      if (robot_state[r] == State::Failed) {
        throw Error(what + ": robot " + robot_name(generated->by) +
                    " generates a task after it failed");
      }
      introduce(generated->task, ev.time, what);
    } else if (const auto* fails = std::get_if<RobotFails>(&ev.body)) {
      std::size_t r = robot_ok(fails->robot, what);
      if (robot_state[r] == State::Absent)
        throw Error(what + ": robot " + robot_name(fails->robot) + " fails before it enters");
      if (robot_state[r] == State::Failed)
        throw Error(what + ": robot " + robot_name(fails->robot) + " fails twice");
      robot_state[r] = State::Failed;
    } else if (const auto* sent = std::get_if<TaskTransmitted>(&ev.body)) {
      std::size_t r = robot_ok(sent->to, what);
      if (robot_state[r] == State::Absent) {
        throw Error(what + ": task transmitted to robot " + robot_name(sent->to) +
                    " before it enters");
      }
      introduce(sent->task, ev.time, what);
    }
  }
  // everything listed was introduced by a command
  if (robots_entered != robots_.size()) {
    throw Error("robot " + robot_name(RobotId{static_cast<std::int32_t>(robots_entered)}) +
                " never enters");
  }
  if (tasks_introduced != tasks_.size()) {
    throw Error("task " + task_name(TaskId{static_cast<std::int32_t>(tasks_introduced)}) +
                " is never introduced");
  }
}

std::vector<std::string> scenario_notes(const Scenario& scenario, int max_cycles) {
  std::vector<std::string> notes;
  std::vector<bool> failed(scenario.robots().size(), false);
  int past_horizon = 0;
  std::string first_past;
  for (const Event& ev : scenario.events()) {
    if (std::ceil(ev.time) >= static_cast<double>(max_cycles)) {
      if (past_horizon++ == 0) first_past = number_17g(ev.time);
      continue;
    }
    if (const auto* fails = std::get_if<RobotFails>(&ev.body)) {
      failed[static_cast<std::size_t>(fails->robot.value)] = true;
    } else if (const auto* sent = std::get_if<TaskTransmitted>(&ev.body)) {
      if (failed[static_cast<std::size_t>(sent->to.value)]) {
        notes.push_back(task_name(sent->task) + " is transmitted to " + robot_name(sent->to) + " at time " + number_17g(ev.time) +
                        ", after it failed: no robot hears of it");
      }
    }
  }
  if (past_horizon > 0) {
    notes.push_back(std::to_string(past_horizon) + (past_horizon == 1 ? " command is" : " commands are") +
                    " at or past the horizon of " + std::to_string(max_cycles) + " cycles (the first at time " + first_past +
                    ") and never run" + " (set AppMaxCycles or --max-cycles to include them)");
  }
  return notes;
}

}  // namespace dta
