// Internal to the 0-1 knapsack solvers (solvers/knapsack*.cc); not part of the public API of
// solvers/knapsack.h.
//
// The reduced instance every knapsack algorithm starts from. An item of profit 0 or heavier
// than the capacity is in no optimal solution that needs it (it adds nothing, or cannot fit),
// and an item of weight 0 and positive profit is in every optimal solution (it costs no
// capacity), so the algorithms solve the knapsack of the other items with the same capacity
// and add the zero-weight items to its solution.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "solvers/knapsack.h"
#include "solvers/solver_util.h"

namespace dta::solvers::knapsack_internal {

using internal::Clock;
using internal::i128;
using internal::seconds_since;

// the items that matter: weight in [1, c] and profit > 0; zero-weight profitable items are
// always taken, the rest can never help
struct Item {
  std::int64_t p = 0;
  std::int64_t w = 0;
  int idx = 0;  // index in the caller's instance
};

struct Reduced {
  std::vector<Item> items;
  std::vector<int> forced;        // zero-weight items with positive profit, always taken
  std::int64_t forced_profit = 0;
  std::int64_t capacity = 0;
  std::int64_t weight_sum = 0;    // of `items`
  std::int64_t profit_sum = 0;    // of `items`
  int n_total = 0;                // items of the caller's instance
};

Reduced reduce_instance(const KnapsackInstance& instance);

// the result of taking every item of `r` (when they all fit) or none
KnapsackResult trivial_result(const Reduced& r, bool take_all);

}  // namespace dta::solvers::knapsack_internal
