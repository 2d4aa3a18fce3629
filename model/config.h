// Configuration files of docs/model.md#configuration-files: the study's `key = value` format with `name.N` lists.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/geometry.h"
#include "model/utility.h"

namespace dta {

// a value with the place it came from, for error messages raised later (e.g. an allocator
// name that only sim/ can check)
struct Located {
  std::string value;
  std::string where;  // "file:line"
};

struct StudyConfig {
  std::vector<Located> allocators;   // MobileRobotType.N (empty: all)
  UtilityParams utility;             // weights, components, m, s, D_max (MaxTaskRange)
  double default_speed = 1.0;        // MobileRobot.Speed: speed when a scenario gives none
  double endurance = 1500.0;         // MobileRobot.Endurance: E, distance units
  int max_cycles = 10000;            // AppMaxCycles
  int cnp_auction_period = 10;       // ContractNet.AuctionPeriod: cycles a CNP auction stays open
  Area area;                         // World.Width, World.Height
  std::vector<std::string> scenario_files;  // ScenarioFileName.N, resolved against the config's folder (absolute)
  std::vector<std::string> ignored_keys;    // GUI/logging/plot keys accepted and ignored
  std::vector<std::string> plot_methods;    // PlotMethodNames.N (kept for the plotting commands)
};

struct ConfigOptions {
  // scale the four weights to sum to 1 instead of rejecting weights that do not
  bool normalize_weights = false;
};

// Throws dta::Error with "source:line: what is wrong" for unknown keys, bad values, list gaps,
// and for weights not summing to 1 (unless normalize_weights), naming the sum and the fix.
StudyConfig parse_config(std::string_view text, const std::string& source, const ConfigOptions& options = {});
// `-` reads standard input; a NUL byte or more than 1 GiB is an error (model/file_io.h)
StudyConfig read_config_file(const std::string& path, const ConfigOptions& options = {});

// A configuration and the fingerprint of the bytes it was read from (16 hex digits of FNV-1a),
// for the studies whose resumable runs must notice a changed file; one read of the file.
struct ConfigFile {
  StudyConfig config;
  std::string hash;
};
ConfigFile load_config_file(const std::string& path, const ConfigOptions& options = {});

// The configuration in canonical form: every key of docs/model.md#configuration-files with its value (numbers in the
// shortest form that reads back exactly), lists indexed from 0, ignored keys listed with an
// empty value. parse_config(write_config(c)) gives c back (places in `Located` aside).
std::string write_config(const StudyConfig& config);

}  // namespace dta
