// The simulator flags of every command that runs allocators on scenario files (`dta run`,
// `verify`, `utility`, `replay`): the setting (--config, --set, --normalize-weights), the run
// options and every allocator's own options, read into one validated SimSetup.
#pragma once

#include <CLI/CLI.hpp>
#include <ostream>

#include "app/allocator_flags.h"
#include "sim/sim_setup.h"

namespace dta::app {

struct SimFlags {
  SimSetupFlags setup;
  AllocatorFlags allocator;  // communication range and every allocator's own options
};

void add_sim_flags(CLI::App* cmd, SimFlags& f);
// the run options alone: --max-cycles, --endurance, --message-loss, --private-transmissions,
// --no-early-stop, --reactivity-from (part of add_sim_flags; `dta bench` adds them beside its own setting flags)
void add_run_option_flags(CLI::App* cmd, SimSetupFlags& f);

// the configuration, then --set, --normalize-weights and the flags (sim/sim_setup.h), validated;
// the configuration's notes go to standard error, or to `notes`
SimSetup make_setup(const SimFlags& f);
SimSetup make_setup(const SimFlags& f, std::ostream& notes);

}  // namespace dta::app
