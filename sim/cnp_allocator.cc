// cnp, the study's contract net protocol (docs/model.md#contract-net-protocol-cnp): the robots'
// agent is in sim/agents.cc, the central contractor in sim/coordinators.cc.
#include "model/error.h"
#include "sim/agents.h"
#include "sim/allocator_registry.h"

namespace dta {

AllocatorInfo cnp_allocator() {
  return AllocatorInfo{
      .kind = AllocatorKind::ContractNet,
      .name = "cnp",
      .aliases = {"CNPMobileRobot"},
      .label = "CNP",
      .description = "contract net protocol: auctions run by a central contractor",
      .reference = "docs/model.md#contract-net-protocol-cnp",
      .options =
          {
              {.flag = "auction-period",
               .field = "cnp_auction_period",
               .type = OptionType::Integer,
               .help = "cycles an auction stays open, >= 1",
               .set = [](SimOptions& o, const OptionValue& v) { o.cnp_auction_period = std::get<int>(v); },
               .get = [](const SimOptions& o) -> OptionValue { return o.cnp_auction_period; },
               .check =
                   [](const SimOptions& o) {
                     if (o.cnp_auction_period < 1) {
                       throw Error(option_error("cnp_auction_period", o.cnp_auction_period, "must be at least 1"));
                     }
                   }},
              {.flag = "completion-timeout",
               .field = "cnp_completion_timeout",
               .type = OptionType::Integer,
               .help = "cycles after an award before the contractor re-auctions it; 0 turns it off, as in the study",
               .set = [](SimOptions& o, const OptionValue& v) { o.cnp_completion_timeout = std::get<int>(v); },
               .get = [](const SimOptions& o) -> OptionValue { return o.cnp_completion_timeout; },
               .check =
                   [](const SimOptions& o) {
                     if (o.cnp_completion_timeout < 0) {
                       throw Error(option_error("cnp_completion_timeout", o.cnp_completion_timeout,
                                                "must be 0 (off) or positive"));
                     }
                   }},
              {.flag = "reopen-limit",
               .field = "cnp_reopen_limit",
               .type = OptionType::Integer,
               .help = "times an auction nobody took opens again before the task is given up; -1: no limit, as in "
                       "the study",
               .set = [](SimOptions& o, const OptionValue& v) { o.cnp_reopen_limit = std::get<int>(v); },
               .get = [](const SimOptions& o) -> OptionValue { return o.cnp_reopen_limit; },
               .check =
                   [](const SimOptions& o) {
                     if (o.cnp_reopen_limit < -1) {
                       throw Error(option_error("cnp_reopen_limit", o.cnp_reopen_limit, "must be -1 (no limit) or at least 0"));
                     }
                   }},
              {.flag = "bid-energy",
               .field = "cnp_energy_check",
               .type = OptionType::Name,
               .help = "check: robots bid only on tasks within their remaining energy; ignore: on any task in range",
               .set =
                   [](SimOptions& o, const OptionValue& v) {
                     const std::string& name = std::get<std::string>(v);
                     if (name != "check" && name != "ignore") {
                       throw Error("unknown bid-energy '" + name + "' (valid: check, ignore)");
                     }
                     o.cnp_energy_check = name == "check";
                   },
               .get = [](const SimOptions& o) -> OptionValue { return std::string(o.cnp_energy_check ? "check" : "ignore"); },
               .check = nullptr},
          },
      .make_agent = make_contract_net_agent,
      .configure_agent = [](AgentConfig& c, const SimOptions& o) { c.cnp_energy_check = o.cnp_energy_check; },
      .make_coordinator = [](const CoordinatorContext& c) -> std::unique_ptr<Coordinator> {
        return std::make_unique<Contractor>(ContractorOptions{
            c.options.cnp_auction_period, c.options.cnp_completion_timeout, c.options.cnp_reopen_limit});
      },
  };
}

}  // namespace dta
