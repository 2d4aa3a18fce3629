// The flags of the communication range and of the baselines' parameters, shared by
// `dta run` / `verify` / `utility` and `dta bench`: each unset flag leaves the option as it was.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "sim/run.h"

namespace dta::app {

struct AllocatorFlags {
  std::optional<double> comm_range;          // --comm-range R: robot-to-robot delivery radius
  std::optional<double> central_range;       // --central-range R: around the area's centre
  std::optional<int> cbba_bundle_size;       // --cbba-bundle-size L
  std::optional<double> cbba_discount;       // --cbba-discount LAMBDA
  std::optional<double> intent_margin;       // --intent-margin M (uf-intent)
  std::optional<std::string> hungarian_cost; // --hungarian-cost utility|distance
};

void add_allocator_flags(CLI::App* cmd, AllocatorFlags& f);
// sets the options the flags give; throws dta::Error on an unknown cost name (the caller
// validates the options)
void apply_allocator_flags(const AllocatorFlags& f, SimOptions& options);

}  // namespace dta::app
