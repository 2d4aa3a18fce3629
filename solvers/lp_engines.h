// Internal to the solvers (lp_bound.cc, mkp_dw.cc, route_cg.cc); not part of the public API.
//
// The two LP engines, Ipopt (solve_lp) and Clp (the column-generation master of mkp_dw), live
// in a plugin, libdta_lp_engines.so, that is loaded on first use: linking them into every
// program would map about twenty shared libraries (Ipopt, MUMPS, scotch, LAPACK, BLAS,
// gfortran, Clp, CoinUtils, ...) at each start, most of the start-up time of a command that
// never solves an LP (docs/performance.md#start-up). The plugin is searched next to the
// running program (/proc/self/exe), next to the shared object holding this code (the Python
// module), then in the build folder it was built in; $DTA_LP_ENGINES, when set, names the one
// file to load instead. engines() throws dta::Error naming the places tried when none holds it.
//
// The plugin throws nothing: failures come back as a status and a message, and the callers
// turn them into dta::Error.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solvers/lp_bound.h"

namespace dta::solvers::lp_plugin {

// bumped whenever a class below changes; the loader refuses a plugin of another version
inline constexpr int kAbiVersion = 2;

// what an Ipopt solve ended with
enum class IpoptOutcome {
  Optimal,     // converged (or to an acceptable level)
  Feasible,    // stopped early: a limit, a stall; x is the last iterate
  Infeasible,  // Ipopt detected an infeasible problem
  Failed,      // initialisation or the solve failed outright; `message` says how
};

// the column-generation master: max sum profit_c x_c, each row sum a_rc x_c <= 1, 0 <= x_c <= 1
// (mkp_dw's columns have a_rc in {0, 1}; route_cg's ng-routes may visit a task more than once)
class DwMaster {
 public:
  virtual ~DwMaster() = default;
  // a new column with coefficients[i] (1 for each when coefficients is null) in rows[i], i <
  // count, and objective `profit`
  virtual void add_column(int count, const int* rows, const double* coefficients, double profit) = 0;
  // re-solves from the last basis (primal simplex); false if no proven optimum
  virtual bool solve() = 0;
  virtual double value() const = 0;
  virtual double dual(int row) const = 0;  // as the simplex reports it
  virtual double x(int column) const = 0;
};

class Engines {
 public:
  virtual ~Engines() = default;
  // the LP (already validated, at least one column) with Ipopt; fills x, row_duals, objective
  // and iterations of `out`
  virtual IpoptOutcome solve_lp(const SparseLp& lp, const IpoptOptions& options, LpSolution& out,
                                std::string& message) const = 0;
  // an empty master with `rows` rows, silenced
  virtual std::unique_ptr<DwMaster> new_dw_master(int rows) const = 0;
};

// the plugin's entry point, extern "C" so that dlsym finds it by this name
inline constexpr const char* kEntryPoint = "dta_lp_engines";
using EntryPoint = const Engines* (*)(int abi_version);

// the engines, loading the plugin on the first call (thread-safe); throws dta::Error when it
// cannot be found or loaded
const Engines& engines();

// The master of a column generation over packing rows (mkp_dw: items and knapsacks; route_cg:
// tasks and robots) in the plugin's simplex, with the duals as the bounds need them.
class PackingMaster {
 public:
  explicit PackingMaster(int rows) : lp_(engines().new_dw_master(rows)) {}
  // a column with coefficients[i] (1 for each when null) in rows[i]
  void add_column(const std::vector<int>& rows, const std::vector<double>* coefficients, double profit) {
    lp_->add_column(static_cast<int>(rows.size()), rows.data(), coefficients ? coefficients->data() : nullptr,
                    profit);
  }
  // re-solves from the last basis; false if the simplex did not reach an optimum
  bool solve() { return lp_->solve(); }
  double value() const { return lp_->value(); }
  // dual of row r, >= 0 for a <= row of the maximisation (the simplex may report -0 or -1e-12)
  double dual(int r) const { return lp_->dual(r) > 0.0 ? lp_->dual(r) : 0.0; }
  double x(int c) const { return lp_->x(c); }
  // after a solve: the duals of the first pi.size() rows into pi and rounded to whole multiples
  // of 1/scale into lam (the bounds are evaluated in those integers), those of the next
  // mu.size() rows into mu
  void read_duals(std::int64_t scale, std::vector<double>& pi, std::vector<std::int64_t>& lam,
                  std::vector<double>& mu) const {
    const int n = static_cast<int>(pi.size());
    for (int i = 0; i < n; ++i) {
      pi[static_cast<std::size_t>(i)] = dual(i);
      lam[static_cast<std::size_t>(i)] = std::llround(pi[static_cast<std::size_t>(i)] * static_cast<double>(scale));
    }
    for (std::size_t j = 0; j < mu.size(); ++j) mu[j] = dual(n + static_cast<int>(j));
  }

 private:
  std::unique_ptr<DwMaster> lp_;
};

}  // namespace dta::solvers::lp_plugin
