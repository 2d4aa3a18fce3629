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
bool many_subsets(const Core& core, int j, std::int64_t limit) {
  const std::int64_t cap = core.capacity[sz(j)];
  if (cap > 1'000'000) return true;
  std::vector<std::int64_t> count(static_cast<std::size_t>(cap) + 1, 0);
  count[0] = 1;
  for (int i = 0; i < core.n; ++i) {
    if (!core.allowed(i, j)) continue;
    const std::int64_t w = core.weight[sz(i)];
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
bool use_bin_completion(const Core& core, const MkpOptions& o) {
  if (o.search == MkpSearch::Items || o.search == MkpSearch::Knapsacks) return false;
  const bool fits = core.n <= 64 && core.m <= 64 && core.m >= 2;
  if (o.search == MkpSearch::BinCompletion || !fits) return fits;
  // at most 8 items per knapsack on average: the reduced-cost test keeps the subsets few
  if (core.n <= 8 * core.m) return true;
  int largest = 0;
  for (int j = 1; j < core.m; ++j) {
    if (core.capacity[sz(j)] > core.capacity[sz(largest)]) largest = j;
  }
  for (int j = 0; j < core.m; ++j) {
    if (j != largest && many_subsets(core, j, 5'000'000)) return false;
  }
  return true;
}

}  // namespace

bool Search::limit_hit() {
  if (options_.node_limit > 0 && nodes >= options_.node_limit) return true;
  if (options_.time_limit_seconds > 0 && seconds_since(start_) > options_.time_limit_seconds) {
    return true;
  }
  return false;
}

std::int64_t Search::evaluate(int k) {
  lagrangian_.valid = false;
  surrogate_.current.valid = false;
  // the undecided items that still fit some allowed residual
  node_.open_items.clear();
  for (int i = k; i < core_.n; ++i) {
    if (path_.decided[sz(i)]) continue;
    for (int j = 0; j < core_.m; ++j) {
      if (may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)]) {
        node_.open_items.push_back(i);
        break;
      }
    }
  }
  node_.first_open_item = node_.open_items.empty() ? core_.n : node_.open_items[0];
  if (node_.open_items.empty()) {
    consider(path_.bin_of_item, path_.value);
    return path_.value;
  }
  // below the root of the knapsack search, after a converged column generation, the
  // lagrangian at the parent's multipliers goes first: it reuses most of the parent's knapsack
  // solutions and is the strongest bound there (on inverse strongly correlated items it
  // closes most nodes the surrogate leaves open), so the surrogate and its split run only
  // where it fails
  std::int64_t lr_first = kInf;
  if (knapsack_search_ && lagrangian_.enabled && columns_.converged &&
      lagrangian_.parent_multipliers != nullptr && !lagrangian_.parent_multipliers->empty() &&
      static_cast<int>(node_.open_items.size()) <= options_.lagrangian_max_items) {
    lagrangian_.multipliers = *lagrangian_.parent_multipliers;
    lr_first = path_.value + lagrangian(options_.lagrangian_node_iterations_dw,
                                        incumbent.value - path_.value, kInf);
    if (lr_first <= incumbent.value) return lr_first;
  }
  // residuals reduced to the largest reachable sum of the weights allowed there
  std::int64_t cap_sum = 0;
  node_.reachable_fill.assign(sz(core_.m), 0);
  for (int j = 0; j < core_.m; ++j) {
    if (path_.residual[sz(j)] == 0) continue;
    // (count and sum first; the weights are listed only when the subset sum is affordable)
    std::int64_t s = 0, count = 0;
    for (int i : node_.open_items) {
      if (may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)]) {
        ++count;
        s += core_.weight[sz(i)];
      }
    }
    std::int64_t r = std::min(s, path_.residual[sz(j)]);
    if (s > path_.residual[sz(j)] && count * (path_.residual[sz(j)] / 64 + 1) <= (1LL << 16)) {
      weight_list_.clear();
      for (int i : node_.open_items) {
        if (may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)])
          weight_list_.push_back(core_.weight[sz(i)]);
      }
      r = max_subset_sum(weight_list_, path_.residual[sz(j)], subset_sum_bits_);
    }
    node_.reachable_fill[sz(j)] = r;
    cap_sum += r;
  }
  // Dantzig bound on the surrogate knapsack (node_.open_items is in efficiency order)
  std::int64_t wsum = 0, psum = 0;
  std::int64_t dantzig = -1;
  break_.item = -1;
  for (int i : node_.open_items) {
    if (wsum + core_.weight[sz(i)] > cap_sum) {
      const i128 frac =
          static_cast<i128>(cap_sum - wsum) * core_.profit[sz(i)] / core_.weight[sz(i)];
      dantzig = psum + static_cast<std::int64_t>(frac);
      break_.item = i;
      break_.profit_before = psum;
      break_.weight_before = wsum;
      break_.capacity = cap_sum;
      break;
    }
    wsum += core_.weight[sz(i)];
    psum += core_.profit[sz(i)];
  }
  std::vector<int> sel;
  std::int64_t bound = 0;
  if (dantzig < 0) {
    // everything left fits the surrogate: it takes all of it
    sel = node_.open_items;
    bound = path_.value + psum;
  } else {
    if (std::min(lr_first, path_.value + dantzig) <= incumbent.value)
      return std::min(lr_first, path_.value + dantzig);
    // (the same items and capacity as the parent's surrogate: node_.open_items only shrinks down
    // the tree, so the same size is the same set; typically the child that left an item out)
    if (surrogate_.parent != nullptr && surrogate_.parent->valid &&
        surrogate_.parent->items == node_.open_items.size() &&
        surrogate_.parent->capacity == cap_sum) {
      surrogate_.current = *surrogate_.parent;
    } else {
      KnapsackInstance kp;
      kp.capacity = cap_sum;
      kp.profits.reserve(node_.open_items.size());
      kp.weights.reserve(node_.open_items.size());
      for (int i : node_.open_items) {
        kp.profits.push_back(core_.profit[sz(i)]);
        kp.weights.push_back(core_.weight[sz(i)]);
      }
      KnapsackOptions ko;
      if (options_.time_limit_seconds > 0) {
        ko.time_limit_seconds = std::max(1e-3, options_.time_limit_seconds - seconds_since(start_));
      }
      // (only a surrogate worth more than the incumbent keeps the node open: the core search
      // drops the rest)
      ko.cutoff = incumbent.value - path_.value;
      const KnapsackResult kr = solve_knapsack(kp, ko);
      surrogate_.current.valid = true;
      surrogate_.current.items = node_.open_items.size();
      surrogate_.current.capacity = cap_sum;
      surrogate_.current.bound = std::min(kr.upper_bound, dantzig);
      surrogate_.current.selected.clear();
      for (int t : kr.selected) surrogate_.current.selected.push_back(node_.open_items[sz(t)]);
    }
    bound = path_.value + surrogate_.current.bound;
    sel = surrogate_.current.selected;
    if (std::min(lr_first, bound) <= incumbent.value) return std::min(lr_first, bound);
  }
  bound = std::min(bound, lr_first);
  // the split, in the knapsack search while it pays: after a split that neither placed the
  // whole surrogate nor improved the incumbent the next one waits twice as many nodes (up to
  // 64), after one that did the next node splits again (deep in the search of inverse
  // strongly correlated items it rarely places everything, and costs much of a node)
  if (options_.bound_and_bound && (!knapsack_search_ || nodes <= 1 || split_.backoff.due())) {
    const std::int64_t before = incumbent.value;
    // bound and bound: split the surrogate solution into the knapsacks
    const bool full = split(sel);
    std::vector<int> bin = path_.bin_of_item;
    std::int64_t v = path_.value;
    for (std::size_t t = 0; t < split_.items.size(); ++t) {
      if (split_.placement[t] >= 0) {
        bin[sz(split_.items[t])] = split_.placement[t];
        v += core_.profit[sz(split_.items[t])];
      }
    }
    if (!full && knapsack_search_) refill_knapsacks(bin, split_.residual, v);
    // (the root's heuristics once: not again when the root is evaluated after its fixing)
    const bool first_root = nodes <= 1 && !columns_.ran;
    if (!full && knapsack_search_ && first_root && v < bound)
      pair_refill(bin, split_.residual, v, 3);
    if (!full && knapsack_search_ && first_root) sequential_fill();
    if (!full) v += greedy_fill(core_, bin, split_.residual, node_.open_items);
    consider(bin, v);
    split_.backoff.paid(full || incumbent.value > before);
    if (bound <= incumbent.value) return bound;
  }
  // the Dantzig-Wolfe bound at the root of the knapsack search (its multipliers start the
  // lagrangian of every node below)
  // (once: the root is evaluated again on the pairs its reduced-cost fixing leaves, where the
  // surrogate, its split and the other bounds see the smaller problem)
  if (knapsack_search_ && nodes <= 1 && !columns_.ran && lagrangian_.enabled &&
      options_.dw_root_rounds > 0 &&
      static_cast<int>(node_.open_items.size()) <= options_.lagrangian_max_items) {
    columns_.ran = true;
    bound = std::min(bound, path_.value + dantzig_wolfe_bound());
    if (bound <= incumbent.value) return bound;
    if (!columns_.closed_pairs.empty()) return std::min(bound, evaluate(k));
  }
  // the fill-count bound (knapsack search only; dropped when 64 tries gained nothing, and like
  // the split waiting twice as many nodes after each try that did not close its node: below
  // the root, after the lagrangian, it rarely closes one)
  if (knapsack_search_ && options_.count_bound && count_bound_.useful &&
      (nodes <= 1 || count_bound_.backoff.due())) {
    count_bound_.candidates.resize(sz(core_.m));
    for (int j = 0; j < core_.m; ++j) {
      count_bound_.candidates[sz(j)].clear();
      if (path_.residual[sz(j)] == 0) continue;
      for (int i : node_.open_items) {
        if (may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)])
          count_bound_.candidates[sz(j)].push_back(i);
      }
    }
    // (the deficit refinement at the root only, where closing the gap ends the search, and not
    // after a converged column generation, whose bound it rarely improves at a fifth of the
    // root's cost)
    const std::int64_t cb = fill_count_bound(
        core_.weight, core_.profit, node_.open_items, count_bound_.candidates, path_.residual,
        node_.reachable_fill, cap_sum, incumbent.value - path_.value, 1 << 18,
        nodes <= 1 && !columns_.converged ? (1 << 27) : 0, count_bound_.scratch);
    {
      ++count_bound_.tries;
      if (path_.value + cb < bound) {
        ++count_bound_.gains;
        bound = path_.value + cb;
      }
      if (count_bound_.tries >= 64 && count_bound_.gains == 0) count_bound_.useful = false;
      count_bound_.backoff.paid(bound <= incumbent.value);
      if (bound <= incumbent.value) return bound;
    }
  }
  // the lagrangian bound, from the multipliers of the parent node (or the Dantzig ones)
  if (lr_first == kInf && lagrangian_.enabled &&
      static_cast<int>(node_.open_items.size()) <= options_.lagrangian_max_items) {
    const bool root =
        lagrangian_.parent_multipliers == nullptr || lagrangian_.parent_multipliers->empty();
    if (root && !columns_.multipliers.empty()) {
      lagrangian_.multipliers = columns_.multipliers;
    } else if (root) {
      // lambda_i = p_i - e w_i above the critical efficiency e = p_b / w_b of the break item
      lagrangian_.multipliers.assign(sz(core_.n), 0);
      std::int64_t ws = 0;
      int brk = -1;
      for (int i : node_.open_items) {
        if (ws + core_.weight[sz(i)] > cap_sum) {
          brk = i;
          break;
        }
        ws += core_.weight[sz(i)];
      }
      if (brk >= 0) {
        for (int i : node_.open_items) {
          if (i == brk) break;
          const i128 l = static_cast<i128>(lagrangian_.scale) * core_.profit[sz(i)] -
                         static_cast<i128>(lagrangian_.scale) * core_.profit[sz(brk)] *
                             core_.weight[sz(i)] / core_.weight[sz(brk)];
          lagrangian_.multipliers[sz(i)] = std::max<std::int64_t>(0, static_cast<std::int64_t>(l));
        }
      }
    } else {
      lagrangian_.multipliers = *lagrangian_.parent_multipliers;
    }
    // (after a converged column generation its multipliers are already the best ones)
    int iterations = options_.lagrangian_root_iterations;
    if (!(root && nodes <= 1)) {
      iterations = columns_.converged ? options_.lagrangian_node_iterations_dw
                                      : options_.lagrangian_node_iterations;
    } else if (columns_.converged) {
      iterations = 1;
    }
    const std::int64_t lr = lagrangian(iterations, incumbent.value - path_.value,
                                       root && nodes <= 1 ? kInf : bound - path_.value);
    bound = std::min(bound, path_.value + lr);
  }
  return bound;
}

void Search::run() {
  const int n = core_.n;
  const int m = core_.m;
  path_.residual = core_.capacity;
  path_.bin_of_item.assign(sz(n), -1);
  path_.value = 0;
  lagrangian_.times_chosen.assign(sz(n), 0);
  path_.decided.assign(sz(n), 0);
  path_.first_position.assign(sz(n), 0);
  knapsacks_.by_capacity.resize(sz(m));
  std::iota(knapsacks_.by_capacity.begin(), knapsacks_.by_capacity.end(), 0);
  std::stable_sort(knapsacks_.by_capacity.begin(), knapsacks_.by_capacity.end(),
                   [&](int a, int b) { return core_.capacity[sz(a)] < core_.capacity[sz(b)]; });
  knapsacks_.position.assign(sz(m), 0);
  for (int t = 0; t < m; ++t) knapsacks_.position[sz(knapsacks_.by_capacity[sz(t)])] = t;
  {
    // scaled profits must stay far from overflow
    std::int64_t ps = 0;
    for (std::int64_t p : core_.profit) ps += p;
    lagrangian_.enabled =
        (options_.lagrangian_root_iterations > 0 || options_.lagrangian_node_iterations > 0) &&
        m > 1 && ps < (std::int64_t{1} << 56);
  }
  // incumbent from the greedy with local improvement
  incumbent.bin_of_item = heuristic_core(core_);
  incumbent.value = core_value(core_, incumbent.bin_of_item);

  std::vector<int> tried;
  // open the node whose undecided items are k..; returns without pushing a frame if pruned
  auto open = [&](int k, std::int64_t parent_bound) {
    lagrangian_.parent_multipliers =
        item_stack_.empty() ? nullptr : &item_stack_.back().multipliers;
    std::int64_t b = std::min(parent_bound, evaluate(k));
    if (b <= incumbent.value || node_.first_open_item >= n) return;
    const int i = node_.first_open_item;
    ItemFrame f;
    f.item = i;
    f.first_child = item_children_.size();
    f.bound = b;
    if (lagrangian_.enabled && !lagrangian_.multipliers.empty())
      f.multipliers = lagrangian_.multipliers;
    lagrangian_.multipliers.clear();
    // knapsacks in order of increasing residual (best fit first)
    knapsacks_by_residual_.resize(sz(m));
    std::iota(knapsacks_by_residual_.begin(), knapsacks_by_residual_.end(), 0);
    std::sort(knapsacks_by_residual_.begin(), knapsacks_by_residual_.end(), [&](int a, int bb) {
      return path_.residual[sz(a)] != path_.residual[sz(bb)]
                 ? path_.residual[sz(a)] < path_.residual[sz(bb)]
                 : a < bb;
    });
    tried.clear();
    for (int j : knapsacks_by_residual_) {
      if (!core_.allowed(i, j) || core_.weight[sz(i)] > path_.residual[sz(j)]) continue;
      bool skip = false;
      if (options_.symmetry) {
        for (int j2 : tried) {
          if (core_.knapsack_class[sz(j2)] == core_.knapsack_class[sz(j)] &&
              path_.residual[sz(j2)] == path_.residual[sz(j)]) {
            skip = true;
            break;
          }
        }
      }
      if (!skip && options_.dominance) {
        const std::size_t from = path_.left_out.size() > 128 ? path_.left_out.size() - 128 : 0;
        for (std::size_t e = from; e < path_.left_out.size() && !skip; ++e) {
          const int x = path_.left_out[e];
          skip = core_.allowed(x, j) && core_.weight[sz(x)] <= core_.weight[sz(i)] &&
                 core_.profit[sz(x)] >= core_.profit[sz(i)];
        }
      }
      tried.push_back(j);  // a skipped twin still stands for its class
      if (!skip) item_children_.push_back(j);
    }
    item_children_.push_back(-1);
    f.child_count = static_cast<int>(item_children_.size() - f.first_child);
    item_stack_.push_back(f);
  };

  nodes = 1;
  if (use_bin_completion(core_, options_)) {
    run_bin_completion();
    return;
  }
  if (options_.search != MkpSearch::Items) {
    knapsack_search_ = true;
    run_knapsacks();
    return;
  }
  open(0, kInf);
  std::int64_t root_bound = item_stack_.empty() ? incumbent.value : item_stack_.front().bound;
  while (!item_stack_.empty()) {
    ItemFrame& f = item_stack_.back();
    // undo the child applied last
    if (f.applied >= 0) {
      path_.residual[sz(f.applied)] += core_.weight[sz(f.item)];
      path_.value -= core_.profit[sz(f.item)];
      path_.bin_of_item[sz(f.item)] = -1;
    } else if (f.applied == -1) {
      path_.left_out.pop_back();
    }
    f.applied = -2;
    if (f.next_child == f.child_count || f.bound <= incumbent.value) {
      item_children_.resize(f.first_child);
      item_stack_.pop_back();
      continue;
    }
    if (limit_hit()) {
      complete = false;
      break;
    }
    const int child = item_children_[f.first_child + sz(f.next_child)];
    ++f.next_child;
    f.applied = child;
    const int item = f.item;
    const std::int64_t bound = f.bound;
    if (child >= 0) {
      path_.residual[sz(child)] -= core_.weight[sz(item)];
      path_.value += core_.profit[sz(item)];
      path_.bin_of_item[sz(item)] = child;
    } else {
      path_.left_out.push_back(item);
    }
    ++nodes;
    open(item + 1, bound);  // may reallocate item_stack_: f is not used after this
  }
  upper_bound = incumbent.value;
  if (!complete) {
    for (const ItemFrame& f : item_stack_) upper_bound = std::max(upper_bound, f.bound);
    upper_bound = std::min(upper_bound, std::max(root_bound, incumbent.value));
  }
}

}  // namespace dta::solvers::mkp_internal
