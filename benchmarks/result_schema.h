// The result schema of one simulator run (docs/model.md#result-schema), shared by every writer
// and reader of run results: `dta run` (CSV and JSON), `dta bench`'s runs.csv and runs.log,
// `dta merge` and `dta plot`. A run is its key columns (scenario, allocator, run_seed, tasks,
// robots) and its metric columns (run_metric_columns(), in that order); values are spelled the
// same everywhere: the shortest text that reads back exactly, an undefined value empty.
//
//   dta::RunKey key{.scenario = "a.txt", .allocator = "UF", .run_seed = 1, .tasks = 5, .robots = 2};
//   std::string line = dta::format_run_fields(key, dta::run_metric_values(result));
//   // line: "a.txt,UF,1,5,2,130.9207672059951,100,..."
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dta {

struct RunResult;  // sim/run.h

struct MetricColumn {
  std::string name;      // CSV column and JSON key, e.g. "reactivity"
  std::string label;     // heading in the family tables; empty: only in runs.csv and aggregates.json
  int decimals = 2;      // digits after the point in tables
  bool per_task = false; // undefined in runs without a completed task (docs/model.md#metrics)
};

// The key of a run: what was run, with which allocator and seed.
struct RunKey {
  std::string scenario;        // the scenario file as given (bench: DIR/FILE of --scenarios, or the
                               // file name `dta generate` gives a generated scenario)
  std::string allocator;       // the registry's label, e.g. "UF" (sim/allocator_registry.h)
  std::uint64_t run_seed = 0;  // the run's seed (docs/model.md#seed-streams)
  int tasks = 0;               // tasks of the scenario, all sources
  int robots = 0;              // robots of the scenario
  friend bool operator==(const RunKey&, const RunKey&) = default;
};

// the key columns, in order
inline constexpr std::array<std::string_view, 5> kRunKeyColumns = {"scenario", "allocator", "run_seed", "tasks",
                                                                  "robots"};

// the metric columns of a run (docs/model.md#metrics), in the schema's order
std::vector<MetricColumn> run_metric_columns();
// their values in a simulator result, one per column; nullopt: undefined
std::vector<std::optional<double>> run_metric_values(const RunResult& result);

// "scenario,allocator,run_seed,tasks,robots" and the metric names, comma separated
std::string run_columns_header(const std::vector<MetricColumn>& metrics);
// a value: the shortest text that reads back exactly; undefined: empty
std::string format_value(const std::optional<double>& value);
// the key and the values as CSV fields, comma separated (no line break); the scenario quoted
// when it holds a comma, a quote or a line break
std::string format_run_fields(const RunKey& key, const std::vector<std::optional<double>>& values);
// Reads fields[first ..] (the key, then one value per column; no field more) written by
// format_run_fields; throws dta::Error naming `where` and the column on a bad or missing field.
void parse_run_fields(const std::vector<std::string>& fields, std::size_t first,
                      const std::vector<MetricColumn>& columns, RunKey& key,
                      std::vector<std::optional<double>>& values, const std::string& where);

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view text);
// The fields of one CSV line (no line break), unquoting quoted fields; throws dta::Error naming
// `where` on an unbalanced quote.
std::vector<std::string> split_csv_line(std::string_view line, const std::string& where);

}  // namespace dta
