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
#include <numeric>

#include "solvers/mkp_search.h"

namespace dta::solvers::mkp_internal {

void Search::reduce_items(std::int64_t bound) {
  if (brk_ < 0 || bound <= best_value) return;
  const std::int64_t pb = c_.p[sz(brk_)], wb = c_.w[sz(brk_)];
  // x_i = 1 for an item past the break item: the Dantzig bound drops by w_i e - p_i
  // (e = pb / wb); below best + 1 the item cannot be in a better solution
  bool past = false;
  std::size_t kept = 0;
  for (std::size_t q = 0; q < rem_.size(); ++q) {
    const int i = rem_[q];
    if (i == brk_) past = true;
    bool drop = false;
    if (past && i != brk_) {
      const i128 lhs =
          static_cast<i128>(value_ + brk_psum_ + c_.p[sz(i)] - best_value - 1) * wb +
          static_cast<i128>(brk_cap_ - brk_wsum_ - c_.w[sz(i)]) * pb;
      drop = lhs < 0;
    }
    if (drop) {
      used_[sz(i)] = 1;
      trail_.push_back(i);
    } else {
      rem_[kept++] = i;
    }
  }
  rem_.resize(kept);
}

int Search::first_open_position() const {
  for (int t = 0; t < c_.m; ++t) {
    const int j = kord_[sz(t)];
    if (res_[sz(j)] == 0) continue;
    for (int i : rem_) {
      if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) return t;
    }
  }
  return c_.m;
}

void Search::run_knapsacks() {
  struct KFrame {
    int item = 0;            // branched on: into knapsack `bin`, then out of it
    int bin = 0;             // the knapsack
    int next_from = 0;       // from_ of the item in the second child
    int saved_from = 0;      // its from_ before
    int stage = 0;           // 0: first child next, 1: second child next, 2: done
    std::size_t trail = 0;   // trail_ size before this node's reductions
    std::int64_t bound = 0;  // bound of this node
    int position = 0;        // the knapsack's position in kord_
    std::vector<std::int64_t> lam;  // lagrangian multipliers reached here (may be empty)
    LrCache cache;                  // its lagrangian knapsacks (when evaluated in one iteration)
    Surrogate sur;                  // its surrogate knapsack (when solved)
    // the best filling of the knapsack alone its item was picked from, when the item leads it
    std::vector<int> filling;
  };
  std::vector<KFrame> st;
  // the exchange of closed_filling_dominated (below), decided at once when the deepest frame's
  // item b would go into its knapsack j while an item i as heavy and at least as profitable
  // was kept out of j on the path: i fits in place of b whatever else j takes
  auto into_dominated = [&](const std::vector<KFrame>& path) {
    const KFrame& fb = path.back();
    const int b = fb.item;
    const int j = fb.bin;
    for (std::size_t a = 0; a + 1 < path.size(); ++a) {
      if (path[a].bin != j || path[a].stage != 2) continue;
      const int i = path[a].item;
      if (c_.w[sz(i)] != c_.w[sz(b)] || c_.p[sz(i)] < c_.p[sz(b)]) continue;
      bool movable = true;
      for (int k = 0; k < c_.m && movable; ++k) {
        if (kpos_[sz(k)] > fb.position && c_.allowed(i, k) && !c_.allowed(b, k)) movable = false;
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
  auto closed_filling_dominated = [&](const std::vector<KFrame>& path, int end) {
    const std::size_t d = path.size();
    for (int q = path.back().position; q < end; ++q) {
      const int j = kord_[sz(q)];
      for (std::size_t a = 0; a < d; ++a) {
        if (path[a].bin != j || path[a].stage != 2) continue;
        const int i = path[a].item;
        auto exchangeable = [&](std::int64_t w, std::int64_t p, int b1, int b2) {
          if (w > c_.w[sz(i)] || p > c_.p[sz(i)] || res_[sz(j)] + w < c_.w[sz(i)]) return false;
          for (int k = 0; k < c_.m && b1 >= 0; ++k) {
            if (kpos_[sz(k)] < end || !c_.allowed(i, k)) continue;
            if (!c_.allowed(b1, k) || (b2 >= 0 && !c_.allowed(b2, k))) return false;
          }
          return true;
        };
        // (no b at all: i fits the residual j is closed with, and moves there)
        if (exchangeable(0, 0, -1, -1)) return true;
        for (std::size_t e = a + 1; e < d; ++e) {
          if (path[e].bin != j || path[e].stage != 1) continue;
          const int b = path[e].item;
          if (exchangeable(c_.w[sz(b)], c_.p[sz(b)], b, -1)) return true;
          for (std::size_t g = e + 1; g < d; ++g) {
            if (path[g].bin != j || path[g].stage != 1) continue;
            const int b2 = path[g].item;
            if (exchangeable(c_.w[sz(b)] + c_.w[sz(b2)], c_.p[sz(b)] + c_.p[sz(b2)], b, b2)) return true;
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
    parent_lam_ = st.empty() ? nullptr : &st.back().lam;
    parent_cache_ = st.empty() ? nullptr : &st.back().cache;
    parent_sur_ = st.empty() ? nullptr : &st.back().sur;
    const std::int64_t b = std::min(parent_bound, evaluate(0));
    parent_sur_ = nullptr;
    if (b <= best_value || rem_.empty()) return;
    KFrame f;
    f.trail = trail_.size();
    f.bound = b;
    if (lr_enabled_ && !lam_.empty()) f.lam = lam_;
    if (lr_enabled_ && lr_cached_ && lr_valid_) f.cache = std::move(cache_out_);
    if (sur_out_.valid) f.sur = std::move(sur_out_);
    sur_out_.valid = false;
    lam_.clear();
    reduce_items(b);
    const int t = first_open_position();
    // the knapsacks closed since the parent's (positions from the parent's up to t): a closed
    // filling that an item left out of it would improve is dominated, and so is the subtree
    const bool dominated = opt_.dominance && !st.empty() && t > st.back().position &&
                           closed_filling_dominated(st, std::min(t, c_.m));
    if (t >= c_.m || dominated) {
      // (or every item left was reduced away: the incumbent is the best of this subtree)
      if (!dominated) consider(bin_, value_);
      for (std::size_t q = f.trail; q < trail_.size(); ++q) used_[sz(trail_[q])] = 0;
      trail_.resize(f.trail);
      return;
    }
    f.position = t;
    const int j = kord_[sz(t)];
    // the item to branch on: the most efficient one of the best filling of knapsack j alone
    // that may enter j. That filling ignores the root's reduced-cost fixing (which closes
    // pairs, not items, and so would change the order the search meets the solutions in: the
    // fixed pairs only prune); only if none of its items may enter j is it taken over the
    // pairs left open.
    int pick = -1;
    // (the first child of a frame of j whose item led its filling: the rest of that filling is
    // the best filling here, as in the lagrangian's reuse, while its items are all still
    // candidates of j)
    std::vector<int> filling;  // the first pass's filling, in rem_'s order
    if (!st.empty() && st.back().stage == 1 && st.back().bin == j && !st.back().filling.empty()) {
      const std::vector<int>& pf = st.back().filling;
      bool still = true;
      for (std::size_t q = 1; q < pf.size() && still; ++q) {
        still = !used_[sz(pf[q])] && may_enter_unfixed(pf[q], j) &&
                std::binary_search(rem_.begin(), rem_.end(), pf[q]);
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
      if (open_only && fixed_out_.empty()) break;
      kp.profits.clear();
      kp.weights.clear();
      kp.capacity = res_[sz(j)];
      items.clear();
      for (int i : rem_) {
        const bool may = open_only ? may_enter(i, j) : may_enter_unfixed(i, j);
        if (may && c_.w[sz(i)] <= kp.capacity) {
          kp.profits.push_back(c_.p[sz(i)]);
          kp.weights.push_back(c_.w[sz(i)]);
          items.push_back(i);
        }
      }
      if (items.empty()) continue;
      best_filling(kp);
      std::sort(kp_sel_.begin(), kp_sel_.end());
      if (!open_only) {
        for (int q : kp_sel_) filling.push_back(items[sz(q)]);
      }
      for (int q : kp_sel_) {
        if (may_enter(items[sz(q)], j)) {
          pick = items[sz(q)];
          break;
        }
      }
    }
    if (pick < 0) {
      // (an empty filling: the most efficient item that may enter j)
      for (int i : rem_) {
        if (may_enter(i, j) && c_.w[sz(i)] <= res_[sz(j)]) {
          pick = i;
          break;
        }
      }
    }
    f.item = pick;
    f.bin = j;
    if (!filling.empty() && filling.front() == pick) f.filling = std::move(filling);
    f.saved_from = from_[sz(pick)];
    // symmetry: when j and the knapsacks after it are empty twins (same capacity, same allowed
    // items) and no item is excluded from part of that run, leaving the item out of j leaves
    // it out of all of them (a solution with it in a twin is a solution with it in j)
    int e = t;
    if (opt_.symmetry && res_[sz(j)] == c_.cap[sz(j)]) {
      while (e + 1 < c_.m) {
        const int j2 = kord_[sz(e + 1)];
        if (c_.bin_class[sz(j2)] != c_.bin_class[sz(j)] || c_.cap[sz(j2)] != c_.cap[sz(j)] ||
            res_[sz(j2)] != c_.cap[sz(j2)])
          break;
        ++e;
      }
      for (int i = 0; i < c_.n && e > t; ++i) {
        if (!used_[sz(i)] && from_[sz(i)] > t && from_[sz(i)] <= e) e = t;
      }
    }
    f.next_from = e + 1;
    st.push_back(std::move(f));
  };

  open(kInf);
  const std::int64_t root_bound = st.empty() ? best_value : st.front().bound;
  while (!st.empty()) {
    KFrame& f = st.back();
    const int i = f.item;
    if (f.stage == 1) {
      // undo the first child
      used_[sz(i)] = 0;
      bin_[sz(i)] = -1;
      res_[sz(f.bin)] += c_.w[sz(i)];
      value_ -= c_.p[sz(i)];
    } else if (f.stage == 2) {
      from_[sz(i)] = f.saved_from;
      for (std::size_t q = f.trail; q < trail_.size(); ++q) used_[sz(trail_[q])] = 0;
      trail_.resize(f.trail);
      st.pop_back();
      continue;
    }
    if (f.bound <= best_value) {
      f.stage = 2;
      continue;
    }
    if (limit_hit()) {
      complete = false;
      break;
    }
    ++nodes;
    const std::int64_t bound = f.bound;
    if (f.stage == 0 && opt_.dominance && into_dominated(st)) {
      // the first child is matched by the first child of an earlier frame: straight to the
      // second
      f.stage = 2;
      from_[sz(i)] = f.next_from;
      open(bound);
      continue;
    }
    if (f.stage == 0) {
      f.stage = 1;
      used_[sz(i)] = 1;
      bin_[sz(i)] = f.bin;
      res_[sz(f.bin)] -= c_.w[sz(i)];
      value_ += c_.p[sz(i)];
    } else {
      f.stage = 2;
      from_[sz(i)] = f.next_from;
    }
    open(bound);  // may reallocate st: f is not used after this
  }
  upper_bound = best_value;
  if (!complete) {
    // open subtrees: the second child of every frame still in its first child, and the node
    // being worked on (the deepest frame)
    for (std::size_t d = 0; d < st.size(); ++d) {
      if (st[d].stage <= 1 || d + 1 == st.size()) upper_bound = std::max(upper_bound, st[d].bound);
    }
    upper_bound = std::min(upper_bound, std::max(root_bound, best_value));
  }
}

}  // namespace dta::solvers::mkp_internal
