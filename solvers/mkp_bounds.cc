// Upper bounds of the multiple knapsack: the fill-count bound with its nested and deficit
// refinements (see mkp_bounds.h for the argument), and the public bounds of solvers/mkp.h on
// a whole instance: the surrogate relaxation (one 0-1 knapsack of all items that fit
// somewhere, capacity sum_j c_j: every MKP solution is a solution of it), the fill-count bound,
// and the LP relaxation without restrictions (the Dantzig bound of the single knapsack of all
// items with capacity sum_j c_j).
#include "solvers/mkp_bounds.h"

#include <algorithm>
#include <functional>
#include <limits>

#include "solvers/knapsack.h"
#include "solvers/mkp.h"
#include "solvers/mkp_core.h"
#include "solvers/mkp_fill.h"

namespace dta::solvers::mkp_internal {

namespace {

// the most of the candidate items (weights w) that fit together in a knapsack of capacity cap,
// the lightest first, and at most limit; scratch holds the sorted weights
std::size_t most_items_fitting(const std::vector<std::int64_t>& w, const std::vector<int>& cand,
                               std::int64_t cap, std::size_t limit,
                               std::vector<std::int64_t>& scratch) {
  scratch.clear();
  for (int i : cand) scratch.push_back(w[sz(i)]);
  std::sort(scratch.begin(), scratch.end());
  std::size_t count = 0;
  std::int64_t sum = 0;
  for (std::int64_t x : scratch) {
    if (sum + x > cap || count == limit) break;
    sum += x;
    ++count;
  }
  return count;
}

// "no way": the count bounds' value of an unreachable count (far from overflow when added)
constexpr std::int64_t kNoCount = std::numeric_limits<std::int64_t>::min() / 4;

// the knapsacks whose per-count values are concave, merged: d[k] = the sum of the k largest
// of their increments `inc` (sorted here), kNoCount past them; d has K + 1 entries. Returns
// the largest count reached.
std::size_t merge_concave(std::vector<std::int64_t>& inc, std::size_t K,
                          std::vector<std::int64_t>& d) {
  std::sort(inc.begin(), inc.end(), std::greater<>());
  d.assign(K + 1, kNoCount);
  d[0] = 0;
  const std::size_t reach = std::min(K, inc.size());
  for (std::size_t k = 1; k <= reach; ++k) d[k] = d[k - 1] + inc[k - 1];
  return reach;
}

// one more knapsack with per-count values g[0..] (kNoCount: that count impossible) added to
// d (counts 0..reach reached) by a max-plus convolution up to count K; returns the new reach.
// `scratch` is overwritten.
std::size_t add_knapsack_counts(std::vector<std::int64_t>& d, std::size_t reach,
                                const std::vector<std::int64_t>& g, std::size_t K,
                                std::vector<std::int64_t>& scratch) {
  scratch.assign(K + 1, kNoCount);
  for (std::size_t x = 0; x <= reach; ++x) {
    if (d[x] == kNoCount) continue;
    for (std::size_t k = 0; k < g.size() && x + k <= K; ++k) {
      if (g[k] != kNoCount) scratch[x + k] = std::max(scratch[x + k], d[x] + g[k]);
    }
  }
  d.swap(scratch);
  return std::min(K, reach + (g.empty() ? 0 : g.size() - 1));
}

// the largest sum over the knapsacks of phi_j(k_j), sum_j k_j = K, phi_j(k) the best sum of
// exactly k values v_i = a w_i - (16 - a) max(0, tau - w_i) of items of cand[j] within cap[j]
// (exact by a DP over count and capacity if it costs at most `budget` cells, else min(a red_j,
// the k largest v_i), concave in k, merged by increments); kNoCount if K items cannot be placed
std::int64_t deficit_count_bound(const std::vector<std::int64_t>& w,
                                 const std::vector<std::vector<int>>& cand,
                                 const std::vector<std::int64_t>& cap,
                                 const std::vector<std::int64_t>& red, std::size_t kk,
                                 std::int64_t tau, std::int64_t a, std::int64_t budget,
                                 DeficitScratch& sc) {
  const std::size_t m = cand.size();
  auto value = [&](int i) {
    return a * w[sz(i)] - (16 - a) * std::max<std::int64_t>(0, tau - w[sz(i)]);
  };
  sc.increments.clear();
  std::vector<std::size_t> exact;
  std::vector<std::size_t> kmax(m, 0);
  for (std::size_t j = 0; j < m; ++j) {
    if (cand[j].empty()) continue;
    kmax[j] = most_items_fitting(w, cand[j], cap[j], kk, sc.values);
    const i128 cells = static_cast<i128>(cand[j].size()) * kmax[j] * (cap[j] + 1);
    if (cells <= budget && cells <= sc.cells_left) {
      sc.cells_left -= static_cast<std::int64_t>(cells);
      exact.push_back(j);
      continue;
    }
    // relaxed: min(a red_j, the k largest values), increments of it
    sc.values.clear();
    for (int i : cand[j]) sc.values.push_back(value(i));
    std::sort(sc.values.begin(), sc.values.end(), std::greater<>());
    std::int64_t top = 0, prev = 0;
    for (std::size_t k = 1; k <= kmax[j]; ++k) {
      top += sc.values[k - 1];
      const std::int64_t f = std::min(a * red[j], top);
      sc.increments.push_back(f - prev);
      prev = f;
    }
  }
  // concave increments merge in decreasing order (the first k of them: the best k-item share)
  std::size_t reach = merge_concave(sc.increments, kk, sc.best_at_count);
  for (std::size_t j : exact) {
    const std::size_t km = kmax[j];
    const auto cols = static_cast<std::size_t>(cap[j]) + 1;
    // f[k][c]: best sum of exactly k values within weight c
    sc.table.assign((km + 1) * cols, kNoCount);
    for (std::size_t c = 0; c < cols; ++c) sc.table[c] = 0;
    for (int i : cand[j]) {
      const auto wi = static_cast<std::size_t>(w[sz(i)]);
      const std::int64_t vi = value(i);
      for (std::size_t k = km; k >= 1; --k) {
        std::int64_t* dst = sc.table.data() + k * cols;
        const std::int64_t* src = sc.table.data() + (k - 1) * cols;
        for (std::size_t c = cols; c-- > wi;) {
          if (src[c - wi] != kNoCount && src[c - wi] + vi > dst[c]) dst[c] = src[c - wi] + vi;
        }
      }
    }
    sc.values.assign(km + 1, kNoCount);
    for (std::size_t k = 0; k <= km; ++k) sc.values[k] = sc.table[k * cols + cols - 1];
    reach = add_knapsack_counts(sc.best_at_count, reach, sc.values, kk, sc.convolution);
  }
  return sc.best_at_count[kk];
}

}  // namespace

// the fill-count bound and why it is valid: see mkp_bounds.h
std::int64_t fill_count_bound(const std::vector<std::int64_t>& w,
                              const std::vector<std::int64_t>& p, const std::vector<int>& items,
                              const std::vector<std::vector<int>>& cand,
                              const std::vector<std::int64_t>& cap,
                              const std::vector<std::int64_t>& red, std::int64_t cap_sum,
                              std::int64_t target, std::int64_t exact_budget,
                              std::int64_t deficit_budget, CountBoundScratch& sc) {
  const std::size_t m = cand.size();
  const std::size_t q = items.size();
  // pooled: the K largest weights (hw) and the K smallest losses (ht)
  sc.weights_desc.clear();
  sc.losses_asc.clear();
  for (int i : items) {
    sc.weights_desc.push_back(w[sz(i)]);
    sc.losses_asc.push_back(w[sz(i)] - p[sz(i)]);
  }
  std::sort(sc.weights_desc.begin(), sc.weights_desc.end(), std::greater<>());
  std::sort(sc.losses_asc.begin(), sc.losses_asc.end());
  sc.heaviest_sum.assign(q + 1, 0);
  sc.least_loss_sum.assign(q + 1, 0);
  for (std::size_t k = 1; k <= q; ++k) {
    sc.heaviest_sum[k] = sc.heaviest_sum[k - 1] + sc.weights_desc[k - 1];
    sc.least_loss_sum[k] = sc.least_loss_sum[k - 1] + sc.losses_asc[k - 1];
  }
  std::int64_t best = 0;  // K = 0
  std::size_t khi = 0, klo = q + 1;
  for (std::size_t k = 1; k <= q; ++k) {
    if (std::min(sc.heaviest_sum[k], cap_sum) - sc.least_loss_sum[k] > target) {
      khi = k;
      klo = std::min(klo, k);
    }
  }
  for (std::size_t k = khi + 1; k <= q; ++k) {
    best = std::max(best, std::min(sc.heaviest_sum[k], cap_sum) - sc.least_loss_sum[k]);
  }
  if (khi == 0) return best;
  sc.deficit.cells_left = deficit_budget;
  // relaxed knapsacks: increments of min(red_j, k heaviest) in inc; exact ones convolved after
  sc.increments.clear();
  std::vector<std::size_t> exact;
  std::vector<std::size_t> kmax(m, 0);
  sc.fill_by_knapsack.resize(m);
  for (std::size_t j = 0; j < m; ++j) {
    sc.fill_by_knapsack[j].assign(1, 0);
    if (cand[j].empty()) continue;
    kmax[j] = most_items_fitting(w, cand[j], cap[j], khi, sc.fill_at_count);
    const i128 cost = static_cast<i128>(cand[j].size()) * kmax[j] * (cap[j] / 64 + 1);
    if (cost <= exact_budget) {
      exact.push_back(j);
      continue;
    }
    std::int64_t fill = 0;
    for (std::size_t k = 1; k <= kmax[j]; ++k) {
      const std::int64_t next =
          std::min(red[j], fill + sc.fill_at_count[sc.fill_at_count.size() - k]);
      sc.increments.push_back(next - fill);
      sc.fill_by_knapsack[j].push_back(next);
      fill = next;
    }
  }
  // d[K]: the largest sum_j G_j(k_j) with sum_j k_j = K, K <= khi
  std::size_t reach = merge_concave(sc.increments, khi, sc.best_at_count);
  for (std::size_t j : exact) {
    const std::size_t km = kmax[j];
    // G_j(k) by a bitset per count: bit s of row k set if k items weigh exactly s
    const std::size_t words = static_cast<std::size_t>(cap[j] / 64 + 1);
    sc.bits.assign((km + 1) * words, 0);
    sc.bits[0] = 1;
    const std::size_t top_bit = static_cast<std::size_t>(cap[j] % 64);
    const std::uint64_t top_mask = top_bit == 63 ? ~0ULL : ((1ULL << (top_bit + 1)) - 1);
    for (int i : cand[j]) {
      const std::size_t ws = static_cast<std::size_t>(w[sz(i)] / 64);
      const unsigned bs = static_cast<unsigned>(w[sz(i)] % 64);
      for (std::size_t k = km; k >= 1; --k) {
        const std::uint64_t* src = sc.bits.data() + (k - 1) * words;
        std::uint64_t* dst = sc.bits.data() + k * words;
        for (std::size_t t = words; t-- > ws;) {
          const std::size_t s = t - ws;
          std::uint64_t v = src[s] << bs;
          if (bs != 0 && s > 0) v |= src[s - 1] >> (64 - bs);
          dst[t] |= v;
        }
        dst[words - 1] &= top_mask;
      }
    }
    sc.fill_at_count.assign(km + 1, kNoCount);
    for (std::size_t k = 0; k <= km; ++k) {
      const std::uint64_t* row = sc.bits.data() + k * words;
      for (std::size_t t = words; t-- > 0;) {
        if (row[t] != 0) {
          sc.fill_at_count[k] =
              std::min(red[j], static_cast<std::int64_t>(t * 64) + (63 - __builtin_clzll(row[t])));
          break;
        }
      }
    }
    sc.fill_by_knapsack[j] = sc.fill_at_count;
    reach = add_knapsack_counts(sc.best_at_count, reach, sc.fill_at_count, khi, sc.convolution);
  }
  // nested: for the t smallest knapsacks B (by capacity) and the rest A, a solution with k_B
  // items in B fills B at most D_B(k_B) (their G_j convolved) and A at most min(the K - k_B
  // largest weights, the sum of A's red_j), which sees small knapsacks that only light items
  // fill without slack (such as a knapsack of 64 and one of 1,113 beside nine of up to
  // 111,925). Examined for the counts klo..khi the pooled bound leaves open.
  sc.nested_bound.assign(khi + 1, kInf);
  sc.by_capacity.clear();
  for (std::size_t j = 0; j < m; ++j) {
    if (!cand[j].empty()) sc.by_capacity.push_back(j);
  }
  std::stable_sort(sc.by_capacity.begin(), sc.by_capacity.end(),
                   [&](std::size_t a, std::size_t b) { return cap[a] < cap[b]; });
  std::int64_t cap_a = 0;
  for (std::size_t j : sc.by_capacity) cap_a += red[j];
  sc.nested_prefix.assign(khi + 1, kNoCount);
  sc.nested_prefix[0] = 0;
  std::size_t pd_reach = 0;
  for (std::size_t t = 0; t + 1 < sc.by_capacity.size(); ++t) {
    const std::size_t j = sc.by_capacity[t];
    pd_reach = add_knapsack_counts(sc.nested_prefix, pd_reach, sc.fill_by_knapsack[j], khi,
                                   sc.convolution);
    cap_a -= red[j];
    for (std::size_t k = klo; k <= khi; ++k) {
      std::int64_t most = kNoCount;
      for (std::size_t kb = 0; kb <= std::min(k, pd_reach); ++kb) {
        if (sc.nested_prefix[kb] != kNoCount)
          most = std::max(most, sc.nested_prefix[kb] + std::min(sc.heaviest_sum[k - kb], cap_a));
      }
      sc.nested_bound[k] = std::min(sc.nested_bound[k], most);
    }
  }
  for (std::size_t k = 1; k <= reach; ++k) {
    if (sc.best_at_count[k] == kNoCount) continue;
    std::int64_t bk =
        std::min({sc.best_at_count[k], sc.heaviest_sum[k], cap_sum, sc.nested_bound[k]}) -
        sc.least_loss_sum[k];
    if (bk > target && deficit_budget > 0) {
      // the deficit: K items weigh at most H(K) less, for each of them lighter than the K-th
      // largest weight tau, its shortfall tau - w_i. So 16 F <= a sum_j f_j + (16 - a) (H(K)
      // - sum_j d_j) for a in [0, 16], which splits by knapsack into the best sum of exactly
      // k_j values v_i = a w_i - (16 - a) max(0, tau - w_i) within c_j (a DP over count and
      // capacity where it costs at most deficit_budget cells, else min(a red_j, the k largest
      // v_i)), convolved over the knapsacks as d is
      // (until the count is closed; the DP cells of all of them within deficit_budget)
      const std::int64_t tau = sc.weights_desc[k - 1];
      for (std::int64_t a : {15, 14, 12}) {
        const std::int64_t db =
            deficit_count_bound(w, cand, cap, red, k, tau, a, deficit_budget, sc.deficit);
        if (db == kNoCount) break;  // no way to place k items: bk stands
        bk = std::min(bk, ((16 - a) * sc.heaviest_sum[k] + db) / 16 - sc.least_loss_sum[k]);
        if (bk <= target) break;
      }
    }
    best = std::max(best, bk);
  }
  return best;
}

}  // namespace dta::solvers::mkp_internal

namespace dta::solvers {

using mkp_internal::CountBoundScratch;
using mkp_internal::fill_count_bound;
using mkp_internal::kInf;
using mkp_internal::max_subset_sum;
using mkp_internal::sz;

std::int64_t mkp_surrogate_bound(const MkpInstance& in) {
  validate(in);
  KnapsackInstance kp;
  for (std::int64_t c : in.capacities) kp.capacity += c;
  for (int i = 0; i < in.items(); ++i) {
    bool fits = false;
    for (int j = 0; j < in.knapsacks() && !fits; ++j) {
      fits = in.may_assign(i, j) && in.weights[sz(i)] <= in.capacities[sz(j)];
    }
    if (!fits) continue;
    kp.profits.push_back(in.profits[sz(i)]);
    kp.weights.push_back(in.weights[sz(i)]);
  }
  return solve_knapsack(kp).value;
}

std::int64_t mkp_fill_count_bound(const MkpInstance& in, bool exact, bool deficit) {
  validate(in);
  const int m = in.knapsacks();
  std::vector<std::vector<int>> cand(sz(m));
  std::vector<int> items;
  for (int i = 0; i < in.items(); ++i) {
    bool fits = false;
    for (int j = 0; j < m; ++j) {
      if (in.may_assign(i, j) && in.weights[sz(i)] <= in.capacities[sz(j)]) {
        cand[sz(j)].push_back(i);
        fits = true;
      }
    }
    if (fits) items.push_back(i);
  }
  std::int64_t cap_sum = 0;
  std::vector<std::int64_t> wl, red(sz(m), 0);
  std::vector<std::uint64_t> bits;
  for (int j = 0; j < m; ++j) {
    wl.clear();
    for (int i : cand[sz(j)]) wl.push_back(in.weights[sz(i)]);
    red[sz(j)] = max_subset_sum(wl, in.capacities[sz(j)], bits);
    cap_sum += red[sz(j)];
  }
  CountBoundScratch sc;
  // every count examined (no target), every knapsack exact or every one relaxed
  return fill_count_bound(in.weights, in.profits, items, cand, in.capacities, red, cap_sum, -1,
                          exact ? kInf : -1, deficit ? (exact ? kInf : 0) : 0, sc);
}

double mkp_lp_bound(const MkpInstance& in) {
  validate(in);
  KnapsackInstance kp;
  kp.profits = in.profits;
  kp.weights = in.weights;
  for (std::int64_t c : in.capacities) kp.capacity += c;
  return dantzig_bound(kp);
}

}  // namespace dta::solvers
