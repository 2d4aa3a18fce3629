// `dta run` over many scenario files: every (scenario, allocator) pair is one run, the runs go
// over sim/parallel.h's workers, and the results come back in job order (scenarios as given,
// then allocators as given) whatever the thread count, as CSV rows or JSON objects in the
// result schema of docs/model.md#result-schema, with the event log of every run if asked.
//
//   dta::RunBatchSpec spec{.files = {"a.txt"}, .allocators = {dta::AllocatorKind::Utility}};
//   dta::RunBatchOutput out = dta::run_batch(spec, data);   // out.results: the CSV text
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/geometry.h"
#include "sim/allocator.h"
#include "sim/run.h"

namespace dta {

struct RunBatchSpec {
  std::vector<std::string> files;          // scenario files, in output order
  Area area;                               // area of files without an `area` command
  std::vector<AllocatorKind> allocators;   // in output order
  SimOptions options;                      // the simulator's options for every run
  std::uint64_t seed = 1;                  // every run's seed (RS streams, message loss): run_seed
  int threads = 1;                         // runs at once, >= 1
  bool json = false;                       // JSON array (with tasks and robots) instead of CSV
  bool trace = false;                      // also collect the event log of every run
  bool progress = false;                   // a progress line of the runs on a terminal's stderr (> 1 file)
};

struct RunBatchOutput {
  std::string results;  // the CSV (header and one row per run) or the JSON text (an array of runs)
  std::string trace;    // scenario,allocator,cycle,event,robot,task,x,y rows (empty unless traced)
};

// Reads the files and runs every pair; throws dta::Error on a bad file or options.
RunBatchOutput run_batch(const RunBatchSpec& spec, const CapabilityData& data);

// the allocators of `dta run`: the --allocator list if given, else the config's MobileRobotType
// names, else the study's four (kAllAllocators); throws dta::Error on a bad name
std::vector<AllocatorKind> choose_allocators(const std::string& list, const std::vector<std::string>& from_config);

}  // namespace dta
