#include "app/sim_flags.h"

#include <iostream>

#include "app/cli_util.h"

namespace dta::app {

void add_sim_flags(CLI::App* cmd, SimFlags& f) {
  add_setting_flags(cmd, f.setup);
  add_run_option_flags(cmd, f.setup);
  add_allocator_flags(cmd, f.allocator);
}

void add_run_option_flags(CLI::App* cmd, SimSetupFlags& setup) {
  cmd->add_option("--max-cycles", setup.max_cycles, "cycles to simulate (default: the configuration's, else 10000)");
  cmd->add_option("--endurance", setup.endurance,
                  "E: every robot's travel budget (distance units; default: the configuration's, else 1500)");
  cmd->add_option("--message-loss", setup.message_loss, "probability that one delivery is dropped, in [0, 1)");
  cmd->add_flag("--private-transmissions", setup.private_transmissions,
                "a task transmitted to a robot stays with it (default: it relays it)");
  cmd->add_flag("--no-early-stop", setup.no_early_stop, "simulate every cycle to the horizon");
  cmd->add_option("--reactivity-from", setup.reactivity_from,
                  "where a task's reactivity counts from: time (the time in its command, default) or cycle (the "
                  "cycle that command ran in)");
}

SimSetup make_setup(const SimFlags& f) { return make_setup(f, std::cerr); }

SimSetup make_setup(const SimFlags& f, std::ostream& notes) {
  SimSetup s = read_sim_setup(f.setup, notes);
  apply_allocator_flags(f.allocator, s.options);
  s.options.validate();
  return s;
}

}  // namespace dta::app
