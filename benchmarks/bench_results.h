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

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "benchmarks/result_schema.h"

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
  std::vector<std::string> allocators; // per variant: its allocator's label, e.g. "UF" (the allocator column)
  std::vector<MetricColumn> metrics;   // the value columns of a row
  std::vector<std::pair<std::string, std::string>> settings;  // other inputs (seed, max cycles, config, ...)
  std::vector<std::string> notes;      // printed under the tables
  std::size_t scenarios = 0;           // number of scenarios; jobs = scenarios x variants
  std::string fingerprint;             // hash of the above and of the scenario list
  // throws dta::Error: empty lists, names with a comma, quote or line break, duplicates, a
  // metric named like a key column, not one allocator per variant
  void validate() const;
  std::size_t jobs() const { return scenarios * variants.size(); }
};

// One run: a scenario with one variant; the columns of runs.csv (docs/model.md#result-schema).
struct RunRow {
  std::size_t job = 0;              // scenario number x variants + variant
  std::size_t family = 0;           // index into BenchMeta::families
  int index = 0;                    // scenario of its set
  std::uint64_t scenario_seed = 0;
  std::size_t variant = 0;          // index into BenchMeta::variants
  RunKey run;                       // scenario, allocator (the variant's), run_seed, tasks, robots
  std::vector<std::optional<double>> values;  // one per metric column; nullopt: undefined
  friend bool operator==(const RunRow&, const RunRow&) = default;
};

// the bench's own key columns, before the run's (kRunKeyColumns) and the metrics
inline constexpr std::array<std::string_view, 5> kBenchKeyColumns = {"job", "family", "index", "scenario_seed",
                                                                    "variant"};

// runs.csv: the header, and one row (no line break): the bench's keys, then the fields of
// format_run_fields (the row of `dta run` for that scenario, allocator and run seed).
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
