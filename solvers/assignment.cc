#include "solvers/assignment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <string>

#include <sys/mman.h>

#include "model/error.h"

namespace dta::solvers {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// largest cost magnitude accepted: keeps every sum of potentials far from overflow
constexpr double kMaxAbsCost = 1e100;
// the relative distance between the certified bound and the assignment's cost below which the
// assignment counts as proven optimal (the cost itself is a rounded sum)
constexpr double kCertifyTolerance = 1e-9;

// The core: n rows <= m columns, row-major costs (stride m), minimisation of the costs (of
// their negatives when kNegate: a maximisation solved without copying the matrix), +inf marks
// a forbidden pair. x: row -> column, y: column -> row, v: column potentials. Every assigned
// row i keeps x[i] as a column of least reduced cost c_ij - v_j (its dual u_i is that reduced
// cost), so the duals stay feasible throughout; free columns keep v_j = 0 when n < m.
template <bool kNegate>
class JvSolver {
 public:
  JvSolver(const double* cost, int n, int m)
      : c_(cost), n_(n), m_(m), x_(static_cast<std::size_t>(n), -1), y_(static_cast<std::size_t>(m), -1),
        v_(static_cast<std::size_t>(m), 0.0) {}

  // runs all phases; false if no complete assignment exists
  bool solve(const AssignmentOptions& options) {
    std::vector<int> free_rows;
    free_rows.reserve(static_cast<std::size_t>(n_));
    if (options.column_reduction && n_ == m_) {
      if (!column_reduction(free_rows)) return false;
    } else {
      for (int i = 0; i < n_; ++i) free_rows.push_back(i);
    }
    for (int pass = 0; pass < options.row_reduction_passes && !free_rows.empty(); ++pass) {
      if (!augmenting_row_reduction(free_rows)) return false;
    }
    d_.resize(static_cast<std::size_t>(m_));
    pred_.resize(static_cast<std::size_t>(m_));
    cols_.resize(static_cast<std::size_t>(m_));
    for (int f : free_rows) {
      if (!augment(f)) return false;
    }
    return true;
  }

  const std::vector<int>& row_to_col() const { return x_; }
  const std::vector<int>& col_to_row() const { return y_; }
  const std::vector<double>& col_potentials() const { return v_; }
  const double* row(int i) const { return c_ + static_cast<std::size_t>(i) * static_cast<std::size_t>(m_); }
  // the cost minimised at (row(i), j)
  static double at(const double* ci, int j) {
    if constexpr (kNegate) {
      return -ci[j];
    } else {
      return ci[j];
    }
  }
  double cost(int i, int j) const { return at(row(i), j); }

 private:
  // phase 1 (square): v_j = min_i c_ij, each column offered to its cheapest row, then every
  // row holding exactly one column lowers that column's potential to its second-best margin
  bool column_reduction(std::vector<int>& free_rows) {
    std::vector<int> argmin(static_cast<std::size_t>(m_), -1);
    std::fill(v_.begin(), v_.end(), kInf);
    // row-major sweep: the column minima in one pass over contiguous memory
    for (int i = 0; i < n_; ++i) {
      const double* ci = row(i);
      double* v = v_.data();
      int* a = argmin.data();
      for (int j = 0; j < m_; ++j) {
        if (at(ci, j) < v[j]) {
          v[j] = at(ci, j);
          a[j] = i;
        }
      }
    }
    std::vector<int> matches(static_cast<std::size_t>(n_), 0);
    for (int j = m_ - 1; j >= 0; --j) {
      const int i = argmin[static_cast<std::size_t>(j)];
      if (i < 0) return false;  // a column with every pair forbidden
      if (++matches[static_cast<std::size_t>(i)] == 1) {
        x_[static_cast<std::size_t>(i)] = j;
        y_[static_cast<std::size_t>(j)] = i;
      }
    }
    // reduction transfer and the list of free rows
    for (int i = 0; i < n_; ++i) {
      const int count = matches[static_cast<std::size_t>(i)];
      if (count == 0) {
        free_rows.push_back(i);
      } else if (count == 1) {
        const int j1 = x_[static_cast<std::size_t>(i)];
        const double* ci = row(i);
        const double* v = v_.data();
        double mu = kInf;
        for (int j = 0; j < m_; ++j) {
          if (j != j1) mu = std::min(mu, at(ci, j) - v[j]);
        }
        if (mu < kInf) v_[static_cast<std::size_t>(j1)] -= mu;
      }
    }
    return true;
  }

  // phase 2: each free row takes its least reduced-cost column j1, lowering v_j1 by the gap to
  // its second best (so it stays the best); the row displaced from j1 is processed at once when
  // the gap was positive, or left for the next pass (or the shortest-path phase) on a tie
  bool augmenting_row_reduction(std::vector<int>& free_rows) {
    const int listed = static_cast<int>(free_rows.size());
    int next = 0;
    int kept = 0;
    // a bound on the work of a pass (real costs can make the gaps tiny)
    long long budget = 8LL * static_cast<long long>(n_) + 64;
    while (next < listed) {
      if (--budget < 0) {
        while (next < listed) free_rows[static_cast<std::size_t>(kept++)] = free_rows[static_cast<std::size_t>(next++)];
        break;
      }
      const int i = free_rows[static_cast<std::size_t>(next++)];
      const double* ci = row(i);
      const double* v = v_.data();
      // least and second least reduced cost of row i
      double u1 = kInf;
      double u2 = kInf;
      int j1 = -1;
      int j2 = -1;
      for (int j = 0; j < m_; ++j) {
        const double h = at(ci, j) - v[j];
        if (h < u2) {
          if (h < u1) {
            u2 = u1;
            j2 = j1;
            u1 = h;
            j1 = j;
          } else {
            u2 = h;
            j2 = j;
          }
        }
      }
      if (j1 < 0) return false;  // a row with every pair forbidden
      int i0 = y_[static_cast<std::size_t>(j1)];
      const bool gap = u1 < u2 && u2 < kInf;
      if (gap) {
        v_[static_cast<std::size_t>(j1)] -= u2 - u1;
      } else if (i0 >= 0 && j2 >= 0) {
        // a tie: take the second column instead, which may be free
        j1 = j2;
        i0 = y_[static_cast<std::size_t>(j1)];
      }
      if (i0 >= 0) x_[static_cast<std::size_t>(i0)] = -1;
      x_[static_cast<std::size_t>(i)] = j1;
      y_[static_cast<std::size_t>(j1)] = i;
      if (i0 >= 0) {
        if (gap) {
          free_rows[static_cast<std::size_t>(--next)] = i0;
        } else {
          free_rows[static_cast<std::size_t>(kept++)] = i0;
        }
      }
    }
    free_rows.resize(static_cast<std::size_t>(kept));
    return true;
  }

  // phase 3: Dijkstra from free row f over reduced costs; cols_ is partitioned into
  // [0, lo) scanned, [lo, up) at the current minimum distance, [up, m) still to reach
  bool augment(int f) {
    double* d = d_.data();
    int* pred = pred_.data();
    int* cols = cols_.data();
    double* v = v_.data();
    const int* y = y_.data();
    {
      const double* cf = row(f);
      for (int j = 0; j < m_; ++j) {
        d[j] = at(cf, j) - v[j];
        pred[j] = f;
        cols[j] = j;
      }
    }
    int lo = 0;
    int up = 0;
    int last = 0;
    int sink = -1;
    double dmin = 0.0;
    while (sink < 0) {
      if (lo == up) {
        // next minimum distance among the columns not yet reached
        last = lo;
        dmin = kInf;
        for (int k = up; k < m_; ++k) {
          const int j = cols[k];
          const double h = d[j];
          if (h <= dmin) {
            if (h < dmin) {
              up = lo;
              dmin = h;
            }
            cols[k] = cols[up];
            cols[up++] = j;
          }
        }
        if (dmin == kInf) return false;  // no augmenting path: no complete assignment
        for (int k = lo; k < up; ++k) {
          if (y[cols[k]] < 0) {
            sink = cols[k];
            break;
          }
        }
        if (sink >= 0) break;
      }
      // scan the row assigned to one column at the minimum distance
      const int j1 = cols[lo++];
      const int i = y[j1];
      const double* ci = row(i);
      const double h = at(ci, j1) - v[j1] - dmin;
      for (int k = up; k < m_; ++k) {
        const int j = cols[k];
        double dj = at(ci, j) - v[j] - h;
        if (dj < d[j]) {
          pred[j] = i;
          if (dj <= dmin) {
            // reduced costs are >= 0, so anything below dmin is rounding
            dj = dmin;
            if (y[j] < 0) {
              d[j] = dj;
              sink = j;
              break;
            }
            cols[k] = cols[up];
            cols[up++] = j;
          }
          d[j] = dj;
        }
      }
    }
    // potentials of the scanned columns
    for (int k = 0; k < last; ++k) {
      const int j = cols[k];
      v[j] += d[j] - dmin;
    }
    // flip the path
    int j = sink;
    while (true) {
      const int i = pred[j];
      y_[static_cast<std::size_t>(j)] = i;
      const int next = x_[static_cast<std::size_t>(i)];
      x_[static_cast<std::size_t>(i)] = j;
      if (i == f) break;
      j = next;
    }
    return true;
  }

  const double* c_;
  int n_;
  int m_;
  std::vector<int> x_;
  std::vector<int> y_;
  std::vector<double> v_;
  std::vector<double> d_;
  std::vector<int> pred_;
  std::vector<int> cols_;
};

// TwoSum: the exact rounding error of s = fl(a + b), so that s + error == a + b exactly. Needs
// IEEE arithmetic with no fused multiply-add contraction (the build sets -ffp-contract=off).
double sum_error(double a, double b, double s) {
  const double b_part = s - a;
  return (a - (s - b_part)) + (b - b_part);
}

// a + b rounded towards -infinity: the nearest double, stepped down when rounding went up
double add_down(double a, double b) {
  const double s = a + b;
  if (!std::isfinite(s)) return s;
  return sum_error(a, b, s) < 0.0 ? std::nextafter(s, -kInf) : s;
}

// The certificate of a minimisation, n rows <= m columns. Whatever rounding did to the column
// potentials v, the duals made here satisfy the dual constraints in exact arithmetic:
//   v_j <= 0 where a column may stay free (n < m), and
//   u_i <= min over allowed j of (c_ij - v_j), exactly,
// so by weak duality their sum, rounded down, is at most the true minimum. It is returned.
// One pass a row: rounding to nearest is monotone, so the exact minimum of c_ij - v_j is among
// the columns whose rounded difference is the least; that least value stands as u_i unless one
// of those differences was rounded up, and then the next double below it does. Only a new least
// or a tie pays for the rounding test, so a row costs a subtraction and a compare per column.
template <class Solver>
double certify(const Solver& solver, int n, int m, std::vector<double>& u, std::vector<double>& v) {
  if (n < m) {
    for (double& vj : v) vj = std::min(vj, 0.0);
  }
  u.assign(static_cast<std::size_t>(n), kInf);
  const double* column_dual = v.data();
  for (int i = 0; i < n; ++i) {
    const double* row = solver.row(i);
    double least = kInf;
    bool least_rounded_up = false;
    for (int j = 0; j < m; ++j) {
      const double cij = Solver::at(row, j);
      const double d = cij - column_dual[j];
      if (d <= least && d < kInf) {
        const bool up = sum_error(cij, -column_dual[j], d) < 0.0;  // d overstates c_ij - v_j
        least_rounded_up = d < least ? up : (least_rounded_up || up);
        least = d;
      }
    }
    u[static_cast<std::size_t>(i)] = least_rounded_up ? std::nextafter(least, -kInf) : least;
  }
  double total = 0.0;
  for (double ui : u) total = add_down(total, ui);
  for (double vj : v) total = add_down(total, vj);
  return total;
}

// Column potentials recomputed from the assignment x alone, for when the solver's potentials
// have lost the optimum's precision (costs many magnitudes apart: a potential near 1e100
// cannot hold a difference of 1). v_j is the shortest distance to column j in the exchange
// graph: a source joined to every column by length 0 (so v_j <= 0), and for each row i holding
// column a, an arc a -> j of length c_ij - c_ia. An optimal assignment leaves no negative
// cycle, so the distances satisfy v_j <= v_a + c_ij - c_ia: with u_i = c_ia - v_a, every dual
// constraint. Bellman-Ford rounds over all arcs, at most `rounds`; rounding in the lengths can
// only cost tightness, never validity, since certify() repairs the result.
template <class Solver>
void potentials_from_assignment(const Solver& solver, int n, int m, const std::vector<int>& x, int rounds,
                                std::vector<double>& v) {
  v.assign(static_cast<std::size_t>(m), 0.0);
  for (int round = 0; round < rounds; ++round) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      const double* row = solver.row(i);
      const int a = x[static_cast<std::size_t>(i)];
      const double cia = Solver::at(row, a);
      const double va = v[static_cast<std::size_t>(a)];
      for (int j = 0; j < m; ++j) {
        const double cij = Solver::at(row, j);
        if (cij == kInf) continue;
        const double through = va + (cij - cia);
        if (through < v[static_cast<std::size_t>(j)]) {
          v[static_cast<std::size_t>(j)] = through;
          changed = true;
        }
      }
    }
    if (!changed) return;
  }
}

// runs the core; x: row -> column, u, v: exactly feasible duals of the minimised costs, bound:
// their objective (a lower bound on the minimum), certified: the bound meets the assignment's
// cost to within kCertifyTolerance of the costs' magnitude
struct CoreResult {
  bool feasible = false;
  bool certified = false;
  double bound = 0.0;
};

template <bool kNegate>
CoreResult solve_core(const double* c, int n, int m, const AssignmentOptions& options, std::vector<int>& x,
                      std::vector<double>& u, std::vector<double>& v) {
  JvSolver<kNegate> solver(c, n, m);
  CoreResult out;
  if (n > 0 && !solver.solve(options)) return out;
  out.feasible = true;
  x = solver.row_to_col();
  v = solver.col_potentials();
  double value = 0.0;
  double magnitude = 0.0;
  for (int i = 0; i < n; ++i) {
    const double cia = solver.cost(i, x[static_cast<std::size_t>(i)]);
    value += cia;
    magnitude += std::fabs(cia);
  }
  const double tolerance = kCertifyTolerance * std::max(1.0, magnitude);
  out.bound = certify(solver, n, m, u, v);
  if (out.bound < value - tolerance) {
    // the solver's potentials are too coarse for this matrix: derive them from the assignment
    // (work bounded to about 2^30 arc visits; past that the better of the two bounds stands)
    const double arcs = std::max(1.0, static_cast<double>(n) * static_cast<double>(m));
    const int rounds = static_cast<int>(std::clamp(std::ldexp(1.0, 30) / arcs, 2.0, static_cast<double>(m) + 1.0));
    std::vector<double> u_exchange;
    std::vector<double> v_exchange;
    potentials_from_assignment(solver, n, m, x, rounds, v_exchange);
    const double exchange_bound = certify(solver, n, m, u_exchange, v_exchange);
    if (exchange_bound > out.bound) {
      out.bound = exchange_bound;
      u = std::move(u_exchange);
      v = std::move(v_exchange);
    }
  }
  out.certified = out.bound >= value - tolerance;
  return out;
}

// the working copy of the matrix. A matrix of at least one huge page (2 MB) goes on 2 MB
// boundaries with transparent huge pages requested: far fewer page faults when it is copied.
// A smaller one is a plain allocation: rounding it up to 2 MB cost a map and an unmap of the
// kernel on every call, which dominated the many small solves of the planner and the tests
struct FreeDeleter {
  void operator()(double* p) const { std::free(p); }
};
std::unique_ptr<double[], FreeDeleter> allocate_matrix(std::size_t cells) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t bytes = std::max<std::size_t>(cells * sizeof(double), sizeof(double));
  if (bytes < kHuge) {
    auto* small = static_cast<double*>(std::malloc(bytes));
    if (small == nullptr) throw std::bad_alloc();
    return std::unique_ptr<double[], FreeDeleter>(small);
  }
  const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
  auto* p = static_cast<double*>(std::aligned_alloc(kHuge, rounded));
  if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(p, rounded, MADV_HUGEPAGE);
#endif
  return std::unique_ptr<double[], FreeDeleter>(p);
}

void validate_instance(const AssignmentInstance& a) {
  if (a.rows < 0 || a.cols < 0) {
    throw Error("assignment: rows and cols must be >= 0, got " + std::to_string(a.rows) + " x " + std::to_string(a.cols));
  }
  const std::size_t cells = static_cast<std::size_t>(a.rows) * static_cast<std::size_t>(a.cols);
  if (a.cost.size() != cells) {
    throw Error("assignment: cost has " + std::to_string(a.cost.size()) + " entries, expected rows * cols = " +
                std::to_string(cells));
  }
  if (!a.forbidden.empty() && a.forbidden.size() != cells) {
    throw Error("assignment: forbidden has " + std::to_string(a.forbidden.size()) +
                " entries, expected 0 or rows * cols = " + std::to_string(cells));
  }
  for (std::size_t k = 0; k < cells; ++k) {
    if (!a.forbidden.empty() && a.forbidden[k]) continue;
    const double c = a.cost[k];
    if (!std::isfinite(c) || std::fabs(c) > kMaxAbsCost) {
      throw Error("assignment: cost at row " + std::to_string(k / static_cast<std::size_t>(a.cols)) + ", column " +
                  std::to_string(k % static_cast<std::size_t>(a.cols)) + " is " + std::to_string(c) +
                  " (must be finite, at most 1e100 in magnitude)");
    }
  }
}

}  // namespace

void AssignmentOptions::validate() const {
  if (row_reduction_passes < 0 || row_reduction_passes > 10) {
    throw Error("AssignmentOptions.row_reduction_passes must be in [0, 10], got " + std::to_string(row_reduction_passes));
  }
}

AssignmentResult solve_assignment(const AssignmentInstance& instance, const AssignmentOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_instance(instance);

  AssignmentResult result;
  const int rows = instance.rows;
  const int cols = instance.cols;
  const bool transpose = rows > cols;
  const int n = transpose ? cols : rows;
  const int m = transpose ? rows : cols;
  const double sign = instance.maximize ? -1.0 : 1.0;

  // the working matrix: n x m row-major, minimisation, +inf on forbidden pairs; the instance's
  // own storage when no transpose and no forbidden pair ask for a copy (a maximisation then
  // negates on the fly)
  std::vector<int> x;
  std::vector<double> u;
  std::vector<double> v;
  CoreResult core;
  if (n == 0 || (!transpose && instance.forbidden.empty())) {
    core = instance.maximize ? solve_core<true>(instance.cost.data(), n, m, options, x, u, v)
                                 : solve_core<false>(instance.cost.data(), n, m, options, x, u, v);
  } else {
    const std::unique_ptr<double[], FreeDeleter> work =
        allocate_matrix(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
    const bool has_forbidden = !instance.forbidden.empty();
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < cols; ++k) {
        const std::size_t src = static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(k);
        const std::size_t dst = transpose ? static_cast<std::size_t>(k) * static_cast<std::size_t>(m) + static_cast<std::size_t>(r)
                                          : src;
        work[dst] = has_forbidden && instance.forbidden[src] ? kInf : sign * instance.cost[src];
      }
    }
    core = solve_core<false>(work.get(), n, m, options, x, u, v);
  }

  result.row_to_col.assign(static_cast<std::size_t>(rows), -1);
  result.col_to_row.assign(static_cast<std::size_t>(cols), -1);
  if (!core.feasible) {
    result.status = SolveStatus::Infeasible;
  } else {
    result.status = core.certified ? SolveStatus::Optimal : SolveStatus::Feasible;
    result.dual_bound = sign * core.bound;
    // back to the instance's orientation and sense
    std::vector<double>& side_n = transpose ? result.col_duals : result.row_duals;
    std::vector<double>& side_m = transpose ? result.row_duals : result.col_duals;
    side_n.resize(static_cast<std::size_t>(n));
    side_m.resize(static_cast<std::size_t>(m));
    for (int i = 0; i < n; ++i) side_n[static_cast<std::size_t>(i)] = sign * u[static_cast<std::size_t>(i)];
    for (int j = 0; j < m; ++j) side_m[static_cast<std::size_t>(j)] = sign * v[static_cast<std::size_t>(j)];
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      const int j = x[static_cast<std::size_t>(i)];
      const int r = transpose ? j : i;
      const int k = transpose ? i : j;
      result.row_to_col[static_cast<std::size_t>(r)] = k;
      result.col_to_row[static_cast<std::size_t>(k)] = r;
      total += instance.at(r, k);
    }
    result.total_cost = total;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace dta::solvers
