// uf, the study's utility robot (docs/model.md#utility-robot-uf); its agent is in sim/agents.cc.
#include "sim/agents.h"
#include "sim/allocator_registry.h"

namespace dta {

AllocatorInfo uf_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Utility,
      .name = "uf",
      .aliases = {"UtilityMobileRobot"},
      .label = "UF",
      .description = "utility function, re-decided every cycle",
      .reference = "docs/model.md#utility-robot-uf",
      .options = {},
      .make_agent = make_utility_agent,
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Broadcaster>();
      },
  };
}

}  // namespace dta
