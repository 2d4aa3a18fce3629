// Flag parsing and loading shared by the subcommands: one way to read a list, an area, the
// capability data, so the same flag means the same thing everywhere.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "model/capability_data.h"
#include "model/geometry.h"

namespace dta::app {

// --data-dir, else the shipped data/ (or $DTA_DATA_DIR)
std::string data_dir(const GlobalOptions& global);

// the survey and suitability files of --data-dir, else the shipped data/ (or $DTA_DATA_DIR)
CapabilityData load_data(const GlobalOptions& global);

// "1,2,5,10" -> {1, 2, 5, 10}: each a positive integer up to 10^6; `what` names the flag
std::vector<int> parse_counts(const std::string& text, const std::string& what);

// "800x600" (or "800X600") -> Area{800, 600}: finite positive numbers
Area parse_area(const std::string& text);

// the output folder, made if missing; a path that cannot be a folder is a dta::Error
void make_folder(const std::string& dir);

// Checks on every option of `app` and its subcommands that takes a value; main calls it once
// after adding the subcommands:
// - an empty value ("--comm-range ''") is rejected with "must not be empty" (CLI11 would leave
//   an optional unset, so the flag would silently mean its default), before the option's own
//   validators run (so "--count ''" says so rather than "Value  not in range");
// - an unsigned number (seeds, counts: type UINT) rejects a negative one with "--seed: must be
//   a non-negative integer, got '-1'" (CLI11 would read -1 as 2^64 - 1).
void add_value_checks(CLI::App& app);

}  // namespace dta::app
