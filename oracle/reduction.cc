#include "oracle/reduction.h"

#include <algorithm>

#include "model/error.h"

namespace dta {

ReducedScenario scenario_from_mkp(const solvers::MkpInstance& mkp) {
  solvers::validate(mkp);
  if (!mkp.allowed.empty()) throw Error("reduction: the instance has assignment restrictions; only unrestricted MKPs map to one-base scenarios");
  if (mkp.knapsacks() == 0) throw Error("reduction: the instance has no knapsack");
  const std::size_t n = mkp.profits.size();

  // profits: all equal (count), or each 60/p for a priority p (priority)
  ReducedScenario out;
  const bool equal = std::all_of(mkp.profits.begin(), mkp.profits.end(), [&](std::int64_t p) { return p == mkp.profits.front(); });
  std::vector<int> priority(n, 1);
  if (equal) {
    out.options.model.profit = ProfitKind::Count;
    out.profit_unit = n == 0 ? 1 : mkp.profits.front();
  } else {
    out.options.model.profit = ProfitKind::Priority;
    for (std::size_t i = 0; i < n; ++i) {
      int found = 0;
      for (int p = 1; p <= 5; ++p) {
        if (task_profit(ProfitKind::Priority, p) == mkp.profits[i]) found = p;
      }
      if (found == 0) {
        throw Error("reduction: profit " + std::to_string(mkp.profits[i]) + " of item " + std::to_string(i) +
                    " is not one of 60, 30, 20, 15, 12 (60/p for a priority p), and the profits are not all equal");
      }
      priority[i] = found;
    }
  }

  // the area holds the base and every task
  std::int64_t far = 1;
  for (std::int64_t w : mkp.weights) far = std::max(far, w);
  const Area area{static_cast<double>(far), 1.0};
  std::vector<Robot> robots;
  std::vector<Task> tasks;
  std::vector<Event> events;
  for (int j = 0; j < mkp.knapsacks(); ++j) {
    Robot r;
    r.id = RobotId{j};
    r.label = j;
    r.position = Vec2{0.0, 0.0};
    r.capabilities = CapabilitySet{Capability::Bomb};
    r.rank = j;
    robots.push_back(r);
    events.push_back(Event{0.0, RobotEnters{r.id}});
    out.options.model.capacities.push_back(static_cast<double>(mkp.capacities[static_cast<std::size_t>(j)]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    Task t;
    t.id = TaskId{static_cast<std::int32_t>(i)};
    t.label = static_cast<std::int64_t>(i);
    t.position = Vec2{static_cast<double>(mkp.weights[i]), 0.0};
    t.priority = priority[i];
    t.required = CapabilitySet{Capability::Bomb};
    tasks.push_back(t);
    events.push_back(Event{0.0, TaskAppears{t.id}});
  }
  out.scenario = Scenario(area, std::move(robots), std::move(tasks), std::move(events));
  out.options.model.resolution = 1.0;
  return out;
}

}  // namespace dta
