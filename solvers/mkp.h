// 0-1 multiple knapsack (MKP) with optional assignment restrictions: exact branch and bound,
// its bounds and heuristics on their own, and a subset DP for tiny instances as a cross-check.
//
// Problem: n items with profits p_i >= 0 and weights w_i >= 0, m knapsacks with capacities
// c_j >= 0, and optionally a table allowed[i][j] (item i may go only into the knapsacks it
// allows);
//   maximise sum_ij p_i x_ij  s.t.  sum_i w_i x_ij <= c_j (every j),  sum_j x_ij <= 1 (every i),
//   x_ij in {0, 1},  x_ij = 0 where allowed[i][j] is false.
// Strongly NP-hard (it contains bin packing); the solver is exponential in the worst case.
//
// Method (solve_mkp):
// - reduction: items that fit no allowed knapsack or have profit 0 are left out; items of
//   weight 0 go into any allowed knapsack.
// - upper bound: the surrogate relaxation with equal multipliers (Martello & Toth 1981), a
//   single 0-1 knapsack of the items that fit somewhere with capacity sum_j c'_j, solved exactly
//   by solve_knapsack (knapsack.h); c'_j is c_j reduced to the largest sum of weights of the
//   items allowed in j that does not exceed c_j (a subset-sum, when cheap enough). The Dantzig
//   bound of the same knapsack screens nodes before the exact knapsack is solved.
// - bound and bound (Pisinger 1999, mulknap): the surrogate solution is split into the
//   knapsacks (subset-sum filling of one knapsack after another, smallest first, the DP's
//   residual sized to the weight range; a small backtracking packing when that leaves some of
//   few items out); when every item of it finds a place, the bound is reached and the node is
//   closed. Often this closes the root. In the knapsack search it runs while it pays (after
//   each split that neither closed its node nor improved the incumbent the next one waits
//   twice as many nodes, up to 64; the fill-count bound likewise), and the knapsacks the split
//   left short are then refilled each by a 0-1 knapsack over its own items and the items
//   placed nowhere; at the root one 0-1 knapsack per knapsack in turn gives another
//   incumbent, as does a pair exchange (a knapsack refilled from its items, a larger one's and
//   the unplaced ones, then the larger one from the rest). The surrogate is solved with the
//   incumbent as cutoff (KnapsackOptions::cutoff) and reused by a child with the same items.
// - fill-count bound (knapsack search): with losses t_i = w_i - p_i a set earns its weight
//   less its losses; a solution with k_j items in knapsack j fills j at most G_j(k_j) (the
//   largest sum of exactly k_j weights <= c_j, a bitset per count, or min(c'_j, k_j heaviest)
//   where that costs too much), fills in all at most the K = sum k_j largest weights and loses
//   at least the K smallest t_i. Maximised over the counts it is below the surrogate when the
//   knapsacks cannot each be filled by few heavy items (inverse strongly correlated items,
//   t_i = 10, dissimilar capacities). At the root each count K is also charged the weight its
//   items lack against the K largest (see mkp_fill_count_bound), which sees a small knapsack
//   that only light items fill when the K heaviest just exceed the capacity sum. Nested: for
//   the t smallest knapsacks B, K items fill B at most D_B(k_B) (their G_j convolved over the
//   k_B items in B) and the others at most min(the K - k_B heaviest, their capacities), which
//   sees the same without the deficit's DP (a knapsack of 64 and one of 1,113 among nine of up
//   to 111,925 at n = 1000: proven at the root, where the surrogate leaves 20 units).
// - lagrangian bound (few items per knapsack, where the surrogate is weak): relaxing "each
//   item at most once" with multipliers lambda_i >= 0 leaves one knapsack per knapsack,
//   UB = sum_i lambda_i + sum_j KP_j(p - lambda); lambda by projected subgradient (Polyak
//   steps), started at the Dantzig multipliers at the root and warm-started from the parent
//   elsewhere. At its best it equals the LP bound of the set-partitioning formulation.
// - Dantzig-Wolfe bound at the root of the knapsack search (mkp_dw.h): that LP bound itself,
//   by column generation (Clp for the master, a 0-1 knapsack per knapsack for the pricing),
//   valid in exact integers at every round. Its columns packed into a solution (at most one
//   per knapsack, then refilled) give an incumbent; reduced-cost fixing closes for the whole
//   search the (item, knapsack) pairs of no solution better than it, and the column
//   generation runs again on what is left (at most 3 passes). Its multipliers are those of
//   every node's lagrangian, evaluated once (a child reuses its parent's knapsack solutions
//   where nothing it holds has changed, or only its items put into that knapsack since) and
//   first, before the surrogate, once the column generation converged. On inverse strongly correlated instances with 3 to 5
//   heavy items per knapsack it is 1 to 8 units above the optimum where the surrogate and
//   fill-count bounds are 5 to 20 above.
// - incumbents: greedy by efficiency into the best-fitting knapsack, then local improvement
//   (insert, swap, move-and-insert), the partial splits of every surrogate solution and the
//   repaired knapsack solutions of the lagrangian.
// - search, chosen by MkpOptions::search:
//   bin completion (Fukunaga & Korf 2007) when knapsacks hold few items: knapsacks are filled
//   one at a time, smallest first, each with a maximal subset of the items left that is not
//   dominated (one item replaceable by a heavier, more profitable one outside, or two items by
//   one; restrictions respected); subsets whose lagrangian reduced profit cannot lift the
//   bound above the incumbent are never generated; the last knapsack is a single 0-1
//   knapsack; states (items used, knapsacks done) already searched with at least the same
//   profit are not searched again (which also removes the symmetry of equal knapsacks).
//   Knapsack by knapsack otherwise (Pisinger's mulknap): knapsacks in order of increasing
//   capacity; at each node the first one some item may still enter is filled alone by a 0-1
//   knapsack and the most efficient item of that filling is branched on: into the knapsack,
//   or kept out of it (and out of the empty identical knapsacks after it, when no item is
//   kept out of part of that run: a solution with the item in one of them maps onto one with
//   it in the first). The bound test of Martello & Toth removes from the subtree every item
//   past the surrogate's break item that, forced in, cannot lift the Dantzig bound above the
//   incumbent. Filling dominance (after bin completion's, Fukunaga & Korf 2007): when a
//   knapsack closes, if an item kept out of it on the path is at least as heavy and as
//   profitable as one of the items (or two) put in after it, and fits in their place, the
//   subtree is pruned: exchanging them maps each of its solutions onto one at least as good
//   in the branch that put the item in, searched before. An item as heavy as one kept out
//   and no more profitable is not tried in the knapsack at all.
//   Branching on items (MkpSearch::Items): in order of decreasing efficiency item k goes into
//   a knapsack it is allowed in and fits, or is left out. Symmetry: knapsacks with the same
//   residual capacity and the same allowed items are interchangeable; only one is tried.
//   Path dominance (Fukunaga 2011): once item k was left out, no later item i with
//   w_i >= w_k and p_i <= p_k goes into a knapsack k was allowed in (swapping them gives a
//   solution of a branch already explored).
// - limits: on a node or time limit the best solution is returned with status Feasible and
//   upper_bound the largest bound of the subtrees left open (always >= the optimum).
// Every node costs O(n m) plus a knapsack solve on the remaining items (and, with the
// lagrangian, up to m small knapsacks per subgradient iteration).
//
// Usage:
//   dta::solvers::MkpInstance mkp{
//       .profits = {6, 5, 4}, .weights = {4, 3, 2}, .capacities = {5, 2}, .allowed = {}};
//   dta::solvers::MkpResult r = dta::solvers::solve_mkp(mkp);
//   // r.status == Optimal, r.value == 10 (item 0 in knapsack 0, item 2 in knapsack 1)
//
// References: S. Martello, P. Toth, "Knapsack Problems: Algorithms and Computer
// Implementations", Wiley 1990 (chapter 6); D. Pisinger, "An exact algorithm for large multiple
// knapsack problems", EJOR 114 (1999) 528-541; A. S. Fukunaga, R. E. Korf, "Bin completion
// algorithms for multicontainer packing, knapsack, and covering problems", JAIR 28 (2007)
// 393-429; A. S. Fukunaga, "A branch-and-bound algorithm for hard multiple knapsack problems",
// Annals of Operations Research 184 (2011) 97-119; G. B. Dantzig, P. Wolfe, "Decomposition
// principle for linear programs", Operations Research 8 (1960) 101-111 (see mkp_dw.h).
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/mkp_dw.h"
#include "solvers/problems.h"

namespace dta::solvers {

// the search of solve_mkp
enum class MkpSearch {
  // bin completion for at most 64 items and 2 to 64 knapsacks with few items per knapsack
  // (n <= 8 m, or every knapsack but the largest fits at most 5 million subsets), else knapsacks
  Auto,
  Items,          // branch on items: item k into any knapsack, or left out
  // knapsack by knapsack (Pisinger's mulknap): the most efficient item of the best filling of
  // the first open knapsack goes into it, or is kept out of it; the default beyond bin completion
  Knapsacks,
  BinCompletion,  // fill one knapsack at a time with a maximal undominated subset (<= 64 items,
                  // <= 64 knapsacks; falls back to items beyond)
};

struct MkpOptions {
  std::int64_t node_limit = 0;      // stop after this many branch-and-bound nodes (0: no limit)
  double time_limit_seconds = 0.0;  // stop after this much wall time, seconds (0: no limit)
  // try only one of interchangeable knapsacks (same residual capacity, same allowed items)
  bool symmetry = true;
  // dominance: item search, path dominance against the last 128 items left out on the path;
  // bin completion, subsets with a replaceable item or pair; knapsack search, a closed
  // knapsack's filling in which an item the path left out of it could replace one or two of
  // its items (or fill its residual)
  bool dominance = true;
  MkpSearch search = MkpSearch::Auto;  // how to branch
  bool bound_and_bound = true;         // try to split every surrogate solution into the knapsacks
  // fill-count bound at every node of the knapsack search (per knapsack the largest fill of
  // exactly k items, against the k items' least loss w_i - p_i; see mkp_fill_count_bound)
  bool count_bound = true;
  // lagrangian bound (relaxing "each item at most once"; one knapsack per knapsack): subgradient
  // iterations at the root and at every other node (0 and 0: off), used while at most
  // lagrangian_max_items undecided items remain
  int lagrangian_root_iterations = 150;
  int lagrangian_node_iterations = 10;
  int lagrangian_max_items = 400;
  // column generation rounds at the root of the knapsack search (mkp_dw.h; 0: off): the
  // Dantzig-Wolfe bound, its columns packed into an incumbent, and its multipliers as the start
  // of every node's lagrangian (needs the lagrangian on, and at most lagrangian_max_items items)
  int dw_root_rounds = 100;
  // reduced-cost fixing after the root's column generation (mkp_dw_fixing): the (item,
  // knapsack) pairs of no solution better than the incumbent are closed for the whole search,
  // and the column generation runs again on the rest (at most 3 passes)
  bool dw_fixing = true;
  // how its pricing knapsacks are solved (DwPricing of mkp_dw.h)
  DwPricing dw_pricing = DwPricing::Auto;
  // subgradient iterations at the nodes when the root's column generation converged: its
  // multipliers are then kept, and with 1 a child reuses every lagrangian knapsack of its
  // parent whose residual and chosen items it still has
  int lagrangian_node_iterations_dw = 1;
  // throws dta::Error naming the bad field (negative or NaN limits)
  void validate() const;
};

struct MkpResult {
  // Optimal, or Feasible when a limit stopped the search
  SolveStatus status = SolveStatus::Optimal;
  std::int64_t value = 0;        // profit of `assignment`
  std::int64_t upper_bound = 0;  // proven bound on the optimum (== value if Optimal)
  std::vector<int> assignment;   // per item: its knapsack index, or -1 if left out
  std::int64_t nodes = 0;        // branch-and-bound nodes explored
  double seconds = 0.0;          // wall time of the solve
};

// Throws dta::Error if the instance is malformed: profits and weights of different sizes,
// a negative profit, weight or capacity, an `allowed` table of the wrong shape, or sums of
// profits, weights or capacities that overflow 64-bit integers.
void validate(const MkpInstance& instance);

// Exact branch and bound (see the header comment); stops early on the limits of `options`.
MkpResult solve_mkp(const MkpInstance& instance, const MkpOptions& options = {});

// Exact DP over item subsets, knapsack after knapsack: F_j(U) = max over T subset of U that
// fits knapsack j of p(T) + F_{j-1}(U \ T). O(m 3^n) time, O(2^n) memory: a cross-check for
// tiny instances only. Throws dta::Error if n > 14 or m > 32.
MkpResult solve_mkp_dp(const MkpInstance& instance);

// The surrogate bound: the optimum of the single 0-1 knapsack of the items that fit some
// allowed knapsack, capacity sum_j c_j (capacities not reduced). >= the MKP optimum.
std::int64_t mkp_surrogate_bound(const MkpInstance& instance);

// The fill-count bound of the whole instance (restrictions respected, capacities as given):
// with t_i = w_i - p_i, max over K and (k_1, .., k_m) summing to K of
//   min(sum_j G_j(k_j), sum of the K largest weights, sum_j G_j*) - (sum of the K smallest t_i),
// G_j(k) the largest sum of exactly k weights of items allowed in j not above c_j, G_j* the
// largest of any number; and for every t < m, the t smallest knapsacks B (by capacity) and
// the rest A, each count K is also held to max over k_B of D_B(k_B) + min(sum of the K - k_B
// largest weights, sum over A of G_j*), D_B the largest sum_{j in B} G_j(k_j) with
// sum k_j = k_B. >= the MKP optimum; strong when t_i is constant (inverse strongly
// correlated items, p_i = w_i - 10). O(sum_j n k_j c_j / 64 + m n^2) time. With exact = false
// every G_j(k) is relaxed to min(G_j*, the k heaviest weights allowed in j) (weaker, O(m n log n)),
// as the search does for knapsacks whose exact G_j would cost too much.
// With deficit (and exact), each count K is also bounded through the weight the items of a
// solution lack against the K largest: with tau the K-th largest weight, a K-item set weighs at
// most H(K) - sum of its shortfalls max(0, tau - w_i); combined with sum_j f_j by multipliers
// a/16 (a = 15, 14, 12) this splits into one DP over count and capacity per knapsack,
// O(n k_j c_j) each (the search runs it at the root, within 2^27 cells).
std::int64_t mkp_fill_count_bound(const MkpInstance& instance, bool exact = true,
                                  bool deficit = true);

// The LP relaxation of the MKP without restrictions (0 <= x_ij <= 1, every item allowed
// everywhere): it equals the Dantzig bound of the single knapsack of all items with capacity
// sum_j c_j. With restrictions the restricted LP is smaller and has no such closed form (the
// Ipopt LP relaxation of the solvers layer solves it); this value stays a valid, weaker,
// upper bound. Always >= mkp_surrogate_bound.
double mkp_lp_bound(const MkpInstance& instance);

// The heuristic incumbent on its own: greedy by efficiency into the best-fitting allowed
// knapsack, then local improvement. status is Feasible (Optimal only if the value meets the
// surrogate bound), upper_bound the surrogate bound, nodes 0.
MkpResult mkp_heuristic(const MkpInstance& instance);

// True if `assignment` has one entry per item, each -1 or a knapsack index the item may go
// into, and no knapsack is over capacity.
bool mkp_is_feasible(const MkpInstance& instance, const std::vector<int>& assignment);

// Sum of the profits of the assigned items (assignment as in MkpResult; entries not checked
// beyond being -1 or not).
std::int64_t mkp_value(const MkpInstance& instance, const std::vector<int>& assignment);

}  // namespace dta::solvers
