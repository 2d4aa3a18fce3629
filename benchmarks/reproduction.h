// The reproduction report (docs/reproduction.md): the source study's published tables beside
// ours, and each of its findings checked against our numbers.
//
//   dta::ReproductionSpec spec;  spec.out_dir = "repro";  spec.scenarios_per_set = 50;
//   std::string md = dta::run_reproduction(spec, data, study_json_text);
//
// run_reproduction runs the four suites behind the study's tables (comparison, knapsack,
// weights, proximity) through the resumable harness into OUT/SUITE (and with `sensitivity` the
// comparison suite under each changed option into OUT/sensitivity/NAME), then builds the report
// from their aggregates.json and the comparison suite's runs.csv (reproduction_report), so the
// report of a finished folder is a pure function of those files and the study's numbers
// (data/study/results.json).
//
// A table row puts the study's value beside our mean and its 95% Student t interval; a finding
// is checked family by family: "reproduced" when it holds in every family it concerns,
// "partly (k of n: ...)" when in some, "not reproduced" when in none.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/capability_data.h"

namespace dta {

struct ReproductionSpec {
  std::string out_dir = "reproduction";  // OUT/SUITE per suite, OUT/reproduction.md
  int scenarios_per_set = 0;             // 0: the suites' own (50, as in the study)
  std::uint64_t seed = 1;                // base seed of the generated scenarios
  int threads = 0;                       // worker threads; 0: one per core
  bool progress = true;                  // the harness's progress line on a terminal
  bool sensitivity = false;              // also the comparison suite under each changed option
};

// the comparison suite under one changed option: its name, what it changes, its aggregates.json
struct SensitivityRun {
  std::string name;
  std::string what;
  std::string aggregates_json;
};

// the suites the report needs, in run order
inline const char* const kReproductionSuites[] = {"comparison", "knapsack", "weights", "proximity"};

// The report from the study's numbers (the JSON text of data/study/results.json, named
// `study_name` in errors) and each suite's aggregates.json text, by suite name; `command` is
// printed as the line that reproduces it. Throws dta::Error naming the file and the field on a
// malformed input or a missing suite, family, variant or metric.
// With `sensitivity`, a section shows in how many families each finding of Tables 5.4-5.7 holds
// under each changed option, the pooled means behind them, and which of the study's values even
// the closest setting leaves outside its 95% interval. With the comparison suite's runs.csv
// text, a section gives the paired differences UF - RS and UF - CNP per family.
std::string reproduction_report(const std::string& study_json, const std::string& study_name,
                                const std::map<std::string, std::string>& aggregates, const std::string& command,
                                const std::vector<SensitivityRun>& sensitivity = {},
                                const std::string& comparison_runs_csv = "");

// Checks the study's numbers, runs (or resumes) the suites, writes OUT/reproduction.md
// atomically and returns its text.
std::string run_reproduction(const ReproductionSpec& spec, const CapabilityData& data, const std::string& study_json,
                             const std::string& study_name, const std::string& command);

}  // namespace dta
