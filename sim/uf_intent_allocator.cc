// uf-intent, UF with intentions (docs/model.md#allocators-beyond-the-study): a robot broadcasts
// the task it pursues and keeps it unless another is better by a margin; the agent is in
// sim/agents.cc.
#include <cmath>

#include "model/error.h"
#include "sim/agents.h"
#include "sim/allocator_registry.h"

namespace dta {

AllocatorInfo uf_intent_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::UtilityIntent,
      .name = "uf-intent",
      .aliases = {},
      .label = "uf-intent",
      .description = "utility function plus a 'pursuing T' broadcast and an inertia margin",
      .reference = "docs/model.md#allocators-beyond-the-study",
      .options =
          {
              {.flag = "intent-margin",
               .field = "intent_margin",
               .type = OptionType::Real,
               .help = "switch target only for a utility gain above this, >= 0",
               .set = [](SimOptions& o, const OptionValue& v) { o.intent_margin = std::get<double>(v); },
               .get = [](const SimOptions& o) -> OptionValue { return o.intent_margin; },
               .check =
                   [](const SimOptions& o) {
                     if (!std::isfinite(o.intent_margin) || o.intent_margin < 0.0) {
                       throw Error(option_error("intent_margin", o.intent_margin, "must be a number >= 0"));
                     }
                   }},
          },
      .make_agent = make_intent_agent,
      .configure_agent = [](AgentConfig& c, const SimOptions& o) { c.switch_margin = o.intent_margin; },
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Broadcaster>();
      },
  };
}

}  // namespace dta
