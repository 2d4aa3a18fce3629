// The allocators: the list that registers them, the enum it makes, and their names at the
// edges. What each allocator is (names, description, options, how to build it) is its
// AllocatorInfo in sim/<name>_allocator.cc (sim/allocator_registry.h).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace dta {

// Every allocator, one line each: its AllocatorKind and the function, in its own file
// sim/<name>_allocator.cc, that returns its AllocatorInfo. This one list makes both the enum and
// the registry (allocators()), so the two cannot disagree. Its order is the order of every
// listing (--help, the valid names of an error, the bench suite `allocators`).
#define DTA_ALLOCATORS(X)               \
  X(Utility, uf_allocator)              \
  X(Random, rs_allocator)               \
  X(ContractNet, cnp_allocator)         \
  X(Knapsack, ks_allocator)             \
  X(Greedy, greedy_allocator)           \
  X(Hungarian, hungarian_allocator)     \
  X(Ssi, ssi_allocator)                 \
  X(UtilityIntent, uf_intent_allocator) \
  X(Cbba, cbba_allocator)

// the allocators of the study (docs/model.md#simulation: uf, rs, cnp, ks) and the baselines
// from the literature (docs/model.md#allocators-beyond-the-study)
enum class AllocatorKind {
#define DTA_ALLOCATOR_KIND(kind, info) kind,
  DTA_ALLOCATORS(DTA_ALLOCATOR_KIND)
#undef DTA_ALLOCATOR_KIND
};
#define DTA_COUNT_ALLOCATOR(kind, info) +1
inline constexpr std::size_t kAllocatorKindCount = 0 DTA_ALLOCATORS(DTA_COUNT_ALLOCATOR);
#undef DTA_COUNT_ALLOCATOR

// the study's four ("all" in allocator lists, the default of `dta run`); the baselines are
// chosen by name
inline constexpr std::array<AllocatorKind, 4> kAllAllocators = {
    AllocatorKind::Utility, AllocatorKind::Random, AllocatorKind::ContractNet, AllocatorKind::Knapsack};

// by its name or an alias (find_allocator of sim/allocator_registry.h); throws dta::Error
// listing the valid names
AllocatorKind parse_allocator(std::string_view name);
// a comma-separated list ("uf,cnp"; "all" = the study's four); throws dta::Error on an unknown name
std::vector<AllocatorKind> parse_allocator_list(std::string_view list);
// the name ("uf")
std::string_view to_string(AllocatorKind kind);

}  // namespace dta
