// hungarian, a central planner from the literature (docs/model.md#allocators-beyond-the-study,
// #assignment-model): the planner and its robots are in sim/planner.cc.
#include "sim/allocator_registry.h"
#include "sim/planner.h"

namespace dta {

AllocatorInfo hungarian_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Hungarian,
      .name = "hungarian",
      .aliases = {},
      .label = "hungarian",
      .description = "central optimal instantaneous assignment, re-planned on every event",
      .reference = "docs/model.md#allocators-beyond-the-study",
      .options =
          {
              {.flag = "hungarian-cost",
               .field = "hungarian_cost",
               .type = OptionType::Name,
               .help = "what the assignment optimises: utility or distance",
               .set = [](SimOptions& o,
                         const OptionValue& v) { o.hungarian_cost = parse_assignment_cost(std::get<std::string>(v)); },
               .get = [](const SimOptions& o) -> OptionValue { return std::string(to_string(o.hungarian_cost)); },
               .check = nullptr},
          },
      .make_agent = make_planned_agent,
      .make_coordinator = [](const CoordinatorContext& c) -> std::unique_ptr<Coordinator> {
        return std::make_unique<CentralPlanner>(PlanMethod::Hungarian, c.options.hungarian_cost, c.fleet, c.utility);
      },
  };
}

}  // namespace dta
