#include "oracle/plan.h"

#include "model/error.h"

namespace dta {

int Plan::task_count() const {
  int n = 0;
  for (const std::vector<TaskId>& list : robots) n += static_cast<int>(list.size());
  return n;
}

void check_plan(const Plan& plan, const Scenario& scenario) {
  const std::size_t robot_count = scenario.robots().size();
  const std::size_t task_count = scenario.tasks().size();
  if (plan.robots.size() != robot_count) {
    throw Error("plan has " + std::to_string(plan.robots.size()) + " robot lists, the scenario " +
                std::to_string(robot_count) + " robots");
  }
  // every task id in range and in at most one list
  std::vector<int> owner(task_count, -1);
  for (std::size_t j = 0; j < plan.robots.size(); ++j) {
    for (TaskId t : plan.robots[j]) {
      if (t.value < 0 || static_cast<std::size_t>(t.value) >= task_count) {
        throw Error("plan of robot " + robot_name(scenario.robots()[j]) + " names task number " + std::to_string(t.value) +
                    ", which the scenario does not have");
      }
      int& o = owner[static_cast<std::size_t>(t.value)];
      if (o >= 0) {
        throw Error("plan gives task " + task_name(scenario.task(t)) + " to robots " +
                    robot_name(scenario.robots()[static_cast<std::size_t>(o)]) + " and " + robot_name(scenario.robots()[j]));
      }
      o = static_cast<int>(j);
    }
  }
}

}  // namespace dta
