// greedy, a central planner from the literature (docs/model.md#allocators-beyond-the-study): the
// planner and its robots are in sim/planner.cc.
#include "sim/allocator_registry.h"
#include "sim/planner.h"

namespace dta {

AllocatorInfo greedy_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Greedy,
      .name = "greedy",
      .aliases = {},
      .label = "greedy",
      .description = "central sequential greedy by utility, re-planned on every event",
      .reference = "docs/model.md#allocators-beyond-the-study",
      .options = {},
      .make_agent = make_planned_agent,
      .make_coordinator = [](const CoordinatorContext& c) -> std::unique_ptr<Coordinator> {
        return std::make_unique<CentralPlanner>(PlanMethod::Greedy, c.options.hungarian_cost, c.fleet, c.utility);
      },
  };
}

}  // namespace dta
