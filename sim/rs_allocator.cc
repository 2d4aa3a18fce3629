// rs, the study's random robot (docs/model.md#random-selection-rs); its agent is in sim/agents.cc.
#include "sim/agents.h"
#include "sim/allocator_registry.h"

namespace dta {

AllocatorInfo rs_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Random,
      .name = "rs",
      .aliases = {"RandomMobileRobot"},
      .label = "RS",
      .description = "random suitable known task, kept until done",
      .reference = "docs/model.md#random-selection-rs",
      .options = {},
      .make_agent = make_random_agent,
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Broadcaster>();
      },
  };
}

}  // namespace dta
