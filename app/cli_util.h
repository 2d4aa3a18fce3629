// Flag handling and loading shared by the subcommands: one data folder, one output folder, one
// check of empty and negative values, so the same flag means the same thing everywhere (the
// lists and the area: model/lists.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "model/capability_data.h"
#include "model/file_io.h"
#include "sim/sim_setup.h"

namespace dta::app {

// The setting flags, with one text on every command that simulates: --config FILE, --set
// NAME=VALUE (repeatable; sim/setting.h), --normalize-weights. They apply in the order of
// sim/sim_setup.h: the file, the assignments, the normalisation, then the command's own flags.
void add_setting_flags(CLI::App* cmd, SimSetupFlags& f);

// The inputs of a command that reads scenario files under a setting, as check_distinct_files
// (model/file_io.h) names them: each scenario file, and the --config file if one is given.
std::vector<NamedPath> scenario_inputs(const std::vector<std::string>& scenarios, const SimSetupFlags& setting);

// "dta: note: OLD is deprecated; use NEW" on standard error
void deprecation_note(const std::string& old_name, const std::string& new_name);

// An old spelling of an option that keeps working for one release: it sets `target` as the
// current spelling does and prints "dta: note: OLD is deprecated; use NEW" on standard error.
// It is left out of the help.
template <typename T>
CLI::Option* add_deprecated_option(CLI::App* cmd, const std::string& old_name, const std::string& new_name,
                                   T& target) {
  return cmd->add_option(old_name, target, "deprecated: use " + new_name)
      ->group("")
      ->each([old_name, new_name](const std::string&) { deprecation_note(old_name, new_name); });
}
// --run-seed N, the seed of a command's runs (RS streams, message loss; default 1), and its old
// spelling --seed on the commands that generate no scenario (run, replay, utility), where
// --seed now names nothing else
void add_run_seed_option(CLI::App* cmd, std::uint64_t& seed);

// --data-dir, else the shipped data/ (or $DTA_DATA_DIR)
std::string data_dir(const GlobalOptions& global);

// the survey and suitability files of --data-dir, else the shipped data/ (or $DTA_DATA_DIR)
CapabilityData load_data(const GlobalOptions& global);

// Checks on every option of `app` and its subcommands that takes a value; main calls it once
// after adding the subcommands:
// - an empty value ("--comm-range ''") is rejected with "must not be empty" (CLI11 would leave
//   an optional unset, so the flag would silently mean its default), before the option's own
//   validators run (so "--count ''" says so rather than "Value  not in range");
// - an unsigned number (seeds, counts: type UINT) rejects a negative one with "--seed: must be
//   a non-negative integer, got '-1'" (CLI11 would read -1 as 2^64 - 1).
void add_value_checks(CLI::App& app);

// The one line dta prints for a command line it cannot parse (after "dta: error: "): CLI11's
// message, an unknown subcommand or flag named with the nearest known one ("unknown subcommand
// 'frobnicate' of `dta` (valid: ...); did you mean 'generate'?"), and where the help is ("see
// `dta run --help`"). `root` is the app after the failed parse.
std::string usage_error_line(CLI::App& root, const CLI::ParseError& error);

}  // namespace dta::app
