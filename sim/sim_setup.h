// The simulator options of `dta run`, `dta verify` and `dta utility`: a study configuration
// file sets the defaults (docs/model.md#configuration-files), the flags override them.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "model/config.h"
#include "model/geometry.h"
#include "sim/run.h"

namespace dta {

// The simulator flags as given (unset: the config's value, else the default). They apply in
// one order on every command: the configuration file, then each `--set NAME=VALUE`
// (sim/setting.h) in the order given, then --normalize-weights, then the dedicated flags.
struct SimSetupFlags {
  std::string config;             // empty: no configuration file
  std::vector<std::string> sets;  // NAME=VALUE, e.g. "m=200"
  std::optional<int> max_cycles;
  std::optional<double> endurance;
  std::optional<double> message_loss;
  std::optional<std::string> reactivity_from;  // "time" or "cycle" (ReactivityOrigin)
  bool private_transmissions = false;
  bool normalize_weights = false;
  bool no_early_stop = false;
};

struct SimSetup {
  SimOptions options;
  Area area;
  std::vector<std::string> allocators_from_config;  // names (empty: none given)
  std::vector<std::string> scenarios_from_config;   // paths, resolved against the config's folder
};

// Copies a configuration's simulator settings into `options`: the utility parameters, the
// default speed, the endurance, the horizon and CNP's auction period (the area is the caller's:
// it is not an option).
void apply_config(const StudyConfig& config, SimOptions& options);

// Reads the configuration (its ignored keys are noted on `err`), checks its allocator names
// ("file:line: ..." on a bad one), then applies the flags. The options are not validated yet:
// the caller may set more of them first.
SimSetup read_sim_setup(const SimSetupFlags& flags, std::ostream& err);

// The part of that order that follows a configuration: the --set assignments, then the
// normalisation of the weights when asked. For commands that read their configuration
// themselves (`dta bench`, `dta gap`); throws dta::Error naming the bad assignment.
void apply_sets(const std::vector<std::string>& sets, bool normalize_weights, SimOptions& options);

// The run options of the flags (horizon, endurance, message loss, private transmissions, early
// stop, where reactivity counts from), each given one replacing the option; throws dta::Error
// naming the flag of a bad name; the last step of read_sim_setup, and of `dta
// bench` after its own configuration reading.
void apply_run_flags(const SimSetupFlags& flags, SimOptions& options);

}  // namespace dta
