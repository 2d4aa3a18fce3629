// 0-1 knapsack by the expanding core (Pisinger's minknap): the items are partially sorted
// around the break item of the Dantzig solution, and a DP over states (profit, weight) starts
// from the break solution and adds the items right of the break item or removes those left of
// it, the nearest first, expanding the core only as far as needed. A state whose bound (the
// Dantzig bound with the next item outside the core, or the cardinality bound) cannot beat
// the incumbent, or that another state dominates (no more weight, at least the profit), holds
// no better solution and is dropped, so the search is exact; items outside the core that the
// bound test of Martello & Toth fixes never enter it. dantzig_bound is the LP value of the same
// partial sort.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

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

// a is strictly more efficient than b: p_a / w_a > p_b / w_b
bool more_efficient(const Item& a, const Item& b) {
  return static_cast<i128>(a.p) * b.w > static_cast<i128>(b.p) * a.w;
}

// a DP state: profit and weight relative to nothing (absolute), and its history node
struct State {
  std::int64_t p;
  std::int64_t w;
  std::int32_t hist;  // index into the history arena, -1: the break solution itself
  std::int32_t k;     // number of items in the solution (cardinality)
};

// max count of the smallest values whose sum is <= limit (expected O(n) by selection)
std::int64_t count_smallest_within(std::vector<std::int64_t>& v, std::int64_t limit) {
  std::size_t lo = 0;
  std::size_t hi = v.size();
  std::int64_t acc = 0;
  while (hi > lo) {
    if (hi - lo == 1) {
      if (acc + v[lo] <= limit) ++lo;
      break;
    }
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(v.begin() + static_cast<std::ptrdiff_t>(lo), v.begin() + static_cast<std::ptrdiff_t>(mid),
                     v.begin() + static_cast<std::ptrdiff_t>(hi));
    std::int64_t sum = 0;
    for (std::size_t q = lo; q < mid; ++q) sum += v[q];
    if (acc + sum <= limit) {
      acc += sum;
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return static_cast<std::int64_t>(lo);
}

// history arena: each node says "item `item` was flipped relative to the break solution"
struct HistNode {
  std::int32_t parent;
  std::int32_t item;
};

class CoreSolver {
 public:
  CoreSolver(Reduced& r, const KnapsackInstance& instance, const KnapsackOptions& options, Clock::time_point start)
      : r_(r), instance_(instance), items_(r.items), c_(r.capacity), options_(options), start_(start) {
    // (held to the profit sum, which nothing beats anyway, so that floor_ + 1 cannot overflow)
    constexpr std::int64_t kLowest = std::numeric_limits<std::int64_t>::min();
    if (options.cutoff > kLowest + r.forced_profit) {
      floor_ = std::min(options.cutoff - r.forced_profit, r.profit_sum);
    }
  }

  KnapsackResult run();
  // the LP relaxation value from the break item alone (no core search)
  double lp_value();

 private:
  // an unsorted interval [lo, hi] of items_ waiting on one side of the break item
  struct Interval {
    std::size_t lo;
    std::size_t hi;
    std::int64_t reduced_at = std::numeric_limits<std::int64_t>::min();  // z of its last reduction
  };

  void find_break();
  // median of three items of [lo, hi] at pseudo-random positions: input already sorted by
  // efficiency (as the multiple knapsack passes it), and the order a partition leaves behind,
  // would make fixed positions (first, middle, last) a bad pivot again and again
  Item pick_pivot(std::size_t lo, std::size_t hi);
  void greedy_incumbent();
  void exact_fill_exchange();
  bool next_right_available();
  bool next_left_available();
  void refill(bool right);
  bool discard_right(const Item& it) const;
  bool discard_left(const Item& it) const;
  void add_item(const Item& it, int sign);
  bool keep(const State& s) const;
  std::int64_t state_bound(const State& s) const;
  std::int64_t linear_bound(const State& s) const;
  std::int32_t new_node(std::int32_t parent, std::int32_t item);
  void collect_garbage();
  bool limit_hit() const;
  void activate_cardinality_bound();
  void update_cardinality_limit();
  bool keep_cardinality(const State& s) const;
  i128 cardinality_bound_scaled(const State& s) const;

  Reduced& r_;
  const KnapsackInstance& instance_;
  std::vector<Item>& items_;
  std::int64_t c_;
  const KnapsackOptions& options_;
  Clock::time_point start_;

  // break solution: items [0, b_) of the partial order; totals
  std::size_t b_ = 0;
  std::int64_t pbar_ = 0;
  std::int64_t wbar_ = 0;
  Item break_item_;
  std::vector<bool> in_break_;  // by caller index

  // unsorted intervals, top = nearest to the break item
  std::vector<Interval> left_stack_;
  std::vector<Interval> right_stack_;
  // the sorted sequences growing away from the break item: right_ in decreasing efficiency
  // (starting with the break item), left_ in increasing efficiency (starting with b - 1)
  std::vector<Item> right_;
  std::vector<Item> left_;
  std::size_t next_r_ = 0;
  std::size_t next_l_ = 0;

  // the incumbent: value z_, its history node, or (best_hist_ == -2) the items of greedy_
  // flipped relative to the break solution
  std::int64_t z_ = 0;
  std::int32_t best_hist_ = -1;
  std::vector<int> greedy_;
  // the caller's cutoff net of the forced items (KnapsackOptions::cutoff): states and items
  // that cannot beat max(z_, floor_) are dropped, as if an incumbent of that value existed
  std::int64_t floor_ = std::numeric_limits<std::int64_t>::min();
  std::int64_t zp() const { return std::max(z_, floor_); }

  std::vector<State> states_;
  std::vector<State> scratch_;
  std::vector<HistNode> arena_;
  std::size_t gc_threshold_ = std::size_t{1} << 22;
  std::uint64_t pivot_seed_ = 0x9e3779b97f4a7c15ULL;  // state of pick_pivot's generator
  std::int64_t nodes_ = 0;

  // the cardinality bound (Martello, Pisinger & Toth 1999), switched on when the state lists
  // grow: a Lagrangian bound with multiplier lambda = a / d on the capacity and mu = m / d on a
  // cardinality constraint, sum x <= K (K = k_max, mu >= 0) or sum x >= K (K = k_min, mu < 0):
  //   d ub = d p + a (c - w) + m (K - k) + d S,
  //   S = sum over items outside the core of max(0, p - lambda w - mu) (right side, may be
  //       added) and max(0, lambda w + mu - p) (left side, may be removed)
  bool card_active_ = false;
  std::int64_t card_a_ = 0;
  std::int64_t card_m_ = 0;
  std::int64_t card_d_ = 1;
  std::int64_t card_k_ = 0;
  i128 card_s_ = 0;  // d S
  std::int64_t card_z_ = 0;       // z when k_min was computed
  std::int64_t card_nodes_ = 0;   // nodes when k_min was computed
  // per state, when removing outside items never makes room for more outside items (the
  // heaviest outside left item is no heavier than the lightest outside right one), the final
  // cardinality is at most k + floor((c - w) / w_minR) (w <= c) or k - ceil((w - c) / w_maxL)
  std::int64_t w_min_right_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t w_max_left_ = 0;
  std::int64_t outside_nodes_ = 0;  // nodes when S and the two weights were computed
  void scan_outside();
  void best_swap_incumbent();
  // the block of items of the break item's efficiency, items_[block_lo_, block_hi_], when
  // find_break ended on one (a flat bound); empty (block_hi_ < block_lo_) otherwise
  std::size_t block_lo_ = 1;
  std::size_t block_hi_ = 0;
};

Item CoreSolver::pick_pivot(std::size_t lo, std::size_t hi) {
  const std::size_t span = hi - lo + 1;
  auto draw = [&]() {
    // xorshift64: deterministic, cheap
    pivot_seed_ ^= pivot_seed_ << 13;
    pivot_seed_ ^= pivot_seed_ >> 7;
    pivot_seed_ ^= pivot_seed_ << 17;
    return items_[lo + static_cast<std::size_t>(pivot_seed_ % span)];
  };
  Item a = draw();
  Item b = draw();
  Item c = draw();
  if (more_efficient(b, a)) std::swap(a, b);
  if (more_efficient(c, b)) std::swap(b, c);
  if (more_efficient(b, a)) std::swap(a, b);
  return b;
}

// partition around the break item (Pisinger's partial sorting): only the intervals the break
// item lies in are split further; the rest wait on the two stacks
void CoreSolver::find_break() {
  std::size_t lo = 0;
  std::size_t hi = items_.size() - 1;
  std::int64_t wsum = 0;  // weight of items_[0, lo), all in the break solution
  constexpr std::size_t kSmall = 16;
  std::size_t sorted_lo = 0;
  std::size_t sorted_hi = 0;
  while (true) {
    if (hi - lo < kSmall) {
      std::sort(items_.begin() + static_cast<std::ptrdiff_t>(lo), items_.begin() + static_cast<std::ptrdiff_t>(hi) + 1,
                more_efficient);
      sorted_lo = lo;
      sorted_hi = hi;
      break;
    }
    const Item pivot = pick_pivot(lo, hi);
    // three-way partition: [lo, i) more efficient, [i, j) equal, [j, hi] less efficient
    std::size_t i = lo;
    std::size_t j = lo;
    std::size_t k = hi + 1;
    std::int64_t w_high = 0;
    std::int64_t w_equal = 0;
    while (j < k) {
      if (more_efficient(items_[j], pivot)) {
        w_high += items_[j].w;
        std::swap(items_[i], items_[j]);
        ++i;
        ++j;
      } else if (more_efficient(pivot, items_[j])) {
        --k;
        std::swap(items_[j], items_[k]);
      } else {
        w_equal += items_[j].w;
        ++j;
      }
    }
    if (wsum + w_high > c_) {
      // the break item is among the more efficient
      if (i <= hi) right_stack_.push_back({i, hi});
      hi = i - 1;
    } else if (wsum + w_high + w_equal > c_) {
      // the break item has the pivot's efficiency: [i, j) is sorted already
      if (i > lo) left_stack_.push_back({lo, i - 1});
      if (j <= hi) right_stack_.push_back({j, hi});
      wsum += w_high;
      sorted_lo = i;
      sorted_hi = j - 1;
      block_lo_ = i;
      block_hi_ = j - 1;
      break;
    } else {
      if (j > lo) left_stack_.push_back({lo, j - 1});
      wsum += w_high + w_equal;
      lo = j;
    }
  }
  // the break item inside the sorted interval
  // (wsum is the weight of items_[0, sorted_lo) on both ways out of the loop above)
  std::size_t pos = sorted_lo;
  std::int64_t wcum = wsum;
  while (wcum + items_[pos].w <= c_) {
    wcum += items_[pos].w;
    ++pos;
  }
  b_ = pos;
  break_item_ = items_[b_];
  in_break_.assign(static_cast<std::size_t>(r_.n_total), false);
  for (std::size_t q = 0; q < b_; ++q) {
    pbar_ += items_[q].p;
    wbar_ += items_[q].w;
    in_break_[static_cast<std::size_t>(items_[q].idx)] = true;
  }
  // the sorted part starts the two sequences; beyond kSmall items on a side (a large block of
  // equal efficiency) the rest waits on the stacks, nearest on top
  const std::size_t right_end = std::min(sorted_hi, b_ + kSmall - 1);
  for (std::size_t q = b_; q <= right_end; ++q) right_.push_back(items_[q]);
  if (right_end < sorted_hi) right_stack_.push_back({right_end + 1, sorted_hi});
  const std::size_t left_begin = b_ - std::min(b_ - sorted_lo, kSmall);
  for (std::size_t q = b_; q-- > left_begin;) left_.push_back(items_[q]);
  if (left_begin > sorted_lo) left_stack_.push_back({sorted_lo, left_begin - 1});
}

// fill the room left by the break solution with any items right of it that fit
void CoreSolver::greedy_incumbent() {
  std::int64_t room = c_ - wbar_;
  std::int64_t value = pbar_;
  for (std::size_t q = b_; q < items_.size(); ++q) {
    if (items_[q].w <= room) {
      room -= items_[q].w;
      value += items_[q].p;
      greedy_.push_back(items_[q].idx);
    }
  }
  z_ = value;
  best_hist_ = greedy_.empty() ? -1 : -2;
}

// On a flat bound (a large block of items share the break item's efficiency e, as all items
// do in subset sum), the Dantzig bound pbar + e (c - wbar) is reached exactly by adding one
// item of the block of weight c - wbar, or by swapping one item of the block in the break
// solution for one outside it exactly c - wbar heavier: the profit grows by e (c - wbar). Such
// a move is looked up in a table over the weights of the block's outside items (O(block +
// weight range), only when the range is at most 4 times the block), before any search; when
// it exists the incumbent meets the bound and the search ends at once.
void CoreSolver::exact_fill_exchange() {
  constexpr std::size_t kFlatBlock = 64;
  if (block_hi_ < block_lo_ || block_hi_ - block_lo_ + 1 < kFlatBlock || b_ > block_hi_) return;
  const std::int64_t room = c_ - wbar_;
  // the Dantzig bound, and whether a move can reach it: e * room must be a whole profit
  const i128 gain_num = static_cast<i128>(room) * break_item_.p;
  if (gain_num % break_item_.w != 0) return;
  const auto target_gain = static_cast<std::int64_t>(gain_num / break_item_.w);
  if (room == 0 || pbar_ + target_gain <= z_) return;
  std::int64_t wlo = std::numeric_limits<std::int64_t>::max();
  std::int64_t whi = 0;
  for (std::size_t q = b_; q <= block_hi_; ++q) {
    wlo = std::min(wlo, items_[q].w);
    whi = std::max(whi, items_[q].w);
  }
  const std::size_t outside = block_hi_ - b_ + 1;
  if (whi - wlo > 4 * static_cast<std::int64_t>(outside)) return;
  // first outside item of the block (in items_ order) of each weight
  std::vector<std::int32_t> of_weight(static_cast<std::size_t>(whi - wlo + 1), -1);
  for (std::size_t q = block_hi_ + 1; q-- > b_;) {
    of_weight[static_cast<std::size_t>(items_[q].w - wlo)] = static_cast<std::int32_t>(q);
  }
  auto lookup = [&](std::int64_t w) -> std::int32_t {
    return w < wlo || w > whi ? -1 : of_weight[static_cast<std::size_t>(w - wlo)];
  };
  std::int32_t add = lookup(room);
  std::int32_t drop = -1;
  for (std::size_t q = block_lo_; add < 0 && q < b_; ++q) {
    add = lookup(room + items_[q].w);
    if (add >= 0) drop = static_cast<std::int32_t>(q);
  }
  if (add < 0) return;
  z_ = pbar_ + target_gain;
  best_hist_ = -2;
  greedy_.clear();
  greedy_.push_back(items_[static_cast<std::size_t>(add)].idx);
  if (drop >= 0) greedy_.push_back(items_[static_cast<std::size_t>(drop)].idx);
}

// bound test of Martello & Toth: an item outside the core can be fixed when the Dantzig bound
// with the item forced to its other value cannot beat the incumbent
bool CoreSolver::discard_right(const Item& it) const {
  // x = 1: pbar + p + (c - wbar - w) p_b / w_b < z + 1
  const i128 lhs = static_cast<i128>(pbar_ + it.p - zp() - 1) * break_item_.w +
                   static_cast<i128>(c_ - wbar_ - it.w) * break_item_.p;
  return lhs < 0;
}

bool CoreSolver::discard_left(const Item& it) const {
  // x = 0: pbar - p + (c - wbar + w) p_b / w_b < z + 1
  const i128 lhs = static_cast<i128>(pbar_ - it.p - zp() - 1) * break_item_.w +
                   static_cast<i128>(c_ - wbar_ + it.w) * break_item_.p;
  return lhs < 0;
}

// take the nearest unsorted interval of one side, drop the items that can be fixed, split it
// until a small most-efficient (right) or least-efficient (left) chunk is left, sort that chunk
// and append it to the side's sequence
void CoreSolver::refill(bool right) {
  std::vector<Interval>& stack = right ? right_stack_ : left_stack_;
  std::vector<Item>& seq = right ? right_ : left_;
  constexpr std::size_t kChunk = 16;
  while (!stack.empty()) {
    Interval iv = stack.back();
    stack.pop_back();
    // reduction: survivors compacted to the front of the interval (again only if z grew)
    std::size_t keep_end = iv.hi + 1;
    if (iv.reduced_at < zp()) {
      keep_end = iv.lo;
      for (std::size_t q = iv.lo; q <= iv.hi; ++q) {
        const bool drop = right ? discard_right(items_[q]) : discard_left(items_[q]);
        if (!drop) items_[keep_end++] = items_[q];
      }
    }
    const std::int64_t reduced_at = zp();
    if (keep_end == iv.lo) continue;
    std::size_t lo = iv.lo;
    std::size_t hi = keep_end - 1;
    // split until small: right side keeps the more efficient part, left the less efficient
    while (hi - lo >= kChunk) {
      const Item pivot = pick_pivot(lo, hi);
      std::size_t i = lo;
      std::size_t j = lo;
      std::size_t k = hi + 1;
      // [lo, i) more efficient than pivot, [i, j) equal, [k, hi] less efficient
      while (j < k) {
        if (more_efficient(items_[j], pivot)) {
          std::swap(items_[i], items_[j]);
          ++i;
          ++j;
        } else if (more_efficient(pivot, items_[j])) {
          --k;
          std::swap(items_[j], items_[k]);
        } else {
          ++j;
        }
      }
      if (right) {
        // nearest to the break item: the most efficient ones
        if (i > lo) {
          stack.push_back({i, hi, reduced_at});
          hi = i - 1;
        } else {
          // everything at least as efficient as the pivot is equal to it: take the equal block
          if (j <= hi) stack.push_back({j, hi, reduced_at});
          hi = j - 1;
          break;
        }
      } else {
        if (k <= hi) {
          stack.push_back({lo, k - 1, reduced_at});
          lo = k;
        } else {
          if (i > lo) stack.push_back({lo, i - 1, reduced_at});
          lo = i;
          break;
        }
      }
    }
    // a large block of equal efficiency: take kChunk of it, the rest waits
    if (hi - lo >= kChunk) {
      if (right) {
        stack.push_back({lo + kChunk, hi, reduced_at});
        hi = lo + kChunk - 1;
      } else {
        stack.push_back({lo, hi - kChunk, reduced_at});
        lo = hi - kChunk + 1;
      }
    }
    std::sort(items_.begin() + static_cast<std::ptrdiff_t>(lo), items_.begin() + static_cast<std::ptrdiff_t>(hi) + 1,
              more_efficient);
    if (right) {
      for (std::size_t q = lo; q <= hi; ++q) seq.push_back(items_[q]);
    } else {
      for (std::size_t q = hi + 1; q-- > lo;) seq.push_back(items_[q]);
    }
    return;
  }
}

bool CoreSolver::next_right_available() {
  if (next_r_ < right_.size()) return true;
  refill(true);
  return next_r_ < right_.size();
}

bool CoreSolver::next_left_available() {
  if (next_l_ < left_.size()) return true;
  refill(false);
  return next_l_ < left_.size();
}

// the linear bound of a state with the next item outside the core on the side it needs
std::int64_t CoreSolver::state_bound(const State& s) const {
  std::int64_t card = std::numeric_limits<std::int64_t>::max();
  if (card_active_) {
    const i128 ub = cardinality_bound_scaled(s);
    i128 q = ub / card_d_;
    if (q * card_d_ > ub) --q;
    card = static_cast<std::int64_t>(q);
  }
  return std::min(card, linear_bound(s));
}

std::int64_t CoreSolver::linear_bound(const State& s) const {
  if (s.w <= c_) {
    if (next_r_ >= right_.size()) return s.p;
    const Item& t = right_[next_r_];
    return s.p + static_cast<std::int64_t>(static_cast<i128>(c_ - s.w) * t.p / t.w);
  }
  if (next_l_ >= left_.size()) return std::numeric_limits<std::int64_t>::min();
  const Item& l = left_[next_l_];
  // floor of a negative quotient
  const i128 num = static_cast<i128>(c_ - s.w) * l.p;
  i128 q = num / l.w;
  if (q * l.w != num) --q;
  return s.p + static_cast<std::int64_t>(q);
}

// a state is kept while its bound can beat the incumbent: floor(ub) >= z + 1
bool CoreSolver::keep(const State& s) const {
  if (card_active_ && !keep_cardinality(s)) return false;
  if (s.w <= c_) {
    if (next_r_ >= right_.size()) return false;  // ub = p <= z
    const Item& t = right_[next_r_];
    return static_cast<i128>(s.p - zp() - 1) * t.w + static_cast<i128>(c_ - s.w) * t.p >= 0;
  }
  if (next_l_ >= left_.size()) return false;
  const Item& l = left_[next_l_];
  return static_cast<i128>(s.p - zp() - 1) * l.w + static_cast<i128>(c_ - s.w) * l.p >= 0;
}

bool CoreSolver::keep_cardinality(const State& s) const {
  return cardinality_bound_scaled(s) >= static_cast<i128>(card_d_) * (zp() + 1);
}

// d times the cardinality bound of a state
i128 CoreSolver::cardinality_bound_scaled(const State& s) const {
  std::int64_t k_limit = card_k_;
  if (card_m_ > 0 && w_max_left_ <= w_min_right_) {
    std::int64_t reach = 0;
    if (s.w <= c_) {
      reach = w_min_right_ == std::numeric_limits<std::int64_t>::max() ? s.k : s.k + (c_ - s.w) / w_min_right_;
    } else {
      if (w_max_left_ == 0) return std::numeric_limits<std::int64_t>::min();
      reach = s.k - (s.w - c_ + w_max_left_ - 1) / w_max_left_;
    }
    k_limit = std::min(k_limit, reach);
  }
  return static_cast<i128>(card_d_) * s.p + static_cast<i128>(card_a_) * (c_ - s.w) +
         static_cast<i128>(card_m_) * (k_limit - s.k) + card_s_;
}

// fit p ~ lambda w + mu over the items (least squares), round to a / d and m / d, find the
// cardinality limit on the side mu asks for, and sum the terms of the items outside the core
void CoreSolver::activate_cardinality_bound() {
  card_active_ = true;
  double sw = 0, sp = 0, sww = 0, swp = 0, cnt = 0;
  for (std::size_t i = 0; i < instance_.profits.size(); ++i) {
    const std::int64_t p = instance_.profits[i];
    const std::int64_t w = instance_.weights[i];
    if (p <= 0 || w <= 0 || w > c_) continue;
    const auto pd = static_cast<double>(p);
    const auto wd = static_cast<double>(w);
    sw += wd;
    sp += pd;
    sww += wd * wd;
    swp += wd * pd;
    cnt += 1;
  }
  const double var = sww - sw * sw / cnt;
  const double lambda = var > 0 ? std::max(0.0, (swp - sw * sp / cnt) / var) : 0.0;
  const double mu = (sp - lambda * sw) / cnt;
  card_d_ = 1024;
  card_a_ = static_cast<std::int64_t>(std::llround(lambda * static_cast<double>(card_d_)));
  card_m_ = static_cast<std::int64_t>(std::llround(mu * static_cast<double>(card_d_)));
  if (std::abs(mu) > 1e15 || std::abs(lambda) > 1e15) {
    card_active_ = false;
    return;
  }
  best_swap_incumbent();
  scan_outside();
  update_cardinality_limit();
}

// the best exchange of one item of the break solution for one item outside it (or a plain
// addition): with the cardinality bound this often closes strongly correlated instances at
// once. The items outside are indexed by weight with prefix maxima of the profit: a table
// over the weight range when it is at most 4 n wide (O(n)), else sorted (O(n log n)).
void CoreSolver::best_swap_incumbent() {
  struct Cand {
    std::int64_t w;
    std::int64_t p;
    int idx;
  };
  std::vector<Cand> out;
  std::vector<Cand> in;
  out.reserve(instance_.profits.size() - b_);
  in.reserve(b_);
  std::int64_t wlo = std::numeric_limits<std::int64_t>::max();
  std::int64_t whi = 0;
  for (std::size_t i = 0; i < instance_.profits.size(); ++i) {
    const std::int64_t p = instance_.profits[i];
    const std::int64_t w = instance_.weights[i];
    if (p <= 0 || w <= 0 || w > c_) continue;
    if (in_break_[i]) {
      in.push_back({w, p, static_cast<int>(i)});
    } else {
      out.push_back({w, p, static_cast<int>(i)});
      wlo = std::min(wlo, w);
      whi = std::max(whi, w);
    }
  }
  if (out.empty()) return;
  // best[q]: the most profitable outside item of weight at most key q (a weight or a rank)
  std::vector<std::ptrdiff_t> best;
  const bool table = whi - wlo <= 4 * static_cast<std::int64_t>(out.size());
  if (table) {
    best.assign(static_cast<std::size_t>(whi - wlo + 1), -1);
    for (std::size_t q = 0; q < out.size(); ++q) {
      std::ptrdiff_t& slot = best[static_cast<std::size_t>(out[q].w - wlo)];
      if (slot < 0 || out[static_cast<std::size_t>(slot)].p < out[q].p) slot = static_cast<std::ptrdiff_t>(q);
    }
  } else {
    std::sort(out.begin(), out.end(), [](const Cand& a, const Cand& b) { return a.w < b.w; });
    best.resize(out.size());
    for (std::size_t q = 0; q < out.size(); ++q) best[q] = static_cast<std::ptrdiff_t>(q);
  }
  for (std::size_t q = 1; q < best.size(); ++q) {
    const std::ptrdiff_t prev = best[q - 1];
    if (prev >= 0 && (best[q] < 0 || out[static_cast<std::size_t>(prev)].p >= out[static_cast<std::size_t>(best[q])].p)) {
      best[q] = prev;
    }
  }
  const std::int64_t room = c_ - wbar_;
  auto best_within = [&](std::int64_t limit) -> std::ptrdiff_t {
    if (limit < wlo) return -1;
    if (table) return best[static_cast<std::size_t>(std::min(limit, whi) - wlo)];
    const auto it = std::upper_bound(out.begin(), out.end(), limit, [](std::int64_t v, const Cand& a) { return v < a.w; });
    if (it == out.begin()) return -1;
    return best[static_cast<std::size_t>(it - out.begin() - 1)];
  };
  std::int64_t gain = 0;
  int drop = -1;
  int add = -1;
  if (const std::ptrdiff_t j = best_within(room); j >= 0 && out[static_cast<std::size_t>(j)].p > gain) {
    gain = out[static_cast<std::size_t>(j)].p;
    add = out[static_cast<std::size_t>(j)].idx;
  }
  for (const Cand& i : in) {
    const std::ptrdiff_t j = best_within(room + i.w);
    if (j < 0) continue;
    const Cand& o = out[static_cast<std::size_t>(j)];
    if (o.p - i.p > gain) {
      gain = o.p - i.p;
      add = o.idx;
      drop = i.idx;
    }
  }
  if (add >= 0 && pbar_ + gain > z_) {
    z_ = pbar_ + gain;
    best_hist_ = -2;
    greedy_.clear();
    greedy_.push_back(add);
    if (drop >= 0) greedy_.push_back(drop);
  }
}

// S and the extreme weights over the items outside the core (they only leave it, so older
// values stay valid, just weaker)
void CoreSolver::scan_outside() {
  // the right side of the break item may add, the left side may remove
  i128 sum = 0;
  std::int64_t wmin = std::numeric_limits<std::int64_t>::max();
  std::int64_t wmax = 0;
  auto add_term = [&](const Item& it) {
    const i128 t = static_cast<i128>(card_d_) * it.p - static_cast<i128>(card_a_) * it.w - card_m_;
    if (t > 0) sum += t;
    wmin = std::min(wmin, it.w);
  };
  auto remove_term = [&](const Item& it) {
    const i128 t = static_cast<i128>(card_a_) * it.w + card_m_ - static_cast<i128>(card_d_) * it.p;
    if (t > 0) sum += t;
    wmax = std::max(wmax, it.w);
  };
  for (std::size_t q = next_r_; q < right_.size(); ++q) add_term(right_[q]);
  for (const Interval& iv : right_stack_) {
    for (std::size_t q = iv.lo; q <= iv.hi; ++q) add_term(items_[q]);
  }
  for (std::size_t q = next_l_; q < left_.size(); ++q) remove_term(left_[q]);
  for (const Interval& iv : left_stack_) {
    for (std::size_t q = iv.lo; q <= iv.hi; ++q) remove_term(items_[q]);
  }
  card_s_ = sum;
  w_min_right_ = wmin;
  w_max_left_ = wmax;
  outside_nodes_ = nodes_;
}

// K: the most items any feasible solution holds (mu >= 0), or the fewest items any solution
// better than z needs (mu < 0; grows with z, so it is recomputed now and then)
void CoreSolver::update_cardinality_limit() {
  std::vector<std::int64_t> v;
  v.reserve(instance_.profits.size());
  std::int64_t psum = 0;
  for (std::size_t i = 0; i < instance_.profits.size(); ++i) {
    const std::int64_t p = instance_.profits[i];
    const std::int64_t w = instance_.weights[i];
    if (p <= 0 || w <= 0 || w > c_) continue;
    v.push_back(card_m_ >= 0 ? w : p);
    psum += p;
  }
  if (card_m_ >= 0) {
    card_k_ = count_smallest_within(v, c_);
  } else {
    // k largest profits reach z + 1  <=>  the n - k smallest sum to at most psum - z - 1
    card_k_ = zp() + 1 > psum ? static_cast<std::int64_t>(v.size()) + 1
                              : static_cast<std::int64_t>(v.size()) - count_smallest_within(v, psum - zp() - 1);
  }
  card_z_ = zp();
  card_nodes_ = nodes_;
}

std::int32_t CoreSolver::new_node(std::int32_t parent, std::int32_t item) {
  arena_.push_back({parent, item});
  return static_cast<std::int32_t>(arena_.size() - 1);
}

// keep only the history reachable from the live states and the incumbent
void CoreSolver::collect_garbage() {
  std::vector<std::int32_t> remap(arena_.size(), -1);
  auto mark = [&](std::int32_t h) {
    while (h >= 0 && remap[static_cast<std::size_t>(h)] == -1) {
      remap[static_cast<std::size_t>(h)] = 0;
      h = arena_[static_cast<std::size_t>(h)].parent;
    }
  };
  for (const State& s : states_) mark(s.hist);
  mark(best_hist_);
  // parents precede children, so one forward pass compacts and renumbers
  std::int32_t next = 0;
  for (std::size_t q = 0; q < arena_.size(); ++q) {
    if (remap[q] == -1) continue;
    HistNode node = arena_[q];
    if (node.parent >= 0) node.parent = remap[static_cast<std::size_t>(node.parent)];
    remap[q] = next;
    arena_[static_cast<std::size_t>(next)] = node;
    ++next;
  }
  arena_.resize(static_cast<std::size_t>(next));
  for (State& s : states_) {
    if (s.hist >= 0) s.hist = remap[static_cast<std::size_t>(s.hist)];
  }
  if (best_hist_ >= 0) best_hist_ = remap[static_cast<std::size_t>(best_hist_)];
  gc_threshold_ = std::max(gc_threshold_, 2 * arena_.size());
}

// merge the state list with its copy shifted by the item (sign +1: add a right item, -1:
// remove a left item), dropping dominated states and those whose bound cannot beat z
void CoreSolver::add_item(const Item& it, int sign) {
  const std::int64_t dp = sign * it.p;
  const std::int64_t dw = sign * it.w;
  scratch_.clear();
  std::size_t i = 0;  // original states
  std::size_t j = 0;  // shifted states
  const std::size_t n = states_.size();
  std::int64_t last_p = std::numeric_limits<std::int64_t>::min();
  while (i < n || j < n) {
    State cand;
    bool shifted = false;
    if (j >= n || (i < n && states_[i].w < states_[j].w + dw) ||
        (i < n && states_[i].w == states_[j].w + dw && states_[i].p >= states_[j].p + dp)) {
      cand = states_[i];
      ++i;
      // an equal-weight shifted state with no more profit is dominated
      if (j < n && states_[j].w + dw == cand.w) ++j;
    } else {
      cand = {states_[j].p + dp, states_[j].w + dw, states_[j].hist, states_[j].k + sign};
      shifted = true;
      ++j;
      if (i < n && states_[i].w == cand.w) ++i;
    }
    if (cand.p <= last_p) continue;  // dominated by a lighter state
    if (shifted) cand.hist = new_node(cand.hist, it.idx);
    ++nodes_;
    if (cand.w <= c_ && cand.p > z_) {
      z_ = cand.p;
      best_hist_ = cand.hist;
    }
    last_p = cand.p;
    scratch_.push_back(cand);
  }
  states_.swap(scratch_);
}

bool CoreSolver::limit_hit() const {
  if (options_.node_limit > 0 && nodes_ >= options_.node_limit) return true;
  if (options_.time_limit_seconds > 0.0 && seconds_since(start_) >= options_.time_limit_seconds) return true;
  return false;
}

double CoreSolver::lp_value() {
  find_break();
  return static_cast<double>(pbar_) +
         static_cast<double>(c_ - wbar_) * static_cast<double>(break_item_.p) / static_cast<double>(break_item_.w);
}

KnapsackResult CoreSolver::run() {
  find_break();
  greedy_incumbent();
  exact_fill_exchange();
  states_.push_back({pbar_, wbar_, -1, static_cast<std::int32_t>(b_)});
  if (pbar_ > z_) {
    z_ = pbar_;
    best_hist_ = -1;
  }
  bool stopped = false;
  bool any_left = true;
  bool any_right = true;
  while (!states_.empty()) {
    if (limit_hit()) {
      stopped = true;
      break;
    }
    // lists that keep growing: add the cardinality bound; refresh k_min as z grows
    const std::int64_t card_after = options_.cardinality_bound_states;
    if (!card_active_ && card_after >= 0 && nodes_ >= card_after) {
      activate_cardinality_bound();
    } else if (card_active_) {
      if (card_m_ < 0 && zp() > card_z_ && nodes_ - card_nodes_ >= std::max<std::int64_t>(card_after / 4, 1000)) {
        update_cardinality_limit();
      }
      // a scan costs O(n): at most one per n states
      if (nodes_ - outside_nodes_ >= static_cast<std::int64_t>(items_.size())) scan_outside();
    }
    // one item on each side: add the next right item, remove the next left one
    any_right = next_right_available();
    if (any_right) {
      const Item t = right_[next_r_++];
      add_item(t, +1);
      next_right_available();
      next_left_available();
      std::erase_if(states_, [&](const State& s) { return !keep(s); });
    }
    any_left = next_left_available();
    if (any_left && !states_.empty()) {
      const Item l = left_[next_l_++];
      add_item(l, -1);
      next_right_available();
      next_left_available();
      std::erase_if(states_, [&](const State& s) { return !keep(s); });
    }
    if (!any_left && !any_right) {
      std::erase_if(states_, [&](const State& s) { return !keep(s); });
    }
    if (arena_.size() > gc_threshold_) collect_garbage();
  }

  KnapsackResult out;
  // (under a cutoff no solution found above it: none exists, the bound is the cutoff)
  out.status = stopped || z_ < floor_ ? SolveStatus::Feasible : SolveStatus::Optimal;
  out.value = z_ + r_.forced_profit;
  std::int64_t bound = zp();
  if (stopped) {
    for (const State& s : states_) bound = std::max(bound, state_bound(s));
  }
  out.upper_bound = bound + r_.forced_profit;
  // the solution: break solution, then the greedy fill or the incumbent's flips
  std::vector<bool> x = in_break_;
  for (int idx : r_.forced) x[static_cast<std::size_t>(idx)] = true;
  if (best_hist_ == -2) {
    for (int idx : greedy_) x[static_cast<std::size_t>(idx)] = !x[static_cast<std::size_t>(idx)];
  } else {
    for (std::int32_t h = best_hist_; h >= 0; h = arena_[static_cast<std::size_t>(h)].parent) {
      const auto idx = static_cast<std::size_t>(arena_[static_cast<std::size_t>(h)].item);
      x[idx] = !x[idx];
    }
  }
  for (std::size_t q = 0; q < x.size(); ++q) {
    if (x[q]) out.selected.push_back(static_cast<int>(q));
  }
  out.nodes = nodes_;
  return out;
}

}  // namespace

KnapsackResult solve_knapsack_bb(const KnapsackInstance& instance, const KnapsackOptions& options) {
  const auto start = Clock::now();
  options.validate();
  validate(instance);
  Reduced r = reduce_instance(instance);
  if (r.weight_sum <= r.capacity) {
    KnapsackResult out = trivial_result(r, true);
    out.seconds = seconds_since(start);
    return out;
  }
  CoreSolver solver(r, instance, options, start);
  KnapsackResult out = solver.run();
  out.seconds = seconds_since(start);
  return out;
}

KnapsackResult solve_knapsack(const KnapsackInstance& instance, const KnapsackOptions& options) {
  return solve_knapsack_bb(instance, options);
}

double dantzig_bound(const KnapsackInstance& instance) {
  validate(instance);
  Reduced r = reduce_instance(instance);
  if (r.weight_sum <= r.capacity) return static_cast<double>(r.forced_profit + r.profit_sum);
  const KnapsackOptions options;
  CoreSolver solver(r, instance, options, Clock::now());
  return static_cast<double>(r.forced_profit) + solver.lp_value();
}

}  // namespace dta::solvers
