#include "model/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

#include "model/error.h"
#include "model/format.h"

namespace dta {

namespace {

void check_point(const std::string& who, Vec2 p, const Area& area) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error(who + ": position is not finite");
  if (!area.contains(p)) {
    throw Error(who + ": position (" + number_17g(p.x) + ", " + number_17g(p.y) + ") is outside the area [0, " +
                number_17g(area.width) + "] x [0, " + number_17g(area.height) + "]");
  }
}

void check_label(const std::string& who, std::int64_t label) {
  if (label < 0 || label > kMaxScenarioId) {
    throw Error(who + ": id " + std::to_string(label) + " is outside [0, " + std::to_string(kMaxScenarioId) + "]");
  }
}

void check_robot(const Robot& r, const Area& area) {
  const std::string who = "robot " + robot_name(r);
  check_label(who, r.label);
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
  const std::string who = "task " + task_name(t);
  check_label(who, t.label);
  check_point(who, t.position, area);
  if (t.priority < 1 || t.priority > 5) {
    throw Error(who + ": priority " + std::to_string(t.priority) + " is outside 1..5");
  }
  if (t.required.empty()) throw Error(who + ": requires at least one capability");
  if (!(t.appear_time >= 0.0 && t.appear_time <= kMaxScenarioTime))
    throw Error(who + ": appear time must be in [0, " + number_g(kMaxScenarioTime) + "]");
}

// robots (or tasks) indexed 0, 1, ... with strictly ascending labels, each checked by `check`
template <typename Item, typename Check>
void check_indexed(const std::vector<Item>& items, const char* kind, std::string (*name)(const Item&), Check check) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    if (item.id.value != static_cast<std::int32_t>(i)) {
      throw Error(std::string(kind) + " number " + std::to_string(i) + " (" + name(item) + ") has index " +
                  std::to_string(item.id.value) + ", expected " + std::to_string(i) + " (" + kind +
                  "s are indexed in ascending id order)");
    }
    check(item);
    if (i > 0 && item.label <= items[i - 1].label) {
      if (item.label == items[i - 1].label) throw Error(std::string(kind) + " id " + name(item) + " is used twice");
      throw Error(std::string(kind) + " " + name(item) + " is listed after " + name(items[i - 1]) + " (" + kind +
                  "s are listed in ascending id order)");
    }
  }
}

// rank[k]: the index of items[k] once sorted by label; throws on a label used twice
template <typename Item>
std::vector<std::int32_t> label_ranks(const std::vector<Item>& items, const char* kind, std::string (*name)(const Item&)) {
  if (items.size() > static_cast<std::size_t>(kMaxScenarioId)) {
    throw Error(std::string("a scenario holds at most ") + std::to_string(kMaxScenarioId) + " " + kind + "s");
  }
  std::vector<std::size_t> order(items.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return items[a].label < items[b].label; });
  std::vector<std::int32_t> rank(items.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && items[order[k]].label == items[order[k - 1]].label) {
      throw Error(std::string(kind) + " id " + name(items[order[k]]) + " is used twice");
    }
    rank[order[k]] = static_cast<std::int32_t>(k);
  }
  return rank;
}

// items[k] moved to index rank[k], its id set to match
template <typename Item, typename Id>
std::vector<Item> permuted(std::vector<Item> items, const std::vector<std::int32_t>& rank) {
  std::vector<Item> out(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto at = static_cast<std::size_t>(rank[k]);
    out[at] = std::move(items[k]);
    out[at].id = Id{rank[k]};
  }
  return out;
}

}  // namespace

std::string robot_name(const Robot& robot) { return "UAV<" + std::to_string(robot.label) + ">"; }
std::string task_name(const Task& task) { return "T<" + std::to_string(task.label) + ">"; }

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
  // indexed in ascending id order, and each value in range
  check_indexed(robots_, "robot", robot_name, [&](const Robot& r) { check_robot(r, area_); });
  check_indexed(tasks_, "task", task_name, [&](const Task& t) { check_task(t, area_); });

  // the events: times, each robot entering and each task introduced once, and who may act
  enum class State { Absent, Present, Failed };
  std::vector<State> robot_state(robots_.size(), State::Absent);
  std::vector<char> introduced(tasks_.size(), 0);
  double last_time = 0.0;
  auto robot_ok = [&](RobotId id, const std::string& what) -> std::size_t {
    if (id.value < 0 || static_cast<std::size_t>(id.value) >= robots_.size()) {
      throw Error(what + ": robot number " + std::to_string(id.value) + " does not exist (the scenario has " +
                  std::to_string(robots_.size()) + ")");
    }
    return static_cast<std::size_t>(id.value);
  };
  auto introduce = [&](TaskId id, double time, const std::string& what) {
    if (id.value < 0 || static_cast<std::size_t>(id.value) >= tasks_.size()) {
      throw Error(what + ": task number " + std::to_string(id.value) + " does not exist (the scenario has " +
                  std::to_string(tasks_.size()) + ")");
    }
    const auto k = static_cast<std::size_t>(id.value);
    if (introduced[k]) throw Error(what + ": task id " + task_name(tasks_[k]) + " is introduced twice");
    if (tasks_[k].appear_time != time) {
      throw Error(what + ": task " + task_name(tasks_[k]) + " has appear time " + number_17g(tasks_[k].appear_time) +
                  " but its command is at time " + number_17g(time));
    }
    introduced[k] = 1;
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
      const std::size_t r = robot_ok(enters->robot, what);
      const std::string who = robot_name(robots_[r]);
      if (robot_state[r] != State::Absent) throw Error(what + ": robot id " + who + " enters twice");
      if (robots_[r].enter_time != ev.time) {
        throw Error(what + ": robot " + who + " has enter time " + number_17g(robots_[r].enter_time) +
                    " but its command is at time " + number_17g(ev.time));
      }
      robot_state[r] = State::Present;
    } else if (const auto* appears = std::get_if<TaskAppears>(&ev.body)) {
      introduce(appears->task, ev.time, what);
    } else if (const auto* generated = std::get_if<TaskGenerated>(&ev.body)) {
      const std::size_t r = robot_ok(generated->by, what);
      if (robot_state[r] == State::Absent) {
        throw Error(what + ": robot " + robot_name(robots_[r]) + " generates a task before it enters");
      }
      if (robot_state[r] == State::Failed) {
        throw Error(what + ": robot " + robot_name(robots_[r]) + " generates a task after it failed");
      }
      introduce(generated->task, ev.time, what);
    } else if (const auto* fails = std::get_if<RobotFails>(&ev.body)) {
      const std::size_t r = robot_ok(fails->robot, what);
      if (robot_state[r] == State::Absent)
        throw Error(what + ": robot " + robot_name(robots_[r]) + " fails before it enters");
      if (robot_state[r] == State::Failed) throw Error(what + ": robot " + robot_name(robots_[r]) + " fails twice");
      robot_state[r] = State::Failed;
    } else if (const auto* sent = std::get_if<TaskTransmitted>(&ev.body)) {
      const std::size_t r = robot_ok(sent->to, what);
      if (robot_state[r] == State::Absent) {
        throw Error(what + ": task transmitted to robot " + robot_name(robots_[r]) + " before it enters");
      }
      introduce(sent->task, ev.time, what);
    }
  }
  // everything listed was introduced by a command
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    if (robot_state[r] == State::Absent) throw Error("robot " + robot_name(robots_[r]) + " never enters");
  }
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    if (!introduced[t]) throw Error("task " + task_name(tasks_[t]) + " is never introduced");
  }
}

Scenario Scenario::from_any_order(Area area, std::vector<Robot> robots, std::vector<Task> tasks,
                                  std::vector<Event> events) {
  const std::vector<std::int32_t> robot_rank = label_ranks(robots, "robot", robot_name);
  const std::vector<std::int32_t> task_rank = label_ranks(tasks, "task", task_name);
  for (std::size_t e = 0; e < events.size(); ++e) {
    const std::string what = "event " + std::to_string(e) + " (time " + number_17g(events[e].time) + ")";
    const auto robot = [&](RobotId& id) {
      if (id.value < 0 || static_cast<std::size_t>(id.value) >= robots.size()) {
        throw Error(what + ": robot number " + std::to_string(id.value) + " does not exist (the scenario has " +
                    std::to_string(robots.size()) + ")");
      }
      id = RobotId{robot_rank[static_cast<std::size_t>(id.value)]};
    };
    const auto task = [&](TaskId& id) {
      if (id.value < 0 || static_cast<std::size_t>(id.value) >= tasks.size()) {
        throw Error(what + ": task number " + std::to_string(id.value) + " does not exist (the scenario has " +
                    std::to_string(tasks.size()) + ")");
      }
      id = TaskId{task_rank[static_cast<std::size_t>(id.value)]};
    };
    std::visit(
        [&](auto& body) {
          using T = std::decay_t<decltype(body)>;
          if constexpr (std::is_same_v<T, RobotEnters>) robot(body.robot);
          if constexpr (std::is_same_v<T, TaskAppears>) task(body.task);
          if constexpr (std::is_same_v<T, TaskGenerated>) {
            robot(body.by);
            task(body.task);
          }
          if constexpr (std::is_same_v<T, RobotFails>) robot(body.robot);
          if constexpr (std::is_same_v<T, TaskTransmitted>) {
            task(body.task);
            robot(body.to);
          }
        },
        events[e].body);
  }
  return Scenario(area, permuted<Robot, RobotId>(std::move(robots), robot_rank),
                  permuted<Task, TaskId>(std::move(tasks), task_rank), std::move(events));
}

std::optional<RobotId> Scenario::find_robot(std::int64_t label) const {
  const auto it = std::lower_bound(robots_.begin(), robots_.end(), label,
                                   [](const Robot& r, std::int64_t l) { return r.label < l; });
  if (it == robots_.end() || it->label != label) return std::nullopt;
  return it->id;
}

std::optional<TaskId> Scenario::find_task(std::int64_t label) const {
  const auto it = std::lower_bound(tasks_.begin(), tasks_.end(), label,
                                   [](const Task& t, std::int64_t l) { return t.label < l; });
  if (it == tasks_.end() || it->label != label) return std::nullopt;
  return it->id;
}

Scenario relabel(const Scenario& scenario, const std::function<std::int64_t(std::int64_t)>& robot_label,
                 const std::function<std::int64_t(std::int64_t)>& task_label) {
  // the events name robots and tasks by index, which is their position in these copies
  std::vector<Robot> robots = scenario.robots();
  std::vector<Task> tasks = scenario.tasks();
  for (Robot& r : robots) r.label = robot_label(r.label);
  for (Task& t : tasks) t.label = task_label(t.label);
  return Scenario::from_any_order(scenario.area(), std::move(robots), std::move(tasks), scenario.events());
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
        notes.push_back(task_name(scenario.task(sent->task)) + " is transmitted to " + robot_name(scenario.robot(sent->to)) +
                        " at time " + number_17g(ev.time) +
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
