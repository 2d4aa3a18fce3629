// The flags of the communication range and of every allocator's own options (the registry's,
// sim/allocator_registry.h), shared by `dta run` / `verify` / `utility` and `dta bench`: each
// unset flag leaves the option as it was.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/allocator_registry.h"
#include "sim/run.h"

namespace dta::app {

// the value given to one allocator option's flag, in the slot of its type
struct AllocatorOptionFlag {
  const AllocatorOption* option = nullptr;
  std::string_view allocator;  // whose option: "cnp"
  std::optional<int> integer;
  std::optional<double> real;
  std::optional<std::string> name;
};

struct AllocatorFlags {
  std::optional<double> comm_range;          // --comm-range R: robot-to-robot delivery radius
  std::optional<double> central_range;       // --central-range R: around the area's centre
  std::vector<AllocatorOptionFlag> options;  // one per allocator option, filled by add_allocator_flags
};

// adds --comm-range, --central-range and one flag per allocator option ("--auction-period")
void add_allocator_flags(CLI::App* cmd, AllocatorFlags& f);
// sets the options the flags give; throws dta::Error naming the flag on a bad name (the caller
// validates the options)
void apply_allocator_flags(const AllocatorFlags& f, SimOptions& options);

// every allocator, one per line, for the help of an --allocator flag: "  uf (UtilityMobileRobot): ..."
std::string allocators_help();

}  // namespace dta::app
