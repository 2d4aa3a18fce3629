// The benchmark harness: runs every (scenario, variant) job of a study in parallel with
// oneTBB, never loses finished work, resumes where it stopped, and writes the outputs of
// benchmarks/bench_results.h.
//
//   dta::BenchPlan plan = ...;            // families, variants, metric columns, scenarios
//   dta::seal_plan(plan);                 // fingerprint
//   dta::JobRunner run = [&](const dta::Scenario& s, std::size_t variant, std::uint64_t seed) {...};
//   dta::HarnessReport r = dta::run_bench(plan, data, run, options);
//
// Durability: each finished run is appended to DIR/runs.log as one line (the runs.csv row and a
// checksum) with a single write(2) on an O_APPEND descriptor, and the log is fdatasync'ed every
// few seconds. Restarted with the same plan, the harness reads the log, drops a torn or corrupt
// line, skips the jobs already done and finally writes the outputs (sorted by job) atomically,
// so an interrupted and resumed study ends with the bytes of an uninterrupted one. Results do
// not depend on the number of threads: every row is a function of its job alone.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "benchmarks/bench_results.h"
#include "benchmarks/transport.h"
#include "model/capability_data.h"
#include "model/generator.h"
#include "model/scenario.h"

namespace dta {

// One scenario of a study: generated from its family's generator and seed, or read from a file.
struct PlannedScenario {
  std::size_t family = 0;  // index into BenchMeta::families
  int tasks = 0;
  int robots = 0;
  int index = 0;           // scenario of its set
  std::uint64_t seed = 0;  // its own seed (derive_seed of the base seed and its key)
  std::string file;        // empty: generate; else the scenario file to read
  std::string name;        // the scenario column of its rows (docs/model.md#result-schema)
};

struct BenchPlan {
  BenchMeta meta;                          // what is run and how it is presented
  std::vector<GeneratorFamily> generators; // one per family: how its scenarios are generated
  std::vector<PlannedScenario> scenarios;  // in output order
  Area file_area;                          // area of scenario files without an `area` command
};

// Sets meta.scenarios and meta.fingerprint (a hash of the description and the scenario list)
// and validates the plan; throws dta::Error.
void seal_plan(BenchPlan& plan);

// The scenario of a planned entry (generated in memory, or read from its file).
Scenario make_scenario(const BenchPlan& plan, const PlannedScenario& entry, const CapabilityData& data);

// The seed of every run of a scenario: derive_seed(scenario seed, {run stream}); the same for
// all variants, so allocators that draw random numbers meet the same streams.
std::uint64_t run_seed(const PlannedScenario& entry);

// Runs one job: the metric values (one per BenchMeta::metrics column) of `variant` on
// `scenario`. Called concurrently from several threads.
using JobRunner =
    std::function<std::vector<std::optional<double>>(const Scenario& scenario, std::size_t variant, std::uint64_t seed)>;

struct HarnessOptions {
  int threads = 0;             // worker threads; 0: one per core
  Shard shard;                 // the slice of scenarios to run
  std::string out_dir;         // where runs.log and the outputs go (created if missing)
  bool progress = true;        // a progress line on stderr, only when stderr is a terminal
  double sync_seconds = 2.0;   // interval between fdatasync calls on the log, > 0
  // the job's ranks when the study is spread over processes (docs/model.md#distributed-runs):
  // every rank calls run_bench with the same plan; rank 0 hands out chunks of scenarios, runs
  // some itself on `threads` workers, and alone touches out_dir; the other ranks run what they
  // are handed on `threads` workers each. Unset, or a job of one rank: this process alone.
  Transport* transport = nullptr;
  // throws dta::Error naming the bad field
  void validate() const;
};

struct HarnessReport {
  std::size_t jobs = 0;          // jobs in the shard
  std::size_t resumed = 0;       // found done in the log
  std::size_t ran = 0;           // run now
  std::size_t dropped_lines = 0; // torn or corrupt log lines dropped (their jobs were run again)
  double wall_seconds = 0.0;     // of the whole call
  double run_seconds = 0.0;      // of the parallel part
  int ranks = 1;                 // processes of the job (transport's size)
  std::size_t chunks = 0;        // chunks of scenarios handed to other ranks (rank 0)
  BenchOutputs outputs;          // as written to out_dir (empty on ranks other than 0)
};

// Runs the plan's jobs in `options.shard` that the log does not hold yet, then writes the
// outputs. Throws dta::Error if out_dir holds the log of a different plan, and, in a job of
// several ranks, on every rank when any rank fails (rank 0's error names the failed rank).
HarnessReport run_bench(const BenchPlan& plan, const CapabilityData& data, const JobRunner& runner,
                        const HarnessOptions& options);

}  // namespace dta
