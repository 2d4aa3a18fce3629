// The allocators of the study and their names (strings only at the edges: one table).
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "model/utility.h"

namespace dta {

// the allocators of the study (docs/model.md#simulation)
enum class AllocatorKind {
  Utility,      // uf, UtilityMobileRobot: the utility function, re-decided every cycle
  Random,       // rs, RandomMobileRobot: a random suitable known task, kept until done
  ContractNet,  // cnp, CNPMobileRobot: auctions run by a central contractor
  Knapsack,     // ks, KnapSackMobileRobot: a plan made in advance by an oracle
  // baselines from the literature (docs/model.md#allocators-beyond-the-study)
  Greedy,       // greedy: central sequential greedy by utility, re-planned on every event
  Hungarian,    // hungarian: central optimal instantaneous assignment, re-planned on every event
  UtilityIntent,  // uf-intent: UF plus a "pursuing T" broadcast and an inertia margin (agents.cc)
  Ssi,          // ssi: sequential single-item auctions of marginal route costs (sim/ssi.h)
  Cbba,         // cbba: consensus-based bundle algorithm, decentralised (sim/cbba.h)
};
// the study's four ("all" in allocator lists, the default of `dta run`); the baselines are
// chosen by name
inline constexpr std::array<AllocatorKind, 4> kAllAllocators = {
    AllocatorKind::Utility, AllocatorKind::Random, AllocatorKind::ContractNet, AllocatorKind::Knapsack};

// the name table: our short name first, then the study's class name
const std::vector<NamedValue<AllocatorKind>>& allocator_kinds();
// by any name of the table; throws dta::Error listing the valid names
AllocatorKind parse_allocator(std::string_view name);
// a comma-separated list ("uf,cnp"; "all" = the study's four); throws dta::Error on an unknown name
std::vector<AllocatorKind> parse_allocator_list(std::string_view list);
// the short name ("uf")
std::string_view to_string(AllocatorKind kind);

}  // namespace dta
