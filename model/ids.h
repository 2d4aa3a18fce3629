// Small value handles for robots and tasks. Within a scenario the value is an index, dense from 0:
// RobotId{k} is the robot with the k-th smallest file id (`UAV<n>`, Robot::label), TaskId{k} the
// task with the k-th smallest `T<n>` (docs/model.md#entities). Comparing handles therefore compares
// file ids, and that order is the deterministic tie-break. Outputs (traces, records, plans,
// tables, errors about a file) name the file id through the scenario, not the index. Outside a
// scenario (the robot API) the caller numbers robots and tasks freely.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>

namespace dta {

struct RobotId {
  std::int32_t value = 0;
  friend auto operator<=>(const RobotId&, const RobotId&) = default;
};

struct TaskId {
  std::int32_t value = 0;
  friend auto operator<=>(const TaskId&, const TaskId&) = default;
};

}  // namespace dta

template <>
struct std::hash<dta::RobotId> {
  std::size_t operator()(dta::RobotId id) const noexcept { return std::hash<std::int32_t>{}(id.value); }
};
template <>
struct std::hash<dta::TaskId> {
  std::size_t operator()(dta::TaskId id) const noexcept { return std::hash<std::int32_t>{}(id.value); }
};
