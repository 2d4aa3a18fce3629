// ks, the study's knapsack robot (docs/model.md#knapsack-robot-ks): an oracle plans the whole
// scenario before the run and hands each robot its list; the agent is in sim/agents.cc.
#include "oracle/oracles.h"
#include "sim/agents.h"
#include "sim/allocator_registry.h"

namespace dta {

AllocatorInfo ks_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::Knapsack,
      .name = "ks",
      .aliases = {"KnapSackMobileRobot"},
      .label = "KS",
      .description = "plan made in advance by an oracle that sees the whole scenario",
      .reference = "docs/model.md#knapsack-robot-ks",
      .options =
          {
              {.flag = "oracle",
               .field = "oracle",
               .type = OptionType::Name,
               .help = "who plans: firstfit (the study's), exact or route",
               .set = [](SimOptions& o, const OptionValue& v) { o.oracle = parse_oracle(std::get<std::string>(v)); },
               .get = [](const SimOptions& o) -> OptionValue { return std::string(to_string(o.oracle)); },
               .check = nullptr},
          },
      .make_agent = make_knapsack_agent,
      .make_coordinator = [](const CoordinatorContext&) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Broadcaster>();
      },
      .make_plan =
          [](const Scenario& scenario, const UtilityFunction& utility, const SimOptions& options) {
            OracleOptions oracle;
            oracle.model.endurance = options.endurance;
            oracle.max_cycles = options.max_cycles;
            oracle.default_speed = options.default_speed;
            return make_oracle_plan(options.oracle, scenario, utility, oracle).plan;
          },
  };
}

}  // namespace dta
