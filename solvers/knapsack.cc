// 0-1 knapsack: the checks of instances and options, and the reduction every algorithm starts
// from (knapsack_reduced.h). The DP over capacity is in knapsack_dp.cc, the expanding-core
// branch and bound (minknap) and the Dantzig bound in knapsack_core.cc.
#include "solvers/knapsack.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "model/error.h"
#include "solvers/knapsack_reduced.h"

namespace dta::solvers::knapsack_internal {

Reduced reduce_instance(const KnapsackInstance& instance) {
  Reduced r;
  r.capacity = instance.capacity;
  r.n_total = instance.size();
  r.items.reserve(instance.profits.size());
  for (int i = 0; i < instance.size(); ++i) {
    const std::int64_t p = instance.profits[static_cast<std::size_t>(i)];
    const std::int64_t w = instance.weights[static_cast<std::size_t>(i)];
    if (p <= 0 || w > instance.capacity) continue;
    if (w == 0) {
      r.forced.push_back(i);
      r.forced_profit += p;
      continue;
    }
    r.items.push_back({p, w, i});
    r.weight_sum += w;
    r.profit_sum += p;
  }
  return r;
}

KnapsackResult trivial_result(const Reduced& r, bool take_all) {
  KnapsackResult out;
  out.selected = r.forced;
  out.value = r.forced_profit;
  if (take_all) {
    for (const Item& it : r.items) out.selected.push_back(it.idx);
    out.value += r.profit_sum;
  }
  std::sort(out.selected.begin(), out.selected.end());
  out.upper_bound = out.value;
  return out;
}

}  // namespace dta::solvers::knapsack_internal

namespace dta::solvers {

void KnapsackOptions::validate() const {
  if (cardinality_bound_states < -1) {
    throw Error("KnapsackOptions.cardinality_bound_states: must be >= -1 (-1: never), got " +
                std::to_string(cardinality_bound_states));
  }
  if (node_limit < 0) throw Error("KnapsackOptions.node_limit: must be >= 0 (0: no limit), got " + std::to_string(node_limit));
  if (!(time_limit_seconds >= 0.0) || !std::isfinite(time_limit_seconds)) {
    throw Error("KnapsackOptions.time_limit_seconds: must be a finite number >= 0 (0: no limit), got " +
                std::to_string(time_limit_seconds));
  }
}

void validate(const KnapsackInstance& instance) {
  if (instance.profits.size() != instance.weights.size()) {
    throw Error("knapsack instance: " + std::to_string(instance.profits.size()) + " profits but " +
                std::to_string(instance.weights.size()) + " weights");
  }
  if (instance.profits.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw Error("knapsack instance: too many items");
  }
  if (instance.capacity < 0) throw Error("knapsack instance: negative capacity " + std::to_string(instance.capacity));
  std::int64_t psum = 0;
  std::int64_t wsum = 0;
  for (std::size_t i = 0; i < instance.profits.size(); ++i) {
    const std::int64_t p = instance.profits[i];
    const std::int64_t w = instance.weights[i];
    if (p < 0) throw Error("knapsack instance: item " + std::to_string(i) + " has negative profit " + std::to_string(p));
    if (w < 0) throw Error("knapsack instance: item " + std::to_string(i) + " has negative weight " + std::to_string(w));
    if (__builtin_add_overflow(psum, p, &psum)) throw Error("knapsack instance: the total profit overflows 64-bit integers");
    if (__builtin_add_overflow(wsum, w, &wsum)) throw Error("knapsack instance: the total weight overflows 64-bit integers");
  }
}

}  // namespace dta::solvers
