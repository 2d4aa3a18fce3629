// Internal to the exact solvers (solvers/*.cc); not part of any public API. The few helpers
// every search shares: a 128-bit integer for exact products of two 64-bit values (profit times
// weight comparisons), the clock of time limits, and an index conversion.
#pragma once

#include <chrono>
#include <cstddef>

namespace dta::solvers::internal {

__extension__ typedef __int128 i128;
using Clock = std::chrono::steady_clock;

// seconds since `start` on the clock of time limits
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

}  // namespace dta::solvers::internal
