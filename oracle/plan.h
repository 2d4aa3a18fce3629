// A plan: the tasks each robot is given in advance by an oracle (docs/model.md#knapsack-robot-ks, #oracles). Every
// oracle (the study's firstfit, the exact and route-aware ones) produces this one type, and
// the KS robot of the simulator runs any of them.
#pragma once

#include <string>
#include <vector>

#include "model/ids.h"
#include "model/scenario.h"

namespace dta {

struct Plan {
  // robots[j]: the tasks of RobotId{j}, in the order the oracle placed them; each task in at
  // most one list
  std::vector<std::vector<TaskId>> robots;

  // every task of the plan, counted once
  int task_count() const;
};

// Throws dta::Error if the plan does not fit the scenario: a list per robot, task ids in range,
// no task in two places.
void check_plan(const Plan& plan, const Scenario& scenario);

}  // namespace dta
