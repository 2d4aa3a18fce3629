#include "oracle/firstfit.h"

#include <cmath>

#include "model/error.h"
#include "oracle/models.h"

namespace dta {

Plan plan_firstfit(const Scenario& scenario, const UtilityFunction& utility, double capacity) {
  if (!std::isfinite(capacity) || capacity < 0.0) throw Error("firstfit capacity must be a non-negative number");
  const std::vector<double> capacities(scenario.robots().size(), capacity);
  const std::vector<char> every_task(scenario.tasks().size(), 1);
  return plan_of(scenario, firstfit_rounds(scenario, suitability_table(scenario, utility), capacities, every_task));
}

std::vector<int> firstfit_rounds(const Scenario& scenario, const std::vector<char>& suitable,
                                 const std::vector<double>& capacities, const std::vector<char>& candidates) {
  const std::vector<Robot>& robots = scenario.robots();
  const std::vector<Task>& tasks = scenario.tasks();
  const std::size_t n = tasks.size(), m = robots.size();
  if (capacities.size() != m) throw Error("firstfit: capacities must have one entry per robot");
  if (suitable.size() != m * n || candidates.size() != n) throw Error("firstfit: tables do not match the scenario");
  // rounds: each robot in id order takes the first candidate not yet dealt (in id order) that
  // it suits and whose star weight fits what is left of its capacity
  std::vector<int> robot_of(n, -1);
  std::vector<double> left = capacities;
  for (bool any = true; any;) {
    any = false;
    for (std::size_t j = 0; j < m; ++j) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!candidates[i] || robot_of[i] >= 0 || !suitable[j * n + i]) continue;
        const double w = distance(robots[j].position, tasks[i].position);
        if (w > left[j]) continue;
        robot_of[i] = static_cast<int>(j);
        left[j] -= w;
        any = true;
        break;
      }
    }
  }
  return robot_of;
}

Plan plan_of(const Scenario& scenario, const std::vector<int>& robot_of) {
  Plan plan;
  plan.robots.resize(scenario.robots().size());
  // (in id order, the order the rounds dealt them: one that did not fit once never fits later)
  for (std::size_t i = 0; i < robot_of.size(); ++i) {
    if (robot_of[i] >= 0) plan.robots[static_cast<std::size_t>(robot_of[i])].push_back(scenario.tasks()[i].id);
  }
  return plan;
}

}  // namespace dta
