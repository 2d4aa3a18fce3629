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
// - lagrangian, dantzig_wolfe (mkp_lagrangian.cc): the relaxation of "each item at most
//   once";
// - split, refill_knapsacks, pair_refill, sequential_fill (mkp_heuristics.cc): incumbents.
#pragma once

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

// the depth-first branch and bound over core items
class Search {
 public:
  Search(const Core& core, const MkpOptions& options, Clock::time_point start)
      : c_(core), opt_(options), start_(start) {}

  void run();

  std::int64_t best_value = 0;
  std::vector<int> best_bin;
  std::int64_t upper_bound = 0;
  bool complete = true;
  std::int64_t nodes = 0;

 private:
  struct Frame {
    int item = 0;                   // core item branched on
    std::size_t first = 0;          // its children in children_
    int count = 0;                  // number of children
    int next = 0;                   // next child to try
    int applied = -2;               // child now applied: knapsack, -1 left out, -2 none
    std::int64_t bound = 0;         // bound of this node
    std::vector<std::int64_t> lam;  // lagrangian multipliers reached at this node (may be empty)
  };

  // bound of the node whose undecided items are k..n-1; may improve the incumbent; sets
  // first_item_ to the first undecided item that still fits somewhere (n if none)
  std::int64_t evaluate(int k);
  // bin completion: fill the knapsacks of bc_order_ one at a time with maximal, undominated
  // subsets of the items left (for at most 64 items and 64 knapsacks)
  void run_bin_completion(std::int64_t root_bound);
  void bc(std::size_t depth, std::int64_t bound);
  void enumerate_subsets(int j, std::uint64_t later);
  void subsets_dfs(std::size_t t, std::uint64_t mask, std::int64_t w, std::int64_t p,
                   std::int64_t rp, std::int64_t min_out);
  // try to place `sel` (core items) into the residual knapsacks; complete placement -> true;
  // placements in split_bin_ (per item of sel), the residuals in split_res_
  bool split(const std::vector<int>& sel);
  bool split_by_subset_sums(const std::vector<int>& sel);
  bool place_complete_ = false;  // the last split_by_subset_sums placed everything
  std::vector<int> saved_place_, saved_sorted_;
  std::vector<std::int64_t> saved_pres_;
  bool pack(std::size_t t, std::int64_t suffix);
  // knapsack-by-knapsack search (Pisinger's mulknap): item i into the first open knapsack or
  // out of it (and out of its empty twins)
  void run_knapsacks();
  // second pass of the split: each knapsack the subset sums left short is refilled by a 0-1
  // knapsack over its own items and the items placed nowhere (bin, residuals r, value v)
  void refill_knapsacks(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v);
  // pair exchange: knapsack a refilled by a 0-1 knapsack over its items, those of knapsack b and
  // the items placed nowhere, then b over what is left; kept when the two gain (b: the largest
  // knapsack, and the next larger one); repeated while it gains, at most `passes` times
  void pair_refill(std::vector<int>& bin, std::vector<std::int64_t>& r, std::int64_t& v,
                   int passes);
  // the best 0-1 knapsack filling of knapsack j (capacity res_[j]) from `pool` (items of rem_
  // allowed in j): its value, its items in kp_sel_ (positions in pool)
  std::int64_t fill_one(int j, const std::vector<int>& pool);
  // the exact 0-1 knapsack of kp: its value, its items in kp_sel_ (positions in kp); the
  // depth-first search and DP of SmallKnapsack for at most 64 items (dfs_share as there),
  // solve_knapsack beyond or when that runs too long
  std::int64_t best_filling(const KnapsackInstance& kp, std::int64_t dfs_share = 16);
  // incumbent from one 0-1 knapsack per knapsack in turn (smallest first, then largest
  // first), each over the items the previous ones left
  void sequential_fill();
  // the bound test of the node just evaluated: items that cannot be in a solution better than
  // the incumbent leave the subtree (marked used_, recorded on trail_); needs brk_ >= 0
  void reduce_items(std::int64_t bound);
  // the first knapsack position (in kord_) some item of rem_ may enter, m if none
  int first_open_position() const;
  // i may enter knapsack j on this path: allowed there and not excluded by branching
  bool may_enter(int i, int j) const {
    return may_enter_unfixed(i, j) && (fixed_out_.empty() || !fixed_out_[sz(i) * sz(c_.m) + sz(j)]);
  }
  // the same before the root's reduced-cost fixing
  bool may_enter_unfixed(int i, int j) const {
    return c_.allowed(i, j) && kpos_[sz(j)] >= from_[sz(i)];
  }
  // pairs (item, knapsack) of no solution better than the incumbent, by the reduced-cost fixing
  // of the root's column generation (empty: none)
  std::vector<std::uint8_t> fixed_out_;
  void consider(const std::vector<int>& bin, std::int64_t value);
  bool limit_hit();
  // the Dantzig-Wolfe bound of the node by column generation (mkp_dw.h), relative to value_;
  // the packing of its columns may improve the incumbent; sets dw_lam_ (scaled by lr_scale_)
  std::int64_t dantzig_wolfe();
  std::vector<std::int64_t> dw_lam_;  // multipliers of the root's column generation (or empty)
  bool dw_converged_ = false;         // it converged or attained the floor of its master value
  bool dw_ran_ = false;               // the root's column generation has run

  const Core& c_;
  const MkpOptions& opt_;
  Clock::time_point start_;

  std::vector<std::int64_t> res_;  // residual capacities
  std::vector<int> bin_;           // current partial assignment (core items)
  std::int64_t value_ = 0;         // profit of bin_
  std::vector<int> excluded_;      // items left out by branching on the current path
  std::vector<int> children_;
  std::vector<Frame> stack_;
  int first_item_ = 0;
  std::vector<std::uint8_t> used_;  // items placed by bin completion or the knapsack search
  // knapsack search: knapsacks by increasing capacity (kord_), the position of each (kpos_),
  // per item the first position it may still enter (from_: 0 unless excluded by branching)
  bool knapsacks_mode_ = false;
  std::vector<int> kord_;
  std::vector<int> kpos_;
  std::vector<int> from_;
  std::vector<int> trail_;  // items removed by reduce_items, undone per node
  // the break item of the last evaluate's surrogate (-1: none, everything fitted), the profit
  // and weight of the items before it and the surrogate capacity
  int brk_ = -1;
  std::int64_t brk_psum_ = 0;
  std::int64_t brk_wsum_ = 0;
  std::int64_t brk_cap_ = 0;
  const std::vector<std::int64_t>* parent_lam_ = nullptr;
  // the lagrangian knapsacks of a node evaluated with one iteration: a child evaluated at the
  // same multipliers keeps knapsack j's solution when every item of it may still enter j and
  // j's residual is unchanged but for the items of it put into j since (its candidates only
  // shrink down the tree, so it stays optimal: see lagrangian)
  struct LrCache {
    std::vector<std::int64_t> res;         // residuals at that node
    std::vector<std::vector<int>> sel;     // per knapsack its knapsack solution
    std::vector<std::int64_t> z;           // per knapsack its value (scaled)
  };
  const LrCache* parent_cache_ = nullptr;  // the parent's (knapsack search only), or null
  LrCache cache_out_;                      // this node's, when lr_cached_
  bool lr_cached_ = false;

  // bin completion state
  struct Subset {
    std::uint64_t mask = 0;
    std::int64_t profit = 0;
    std::int64_t reduced = 0;  // sum of S p_i - lambda_i (when the lagrangian ran)
  };
  bool sub_use_rp_ = false;                        // prune subsets by their reduced profit
  std::int64_t sub_threshold_ = 0;                 // keep only subsets of reduced profit >= this
  std::vector<std::int64_t> sub_rp_;               // per candidate position: S p - lambda
  std::vector<std::int64_t> sub_rp_suffix_;        // sum of the positive ones from a position on
  std::vector<int> bc_order_;                      // knapsacks in the order they are filled
  std::vector<std::uint64_t> allow_mask_;          // per item: knapsacks it may go into (and fits)
  std::vector<std::vector<std::int64_t>> bc_lam_;  // multipliers per depth
  std::vector<std::int64_t> bc_bounds_;            // bound of the node open at each depth
  std::vector<int> sub_cand_;                      // candidates of the knapsack being filled
  std::int64_t sub_cap_ = 0;
  std::uint64_t sub_later_ = 0;
  std::vector<Subset> sub_out_;
  std::uint64_t used_mask_ = 0;
  struct KeyHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::size_t>& k) const {
      return std::hash<std::uint64_t>()(k.first * 0x9e3779b97f4a7c15ULL + k.second);
    }
  };
  std::unordered_map<std::pair<std::uint64_t, std::size_t>, std::int64_t, KeyHash> memo_;
  bool aborted_ = false;

  // scratch
  std::vector<int> rem_;  // (ascending)
  std::vector<std::int64_t> red_;
  std::vector<std::int64_t> wlist_;
  std::vector<std::uint64_t> bits_;
  std::vector<int> reach_;
  std::vector<int> sorted_;
  std::vector<std::pair<std::int64_t, int>> wkeys_;  // (weight, item) of split_by_subset_sums
  std::vector<int> pos_of_;                          // item -> position in sorted_ (its items)
  std::vector<int> place_;
  std::vector<std::int64_t> pres_;
  std::int64_t pack_budget_ = 0;
  std::vector<int> order_;

  // fill-count bound state
  std::vector<std::vector<int>> cb_cand_;
  CountBoundScratch cb_scratch_;
  bool cb_useful_ = true;
  std::int64_t cb_tries_ = 0, cb_gains_ = 0;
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
  Backoff cb_backoff_, split_backoff_;  // the fill-count bound's and the split's
  // the surrogate knapsack of a node: its items (a count: see evaluate), capacity, bound
  // (relative to value_) and solution
  struct Surrogate {
    bool valid = false;
    std::size_t items = 0;
    std::int64_t capacity = 0;
    std::int64_t bound = 0;
    std::vector<int> selected;
  };
  const Surrogate* parent_sur_ = nullptr;  // the parent's (knapsack search only), or null
  Surrogate sur_out_;                      // this node's, when valid

  // lagrangian relaxation of "each item at most once" (profits scaled by lr_scale_)
  // stops early when after 3 iterations the bound is still >= stop_at (no gain over the surrogate)
  std::int64_t lagrangian(int iterations, std::int64_t target, std::int64_t stop_at);
  bool lr_enabled_ = false;
  std::int64_t lr_scale_ = 16;
  std::vector<std::int64_t> lam_;         // multipliers of the node being evaluated (scaled)
  std::vector<std::int64_t> best_lam_;    // scratch
  std::vector<int> count_;                // per core item: knapsacks choosing it
  std::vector<int> lr_pick_;              // per core item: a knapsack choosing it
  std::vector<std::vector<int>> lr_sel_;  // per knapsack: the items its knapsack solve took
  SmallKnapsack small_kp_;
  KnapsackInstance kp_;
  std::vector<int> kp_sel_;
  std::vector<std::uint8_t> taken_;  // pair_refill: items knapsack a took
  bool lr_valid_ = false;           // the last evaluate ran the lagrangian
  std::int64_t lr_ub_s_ = 0;        // its best bound (scaled, relative to value_)
  std::vector<std::int64_t> lr_z_;  // per knapsack: its knapsack value at that bound
  std::vector<std::int64_t> lr_z_cur_;
};

}  // namespace dta::solvers::mkp_internal
