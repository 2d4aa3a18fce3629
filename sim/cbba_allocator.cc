// cbba, the consensus-based bundle algorithm from the literature
// (docs/model.md#allocators-beyond-the-study): decentralised, its robots talk only to their
// neighbours; the agent is in sim/cbba.cc.
#include <cmath>

#include "model/error.h"
#include "sim/allocator_registry.h"
#include "sim/cbba.h"

namespace dta {

AllocatorInfo cbba_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Cbba,
      .name = "cbba",
      .aliases = {},
      .label = "CBBA",
      .description = "consensus-based bundle algorithm: decentralised bundles and consensus with neighbours",
      .reference = "docs/model.md#allocators-beyond-the-study",
      .options =
          {
              {.flag = "cbba-bundle-size",
               .field = "cbba_bundle_size",
               .type = OptionType::Integer,
               .help = "tasks a robot's bundle holds at most, >= 1",
               .set = [](SimOptions& o, const OptionValue& v) { o.cbba_bundle_size = std::get<int>(v); },
               .get = [](const SimOptions& o) -> OptionValue { return o.cbba_bundle_size; },
               .check =
                   [](const SimOptions& o) {
                     if (o.cbba_bundle_size < 1) {
                       throw Error(option_error("cbba_bundle_size", o.cbba_bundle_size, "must be at least 1"));
                     }
                   }},
              {.flag = "cbba-discount",
               .field = "cbba_discount",
               .type = OptionType::Real,
               .help = "per-cycle discount lambda of a task's reward, in (0, 1]",
               .set = [](SimOptions& o, const OptionValue& v) { o.cbba_discount = std::get<double>(v); },
               .get = [](const SimOptions& o) -> OptionValue { return o.cbba_discount; },
               .check =
                   [](const SimOptions& o) {
                     if (!std::isfinite(o.cbba_discount) || o.cbba_discount <= 0.0 || o.cbba_discount > 1.0) {
                       throw Error(option_error("cbba_discount", o.cbba_discount, "must be in (0, 1]"));
                     }
                   }},
          },
      .make_agent = make_cbba_agent,
      .configure_agent =
          [](AgentConfig& c, const SimOptions& o) {
            c.cbba_bundle_size = o.cbba_bundle_size;
            c.cbba_discount = o.cbba_discount;
          },
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Broadcaster>();
      },
      .needs_neighbours = true,
  };
}

}  // namespace dta
