// The knapsack-by-knapsack search of the multiple knapsack solver (Pisinger's mulknap): the
// knapsacks are filled in order of increasing capacity; at each node the first knapsack some
// item may still enter is filled alone by a 0-1 knapsack and the most efficient item of that
// filling is branched on, into the knapsack or kept out of it. The two children partition the
// solutions of the node (the item is in that knapsack or not), so the search is exact; three
// rules prune it without losing an optimum:
// - bound test (Martello & Toth): an item past the surrogate's break item that, forced in,
//   cannot lift the Dantzig bound above the incumbent is in no better solution of the subtree;
// - symmetry: leaving the item out of an empty knapsack leaves it out of the empty identical
//   knapsacks after it (a solution with the item in one of them maps onto one with it in the
//   first);
// - filling dominance: when a knapsack closes, an item kept out of it that is at least as heavy
//   and as profitable as one or two items put in after it and fits in their place can be
//   exchanged with them, which maps every solution of the subtree onto one at least as good in
//   the branch that put the item in, searched before.
#include <algorithm>

#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

void Search::reduce_items(std::int64_t bound) {
  if (break_.item < 0 || bound <= incumbent.value) return;
  const std::int64_t pb = core_.profit[sz(break_.item)], wb = core_.weight[sz(break_.item)];
  // x_i = 1 for an item past the break item: the Dantzig bound drops by w_i e - p_i
  // (e = pb / wb); below best + 1 the item cannot be in a better solution
  bool past = false;
  std::size_t kept = 0;
  for (std::size_t q = 0; q < node_.open_items.size(); ++q) {
    const int i = node_.open_items[q];
    if (i == break_.item) past = true;
    bool drop = false;
    if (past && i != break_.item) {
      const i128 lhs =
          static_cast<i128>(path_.value + break_.profit_before + core_.profit[sz(i)] -
                            incumbent.value - 1) *
              wb +
          static_cast<i128>(break_.capacity - break_.weight_before - core_.weight[sz(i)]) * pb;
      drop = lhs < 0;
    }
    if (drop) {
      path_.decided[sz(i)] = 1;
      path_.reduced_trail.push_back(i);
    } else {
      node_.open_items[kept++] = i;
    }
  }
  node_.open_items.resize(kept);
}

int Search::first_open_position() const {
  for (int t = 0; t < core_.m; ++t) {
    const int j = knapsacks_.by_capacity[sz(t)];
    if (path_.residual[sz(j)] == 0) continue;
    for (int i : node_.open_items) {
      if (may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)]) return t;
    }
  }
  return core_.m;
}

void Search::run_knapsacks() {
  struct KnapsackFrame {
    int item = 0;  // branched on: into `knapsack`, then out of it
    int knapsack = 0;
    int position_when_out = 0;     // path_.first_position of the item in the second child
    int saved_first_position = 0;  // its path_.first_position before
    int stage = 0;                 // 0: first child next, 1: second child next, 2: done
    std::size_t trail_size = 0;    // path_.reduced_trail size before this node's reductions
    std::int64_t bound = 0;        // bound of this node
    int position = 0;              // the knapsack's position in knapsacks_.by_capacity
    std::vector<std::int64_t> multipliers;  // lagrangian multipliers reached here (may be empty)
    LagrangianCache cache;        // its lagrangian knapsacks (when evaluated in one iteration)
    SurrogateKnapsack surrogate;  // its surrogate knapsack (when solved)
    // the best filling of the knapsack alone its item was picked from, when the item leads it
    std::vector<int> filling;
  };
  std::vector<KnapsackFrame> frames;
  // the exchange of closed_filling_dominated (below), decided at once when the deepest frame's
  // item b would go into its knapsack j while an item i as heavy and at least as profitable
  // was kept out of j on the path: i fits in place of b whatever else j takes
  auto into_dominated = [&](const std::vector<KnapsackFrame>& path) {
    const KnapsackFrame& fb = path.back();
    const int b = fb.item;
    const int j = fb.knapsack;
    for (std::size_t a = 0; a + 1 < path.size(); ++a) {
      if (path[a].knapsack != j || path[a].stage != 2) continue;
      const int i = path[a].item;
      if (core_.weight[sz(i)] != core_.weight[sz(b)] || core_.profit[sz(i)] < core_.profit[sz(b)])
        continue;
      bool movable = true;
      for (int k = 0; k < core_.m && movable; ++k) {
        if (knapsacks_.position[sz(k)] > fb.position && core_.allowed(i, k) && !core_.allowed(b, k))
          movable = false;
      }
      if (movable) return true;
    }
    return false;
  };
  // filling dominance (bin completion's, on the path): the knapsack j at a position from the
  // deepest frame's up to `end` is closed with its filling F final. If an item i left out of j
  // by a frame of j (second child) and an item b put into j by a later frame (first child)
  // have w_b <= w_i, p_b <= p_i, and i fits in place of b (w(F) - w_b + w_i <= c_j), then every
  // solution S of this subtree is matched by S' = S with i and b exchanged (b where S has i, or
  // nowhere): S' is feasible (b may go wherever i may: checked), worth at least S, and in the
  // first child of i's frame, searched before. No item, or a pair of items put in after i's
  // frame, is tried in place of b too.
  auto closed_filling_dominated = [&](const std::vector<KnapsackFrame>& path, int end) {
    const std::size_t d = path.size();
    for (int q = path.back().position; q < end; ++q) {
      const int j = knapsacks_.by_capacity[sz(q)];
      for (std::size_t a = 0; a < d; ++a) {
        if (path[a].knapsack != j || path[a].stage != 2) continue;
        const int i = path[a].item;
        auto exchangeable = [&](std::int64_t w, std::int64_t p, int b1, int b2) {
          if (w > core_.weight[sz(i)] || p > core_.profit[sz(i)] ||
              path_.residual[sz(j)] + w < core_.weight[sz(i)])
            return false;
          for (int k = 0; k < core_.m && b1 >= 0; ++k) {
            if (knapsacks_.position[sz(k)] < end || !core_.allowed(i, k)) continue;
            if (!core_.allowed(b1, k) || (b2 >= 0 && !core_.allowed(b2, k))) return false;
          }
          return true;
        };
        // (no b at all: i fits the residual j is closed with, and moves there)
        if (exchangeable(0, 0, -1, -1)) return true;
        for (std::size_t e = a + 1; e < d; ++e) {
          if (path[e].knapsack != j || path[e].stage != 1) continue;
          const int b = path[e].item;
          if (exchangeable(core_.weight[sz(b)], core_.profit[sz(b)], b, -1)) return true;
          for (std::size_t g = e + 1; g < d; ++g) {
            if (path[g].knapsack != j || path[g].stage != 1) continue;
            const int b2 = path[g].item;
            if (exchangeable(core_.weight[sz(b)] + core_.weight[sz(b2)],
                             core_.profit[sz(b)] + core_.profit[sz(b2)], b, b2))
              return true;
          }
        }
      }
    }
    return false;
  };
  std::vector<int> items;
  KnapsackInstance kp;
  // evaluate the node of the current state; push it if it must be branched on
  auto open = [&](std::int64_t parent_bound) {
    lagrangian_.parent_multipliers = frames.empty() ? nullptr : &frames.back().multipliers;
    lagrangian_.parent_cache = frames.empty() ? nullptr : &frames.back().cache;
    surrogate_.parent = frames.empty() ? nullptr : &frames.back().surrogate;
    const std::int64_t b = std::min(parent_bound, evaluate(0));
    surrogate_.parent = nullptr;
    if (b <= incumbent.value || node_.open_items.empty()) return;
    KnapsackFrame f;
    f.trail_size = path_.reduced_trail.size();
    f.bound = b;
    if (lagrangian_.enabled && !lagrangian_.multipliers.empty())
      f.multipliers = lagrangian_.multipliers;
    if (lagrangian_.enabled && lagrangian_.cached && lagrangian_.valid)
      f.cache = std::move(lagrangian_.cache);
    if (surrogate_.current.valid) f.surrogate = std::move(surrogate_.current);
    surrogate_.current.valid = false;
    lagrangian_.multipliers.clear();
    reduce_items(b);
    const int t = first_open_position();
    // the knapsacks closed since the parent's (positions from the parent's up to t): a closed
    // filling that an item left out of it would improve is dominated, and so is the subtree
    const bool dominated = options_.dominance && !frames.empty() && t > frames.back().position &&
                           closed_filling_dominated(frames, std::min(t, core_.m));
    if (t >= core_.m || dominated) {
      // (or every item left was reduced away: the incumbent is the best of this subtree)
      if (!dominated) consider(path_.bin_of_item, path_.value);
      for (std::size_t q = f.trail_size; q < path_.reduced_trail.size(); ++q)
        path_.decided[sz(path_.reduced_trail[q])] = 0;
      path_.reduced_trail.resize(f.trail_size);
      return;
    }
    f.position = t;
    const int j = knapsacks_.by_capacity[sz(t)];
    // the item to branch on: the most efficient one of the best filling of knapsack j alone
    // that may enter j. That filling ignores the root's reduced-cost fixing (which closes
    // pairs, not items, and so would change the order the search meets the solutions in: the
    // fixed pairs only prune); only if none of its items may enter j is it taken over the
    // pairs left open.
    int pick = -1;
    // (the first child of a frame of j whose item led its filling: the rest of that filling is
    // the best filling here, as in the lagrangian's reuse, while its items are all still
    // candidates of j)
    std::vector<int> filling;  // the first pass's filling, in node_.open_items's order
    if (!frames.empty() && frames.back().stage == 1 && frames.back().knapsack == j &&
        !frames.back().filling.empty()) {
      const std::vector<int>& pf = frames.back().filling;
      bool still = true;
      for (std::size_t q = 1; q < pf.size() && still; ++q) {
        still = !path_.decided[sz(pf[q])] && may_enter_unfixed(pf[q], j) &&
                std::binary_search(node_.open_items.begin(), node_.open_items.end(), pf[q]);
      }
      if (still) {
        filling.assign(pf.begin() + 1, pf.end());
        for (int i : filling) {
          if (may_enter(i, j)) {
            pick = i;
            break;
          }
        }
      }
    }
    for (int pass = filling.empty() ? 0 : 1; pass < 2 && pick < 0; ++pass) {
      const bool open_only = pass == 1;
      if (open_only && columns_.closed_pairs.empty()) break;
      kp.profits.clear();
      kp.weights.clear();
      kp.capacity = path_.residual[sz(j)];
      items.clear();
      for (int i : node_.open_items) {
        const bool may = open_only ? may_enter(i, j) : may_enter_unfixed(i, j);
        if (may && core_.weight[sz(i)] <= kp.capacity) {
          kp.profits.push_back(core_.profit[sz(i)]);
          kp.weights.push_back(core_.weight[sz(i)]);
          items.push_back(i);
        }
      }
      if (items.empty()) continue;
      best_filling(kp);
      std::sort(filling_.begin(), filling_.end());
      if (!open_only) {
        for (int q : filling_) filling.push_back(items[sz(q)]);
      }
      for (int q : filling_) {
        if (may_enter(items[sz(q)], j)) {
          pick = items[sz(q)];
          break;
        }
      }
    }
    if (pick < 0) {
      // (an empty filling: the most efficient item that may enter j)
      for (int i : node_.open_items) {
        if (may_enter(i, j) && core_.weight[sz(i)] <= path_.residual[sz(j)]) {
          pick = i;
          break;
        }
      }
    }
    f.item = pick;
    f.knapsack = j;
    if (!filling.empty() && filling.front() == pick) f.filling = std::move(filling);
    f.saved_first_position = path_.first_position[sz(pick)];
    // symmetry: when j and the knapsacks after it are empty twins (same capacity, same allowed
    // items) and no item is excluded from part of that run, leaving the item out of j leaves
    // it out of all of them (a solution with it in a twin is a solution with it in j)
    int e = t;
    if (options_.symmetry && path_.residual[sz(j)] == core_.capacity[sz(j)]) {
      while (e + 1 < core_.m) {
        const int j2 = knapsacks_.by_capacity[sz(e + 1)];
        if (core_.knapsack_class[sz(j2)] != core_.knapsack_class[sz(j)] ||
            core_.capacity[sz(j2)] != core_.capacity[sz(j)] ||
            path_.residual[sz(j2)] != core_.capacity[sz(j2)])
          break;
        ++e;
      }
      for (int i = 0; i < core_.n && e > t; ++i) {
        if (!path_.decided[sz(i)] && path_.first_position[sz(i)] > t &&
            path_.first_position[sz(i)] <= e)
          e = t;
      }
    }
    f.position_when_out = e + 1;
    frames.push_back(std::move(f));
  };

  open(kInf);
  const std::int64_t root_bound = frames.empty() ? incumbent.value : frames.front().bound;
  while (!frames.empty()) {
    KnapsackFrame& f = frames.back();
    const int i = f.item;
    if (f.stage == 1) {
      // undo the first child
      path_.decided[sz(i)] = 0;
      path_.bin_of_item[sz(i)] = -1;
      path_.residual[sz(f.knapsack)] += core_.weight[sz(i)];
      path_.value -= core_.profit[sz(i)];
    } else if (f.stage == 2) {
      path_.first_position[sz(i)] = f.saved_first_position;
      for (std::size_t q = f.trail_size; q < path_.reduced_trail.size(); ++q)
        path_.decided[sz(path_.reduced_trail[q])] = 0;
      path_.reduced_trail.resize(f.trail_size);
      frames.pop_back();
      continue;
    }
    if (f.bound <= incumbent.value) {
      f.stage = 2;
      continue;
    }
    if (limit_hit()) {
      complete = false;
      break;
    }
    ++nodes;
    const std::int64_t bound = f.bound;
    if (f.stage == 0 && options_.dominance && into_dominated(frames)) {
      // the first child is matched by the first child of an earlier frame: straight to the
      // second
      f.stage = 2;
      path_.first_position[sz(i)] = f.position_when_out;
      open(bound);
      continue;
    }
    if (f.stage == 0) {
      f.stage = 1;
      path_.decided[sz(i)] = 1;
      path_.bin_of_item[sz(i)] = f.knapsack;
      path_.residual[sz(f.knapsack)] -= core_.weight[sz(i)];
      path_.value += core_.profit[sz(i)];
    } else {
      f.stage = 2;
      path_.first_position[sz(i)] = f.position_when_out;
    }
    open(bound);  // may reallocate frames: f is not used after this
  }
  upper_bound = incumbent.value;
  if (!complete) {
    // open subtrees: the second child of every frame still in its first child, and the node
    // being worked on (the deepest frame)
    for (std::size_t d = 0; d < frames.size(); ++d) {
      if (frames[d].stage <= 1 || d + 1 == frames.size())
        upper_bound = std::max(upper_bound, frames[d].bound);
    }
    upper_bound = std::min(upper_bound, std::max(root_bound, incumbent.value));
  }
}

}  // namespace dta::solvers::mkp_internal
