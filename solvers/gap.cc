#include "solvers/gap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "model/error.h"
#include "solvers/knapsack.h"

namespace dta::solvers {

namespace {

using Clock = std::chrono::steady_clock;
// exact products of two 64-bit numbers
__extension__ typedef __int128 Wide;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// the lagrangian relaxation of "each item at most once" with multipliers lambda_i >= 0:
//   L(lambda) = sum_i lambda_i + sum_j max { sum_i (p_i - lambda_i) x_ij : sum_i w_ij x_ij <= r_j, 0 <= x <= 1 }
// over the items still free that fit some allowed knapsack (the others are 0 in every solution);
// each knapsack's LP is its Dantzig bound. L(lambda) >= the optimum for every lambda >= 0.
class Lagrangian {
 public:
  explicit Lagrangian(const GapInstance& g) : g_(g), n_(g.items()), m_(g.knapsacks()) {
    lambda_.assign(static_cast<std::size_t>(n_), 0.0);
    order_.resize(static_cast<std::size_t>(m_));
  }

  const std::vector<double>& multipliers() const { return lambda_; }
  void set_multipliers(const std::vector<double>& lambda) {
    lambda_ = lambda;
    sort_items();
  }

  // sorts each knapsack's items by reduced profit per weight for the current multipliers
  void sort_items() {
    for (int j = 0; j < m_; ++j) {
      std::vector<int>& o = order_[static_cast<std::size_t>(j)];
      o.clear();
      for (int i = 0; i < n_; ++i) {
        if (g_.may_assign(i, j) && reduced(i) > 0.0) o.push_back(i);
      }
      // weight 0 first (infinite ratio), then by (p - lambda) / w
      std::stable_sort(o.begin(), o.end(), [&](int a, int b) {
        const double wa = static_cast<double>(g_.weight(a, j)), wb = static_cast<double>(g_.weight(b, j));
        return reduced(a) * wb > reduced(b) * wa;
      });
    }
  }

  // L(lambda) of the node whose free items are those with free[i], residual capacities r;
  // with x non-null, x[i * m + j] receives the knapsacks' LP solutions
  double value(const std::vector<char>& free, const std::vector<std::int64_t>& r, std::vector<double>* x) const {
    double total = 0.0;
    for (int i = 0; i < n_; ++i) {
      if (free[static_cast<std::size_t>(i)] && fits_somewhere(i, r)) total += lambda_[static_cast<std::size_t>(i)];
    }
    if (x) x->assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(m_), 0.0);
    for (int j = 0; j < m_; ++j) {
      const std::int64_t rj = r[static_cast<std::size_t>(j)];
      std::int64_t cap = rj;
      for (int i : order_[static_cast<std::size_t>(j)]) {
        const std::int64_t w = g_.weight(i, j);
        if (!free[static_cast<std::size_t>(i)] || w > rj) continue;
        const double q = reduced(i);
        if (w <= cap) {
          cap -= w;
          total += q;
          if (x) (*x)[static_cast<std::size_t>(i) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(j)] = 1.0;
        } else {
          const double f = static_cast<double>(cap) / static_cast<double>(w);
          total += q * f;
          if (x) (*x)[static_cast<std::size_t>(i) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(j)] = f;
          break;
        }
      }
    }
    return total;
  }

  // L(lambda) with each knapsack's 0-1 optimum in place of its LP (Martello & Toth's bound
  // with multipliers): reduced profits scaled by kScale and rounded up, so the value stays
  // >= the true one; a knapsack stopped by its limit counts with its upper bound. x receives
  // the 0-1 solutions.
  double integer_value(const std::vector<char>& free, const std::vector<std::int64_t>& r, std::vector<double>* x) const {
    constexpr double kScale = 65536.0;
    double total = 0.0;
    for (int i = 0; i < n_; ++i) {
      if (free[static_cast<std::size_t>(i)] && fits_somewhere(i, r)) total += lambda_[static_cast<std::size_t>(i)];
    }
    if (x) x->assign(static_cast<std::size_t>(n_) * static_cast<std::size_t>(m_), 0.0);
    KnapsackOptions ko;
    ko.node_limit = 200'000;
    for (int j = 0; j < m_; ++j) {
      const std::int64_t rj = r[static_cast<std::size_t>(j)];
      KnapsackInstance kp;
      kp.capacity = rj;
      std::vector<int> items;
      for (int i : order_[static_cast<std::size_t>(j)]) {
        const std::int64_t w = g_.weight(i, j);
        if (!free[static_cast<std::size_t>(i)] || w > rj) continue;
        items.push_back(i);
        kp.profits.push_back(static_cast<std::int64_t>(std::ceil(reduced(i) * kScale)));
        kp.weights.push_back(w);
      }
      if (items.empty()) continue;
      const KnapsackResult k = solve_knapsack(kp, ko);
      total += static_cast<double>(k.upper_bound) / kScale;
      if (x) {
        for (int t : k.selected) {
          (*x)[static_cast<std::size_t>(items[static_cast<std::size_t>(t)]) * static_cast<std::size_t>(m_) +
               static_cast<std::size_t>(j)] = 1.0;
        }
      }
    }
    return total;
  }

  // projected subgradient with Polyak steps towards `target` (the incumbent); keeps the best
  // multipliers found. Calls improve(x) with each knapsack solution so the caller can repair
  // it into an incumbent. Returns the best L found. integer: the 0-1 knapsacks (integer_value),
  // else their LPs (value).
  template <typename Improve>
  double optimise(const std::vector<char>& free, const std::vector<std::int64_t>& r, int iterations,
                  std::int64_t& target, bool integer, Improve improve) {
    sort_items();
    std::vector<double> x;
    auto eval = [&](std::vector<double>* out) { return integer ? integer_value(free, r, out) : value(free, r, out); };
    double best = eval(&x);
    std::vector<double> best_lambda = lambda_;
    double theta = 2.0;
    int stall = 0;
    for (int it = 0; it < iterations; ++it) {
      improve(x);
      if (std::floor(best + 1e-6) <= static_cast<double>(target)) break;
      // g_i = 1 - sum_j x_ij over the items that count
      std::vector<double> grad(static_cast<std::size_t>(n_), 0.0);
      double norm = 0.0;
      for (int i = 0; i < n_; ++i) {
        if (!free[static_cast<std::size_t>(i)] || !fits_somewhere(i, r)) continue;
        double s = 1.0;
        for (int j = 0; j < m_; ++j) s -= x[static_cast<std::size_t>(i) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(j)];
        // projection: a zero multiplier with a positive gradient stays at zero
        if (lambda_[static_cast<std::size_t>(i)] <= 0.0 && s > 0.0) s = 0.0;
        grad[static_cast<std::size_t>(i)] = s;
        norm += s * s;
      }
      if (norm <= 1e-12) break;  // the solutions place every item at most once: no better lambda along g
      const double current = eval(nullptr);
      const double step = theta * std::max(current - static_cast<double>(target), 1e-3) / norm;
      for (int i = 0; i < n_; ++i) {
        double& l = lambda_[static_cast<std::size_t>(i)];
        l = std::max(0.0, l - step * grad[static_cast<std::size_t>(i)]);
      }
      sort_items();
      const double v = eval(&x);
      if (v < best - 1e-9) {
        best = v;
        best_lambda = lambda_;
        stall = 0;
      } else if (++stall >= 10) {
        theta *= 0.5;
        stall = 0;
        if (theta < 1e-4) break;
      }
    }
    lambda_ = best_lambda;
    sort_items();
    return best;
  }

 private:
  double reduced(int i) const {
    return static_cast<double>(g_.profits[static_cast<std::size_t>(i)]) - lambda_[static_cast<std::size_t>(i)];
  }
  bool fits_somewhere(int i, const std::vector<std::int64_t>& r) const {
    if (g_.profits[static_cast<std::size_t>(i)] == 0) return false;
    for (int j = 0; j < m_; ++j) {
      if (g_.may_assign(i, j) && g_.weight(i, j) <= r[static_cast<std::size_t>(j)]) return true;
    }
    return false;
  }

  const GapInstance& g_;
  int n_;
  int m_;
  std::vector<double> lambda_;
  std::vector<std::vector<int>> order_;  // per knapsack: items by reduced profit per weight
};

// a real-valued bound on integer profits, rounded down with a margin for rounding errors
std::int64_t floor_bound(double v) { return static_cast<std::int64_t>(std::floor(v + 1e-6)); }

// the depth-first search with its state
class GapSearch {
 public:
  GapSearch(const GapInstance& g, const GapOptions& o) : g_(g), o_(o), t0_(Clock::now()), lagrangian_(g) {
    n_ = g.items();
    m_ = g.knapsacks();
    // items by decreasing profit per cheapest weight (weight 0 first)
    order_.resize(static_cast<std::size_t>(n_));
    std::iota(order_.begin(), order_.end(), 0);
    std::vector<double> eff(static_cast<std::size_t>(n_), 0.0);
    for (int i = 0; i < n_; ++i) {
      std::int64_t w = std::numeric_limits<std::int64_t>::max();
      for (int j = 0; j < m_; ++j) {
        if (g.may_assign(i, j)) w = std::min(w, g.weight(i, j));
      }
      eff[static_cast<std::size_t>(i)] =
          w == 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(g.profits[static_cast<std::size_t>(i)]) / static_cast<double>(w);
    }
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
      return eff[static_cast<std::size_t>(a)] > eff[static_cast<std::size_t>(b)];
    });
    residual_ = g.capacities;
    current_.assign(static_cast<std::size_t>(n_), -1);
    best_.assign(static_cast<std::size_t>(n_), -1);
    free_.assign(static_cast<std::size_t>(n_), 1);
  }

  // the root bounds alone (gap_surrogate_bound, gap_lagrangian_bound)
  std::int64_t root_surrogate() { return surrogate(0, 0); }
  std::int64_t root_lagrangian(int iterations) {
    greedy();
    std::int64_t target = best_value_;
    const double l = lagrangian_.optimise(free_, residual_, iterations, target, false, [](const std::vector<double>&) {});
    return floor_bound(l);
  }

  // starts the search from a known feasible solution and a known bound on the optimum
  void seed(const std::vector<int>& assignment, std::optional<std::int64_t> upper_bound) {
    offer(assignment);
    if (upper_bound) known_bound_ = known_bound_ ? std::min(*known_bound_, *upper_bound) : *upper_bound;
  }

  GapResult run() {
    greedy();
    root_bound_ = surrogate(0, 0);
    if (o_.lagrangian_iterations > 0 && root_bound_ > best_value_) {
      const double l = lagrangian_.optimise(free_, residual_, o_.lagrangian_iterations, best_value_, false,
                                            [&](const std::vector<double>& x) { repair(x); });
      use_lagrangian_ = true;
      root_bound_ = std::min(root_bound_, floor_bound(l));
      // the 0-1 knapsacks, from the LP's multipliers; the nodes keep the LP's (their bound
      // is the LP one)
      if (o_.integer_iterations > 0 && root_bound_ > best_value_) {
        const std::vector<double> lp_lambda = lagrangian_.multipliers();
        const double li = lagrangian_.optimise(free_, residual_, o_.integer_iterations, best_value_, true,
                                               [&](const std::vector<double>& x) { repair(x); });
        root_bound_ = std::min(root_bound_, floor_bound(li));
        lagrangian_.set_multipliers(lp_lambda);
      }
    }
    if (known_bound_) root_bound_ = std::min(root_bound_, *known_bound_);
    root_bound_ = std::max(root_bound_, best_value_);
    if (root_bound_ > best_value_) dfs(0, 0);
    GapResult r;
    r.status = stopped_ ? SolveStatus::Feasible : SolveStatus::Optimal;
    r.value = best_value_;
    // on a limit: the largest bound of the nodes left open (each bounds its subtree)
    r.upper_bound = stopped_ ? std::max(std::min(open_bound_, root_bound_), best_value_) : best_value_;
    r.root_bound = root_bound_;
    r.assignment = best_;
    r.nodes = nodes_;
    r.seconds = seconds_since(t0_);
    return r;
  }

 private:
  // items by efficiency, each into the allowed knapsack where it fits with the least weight
  void greedy() {
    std::vector<int> a(static_cast<std::size_t>(n_), -1);
    std::vector<std::int64_t> res = g_.capacities;
    fill(a, res);
    offer(a);
  }

  // completes `a` greedily: the items left out, by efficiency, into the allowed knapsack where
  // they fit with the least weight
  void fill(std::vector<int>& a, std::vector<std::int64_t>& res) const {
    for (int i : order_) {
      if (a[static_cast<std::size_t>(i)] >= 0 || g_.profits[static_cast<std::size_t>(i)] == 0) continue;
      int bj = -1;
      for (int j = 0; j < m_; ++j) {
        if (!g_.may_assign(i, j) || g_.weight(i, j) > res[static_cast<std::size_t>(j)]) continue;
        if (bj < 0 || g_.weight(i, j) < g_.weight(i, bj)) bj = j;
      }
      if (bj < 0) continue;
      a[static_cast<std::size_t>(i)] = bj;
      res[static_cast<std::size_t>(bj)] -= g_.weight(i, bj);
    }
  }

  // takes `a` as the incumbent if it is better
  void offer(const std::vector<int>& a) {
    std::int64_t v = 0;
    for (int i = 0; i < n_; ++i) {
      if (a[static_cast<std::size_t>(i)] >= 0) v += g_.profits[static_cast<std::size_t>(i)];
    }
    if (v > best_value_ || best_.empty()) {
      best_value_ = v;
      best_ = a;
    }
  }

  // a lagrangian LP solution made feasible: each item whole in one of the knapsacks whose LP
  // took it whole (the largest share, then the least weight), capacities respected, then filled
  void repair(const std::vector<double>& x) {
    std::vector<int> a(static_cast<std::size_t>(n_), -1);
    std::vector<std::int64_t> res = g_.capacities;
    for (int i : order_) {
      int bj = -1;
      for (int j = 0; j < m_; ++j) {
        const double v = x[static_cast<std::size_t>(i) * static_cast<std::size_t>(m_) + static_cast<std::size_t>(j)];
        if (v < 0.999 || g_.weight(i, j) > res[static_cast<std::size_t>(j)]) continue;
        if (bj < 0 || g_.weight(i, j) < g_.weight(i, bj)) bj = j;
      }
      if (bj < 0) continue;
      a[static_cast<std::size_t>(i)] = bj;
      res[static_cast<std::size_t>(bj)] -= g_.weight(i, bj);
    }
    fill(a, res);
    offer(a);
  }

  // profit so far plus the rounded-down Dantzig value of the surrogate knapsack of the free
  // items (one knapsack of capacity sum_j r_j, item i weighing its least w_ij where it fits)
  std::int64_t surrogate(int depth, std::int64_t value) {
    std::int64_t cap = 0;
    for (std::int64_t r : residual_) cap += r;
    items_.clear();
    for (int k = depth; k < n_; ++k) {
      const int i = order_[static_cast<std::size_t>(k)];
      const std::int64_t p = g_.profits[static_cast<std::size_t>(i)];
      if (p == 0) continue;
      std::int64_t w = -1;
      for (int j = 0; j < m_; ++j) {
        if (!g_.may_assign(i, j) || g_.weight(i, j) > residual_[static_cast<std::size_t>(j)]) continue;
        if (w < 0 || g_.weight(i, j) < w) w = g_.weight(i, j);
      }
      if (w >= 0) items_.push_back({p, w});
    }
    std::sort(items_.begin(), items_.end(), [](const Item& a, const Item& b) {
      // a.p / a.w > b.p / b.w without division (weights may be 0)
      return static_cast<Wide>(a.p) * b.w > static_cast<Wide>(b.p) * a.w;
    });
    std::int64_t total = value;
    for (const Item& it : items_) {
      if (it.w <= cap) {
        cap -= it.w;
        total += it.p;
      } else {
        // the fraction of the break item, rounded down
        total += static_cast<std::int64_t>(static_cast<Wide>(it.p) * cap / it.w);
        break;
      }
    }
    return total;
  }

  // the bound of a node: the lagrangian with the root's multipliers (when on), then the
  // surrogate; the smaller. With `stop_at` the surrogate is skipped once the lagrangian prunes.
  std::int64_t bound(int depth, std::int64_t value, std::optional<std::int64_t> stop_at) {
    std::int64_t b = std::numeric_limits<std::int64_t>::max();
    if (use_lagrangian_) {
      b = value + floor_bound(lagrangian_.value(free_, residual_, nullptr));
      if (stop_at && b <= *stop_at) return b;
    }
    return std::min(b, surrogate(depth, value));
  }

  bool limit_hit() {
    if (o_.node_limit > 0 && nodes_ >= o_.node_limit) return true;
    if (o_.time_limit_seconds > 0.0 && (nodes_ & 1023) == 0 && seconds_since(t0_) > o_.time_limit_seconds) return true;
    return false;
  }

  // a node left unexplored by the limit: its bound joins the bound of the open nodes
  void leave_open(int depth, std::int64_t value) { open_bound_ = std::max(open_bound_, bound(depth, value, std::nullopt)); }

  void dfs(int depth, std::int64_t value) {
    if (stopped_ || limit_hit()) {
      stopped_ = true;
      leave_open(depth, value);
      return;
    }
    ++nodes_;
    if (value > best_value_) {
      best_value_ = value;
      best_ = current_;
    }
    if (depth == n_) return;
    if (bound(depth, value, best_value_) <= best_value_) return;
    const int i = order_[static_cast<std::size_t>(depth)];
    const std::int64_t p = g_.profits[static_cast<std::size_t>(i)];
    // knapsacks it fits, cheapest first
    std::vector<int> fits;
    if (p > 0) {
      for (int j = 0; j < m_; ++j) {
        if (g_.may_assign(i, j) && g_.weight(i, j) <= residual_[static_cast<std::size_t>(j)]) fits.push_back(j);
      }
      std::stable_sort(fits.begin(), fits.end(), [&](int a, int b) { return g_.weight(i, a) < g_.weight(i, b); });
    }
    free_[static_cast<std::size_t>(i)] = 0;
    for (int j : fits) {
      residual_[static_cast<std::size_t>(j)] -= g_.weight(i, j);
      current_[static_cast<std::size_t>(i)] = j;
      dfs(depth + 1, value + p);
      current_[static_cast<std::size_t>(i)] = -1;
      residual_[static_cast<std::size_t>(j)] += g_.weight(i, j);
    }
    dfs(depth + 1, value);
    free_[static_cast<std::size_t>(i)] = 1;
  }

  struct Item {
    std::int64_t p;
    std::int64_t w;
  };

  const GapInstance& g_;
  const GapOptions& o_;
  Clock::time_point t0_;
  Lagrangian lagrangian_;
  bool use_lagrangian_ = false;
  int n_ = 0;
  int m_ = 0;
  std::vector<int> order_;
  std::vector<std::int64_t> residual_;
  std::vector<int> current_;
  std::vector<int> best_;
  std::vector<char> free_;  // the item is not yet decided at this node
  std::vector<Item> items_;
  std::int64_t best_value_ = 0;
  std::int64_t root_bound_ = 0;
  std::int64_t open_bound_ = 0;
  std::optional<std::int64_t> known_bound_;  // a bound proven by someone else (seed)
  std::int64_t nodes_ = 0;
  bool stopped_ = false;
};

// the profit of an assignment
std::int64_t gap_value(const GapInstance& g, const std::vector<int>& assignment) {
  std::int64_t v = 0;
  for (int i = 0; i < g.items(); ++i) {
    if (assignment[static_cast<std::size_t>(i)] >= 0) v += g.profits[static_cast<std::size_t>(i)];
  }
  return v;
}

}  // namespace

void GapOptions::validate() const {
  if (node_limit < 0) throw Error("gap options: node_limit must be >= 0");
  if (lagrangian_iterations < 0) throw Error("gap options: lagrangian_iterations must be >= 0");
  if (integer_iterations < 0) throw Error("gap options: integer_iterations must be >= 0");
  mkp.validate();
  if (!(time_limit_seconds >= 0.0) || !std::isfinite(time_limit_seconds)) {
    throw Error("gap options: time_limit_seconds must be a finite number >= 0");
  }
}

void validate(const GapInstance& g) {
  const std::size_t n = g.profits.size(), m = g.capacities.size();
  if (g.weights.size() != n * m) {
    throw Error("gap instance: weights has " + std::to_string(g.weights.size()) + " entries, items x knapsacks = " +
                std::to_string(n * m));
  }
  if (!g.allowed.empty() && g.allowed.size() != n * m) {
    throw Error("gap instance: allowed has " + std::to_string(g.allowed.size()) + " entries, items x knapsacks = " +
                std::to_string(n * m));
  }
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max() / 4;
  std::int64_t sp = 0, sc = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (g.profits[i] < 0) throw Error("gap instance: profit of item " + std::to_string(i) + " is negative");
    if (g.profits[i] > kMax - sp) throw Error("gap instance: the sum of the profits overflows");
    sp += g.profits[i];
  }
  for (std::size_t j = 0; j < m; ++j) {
    if (g.capacities[j] < 0) throw Error("gap instance: capacity of knapsack " + std::to_string(j) + " is negative");
    if (g.capacities[j] > kMax - sc) throw Error("gap instance: the sum of the capacities overflows");
    sc += g.capacities[j];
  }
  for (std::size_t k = 0; k < g.weights.size(); ++k) {
    if (g.weights[k] < 0) {
      throw Error("gap instance: weight of item " + std::to_string(k / m) + " in knapsack " + std::to_string(k % m) +
                  " is negative");
    }
    if (g.weights[k] > kMax) throw Error("gap instance: weight of item " + std::to_string(k / m) + " is too large");
  }
}

bool gap_weights_uniform(const GapInstance& g) {
  for (int i = 0; i < g.items(); ++i) {
    std::int64_t w = -1;
    for (int j = 0; j < g.knapsacks(); ++j) {
      if (!g.may_assign(i, j)) continue;
      if (w < 0) w = g.weight(i, j);
      else if (g.weight(i, j) != w) return false;
    }
  }
  return true;
}

GapInstance mkp_to_gap(const MkpInstance& mkp) {
  GapInstance g;
  g.profits = mkp.profits;
  g.capacities = mkp.capacities;
  for (int i = 0; i < mkp.items(); ++i) {
    for (int j = 0; j < mkp.knapsacks(); ++j) {
      g.weights.push_back(mkp.weights[static_cast<std::size_t>(i)]);
      if (!mkp.allowed.empty()) g.allowed.push_back(mkp.may_assign(i, j));
    }
  }
  return g;
}

MkpInstance gap_to_mkp(const GapInstance& g) {
  if (!gap_weights_uniform(g)) throw Error("gap instance: weights depend on the knapsack, not an MKP");
  MkpInstance mkp;
  mkp.profits = g.profits;
  mkp.capacities = g.capacities;
  mkp.weights.assign(g.profits.size(), 0);
  bool restricted = false;
  mkp.allowed.assign(g.profits.size(), std::vector<bool>(g.capacities.size(), false));
  for (int i = 0; i < g.items(); ++i) {
    for (int j = 0; j < g.knapsacks(); ++j) {
      if (!g.may_assign(i, j)) {
        restricted = true;
        continue;
      }
      mkp.weights[static_cast<std::size_t>(i)] = g.weight(i, j);
      mkp.allowed[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = true;
    }
  }
  if (!restricted) mkp.allowed.clear();
  return mkp;
}

GapResult solve_gap(const GapInstance& instance, const GapOptions& options, const std::vector<int>& start) {
  validate(instance);
  options.validate();
  if (!start.empty() && !gap_is_feasible(instance, start)) throw Error("gap: the start assignment is not feasible");
  // uniform weights: the MKP solver first; if its limit stops it, this search goes on from its
  // solution and bound (both valid, the better of each kept)
  std::optional<MkpResult> mkp;
  if (options.use_mkp && gap_weights_uniform(instance)) {
    mkp = solve_mkp(gap_to_mkp(instance), options.mkp);
    if (mkp->status == SolveStatus::Optimal && (start.empty() || gap_value(instance, start) <= mkp->value)) {
      GapResult r;
      r.status = mkp->status;
      r.value = mkp->value;
      r.upper_bound = mkp->upper_bound;
      r.root_bound = mkp->upper_bound;
      r.assignment = mkp->assignment;
      r.nodes = mkp->nodes;
      r.seconds = mkp->seconds;
      r.solved_as_mkp = true;
      return r;
    }
  }
  if (instance.knapsacks() == 0 || instance.items() == 0) {
    GapResult r;
    r.assignment.assign(static_cast<std::size_t>(instance.items()), -1);
    return r;
  }
  GapSearch search(instance, options);
  if (mkp) search.seed(mkp->assignment, mkp->upper_bound);
  if (!start.empty()) search.seed(start, std::nullopt);
  GapResult r = search.run();
  if (mkp) {
    r.nodes += mkp->nodes;
    r.seconds += mkp->seconds;
    r.solved_as_mkp = true;
  }
  return r;
}

std::int64_t gap_surrogate_bound(const GapInstance& instance) {
  validate(instance);
  if (instance.knapsacks() == 0) return 0;
  const GapOptions o;
  GapSearch search(instance, o);
  return search.root_surrogate();
}

std::int64_t gap_lagrangian_bound(const GapInstance& instance, int iterations) {
  validate(instance);
  if (iterations < 0) throw Error("gap lagrangian bound: iterations must be >= 0");
  if (instance.knapsacks() == 0) return 0;
  const GapOptions o;
  GapSearch search(instance, o);
  return search.root_lagrangian(iterations);
}

GapResult solve_gap_enumerate(const GapInstance& g) {
  validate(g);
  const int n = g.items(), m = g.knapsacks();
  double count = std::pow(static_cast<double>(m + 1), n);
  if (count > 1e7) throw Error("gap enumeration: (m + 1)^n = " + std::to_string(count) + " assignments, at most 10^7");
  const auto t0 = Clock::now();
  GapResult best;
  best.assignment.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> a(static_cast<std::size_t>(n), -1);
  // odometer over a_i in {-1, 0, .., m-1}
  while (true) {
    ++best.nodes;
    if (gap_is_feasible(g, a)) {
      std::int64_t v = 0;
      for (int i = 0; i < n; ++i) {
        if (a[static_cast<std::size_t>(i)] >= 0) v += g.profits[static_cast<std::size_t>(i)];
      }
      if (v > best.value) {
        best.value = v;
        best.assignment = a;
      }
    }
    int k = 0;
    while (k < n && a[static_cast<std::size_t>(k)] == m - 1) a[static_cast<std::size_t>(k++)] = -1;
    if (k == n) break;
    ++a[static_cast<std::size_t>(k)];
  }
  best.upper_bound = best.value;
  best.seconds = seconds_since(t0);
  return best;
}

bool gap_is_feasible(const GapInstance& g, const std::vector<int>& assignment) {
  if (assignment.size() != g.profits.size()) return false;
  std::vector<std::int64_t> load(g.capacities.size(), 0);
  for (int i = 0; i < g.items(); ++i) {
    const int j = assignment[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    if (j >= g.knapsacks() || !g.may_assign(i, j)) return false;
    load[static_cast<std::size_t>(j)] += g.weight(i, j);
  }
  for (std::size_t j = 0; j < load.size(); ++j) {
    if (load[j] > g.capacities[j]) return false;
  }
  return true;
}

}  // namespace dta::solvers
