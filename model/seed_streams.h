// The keys of the seed streams a study derives with derive_seed (model/random.h): one place,
// so two layers that must draw the same stream (the benchmark harness and the tuner's pools
// both seed a scenario's run with kRun, through run_seed) cannot drift apart, and two that must not never
// share a key. Each is its name in ASCII, so a key read in a log or a debugger says what it is.
// Changing any of them changes every result (runs.csv, gap.csv, result.json, the golden hashes).
#pragma once

#include <cstdint>

#include "model/random.h"

namespace dta::seed_streams {

// the run of a scenario in `dta bench`, `dta tune`'s pools and `dta eval`:
// derive_seed(scenario seed, {kRun})
inline constexpr std::uint64_t kRun = 0x72756e;  // "run"
// the runs of a scenario in `dta gap` and `dta hardness online`: derive_seed(scenario seed, {kGap})
inline constexpr std::uint64_t kGap = 0x676170;  // "gap"
// the base of a tuning pool: derive_seed(seed, {kPool + pool kind, repeat})
inline constexpr std::uint64_t kPool = 0x706f6f6c00ULL;  // "pool" followed by the kind byte
// the search seed of repeat r > 0 of `dta tune`: derive_seed(seed, {kRepeat, r})
inline constexpr std::uint64_t kRepeat = 0x726570ULL;  // "rep"
// the bootstrap resamples of repeat r's paired test: derive_seed(seed, {kBootstrap, r})
inline constexpr std::uint64_t kBootstrap = 0x626f6f74ULL;  // "boot"
// the random search's draws: derive_seed(search seed, {kRandomSearch})
inline constexpr std::uint64_t kRandomSearch = 0x72616e64ULL;  // "rand"
// the message-loss draws of a run: derive_seed(run seed, {kLoss, 0}), apart from the robots'
// own streams derive_seed(run seed, {robot id})
inline constexpr std::uint64_t kLoss = 0x6c6f7373;  // "loss"

// the seed of a scenario's run in `dta bench`, `dta tune`'s pools and `dta eval`
inline std::uint64_t run_seed(std::uint64_t scenario_seed) { return derive_seed(scenario_seed, {kRun}); }

}  // namespace dta::seed_streams
