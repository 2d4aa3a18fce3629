// Internal to the multiple knapsack solver (solvers/mkp_*.cc); not part of the public API of
// solvers/mkp.h.
//
// Root and node heuristics of the multiple knapsack: incumbents, never bounds. Every one of
// them only builds feasible solutions (each item at most once, allowed knapsacks, capacities
// kept), so whatever it finds may become the incumbent:
// - greedy_fill: items by decreasing efficiency into the best-fitting allowed knapsack;
// - local_improve: insert, move-and-insert and swap, each strictly improving;
// - heuristic_core: the two of them from the empty solution (mkp_heuristic, and the first
//   incumbent of every search).
// The heuristics that work on a node of the search (the split of the surrogate solution, its
// backtracking packing, the refills by 0-1 knapsacks, the pair exchange and the sequential
// knapsacks) are members of Search, defined in mkp_heuristics.cc.
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/mkp_core.h"

namespace dta::solvers::mkp_internal {

// greedy, in the order of `items`, into the best-fitting allowed knapsack; works on `bin` (per
// core item, -1 = out) and the residuals `res` in place; returns the profit gained
std::int64_t greedy_fill(const Core& core, std::vector<int>& bin, std::vector<std::int64_t>& res,
                         const std::vector<int>& items);

// the heuristic solution on the core: per core item its knapsack or -1
std::vector<int> heuristic_core(const Core& core);

}  // namespace dta::solvers::mkp_internal
