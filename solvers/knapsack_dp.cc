// 0-1 knapsack by dynamic programming over capacity: f_k(c) = max(f_{k-1}(c),
// f_{k-1}(c - w_k) + p_k) is the best profit of the first k items within capacity c, exact by
// induction on k. solve_knapsack_dp keeps one decision bit per (item, capacity) to recover
// the items, and divides the items in two when that table is too large (the best split of the
// capacity between the halves is where the sum of their two last rows is largest);
// solve_knapsack_dp_capacities answers several capacities from one table of the largest.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/error.h"
#include "solvers/knapsack.h"
#include "solvers/knapsack_reduced.h"

namespace dta::solvers {

using knapsack_internal::Clock;
using knapsack_internal::i128;
using knapsack_internal::Item;
using knapsack_internal::reduce_instance;
using knapsack_internal::Reduced;
using knapsack_internal::seconds_since;
using knapsack_internal::trivial_result;

namespace {

// bit matrix DP on items[lo, hi) with capacity cap: appends the chosen items, returns the value
std::int64_t dp_bit_matrix(const std::vector<Item>& items, std::size_t lo, std::size_t hi, std::int64_t cap,
                           std::vector<int>& chosen) {
  const auto width = static_cast<std::size_t>(cap) + 1;
  const std::size_t words = (width + 63) / 64;
  std::vector<std::int64_t> row(width, 0);
  std::vector<std::uint64_t> bits((hi - lo) * words, 0);
  // row[k]: best profit of the items seen so far with weight <= k
  for (std::size_t i = lo; i < hi; ++i) {
    const auto w = static_cast<std::size_t>(items[i].w);
    const std::int64_t p = items[i].p;
    std::uint64_t* b = bits.data() + (i - lo) * words;
    for (std::size_t k = width; k-- > w;) {
      const std::int64_t with = row[k - w] + p;
      if (with > row[k]) {
        row[k] = with;
        b[k >> 6] |= std::uint64_t{1} << (k & 63);
      }
    }
  }
  // walk back the decisions from the full capacity
  std::size_t k = width - 1;
  for (std::size_t i = hi; i-- > lo;) {
    const std::uint64_t* b = bits.data() + (i - lo) * words;
    if ((b[k >> 6] >> (k & 63)) & 1U) {
      chosen.push_back(items[i].idx);
      k -= static_cast<std::size_t>(items[i].w);
    }
  }
  return row[width - 1];
}

// one DP row over items[lo, hi): best profit with weight <= k, for k = 0..cap
std::vector<std::int64_t> dp_row(const std::vector<Item>& items, std::size_t lo, std::size_t hi, std::int64_t cap) {
  const auto width = static_cast<std::size_t>(cap) + 1;
  std::vector<std::int64_t> row(width, 0);
  for (std::size_t i = lo; i < hi; ++i) {
    const auto w = static_cast<std::size_t>(items[i].w);
    const std::int64_t p = items[i].p;
    for (std::size_t k = width; k-- > w;) row[k] = std::max(row[k], row[k - w] + p);
  }
  return row;
}

// divide and conquer on the items when the bit matrix would be too large
std::int64_t dp_divide(const std::vector<Item>& items, std::size_t lo, std::size_t hi, std::int64_t cap,
                       std::uint64_t max_bits, std::vector<int>& chosen) {
  if (hi <= lo || cap <= 0) return 0;
  if (static_cast<std::uint64_t>(hi - lo) * static_cast<std::uint64_t>(cap + 1) <= max_bits || hi - lo == 1) {
    return dp_bit_matrix(items, lo, hi, cap, chosen);
  }
  const std::size_t mid = lo + (hi - lo) / 2;
  std::int64_t split = 0;
  std::int64_t best = -1;
  {
    const std::vector<std::int64_t> left = dp_row(items, lo, mid, cap);
    const std::vector<std::int64_t> right = dp_row(items, mid, hi, cap);
    for (std::int64_t k = 0; k <= cap; ++k) {
      const std::int64_t v = left[static_cast<std::size_t>(k)] + right[static_cast<std::size_t>(cap - k)];
      if (v > best) {
        best = v;
        split = k;
      }
    }
  }
  dp_divide(items, lo, mid, split, max_bits, chosen);
  dp_divide(items, mid, hi, cap - split, max_bits, chosen);
  return best;
}

}  // namespace

KnapsackResult solve_knapsack_dp(const KnapsackInstance& instance, std::uint64_t max_decision_bits) {
  const auto start = Clock::now();
  validate(instance);
  Reduced r = reduce_instance(instance);
  if (r.weight_sum <= r.capacity) {
    KnapsackResult out = trivial_result(r, true);
    out.seconds = seconds_since(start);
    return out;
  }
  // weights above c were removed, so the DP needs columns up to min(c, sum of weights)
  const std::int64_t cap = std::min(r.capacity, r.weight_sum);
  // one row of c + 1 values must stay below 512 MiB (the divide and conquer holds three)
  if (cap > (std::int64_t{1} << 26)) {
    throw Error("knapsack DP: capacity " + std::to_string(cap) +
                " is too large for dynamic programming over capacity (at most 2^26); use solve_knapsack");
  }
  KnapsackResult out;
  out.selected = r.forced;
  const std::int64_t value = dp_divide(r.items, 0, r.items.size(), cap, max_decision_bits, out.selected);
  std::sort(out.selected.begin(), out.selected.end());
  out.value = value + r.forced_profit;
  out.upper_bound = out.value;
  out.nodes = static_cast<std::int64_t>(r.items.size()) * (cap + 1);
  out.seconds = seconds_since(start);
  return out;
}

namespace {

// one item's step of the 0-1 DP over capacity for c in [lo, C): next[c] = max(value[c],
// value[c - w] + p), row[c] = 1 where the item is taken. Branch-free so that it vectorises; on
// x86-64 an AVX2 clone is chosen at run time when the processor has it (64-bit compares
// vectorise only with AVX2). Not under the thread
// sanitizer: the clone's resolver runs while the program is loaded, before TSan's runtime is up,
// and its instrumented code crashes every program linking this library.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("avx2", "default")))
#endif
void dp_row(const std::int64_t* __restrict value, std::int64_t* __restrict next, std::uint8_t* __restrict row,
            std::size_t lo, std::size_t C, std::size_t w, std::int64_t p) {
  for (std::size_t c = lo; c < C; ++c) {
    const std::int64_t with = value[c - w] + p;
    const std::int64_t without = value[c];
    const bool in = with > without;
    next[c] = in ? with : without;
    row[c] = in;
  }
}

}  // namespace

std::vector<KnapsackResult> solve_knapsack_dp_capacities(const KnapsackInstance& instance,
                                                         const std::vector<std::int64_t>& capacities,
                                                         std::uint64_t max_decision_bytes) {
  const auto start = Clock::now();
  std::int64_t largest = 0;
  for (std::size_t k = 0; k < capacities.size(); ++k) {
    if (capacities[k] < 0) {
      throw Error("knapsack DP: capacity " + std::to_string(k) + " is negative (" + std::to_string(capacities[k]) + ")");
    }
    largest = std::max(largest, capacities[k]);
  }
  KnapsackInstance widest = instance;
  widest.capacity = largest;
  validate(widest);
  // the items that fit the largest capacity: those heavier than a smaller one never enter a
  // filling within it, so one table serves every capacity
  Reduced r = reduce_instance(widest);
  const std::int64_t cap = std::min(largest, r.weight_sum);
  const std::size_t P = r.items.size();
  const std::size_t C = static_cast<std::size_t>(cap) + 1;
  if (cap > (std::int64_t{1} << 26) || static_cast<i128>(P) * static_cast<i128>(C) > static_cast<i128>(max_decision_bytes)) {
    throw Error("knapsack DP over several capacities: " + std::to_string(P) + " items by " + std::to_string(C) +
                " capacities exceed the limit of " + std::to_string(max_decision_bytes) + " decisions");
  }
  // value[c]: the best filling of the items so far within c; take[t * C + c]: item t is in it
  std::vector<std::int64_t> value(C, 0), next(C, 0);
  std::vector<std::uint8_t> take(P * C, 0);
  for (std::size_t t = 0; t < P; ++t) {
    const std::size_t w = static_cast<std::size_t>(r.items[t].w);
    const std::int64_t p = r.items[t].p;
    std::uint8_t* row = &take[t * C];
    const std::size_t lo = std::min(w, C);
    std::copy(value.begin(), value.begin() + static_cast<std::ptrdiff_t>(lo), next.begin());
    dp_row(value.data(), next.data(), row, lo, C, w, p);
    value.swap(next);
  }
  std::vector<KnapsackResult> out(capacities.size());
  for (std::size_t k = 0; k < capacities.size(); ++k) {
    KnapsackResult& res = out[k];
    std::size_t c = static_cast<std::size_t>(std::min(capacities[k], cap));
    res.value = value[c] + r.forced_profit;
    res.upper_bound = res.value;
    res.selected = r.forced;
    for (std::size_t t = P; t-- > 0;) {
      if (take[t * C + c]) {
        res.selected.push_back(r.items[t].idx);
        c -= static_cast<std::size_t>(r.items[t].w);
      }
    }
    std::sort(res.selected.begin(), res.selected.end());
    res.nodes = static_cast<std::int64_t>(P * C);
  }
  const double seconds = seconds_since(start);
  for (KnapsackResult& res : out) res.seconds = seconds;
  return out;
}

}  // namespace dta::solvers
