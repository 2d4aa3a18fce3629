// Results of a benchmark study: the description of what was run (BenchMeta), one row per run
// (RunRow), and the outputs made from them: runs.csv, aggregates.json, tables.md and
// bench.json. Every output is a pure function of the description and the rows, so a run on
// 1 or 2 threads, a resumed run, and shards merged with `dta merge` give the same bytes.
//
//   dta::BenchOutputs out = dta::make_outputs(meta, rows, dta::Shard{});
//   dta::write_outputs("results/", out);
//
// Aggregates (docs/model.md#metrics): per set (family x tasks x robots), per family and overall, each per
// variant, with mean, sample sd, count, the runs where the metric was undefined, and a 95%
// Student t interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>


namespace dta {

// A deterministic slice of a study: scenarios whose number is index modulo count.
struct Shard {
  int index = 0;  // 0 .. count - 1
  int count = 1;  // number of slices, >= 1
  // throws dta::Error naming the field
  void validate() const;
  friend bool operator==(const Shard&, const Shard&) = default;
};
// "i/N" (throws dta::Error with the text on anything else)
Shard parse_shard(std::string_view text);
std::string to_string(const Shard& shard);

struct MetricColumn {
  std::string name;      // CSV column and JSON key, e.g. "reactivity"
  std::string label;     // heading in the family tables; empty: only in runs.csv and aggregates.json
  int decimals = 2;      // digits after the point in tables
  bool per_task = false; // undefined in runs without a completed task (docs/model.md#metrics)
};

struct BenchFamily {
  std::string name;   // in runs.csv and JSON, e.g. "homogeneous"
  std::string label;  // table title, e.g. "Homogeneous (BOMB)"
};

// Everything that determines a study's results, and how to present them.
struct BenchMeta {
  std::string suite;                   // e.g. "comparison"
  std::string title;                   // one line for the top of tables.md
  std::vector<BenchFamily> families;   // in output order
  std::vector<std::string> variants;   // allocator and parameter variant names, in output order
  std::vector<MetricColumn> metrics;   // the value columns of a row
  std::vector<std::pair<std::string, std::string>> settings;  // other inputs (seed, max cycles, config, ...)
  std::vector<std::string> notes;      // printed under the tables
  std::size_t scenarios = 0;           // number of scenarios; jobs = scenarios x variants
  std::string fingerprint;             // hash of the above and of the scenario list
  // throws dta::Error: empty lists, names with a comma, quote or line break, duplicates
  void validate() const;
  std::size_t jobs() const { return scenarios * variants.size(); }
};

// One run: a scenario with one variant.
struct RunRow {
  std::size_t job = 0;            // scenario number x variants + variant
  std::size_t family = 0;         // index into BenchMeta::families
  int tasks = 0;
  int robots = 0;
  int index = 0;                  // scenario of its set
  std::uint64_t scenario_seed = 0;
  std::size_t variant = 0;        // index into BenchMeta::variants
  std::vector<std::optional<double>> values;  // one per metric column; nullopt: undefined
  friend bool operator==(const RunRow&, const RunRow&) = default;
};

// runs.csv: the header, and one row (no line break); numbers in shortest round-trip form,
// undefined values as empty fields.
std::string csv_header(const BenchMeta& meta);
std::string format_row(const BenchMeta& meta, const RunRow& row);
// Parses a row written by format_row; throws dta::Error naming `where` on anything else.
RunRow parse_row(const BenchMeta& meta, std::string_view line, const std::string& where);

// bench.json: the description and the shard, enough for `dta merge` to rebuild every output.
std::string meta_to_json(const BenchMeta& meta, const Shard& shard, std::size_t rows);
// throws dta::Error naming `where`
std::pair<BenchMeta, Shard> meta_from_json(std::string_view text, const std::string& where);

struct BenchOutputs {
  std::string runs_csv;
  std::string aggregates_json;
  std::string tables_md;
  std::string bench_json;
};

// The outputs of `rows` (sorted by job, each job at most once).
BenchOutputs make_outputs(const BenchMeta& meta, const std::vector<RunRow>& rows, const Shard& shard);
// Writes runs.csv, aggregates.json, tables.md and bench.json into `dir`, each atomically.
void write_outputs(const std::string& dir, const BenchOutputs& outputs);

// Reads the bench.json and runs.csv of each folder (shard outputs of one study), checks they
// are of the same study, that no job appears twice with different values and that together
// they cover every job, and returns the outputs one process would have written.
BenchOutputs merge_results(const std::vector<std::string>& dirs);

}  // namespace dta
