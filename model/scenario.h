// Tasks, robots and scenarios (docs/model.md#entities and #scenario-files) as immutable values.
//
// A scenario is the list of timed commands of a scenario file, in file order, plus the
// area. Ids are dense: the k-th robot to enter has RobotId{k}, the k-th task introduced
// (by `appears`, `generates` or `transmitted to`) has TaskId{k}; commands are in
// non-decreasing time; numbers lie within the limits below. The constructor checks all of this
// and throws dta::Error.
#pragma once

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

struct Task {
  TaskId id;
  Vec2 position;
  int priority = 1;           // 1..5, 1 the most important
  CapabilitySet required;     // one or more
  double appear_time = 0.0;   // cycles; the time of the command that introduced the task
  friend bool operator==(const Task&, const Task&) = default;
};

struct Robot {
  RobotId id;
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
  // Checks ids, times, areas and values (see the file comment); throws dta::Error.
  Scenario(Area area, std::vector<Robot> robots, std::vector<Task> tasks, std::vector<Event> events);

  const Area& area() const { return area_; }
  // indexed by RobotId::value
  const std::vector<Robot>& robots() const { return robots_; }
  // indexed by TaskId::value
  const std::vector<Task>& tasks() const { return tasks_; }
  // in file order
  const std::vector<Event>& events() const { return events_; }

  const Robot& robot(RobotId id) const { return robots_[static_cast<std::size_t>(id.value)]; }
  const Task& task(TaskId id) const { return tasks_[static_cast<std::size_t>(id.value)]; }

  friend bool operator==(const Scenario&, const Scenario&) = default;

 private:
  Area area_;
  std::vector<Robot> robots_;
  std::vector<Task> tasks_;
  std::vector<Event> events_;
};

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
