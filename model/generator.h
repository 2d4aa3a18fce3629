// Random scenarios of docs/model.md#scenario-generation, as the study generated them for its experiments.
//
// A family fixes how capabilities are drawn (one given capability for everyone, one random
// capability per robot and task, or two distinct random ones per robot) and whether robots
// start at the area's centre. For every (tasks, robots) pair a set of scenarios is made; each
// scenario has its own seed derived from the base seed and its key, so any one of them can be
// regenerated alone:
//
//   dta::GeneratorFamily family{dta::CapabilityMode::Any};
//   dta::ScenarioKey key{family, /*tasks=*/10, /*robots=*/5, /*index=*/7};
//   dta::Scenario s = dta::generate_scenario(key, /*base_seed=*/1, data);
//
// Distributions (all drawn from dta::Rng): task appear time uniform in [0, 2500), robot enter
// time uniform in [0, 500), positions uniform in the area (robots at its centre when central),
// heading uniform in [0, 360), speed 1. Homogeneous tasks have priority 1; otherwise priority
// P(p) ~ exp(-(p-3)^2/2), p = 1..5, and capabilities are drawn with probability proportional
// to the survey count n_c (MULTI robots: two distinct, without replacement).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/capability.h"
#include "model/capability_data.h"
#include "model/file_io.h"
#include "model/geometry.h"
#include "model/scenario.h"

namespace dta {

// how capabilities are drawn
enum class CapabilityMode : std::uint8_t {
  Single,  // homogeneous: every robot and task has the family's one capability, priority 1
  Any,     // one random capability per robot and per task, weighted by survey count
  Multi,   // robots: two distinct random capabilities; tasks: one random capability
};

// the time windows of docs/model.md#scenario-generation (cycles)
inline constexpr double kTaskAppearWindow = 2500.0;  // tasks appear in [0, 2500) by default
inline constexpr double kRobotEnterWindow = 500.0;   // robots enter in [0, 500)

struct GeneratorFamily {
  CapabilityMode mode = CapabilityMode::Single;  // how capabilities are drawn
  Capability capability = Capability::Bomb;      // the one capability (mode Single only)
  bool central = false;                          // robots enter at the area's centre
  Area area;                                     // where tasks and robots are placed
  double appear_window = kTaskAppearWindow;      // tasks appear uniformly in [0, appear_window)
                                                 //   (not in the name: the draws are the same,
                                                 //   the appear times scaled)
  // the family's name in file names and manifests: "bomb", "infra_red", "any", "multi",
  // with "_central" appended when central ("any_central")
  std::string name() const;
  // a number identifying the family (mode, capability, central) in seed derivation
  std::uint64_t code() const;
  friend bool operator==(const GeneratorFamily&, const GeneratorFamily&) = default;
};

// Parses "BOMB" / "B" / any capability name (Single), "ANY", "MULTI" (case-insensitive);
// throws dta::Error listing the valid values.
GeneratorFamily parse_capability_mode(std::string_view text, bool central, Area area = {});

// throws dta::Error unless 0 < window <= kMaxScenarioTime
void check_appear_window(double window);

// One scenario of a set.
struct ScenarioKey {
  GeneratorFamily family;
  int tasks = 1;   // exactly this many tasks
  int robots = 1;  // exactly this many robots
  int index = 0;   // which scenario of the set, from 0
};

// The scenario's own seed: derive_seed(base_seed, {family code, tasks, robots, index}).
std::uint64_t scenario_seed(const ScenarioKey& key, std::uint64_t base_seed);

// The scenario of `key` drawn from its own seed (throws dta::Error on counts < 1).
// `data` gives the survey counts that weight random capabilities.
Scenario generate_scenario(const ScenarioKey& key, std::uint64_t base_seed, const CapabilityData& data);
// The same from an explicit per-scenario seed.
Scenario generate_scenario_from_seed(const ScenarioKey& key, std::uint64_t seed, const CapabilityData& data);

// "any_t10_r5_i007_s1.txt": family, counts, index and the base seed.
std::string scenario_file_name(const ScenarioKey& key, std::uint64_t base_seed);

// What `dta generate` makes.
struct GeneratorOptions {
  std::vector<int> task_counts = {1, 2, 5, 10, 25, 50, 100};  // tasks per scenario, each >= 1
  std::vector<int> robot_counts = {1, 2, 5, 10};              // robots per scenario, each >= 1
  GeneratorFamily family;                                    // capability mode, central, area
  int count = 50;                                            // scenarios per (tasks, robots) set, >= 1
  std::uint64_t seed = 1;                                    // base seed
  // throws dta::Error naming the bad field
  void validate() const;
};

// The values of `dta generate`'s flags as given: the study's positional form TASKS ROBOTS CAPS
// CENTRAL(0|1), or --tasks, --robots, --family and --central (empty: not given), never both.
struct GenerateFlags {
  std::vector<std::string> positional;
  std::string tasks;   // default 1,2,5,10,25,50,100
  std::string robots;  // default 1,2,5,10
  std::string caps;    // required
  bool central = false;
  int count = 50;
  std::uint64_t seed = 1;
  std::string area;  // WIDTHxHEIGHT, empty: 800x600
  std::optional<double> appear_window;  // cycles; empty: kTaskAppearWindow
};

// the generator options the flags give, validated; throws dta::Error naming the form or flag
GeneratorOptions generator_options_of(const GenerateFlags& flags);

// One generated file as listed in the manifest.
struct ManifestEntry {
  std::string file;    // file name inside the folder
  std::string family;  // GeneratorFamily::name()
  int tasks = 0;
  int robots = 0;
  int index = 0;
  std::uint64_t seed = 0;  // the scenario's own seed
};

// Every scenario key of the options, in order: tasks, then robots, then index.
std::vector<ScenarioKey> scenario_keys(const GeneratorOptions& options);

// Writes every scenario file and manifest.csv (file,family,tasks,robots,index,seed) into
// `out_dir` (created if missing); each file is written to a temporary name and renamed.
// Returns the manifest entries. Throws dta::Error if a file cannot be written.
std::vector<ManifestEntry> generate_to_directory(const GeneratorOptions& options, const CapabilityData& data,
                                                 const std::string& out_dir);

// manifest.csv text and its reader (throws dta::Error with "path:line: ..." on bad rows).
std::string write_manifest(const std::vector<ManifestEntry>& entries);
std::vector<ManifestEntry> read_manifest(const std::string& path);

}  // namespace dta
