// The search driver and the node evaluation of the multiple knapsack solver (see
// mkp_search.h). Every bound evaluate computes is a relaxation of the node's remaining problem
// (its items, its residual capacities, the pairs still open), so the smallest of them bounds
// every solution of the subtree and a node whose bound does not exceed the incumbent is
// closed. The item search branches on the items in efficiency order: item k into each
// knapsack it fits, or left out; knapsacks that are interchangeable (same class, same
// residual) are tried once, and path dominance skips a knapsack for item i when an item left
// out before it, allowed there, is no heavier and at least as profitable (swapping them maps
// every solution of that branch onto one of a branch already searched).
#include "solvers/mkp_search.h"

#include <algorithm>
#include <numeric>

#include "solvers/mkp_heuristics.h"

namespace dta::solvers::mkp_internal {

namespace {

// true if more than `limit` subsets of the items allowed in knapsack j fit it (a counting DP
// over capacity, saturated at the limit); capacities above 10^6 count as too many
bool many_subsets(const Core& c, int j, std::int64_t limit) {
  const std::int64_t cap = c.cap[sz(j)];
  if (cap > 1'000'000) return true;
  std::vector<std::int64_t> count(static_cast<std::size_t>(cap) + 1, 0);
  count[0] = 1;
  for (int i = 0; i < c.n; ++i) {
    if (!c.allowed(i, j)) continue;
    const std::int64_t w = c.w[sz(i)];
    for (std::int64_t x = cap; x >= w; --x) {
      count[static_cast<std::size_t>(x)] = std::min(
          limit, count[static_cast<std::size_t>(x)] + count[static_cast<std::size_t>(x - w)]);
    }
  }
  std::int64_t total = 0;
  for (std::int64_t v : count) {
    total = std::min(limit, total + v);
    if (total >= limit) return true;
  }
  return false;
}

// bin completion for few items per knapsack (bit masks: at most 64 items and knapsacks; at
// most 8 items per knapsack on average, or else every knapsack but the largest with at most 5
// million fitting subsets), item branching otherwise
bool use_bin_completion(const Core& c, const MkpOptions& o) {
  if (o.search == MkpSearch::Items || o.search == MkpSearch::Knapsacks) return false;
  const bool fits = c.n <= 64 && c.m <= 64 && c.m >= 2;
  if (o.search == MkpSearch::BinCompletion || !fits) return fits;
  // at most 8 items per knapsack on average: the reduced-cost test keeps the subsets few
  if (c.n <= 8 * c.m) return true;
  int largest = 0;
  for (int j = 1; j < c.m; ++j) {
    if (c.cap[sz(j)] > c.cap[sz(largest)]) largest = j;
  }
  for (int j = 0; j < c.m; ++j) {
    if (j != largest && many_subsets(c, j, 5'000'000)) return false;
  }
  return true;
}

}  // namespace

void Search::consider(const std::vector<int>& bin, std::int64_t value) {
  if (value > best_value) {
    best_value = value;
    best_bin = bin;
  }
}

bool Search::limit_hit() {
  if (opt_.node_limit > 0 && nodes >= opt_.node_limit) return true;
  if (opt_.time_limit_seconds > 0 && seconds_since(start_) > opt_.time_limit_seconds) {
    return true;
  }
  return false;
}

std::int64_t Search::evaluate(int k) {
  lr_valid_ = false;
  sur_out_.valid = false;
  // the undecided items that still fit some allowed residual
  rem_.clear();
  for (int i = k; i < c_.n; ++i) {
    if (used_[sz(i)]) continue;
    for (int j = 0; j < c_.m; ++j) {
      if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
        rem_.push_back(i);
        break;
      }
    }
  }
  first_item_ = rem_.empty() ? c_.n : rem_[0];
  if (rem_.empty()) {
    consider(bin_, value_);
    return value_;
  }
  // below the root of the knapsack search, after a converged column generation, the
  // lagrangian at the parent's multipliers goes first: it reuses most of the parent's knapsack
  // solutions and is the strongest bound there (on iscor m = 10, n = 100 it closed most nodes
  // the surrogate left open), so the surrogate and its split run only where it fails
  std::int64_t lr_first = kInf;
  if (knapsacks_mode_ && lr_enabled_ && dw_converged_ && parent_lam_ != nullptr && !parent_lam_->empty() &&
      static_cast<int>(rem_.size()) <= opt_.lagrangian_max_items) {
    lam_ = *parent_lam_;
    lr_first = value_ + lagrangian(opt_.lagrangian_node_iterations_dw, best_value - value_, kInf);
    if (lr_first <= best_value) return lr_first;
  }
  // residuals reduced to the largest reachable sum of the weights allowed there
  std::int64_t cap_sum = 0;
  red_.assign(sz(c_.m), 0);
  for (int j = 0; j < c_.m; ++j) {
    if (res_[sz(j)] == 0) continue;
    // (count and sum first; the weights are listed only when the subset sum is affordable)
    std::int64_t s = 0, count = 0;
    for (int i : rem_) {
      if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
        ++count;
        s += c_.w[sz(i)];
      }
    }
    std::int64_t r = std::min(s, res_[sz(j)]);
    if (s > res_[sz(j)] && count * (res_[sz(j)] / 64 + 1) <= (1LL << 16)) {
      wlist_.clear();
      for (int i : rem_) {
        if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) wlist_.push_back(c_.w[sz(i)]);
      }
      r = max_subset_sum(wlist_, res_[sz(j)], bits_);
    }
    red_[sz(j)] = r;
    cap_sum += r;
  }
  // Dantzig bound on the surrogate knapsack (rem_ is in efficiency order)
  std::int64_t wsum = 0, psum = 0;
  std::int64_t dantzig = -1;
  brk_ = -1;
  for (int i : rem_) {
    if (wsum + c_.w[sz(i)] > cap_sum) {
      const i128 frac = static_cast<i128>(cap_sum - wsum) * c_.p[sz(i)] / c_.w[sz(i)];
      dantzig = psum + static_cast<std::int64_t>(frac);
      brk_ = i;
      brk_psum_ = psum;
      brk_wsum_ = wsum;
      brk_cap_ = cap_sum;
      break;
    }
    wsum += c_.w[sz(i)];
    psum += c_.p[sz(i)];
  }
  std::vector<int> sel;
  std::int64_t bound = 0;
  if (dantzig < 0) {
    // everything left fits the surrogate: it takes all of it
    sel = rem_;
    bound = value_ + psum;
  } else {
    if (std::min(lr_first, value_ + dantzig) <= best_value) return std::min(lr_first, value_ + dantzig);
    // (the same items and capacity as the parent's surrogate: rem_ only shrinks down the tree,
    // so the same size is the same set; typically the child that left an item out)
    if (parent_sur_ != nullptr && parent_sur_->valid && parent_sur_->items == rem_.size() &&
        parent_sur_->capacity == cap_sum) {
      sur_out_ = *parent_sur_;
    } else {
      KnapsackInstance kp;
      kp.capacity = cap_sum;
      kp.profits.reserve(rem_.size());
      kp.weights.reserve(rem_.size());
      for (int i : rem_) {
        kp.profits.push_back(c_.p[sz(i)]);
        kp.weights.push_back(c_.w[sz(i)]);
      }
      KnapsackOptions ko;
      if (opt_.time_limit_seconds > 0) {
        ko.time_limit_seconds = std::max(1e-3, opt_.time_limit_seconds - seconds_since(start_));
      }
      // (only a surrogate worth more than the incumbent keeps the node open: the core search
      // drops the rest; 4x faster on iscor m = 10, n = 100 dissimilar seed 5)
      ko.cutoff = best_value - value_;
      const KnapsackResult kr = solve_knapsack(kp, ko);
      sur_out_.valid = true;
      sur_out_.items = rem_.size();
      sur_out_.capacity = cap_sum;
      sur_out_.bound = std::min(kr.upper_bound, dantzig);
      sur_out_.selected.clear();
      for (int t : kr.selected) sur_out_.selected.push_back(rem_[sz(t)]);
    }
    bound = value_ + sur_out_.bound;
    sel = sur_out_.selected;
    if (std::min(lr_first, bound) <= best_value) return std::min(lr_first, bound);
  }
  bound = std::min(bound, lr_first);
  // the split, in the knapsack search while it pays: after a split that neither placed the
  // whole surrogate nor improved the incumbent the next one waits twice as many nodes (up to
  // 64), after one that did the next node splits again (on iscor m = 10, n = 100 dissimilar
  // seed 5 it ran at 125,000 nodes and never succeeded, at 40 % of the time)
  if (opt_.bound_and_bound && (!knapsacks_mode_ || nodes <= 1 || split_backoff_.due())) {
    const std::int64_t before = best_value;
    // bound and bound: split the surrogate solution into the knapsacks
    const bool full = split(sel);
    std::vector<int> bin = bin_;
    std::int64_t v = value_;
    for (std::size_t t = 0; t < sorted_.size(); ++t) {
      if (place_[t] >= 0) {
        bin[sz(sorted_[t])] = place_[t];
        v += c_.p[sz(sorted_[t])];
      }
    }
    if (!full && knapsacks_mode_) refill_knapsacks(bin, pres_, v);
    // (the root's heuristics once: not again when the root is evaluated after its fixing)
    const bool first_root = nodes <= 1 && !dw_ran_;
    if (!full && knapsacks_mode_ && first_root && v < bound) pair_refill(bin, pres_, v, 3);
    if (!full && knapsacks_mode_ && first_root) sequential_fill();
    if (!full) v += greedy_fill(c_, bin, pres_, rem_);
    consider(bin, v);
    split_backoff_.paid(full || best_value > before);
    if (bound <= best_value) return bound;
  }
  // the Dantzig-Wolfe bound at the root of the knapsack search (its multipliers start the
  // lagrangian of every node below)
  // (once: the root is evaluated again on the pairs its reduced-cost fixing leaves, where the
  // surrogate, its split and the other bounds see the smaller problem)
  if (knapsacks_mode_ && nodes <= 1 && !dw_ran_ && lr_enabled_ && opt_.dw_root_rounds > 0 &&
      static_cast<int>(rem_.size()) <= opt_.lagrangian_max_items) {
    dw_ran_ = true;
    bound = std::min(bound, value_ + dantzig_wolfe());
    if (bound <= best_value) return bound;
    if (!fixed_out_.empty()) return std::min(bound, evaluate(k));
  }
  // the fill-count bound (knapsack search only; dropped when 64 tries gained nothing, and like
  // the split waiting twice as many nodes after each try that did not close its node: on
  // iscor m = 10, n = 100 dissimilar seed 5, after the lagrangian, it closed 31 of 60,000)
  if (knapsacks_mode_ && opt_.count_bound && cb_useful_ && (nodes <= 1 || cb_backoff_.due())) {
    cb_cand_.resize(sz(c_.m));
    for (int j = 0; j < c_.m; ++j) {
      cb_cand_[sz(j)].clear();
      if (res_[sz(j)] == 0) continue;
      for (int i : rem_) {
        if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) cb_cand_[sz(j)].push_back(i);
      }
    }
    // (the deficit refinement at the root only, where closing the gap ends the search, and not
    // after a converged column generation: on iscor m = 10, n = 100, seeds 1-30, it closed one
    // more root there but cost 20 % of a typical root; without it the median time of the
    // dissimilar cell fell from 0.22 to 0.17 s, with the same instances proven)
    const std::int64_t cb =
        fill_count_bound(c_.w, c_.p, rem_, cb_cand_, res_, red_, cap_sum, best_value - value_,
                         1 << 18, nodes <= 1 && !dw_converged_ ? (1 << 27) : 0, cb_scratch_);
    {
      ++cb_tries_;
      if (value_ + cb < bound) {
        ++cb_gains_;
        bound = value_ + cb;
      }
      if (cb_tries_ >= 64 && cb_gains_ == 0) cb_useful_ = false;
      cb_backoff_.paid(bound <= best_value);
      if (bound <= best_value) return bound;
    }
  }
  // the lagrangian bound, from the multipliers of the parent node (or the Dantzig ones)
  if (lr_first == kInf && lr_enabled_ && static_cast<int>(rem_.size()) <= opt_.lagrangian_max_items) {
    const bool root = parent_lam_ == nullptr || parent_lam_->empty();
    if (root && !dw_lam_.empty()) {
      lam_ = dw_lam_;
    } else if (root) {
      // lambda_i = p_i - e w_i above the critical efficiency e = p_b / w_b of the break item
      lam_.assign(sz(c_.n), 0);
      std::int64_t ws = 0;
      int brk = -1;
      for (int i : rem_) {
        if (ws + c_.w[sz(i)] > cap_sum) {
          brk = i;
          break;
        }
        ws += c_.w[sz(i)];
      }
      if (brk >= 0) {
        for (int i : rem_) {
          if (i == brk) break;
          const i128 l = static_cast<i128>(lr_scale_) * c_.p[sz(i)] -
                         static_cast<i128>(lr_scale_) * c_.p[sz(brk)] * c_.w[sz(i)] / c_.w[sz(brk)];
          lam_[sz(i)] = std::max<std::int64_t>(0, static_cast<std::int64_t>(l));
        }
      }
    } else {
      lam_ = *parent_lam_;
    }
    // (after a converged column generation its multipliers are already the best ones)
    int iterations = opt_.lagrangian_root_iterations;
    if (!(root && nodes <= 1)) {
      iterations = dw_converged_ ? opt_.lagrangian_node_iterations_dw
                                 : opt_.lagrangian_node_iterations;
    } else if (dw_converged_) {
      iterations = 1;
    }
    const std::int64_t lr =
        lagrangian(iterations, best_value - value_, root && nodes <= 1 ? kInf : bound - value_);
    bound = std::min(bound, value_ + lr);
  }
  return bound;
}

void Search::run() {
  const int n = c_.n;
  const int m = c_.m;
  res_ = c_.cap;
  bin_.assign(sz(n), -1);
  value_ = 0;
  count_.assign(sz(n), 0);
  lr_pick_.assign(sz(n), -1);
  used_.assign(sz(n), 0);
  from_.assign(sz(n), 0);
  kord_.resize(sz(m));
  std::iota(kord_.begin(), kord_.end(), 0);
  std::stable_sort(kord_.begin(), kord_.end(),
                   [&](int a, int b) { return c_.cap[sz(a)] < c_.cap[sz(b)]; });
  kpos_.assign(sz(m), 0);
  for (int t = 0; t < m; ++t) kpos_[sz(kord_[sz(t)])] = t;
  {
    // scaled profits must stay far from overflow
    std::int64_t ps = 0;
    for (std::int64_t p : c_.p) ps += p;
    lr_enabled_ = (opt_.lagrangian_root_iterations > 0 || opt_.lagrangian_node_iterations > 0) &&
                  m > 1 && ps < (std::int64_t{1} << 56);
  }
  // incumbent from the greedy with local improvement
  best_bin = heuristic_core(c_);
  best_value = core_value(c_, best_bin);

  std::vector<int> tried;
  // open the node whose undecided items are k..; returns false if it was pruned
  auto open = [&](int k, std::int64_t parent_bound) {
    parent_lam_ = stack_.empty() ? nullptr : &stack_.back().lam;
    std::int64_t b = std::min(parent_bound, evaluate(k));
    if (b <= best_value || first_item_ >= n) return;
    const int i = first_item_;
    Frame f;
    f.item = i;
    f.first = children_.size();
    f.bound = b;
    if (lr_enabled_ && !lam_.empty()) f.lam = lam_;
    lam_.clear();
    // knapsacks in order of increasing residual (best fit first)
    order_.resize(sz(m));
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), [&](int a, int bb) {
      return res_[sz(a)] != res_[sz(bb)] ? res_[sz(a)] < res_[sz(bb)] : a < bb;
    });
    tried.clear();
    for (int j : order_) {
      if (!c_.allowed(i, j) || c_.w[sz(i)] > res_[sz(j)]) continue;
      bool skip = false;
      if (opt_.symmetry) {
        for (int j2 : tried) {
          if (c_.bin_class[sz(j2)] == c_.bin_class[sz(j)] && res_[sz(j2)] == res_[sz(j)]) {
            skip = true;
            break;
          }
        }
      }
      if (!skip && opt_.dominance) {
        const std::size_t from = excluded_.size() > 128 ? excluded_.size() - 128 : 0;
        for (std::size_t e = from; e < excluded_.size() && !skip; ++e) {
          const int x = excluded_[e];
          skip = c_.allowed(x, j) && c_.w[sz(x)] <= c_.w[sz(i)] && c_.p[sz(x)] >= c_.p[sz(i)];
        }
      }
      tried.push_back(j);  // a skipped twin still stands for its class
      if (!skip) children_.push_back(j);
    }
    children_.push_back(-1);
    f.count = static_cast<int>(children_.size() - f.first);
    stack_.push_back(f);
  };

  nodes = 1;
  if (use_bin_completion(c_, opt_)) {
    run_bin_completion(kInf);
    return;
  }
  if (opt_.search != MkpSearch::Items) {
    knapsacks_mode_ = true;
    run_knapsacks();
    return;
  }
  open(0, kInf);
  std::int64_t root_bound = stack_.empty() ? best_value : stack_.front().bound;
  while (!stack_.empty()) {
    Frame& f = stack_.back();
    // undo the child applied last
    if (f.applied >= 0) {
      res_[sz(f.applied)] += c_.w[sz(f.item)];
      value_ -= c_.p[sz(f.item)];
      bin_[sz(f.item)] = -1;
    } else if (f.applied == -1) {
      excluded_.pop_back();
    }
    f.applied = -2;
    if (f.next == f.count || f.bound <= best_value) {
      children_.resize(f.first);
      stack_.pop_back();
      continue;
    }
    if (limit_hit()) {
      complete = false;
      break;
    }
    const int child = children_[f.first + sz(f.next)];
    ++f.next;
    f.applied = child;
    const int item = f.item;
    const std::int64_t bound = f.bound;
    if (child >= 0) {
      res_[sz(child)] -= c_.w[sz(item)];
      value_ += c_.p[sz(item)];
      bin_[sz(item)] = child;
    } else {
      excluded_.push_back(item);
    }
    ++nodes;
    open(item + 1, bound);  // may reallocate stack_: f is not used after this
  }
  upper_bound = best_value;
  if (!complete) {
    for (const Frame& f : stack_) upper_bound = std::max(upper_bound, f.bound);
    upper_bound = std::min(upper_bound, std::max(root_bound, best_value));
  }
}

}  // namespace dta::solvers::mkp_internal
