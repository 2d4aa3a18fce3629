// Builds small scenarios in code for tests, benchmarks and examples: commands are added in
// time order, ids (file ids and indices alike) are handed out densely in the order robots enter
// and tasks are introduced.
//
//   dta::ScenarioBuilder b;
//   dta::RobotId r = b.robot(0.0, {100, 100}, {dta::Capability::Bomb});
//   dta::TaskId t = b.task(2.0, {130, 100}, 1, {dta::Capability::Bomb});
//   dta::Scenario s = b.build();
#pragma once

#include <optional>
#include <vector>

#include "model/scenario.h"

namespace dta {

class ScenarioBuilder {
 public:
  explicit ScenarioBuilder(Area area = {}) : area_(area) {}

  RobotId robot(double time, Vec2 at, CapabilitySet caps, std::optional<double> speed = std::nullopt) {
    const RobotId id{static_cast<std::int32_t>(robots_.size())};
    robots_.push_back(Robot{id, id.value, at, 0.0, speed, caps, 0, time});
    events_.push_back(Event{time, RobotEnters{id}});
    return id;
  }
  TaskId task(double time, Vec2 at, int priority, CapabilitySet caps) {
    const TaskId id = new_task(time, at, priority, caps);
    events_.push_back(Event{time, TaskAppears{id}});
    return id;
  }
  TaskId generated(double time, RobotId by, Vec2 at, int priority, CapabilitySet caps) {
    const TaskId id = new_task(time, at, priority, caps);
    events_.push_back(Event{time, TaskGenerated{by, id}});
    return id;
  }
  TaskId transmitted(double time, RobotId to, Vec2 at, int priority, CapabilitySet caps) {
    const TaskId id = new_task(time, at, priority, caps);
    events_.push_back(Event{time, TaskTransmitted{id, to}});
    return id;
  }
  void fails(double time, RobotId robot) { events_.push_back(Event{time, RobotFails{robot}}); }

  // throws dta::Error if the commands are not a valid scenario
  Scenario build() const { return Scenario(area_, robots_, tasks_, events_); }

 private:
  TaskId new_task(double time, Vec2 at, int priority, CapabilitySet caps) {
    const TaskId id{static_cast<std::int32_t>(tasks_.size())};
    tasks_.push_back(Task{id, id.value, at, priority, caps, time});
    return id;
  }
  Area area_;
  std::vector<Robot> robots_;
  std::vector<Task> tasks_;
  std::vector<Event> events_;
};

}  // namespace dta
