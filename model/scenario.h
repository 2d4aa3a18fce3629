// Tasks, robots and scenarios (docs/model.md#entities and #scenario-files) as immutable values.
//
// A scenario is the list of timed commands of a scenario file, in file order, plus the
// area. Every robot and task carries the id written in the file (`label`: non-negative, at most
// kMaxScenarioId, distinct among robots and among tasks, in any order and with gaps), and is
// indexed by its rank among those ids: robots() and tasks() are in ascending label order and
// RobotId{k} / TaskId{k} name the k-th. Each robot enters once, each task is introduced once
// (by `appears`, `generates` or `transmitted to`); commands are in non-decreasing time; numbers
// lie within the limits below. The constructor checks all of this and throws dta::Error.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "model/capability.h"
#include "model/geometry.h"
#include "model/ids.h"

namespace dta {

// The ranges a scenario's numbers must lie in (docs/model.md#scenario-files, Limits). Within
// them every time, distance, travel time and energy converts to whole cycles or weight units
// without overflow (a distance is at most about 1.5e9, a travel time at most about 1.5e15
// cycles), and squared distances neither underflow nor overflow.
inline constexpr double kMaxScenarioTime = 1e15;  // cycles: enter, appear and command times
inline constexpr double kMinAreaSide = 1e-3;      // width and height of the area
inline constexpr double kMaxAreaSide = 1e9;
inline constexpr double kMinSpeed = 1e-6;         // distance per cycle
inline constexpr double kMaxSpeed = 1e9;
inline constexpr double kMaxEndurance = 1e15;     // distance
// the largest id `UAV<n>` or `T<n>` (a 32-bit signed integer, so every reader of dta's outputs
// holds it)
inline constexpr std::int64_t kMaxScenarioId = 2147483647;

struct Task {
  TaskId id;                  // its index in Scenario::tasks()
  std::int64_t label = 0;     // the id written in files, T<label>
  Vec2 position;
  int priority = 1;           // 1..5, 1 the most important
  CapabilitySet required;     // one or more
  double appear_time = 0.0;   // cycles; the time of the command that introduced the task
  friend bool operator==(const Task&, const Task&) = default;
};

struct Robot {
  RobotId id;                    // its index in Scenario::robots()
  std::int64_t label = 0;        // the id written in files, UAV<label>
  Vec2 position;                 // where it enters
  double heading = 0.0;          // degrees in [0, 360)
  std::optional<double> speed;   // distance per cycle; nullopt: the configured default
  CapabilitySet capabilities;    // one or more
  int rank = 0;
  double enter_time = 0.0;       // cycles
  friend bool operator==(const Robot&, const Robot&) = default;
};

// the five commands of docs/model.md#scenario-files
struct RobotEnters {
  RobotId robot;
  friend bool operator==(const RobotEnters&, const RobotEnters&) = default;
};
struct TaskAppears {
  TaskId task;
  friend bool operator==(const TaskAppears&, const TaskAppears&) = default;
};
struct TaskGenerated {  // a robot spots a task and announces it
  RobotId by;
  TaskId task;
  friend bool operator==(const TaskGenerated&, const TaskGenerated&) = default;
};
struct RobotFails {
  RobotId robot;
  friend bool operator==(const RobotFails&, const RobotFails&) = default;
};
struct TaskTransmitted {  // a user sends a task to one robot; the task's position is the user pt
  TaskId task;
  RobotId to;
  friend bool operator==(const TaskTransmitted&, const TaskTransmitted&) = default;
};

using EventBody = std::variant<RobotEnters, TaskAppears, TaskGenerated, RobotFails, TaskTransmitted>;

struct Event {
  double time = 0.0;  // cycles, >= 0; runs at the start of the first cycle k >= time
  EventBody body;
  friend bool operator==(const Event&, const Event&) = default;
};

class Scenario {
 public:
  Scenario() = default;
  // Checks ids, times, areas and values (see the file comment); throws dta::Error. robots[k].id
  // must be RobotId{k} and the labels ascending (tasks likewise); events name robots and tasks
  // by these indices.
  Scenario(Area area, std::vector<Robot> robots, std::vector<Task> tasks, std::vector<Event> events);

  // The same from robots and tasks listed in any order (as a file introduces them): events name
  // them by their position in these vectors (RobotId{k} is robots[k]), whose `id` fields are
  // ignored. Robots and tasks are re-indexed in ascending label order and the events renamed to
  // match. Throws dta::Error as the constructor does (also on a label used twice).
  static Scenario from_any_order(Area area, std::vector<Robot> robots, std::vector<Task> tasks,
                                 std::vector<Event> events);

  const Area& area() const { return area_; }
  // in ascending label order, indexed by RobotId::value
  const std::vector<Robot>& robots() const { return robots_; }
  // in ascending label order, indexed by TaskId::value
  const std::vector<Task>& tasks() const { return tasks_; }
  // in file order
  const std::vector<Event>& events() const { return events_; }

  const Robot& robot(RobotId id) const { return robots_[static_cast<std::size_t>(id.value)]; }
  const Task& task(TaskId id) const { return tasks_[static_cast<std::size_t>(id.value)]; }
  // the robot or task whose file id is `label`, if any
  std::optional<RobotId> find_robot(std::int64_t label) const;
  std::optional<TaskId> find_task(std::int64_t label) const;

  friend bool operator==(const Scenario&, const Scenario&) = default;

 private:
  Area area_;
  std::vector<Robot> robots_;
  std::vector<Task> tasks_;
  std::vector<Event> events_;
};

// "UAV<label>" and "T<label>": how every output names a robot or a task
std::string robot_name(const Robot& robot);
std::string task_name(const Task& task);

// The scenario with every robot's label replaced by robot_label(label) and every task's by
// task_label(label); robots and tasks are re-indexed in ascending new-label order and the events
// renamed to match (Scenario::from_any_order). A map that keeps the order keeps every index.
// Throws dta::Error if a map sends two ids to one or outside [0, kMaxScenarioId].
Scenario relabel(const Scenario& scenario, const std::function<std::int64_t(std::int64_t)>& robot_label,
                 const std::function<std::int64_t(std::int64_t)>& task_label);

// What a valid scenario holds that no allocator can use, one sentence each, in command order:
// a command at or past the horizon (its cycle ceil(t) >= max_cycles: it never runs), and a task
// transmitted to a robot that has failed by then (nobody hears of it; it still counts among the
// scenario's tasks). `dta scenario check` prints them as notes (docs/model.md#scenario-files).
std::vector<std::string> scenario_notes(const Scenario& scenario, int max_cycles);

// Scenario files (docs/model.md#scenario-files). `source` names the input in error messages ("file:line:column: ...").
// The grammar and the choices where docs/model.md#scenario-files is silent (e.g. `with speed<v>` may be omitted) are
// written at the top of model/scenario_io.cc.
// `default_area` applies when the file has no `area<w,h>.` command.
Scenario parse_scenario(std::string_view text, const std::string& source, Area default_area = {});
// `-` reads standard input; a NUL byte or more than 1 GiB is an error (model/file_io.h)
Scenario read_scenario_file(const std::string& path, Area default_area = {});
// Canonical text; `area<w,h>.` first when the area is not `default_area`.
std::string write_scenario(const Scenario& scenario, Area default_area = {});

}  // namespace dta
