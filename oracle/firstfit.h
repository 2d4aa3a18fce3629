// The study's `firstfit` oracle (docs/model.md#oracles) over the star model of docs/model.md#knapsack-view.
//
// Problem: give each robot j a set of tasks whose star weights w_ij = distance(initial
// position of j, task i) sum to at most its capacity (the endurance E), a task only to a robot
// suitable for it (S > 0), each task at most once. Greedy, as the study did: repeat rounds
// while any task is placed; in a round each robot in id order takes the first unplaced task in
// id order it is suitable for whose weight fits its remaining capacity.
// Complexity: O(rounds * robots * tasks), rounds <= tasks.
//
//   dta::UtilityFunction f(params, data);
//   dta::Plan plan = dta::plan_firstfit(scenario, f, 1500.0);
//   // plan.robots[j]: the tasks of robot j in the order they were placed
//
// Reference: the source study's KnapSackMobileRobot oracle (2008), restated in docs/model.md#oracles.
#pragma once

#include <vector>

#include "model/scenario.h"
#include "model/utility.h"
#include "oracle/plan.h"

namespace dta {

// capacity: the endurance E (distance units), >= 0
Plan plan_firstfit(const Scenario& scenario, const UtilityFunction& utility, double capacity);

// The rounds themselves, for per-robot capacities and a subset of the tasks: suitable[j * n + i]
// says robot j may take task i (n tasks; oracle/models.h: suitability_table), capacities[j] is
// robot j's, and only the tasks with candidates[i] set are dealt. Returns the robot each task is
// dealt to, -1 where none. A robot's tasks come out in id order.
std::vector<int> firstfit_rounds(const Scenario& scenario, const std::vector<char>& suitable,
                                 const std::vector<double>& capacities, const std::vector<char>& candidates);

// the plan of a robot_of vector as firstfit_rounds returns it: each robot's tasks in id order
Plan plan_of(const Scenario& scenario, const std::vector<int>& robot_of);

}  // namespace dta
