// Internal to the multiple knapsack solver (solvers/mkp_*.cc); not part of the public API of
// solvers/mkp.h.
//
// The exact search of solve_mkp (see solvers/mkp.h for the method): one depth-first branch and
// bound over the core items, in one of three modes, sharing the node evaluation:
// - evaluate (mkp_search.cc): the bounds of a node in order of cost (lagrangian at the
//   parent's multipliers, Dantzig, surrogate, its split, Dantzig-Wolfe at the root, fill-count
//   bound, lagrangian), each stopping as soon as the node cannot beat the incumbent;
// - run (mkp_search.cc): chooses the mode, and branches on items itself;
// - run_knapsacks (mkp_knapsack_search.cc): knapsack by knapsack;
// - run_bin_completion (mkp_bin_completion.cc): one knapsack's undominated filling at a time;
// - lagrangian, dantzig_wolfe_bound (mkp_lagrangian.cc): the relaxation of "each item at most
//   once";
// - split, refill_knapsacks, pair_refill, sequential_fill (mkp_heuristics.cc): incumbents.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "solvers/knapsack.h"
#include "solvers/mkp.h"
#include "solvers/mkp_bounds.h"
#include "solvers/mkp_core.h"
#include "solvers/mkp_fill.h"

namespace dta::solvers::mkp_internal {

// the best solution found so far
struct Incumbent {
  std::int64_t value = 0;
  std::vector<int> bin_of_item;  // per core item its knapsack, -1 if left out
};

// the partial solution of the node being worked on, changed in place down the path and back
struct PathState {
  std::vector<std::int64_t> residual;  // per knapsack its residual capacity
  std::vector<int> bin_of_item;        // per core item its knapsack, -1 if not placed
  std::int64_t value = 0;              // profit of bin_of_item
  // per core item: decided on the path (placed by bin completion or the knapsack search, or
  // removed from the subtree by the bound test)
  std::vector<std::uint8_t> decided;
  std::vector<int> left_out;  // item search: the items left out by branching on the path
  // knapsack search: per item the first position (in KnapsackOrder) it may still enter, 0
  // unless branching kept it out of the knapsacks before
  std::vector<int> first_position;
  std::vector<int> reduced_trail;  // items removed by reduce_items, undone per node
};

// what evaluate found about the undecided items of the node
struct NodeItems {
  std::vector<int> open_items;  // undecided items that fit some allowed residual (ascending)
  int first_open_item = 0;      // the first of them (n if none)
  // per knapsack the largest fill its candidates reach (a subset sum when cheap enough)
  std::vector<std::int64_t> reachable_fill;
};

// knapsack search: knapsacks by increasing capacity, and the position of each in that order
struct KnapsackOrder {
  std::vector<int> by_capacity;
  std::vector<int> position;
};

// the break item of the last evaluate's surrogate knapsack (Dantzig bound)
struct BreakItem {
  int item = -1;                   // -1: none, everything fitted
  std::int64_t profit_before = 0;  // profit of the items before it
  std::int64_t weight_before = 0;  // their weight
  std::int64_t capacity = 0;       // the surrogate capacity
};

// the surrogate knapsack of a node: its items (a count: see evaluate), capacity, bound
// (relative to the path's value) and solution
struct SurrogateKnapsack {
  bool valid = false;
  std::size_t items = 0;
  std::int64_t capacity = 0;
  std::int64_t bound = 0;
  std::vector<int> selected;
};

struct SurrogateReuse {
  const SurrogateKnapsack* parent = nullptr;  // the parent's (knapsack search only), or null
  SurrogateKnapsack current;                  // this node's, when valid
};

// the lagrangian knapsacks of a node evaluated with one iteration: a child evaluated at the
// same multipliers keeps knapsack j's solution when every item of it may still enter j and
// j's residual is unchanged but for the items of it put into j since (its candidates only
// shrink down the tree, so it stays optimal: see lagrangian)
struct LagrangianCache {
  std::vector<std::int64_t> residual;       // residuals at that node
  std::vector<std::vector<int>> selection;  // per knapsack its knapsack solution
  std::vector<std::int64_t> value;          // per knapsack its value (scaled)
};

// the lagrangian relaxation of "each item at most once" (profits scaled by `scale`)
struct LagrangianState {
  bool enabled = false;
  std::int64_t scale = 16;
  std::vector<std::int64_t> multipliers;         // of the node being evaluated (scaled)
  std::vector<std::int64_t> best_multipliers;    // scratch
  std::vector<int> times_chosen;                 // per core item: knapsacks choosing it
  std::vector<std::vector<int>> selection;       // per knapsack: the items its knapsack solve took
  bool valid = false;                            // the last evaluate ran the lagrangian
  std::int64_t bound_scaled = 0;                 // its best bound (scaled, relative to the path)
  std::vector<std::int64_t> knapsack_value;      // per knapsack: its knapsack value at that bound
  std::vector<std::int64_t> knapsack_value_now;  // the same at the current iteration
  const std::vector<std::int64_t>* parent_multipliers = nullptr;  // the parent's, or null
  const LagrangianCache* parent_cache = nullptr;  // the parent's (knapsack search), or null
  LagrangianCache cache;                          // this node's, when cached
  bool cached = false;
};

// the Dantzig-Wolfe bound of the root of the knapsack search (mkp_dw.h)
struct ColumnGenerationState {
  std::vector<std::int64_t> multipliers;  // of its last pass, scaled as the lagrangian's (or empty)
  bool converged = false;                 // it converged or attained the floor of its master value
  bool ran = false;                       // it has run
  // pairs (item, knapsack) of no solution better than the incumbent, by the reduced-cost
  // fixing (n x m; empty: none)
  std::vector<std::uint8_t> closed_pairs;
};

// a step of evaluate that runs while it pays: after each try that did not, the next one waits
// twice as many calls (up to 64); after one that did, the next call tries again
struct Backoff {
  std::int64_t wait = 0;   // calls since the last try
  std::int64_t every = 1;  // calls between tries
  bool due() {
    if (++wait < every) return false;
    wait = 0;
    return true;
  }
  void paid(bool yes) { every = yes ? 1 : std::min<std::int64_t>(2 * every, 64); }
};

// the fill-count bound at the nodes of the knapsack search
struct CountBoundState {
  std::vector<std::vector<int>> candidates;  // per knapsack the items that may enter it
  CountBoundScratch scratch;
  bool useful = true;  // false once 64 tries gained nothing
  std::int64_t tries = 0;
  std::int64_t gains = 0;
  Backoff backoff;
};

// the split of a surrogate solution into the knapsacks
struct SplitState {
  Backoff backoff;
  std::vector<int> items;              // the items to place, heaviest first
  std::vector<int> placement;          // per position of `items` its knapsack, -1 if left out
  std::vector<std::int64_t> residual;  // the residuals after the placement
  bool complete = false;               // the last split_by_subset_sums placed everything
  std::vector<int> saved_placement, saved_items;  // the subset sums' placement, while packing
  std::vector<std::int64_t> saved_residual;
  std::vector<std::pair<std::int64_t, int>> weight_keys;  // (weight, item) of the sort
  std::vector<int> position_of;                           // item -> its position in `items`
  std::vector<int> first_reach;                           // the subset-sum DP's table
  std::int64_t pack_budget = 0;                           // nodes left to the backtracking packing
};

// bin completion: one subset of the candidates of the knapsack being filled
struct Subset {
  std::uint64_t mask = 0;
  std::int64_t profit = 0;
  std::int64_t reduced = 0;  // sum of S p_i - lambda_i (when the lagrangian ran)
};

// bin completion: the enumeration of the undominated subsets of one knapsack
struct SubsetEnumeration {
  bool prune_by_reduced_profit = false;       // prune subsets by their reduced profit
  std::int64_t threshold = 0;                 // keep only subsets of reduced profit >= this
  std::vector<std::int64_t> reduced_profit;   // per candidate position: S p - lambda
  std::vector<std::int64_t> positive_suffix;  // sum of the positive ones from a position on
  std::vector<int> candidates;                // of the knapsack being filled, heaviest first
  std::int64_t capacity = 0;
  std::uint64_t later_knapsacks = 0;  // the knapsacks filled after it (bit j: knapsack j)
  std::vector<Subset> found;
};

struct StateHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::size_t>& k) const {
    return std::hash<std::uint64_t>()(k.first * 0x9e3779b97f4a7c15ULL + k.second);
  }
};

struct BinCompletionState {
  std::vector<int> order;                   // knapsacks in the order they are filled
  std::vector<std::uint64_t> allowed_mask;  // per item: knapsacks it may go into (and fits)
  std::vector<std::vector<std::int64_t>> multipliers_at_depth;
  std::vector<std::int64_t> bound_at_depth;  // bound of the node open at each depth
  std::uint64_t used_mask = 0;               // items placed on the path
  // (items used, depth) searched with the best value of the path then
  std::unordered_map<std::pair<std::uint64_t, std::size_t>, std::int64_t, StateHash> searched;
  bool aborted = false;
};

// the depth-first branch and bound over core items
class Search {
 public:
  Search(const Core& core, const MkpOptions& options, Clock::time_point start)
      : core_(core), options_(options), start_(start) {}

  void run();

  Incumbent incumbent;
  std::int64_t upper_bound = 0;
  bool complete = true;
  std::int64_t nodes = 0;

 private:
  // a node of the item search
  struct ItemFrame {
    int item = 0;                 // core item branched on
    std::size_t first_child = 0;  // its children in item_children_
    int child_count = 0;
    int next_child = 0;                     // next child to try
    int applied = -2;                       // child now applied: knapsack, -1 left out, -2 none
    std::int64_t bound = 0;                 // bound of this node
    std::vector<std::int64_t> multipliers;  // lagrangian multipliers reached here (may be empty)
  };

  // mkp_search.cc
  // bound of the node whose undecided items are k..n-1; may improve the incumbent; sets
  // node_.first_open_item to the first undecided item that still fits somewhere (n if none)
  std::int64_t evaluate(int k);
  void consider(const std::vector<int>& bin, std::int64_t value) {
    if (value > incumbent.value) {
      incumbent.value = value;
      incumbent.bin_of_item = bin;
    }
  }
  bool limit_hit();
  // i may enter knapsack j on this path: allowed there and not excluded by branching
  bool may_enter(int i, int j) const {
    return may_enter_unfixed(i, j) &&
           (columns_.closed_pairs.empty() || !columns_.closed_pairs[sz(i) * sz(core_.m) + sz(j)]);
  }
  // the same before the root's reduced-cost fixing
  bool may_enter_unfixed(int i, int j) const {
    return core_.allowed(i, j) && knapsacks_.position[sz(j)] >= path_.first_position[sz(i)];
  }

  // mkp_lagrangian.cc
  // lagrangian relaxation of "each item at most once" from lagrangian_.multipliers; stops
  // early when after 3 iterations the bound is still >= stop_at (no gain over the surrogate)
  std::int64_t lagrangian(int iterations, std::int64_t target, std::int64_t stop_at);
  // the Dantzig-Wolfe bound of the node by column generation (mkp_dw.h), relative to the
  // path's value; the packing of its columns may improve the incumbent; sets
  // columns_.multipliers (scaled as the lagrangian's)
  std::int64_t dantzig_wolfe_bound();

  // mkp_knapsack_search.cc
  // knapsack-by-knapsack search (Pisinger's mulknap): item i into the first open knapsack or
  // out of it (and out of its empty twins)
  void run_knapsacks();
  // the bound test of the node just evaluated: items that cannot be in a solution better than
  // the incumbent leave the subtree (marked decided, recorded on the reduced trail); needs a
  // break item
  void reduce_items(std::int64_t bound);
  // the first knapsack position (in knapsacks_) some open item may enter, m if none
  int first_open_position() const;

  // mkp_bin_completion.cc
  // bin completion: fill the knapsacks of bin_completion_.order one at a time with maximal,
  // undominated subsets of the items left (for at most 64 items and 64 knapsacks)
  void run_bin_completion();
  void complete_bins(std::size_t depth, std::int64_t bound);
  void enumerate_subsets(int j, std::uint64_t later);
  void subsets_dfs(std::size_t t, std::uint64_t mask, std::int64_t w, std::int64_t p,
                   std::int64_t rp, std::int64_t min_out);

  // mkp_heuristics.cc
  // try to place `sel` (core items) into the residual knapsacks; complete placement -> true;
  // the placement in split_.placement (per item of split_.items), the residuals in
  // split_.residual
  bool split(const std::vector<int>& sel);
  bool split_by_subset_sums(const std::vector<int>& sel);
  bool pack(std::size_t t, std::int64_t suffix);
  // second pass of the split: each knapsack the subset sums left short is refilled by a 0-1
  // knapsack over its own items and the items placed nowhere (bin, residuals r, value v)
  void refill_knapsacks(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v);
  // pair exchange: knapsack a refilled by a 0-1 knapsack over its items, those of knapsack b and
  // the items placed nowhere, then b over what is left; kept when the two gain (b: the largest
  // knapsack, and the next larger one); repeated while it gains, at most `passes` times
  void pair_refill(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v,
                   int passes);
  // the best 0-1 knapsack filling of knapsack j (its residual) from `pool` (open items allowed
  // in j): its value, its items in filling_ (positions in pool)
  std::int64_t fill_one(int j, const std::vector<int>& pool);
  // the exact 0-1 knapsack of kp: its value, its items in filling_ (positions in kp); the
  // depth-first search and DP of SmallKnapsack for at most 64 items (dfs_share as there),
  // solve_knapsack beyond or when that runs too long
  std::int64_t best_filling(const KnapsackInstance& kp, std::int64_t dfs_share = 16);
  // incumbent from one 0-1 knapsack per knapsack in turn (smallest first, then largest
  // first), each over the items the previous ones left
  void sequential_fill();

  const Core& core_;
  const MkpOptions& options_;
  Clock::time_point start_;

  PathState path_;
  NodeItems node_;
  KnapsackOrder knapsacks_;
  BreakItem break_;
  SurrogateReuse surrogate_;
  LagrangianState lagrangian_;
  ColumnGenerationState columns_;
  CountBoundState count_bound_;
  SplitState split_;
  BinCompletionState bin_completion_;
  SubsetEnumeration subsets_;
  bool knapsack_search_ = false;  // the knapsack search runs (else items or bin completion)

  // item search
  std::vector<int> item_children_;  // the children of every frame on the stack
  std::vector<ItemFrame> item_stack_;

  // scratch
  std::vector<int> knapsacks_by_residual_;
  std::vector<std::int64_t> weight_list_;
  std::vector<std::uint64_t> subset_sum_bits_;
  SmallKnapsack small_knapsack_;
  KnapsackInstance fill_instance_;
  std::vector<int> filling_;                  // the last best_filling's items
  std::vector<std::uint8_t> taken_by_first_;  // pair_refill: items knapsack a took
};

}  // namespace dta::solvers::mkp_internal
