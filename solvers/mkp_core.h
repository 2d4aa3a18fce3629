// Internal to the multiple knapsack solver (solvers/mkp_*.cc); not part of the public API of
// solvers/mkp.h.
//
// The reduced instance the exact solver works on (Core) and the helpers all its parts share.
// build_core leaves out the items of profit 0 and those that fit no allowed knapsack (neither
// can raise the value of a solution), puts the items of weight 0 into the first knapsack they
// are allowed in (they cost no capacity, so some optimum holds them all), and sorts the rest
// by decreasing efficiency p_i / w_i, which the Dantzig bounds, the break item and the
// branching order of every search rely on. Knapsacks whose allowed columns are equal share a
// class: two of them with the same residual capacity are interchangeable, which the searches
// use to try only one.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "solvers/problems.h"
#include "solvers/solver_util.h"

namespace dta::solvers::mkp_internal {

using internal::Clock;
using internal::i128;
using internal::seconds_since;
using internal::sz;
constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max();

// p_a / w_a > p_b / w_b without division (weights > 0)
inline bool more_efficient(std::int64_t pa, std::int64_t wa, std::int64_t pb, std::int64_t wb) {
  return static_cast<i128>(pa) * wb > static_cast<i128>(pb) * wa;
}

// the reduced problem the search works on: items that matter (profit > 0, weight > 0, fitting
// some allowed knapsack), sorted by decreasing efficiency; zero-weight items already placed
struct Core {
  int n = 0;                                // items
  int m = 0;                                // knapsacks
  std::vector<std::int64_t> weight;         // per item, > 0
  std::vector<std::int64_t> profit;         // per item, > 0
  std::vector<int> original_index;          // per item: its index in the caller's instance
  std::vector<std::uint8_t> allowed_table;  // n x m: may go into j and w_i <= c_j
  std::vector<std::int64_t> capacity;       // per knapsack
  std::vector<int> knapsack_class;          // knapsacks with the same allowed column share a class
  // per item of the caller's instance: its knapsack if the reduction decided it, else -1
  std::vector<int> fixed_assignment;
  std::int64_t fixed_value = 0;  // profit of the items placed by the reduction
  bool allowed(int i, int j) const { return allowed_table[sz(i) * sz(m) + sz(j)] != 0; }
};

Core build_core(const MkpInstance& in);

// 0, 1, .., n - 1: every core item
std::vector<int> all_items(const Core& core);

// the profit of a core assignment (per core item its knapsack or -1)
std::int64_t core_value(const Core& core, const std::vector<int>& bin);

// map a core assignment back to the caller's items
std::vector<int> to_original(const Core& core, const std::vector<int>& bin);

}  // namespace dta::solvers::mkp_internal
