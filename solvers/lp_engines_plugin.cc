// The LP-engines plugin (solvers/lp_engines.h): Ipopt for solve_lp and Clp for the
// column-generation master, built as libdta_lp_engines.so and loaded on first use, so that
// programs map Ipopt, Clp and their dependencies only when they solve an LP. Nothing here
// throws across the plugin boundary: failures come back as an outcome and a message.
#include <ClpSimplex.hpp>
#include <CoinFinite.hpp>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "solvers/lp_engines.h"

namespace dta::solvers::lp_plugin {
namespace {

// Ipopt reads any bound beyond +-1e19 as infinite
constexpr double kIpoptInf = 1e20;

double to_ipopt_bound(double b) { return std::isinf(b) ? (b > 0 ? kIpoptInf : -kIpoptInf) : b; }

// The LP as Ipopt's TNLP: min s * objective . x with s = -1 for a maximisation; constant
// gradient, constant Jacobian A, zero Hessian. Nothing here throws (plain array copies).
class LpTnlp : public Ipopt::TNLP {
 public:
  LpTnlp(const SparseLp& lp, LpSolution& out)
      : lp_(lp), out_(out), sign_(lp.maximize ? -1.0 : 1.0) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = lp_.cols;
    m = lp_.rows;
    nnz_jac_g = static_cast<Ipopt::Index>(lp_.entries.size());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    for (Ipopt::Index k = 0; k < n; ++k) {
      x_l[k] = to_ipopt_bound(lp_.col_lower[static_cast<std::size_t>(k)]);
      x_u[k] = to_ipopt_bound(lp_.col_upper[static_cast<std::size_t>(k)]);
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = to_ipopt_bound(lp_.row_lower[static_cast<std::size_t>(r)]);
      g_u[r] = to_ipopt_bound(lp_.row_upper[static_cast<std::size_t>(r)]);
    }
    return true;
  }

  // start at the point of the box nearest to 0 (Ipopt moves it inside)
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) {
      for (Ipopt::Index k = 0; k < n; ++k) {
        x[k] = std::clamp(0.0, lp_.col_lower[static_cast<std::size_t>(k)],
                          lp_.col_upper[static_cast<std::size_t>(k)]);
      }
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    double f = 0.0;
    for (Ipopt::Index k = 0; k < n; ++k) f += lp_.objective[static_cast<std::size_t>(k)] * x[k];
    obj_value = sign_ * f;
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* grad_f) override {
    for (Ipopt::Index k = 0; k < n; ++k)
      grad_f[k] = sign_ * lp_.objective[static_cast<std::size_t>(k)];
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    std::fill(g, g + m, 0.0);
    for (const SparseLp::Entry& e : lp_.entries) g[e.row] += e.value * x[e.col];
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index k = 0; k < nele_jac; ++k) {
        iRow[k] = lp_.entries[static_cast<std::size_t>(k)].row;
        jCol[k] = lp_.entries[static_cast<std::size_t>(k)].col;
      }
    } else {
      for (Ipopt::Index k = 0; k < nele_jac; ++k)
        values[k] = lp_.entries[static_cast<std::size_t>(k)].value;
    }
    return true;
  }

  // the Hessian of the Lagrangian of an LP is zero: no entries
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index*, Ipopt::Index*,
              Ipopt::Number*) override {
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    out_.x.assign(x, x + n);
    // Ipopt's multipliers belong to min s * f; -s * lambda is the shadow price of the stated
    // objective
    out_.row_duals.resize(static_cast<std::size_t>(m));
    for (Ipopt::Index r = 0; r < m; ++r)
      out_.row_duals[static_cast<std::size_t>(r)] = -sign_ * lambda[r];
    double f = 0.0;
    for (Ipopt::Index k = 0; k < n; ++k) f += lp_.objective[static_cast<std::size_t>(k)] * x[k];
    out_.objective = f;
  }

 private:
  const SparseLp& lp_;
  LpSolution& out_;
  double sign_;
};

IpoptOutcome solve_with_ipopt(const SparseLp& lp, const IpoptOptions& options, LpSolution& out,
                              std::string& message) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  // silence: no banner, no iteration log, no options file read from the working folder
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", std::max(options.tolerance, 1e-12));
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetNumericValue("max_cpu_time", options.time_limit);
  // an LP: constant constraint Jacobians and Hessian
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("mehrotra_algorithm", "yes");
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {
    message = "Ipopt: initialisation failed";
    return IpoptOutcome::Failed;
  }

  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new LpTnlp(lp, out);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  IpoptOutcome outcome = IpoptOutcome::Failed;
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      outcome = IpoptOutcome::Optimal;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      outcome = IpoptOutcome::Infeasible;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::Restoration_Failed:
    case Ipopt::Feasible_Point_Found:
    case Ipopt::User_Requested_Stop:
    case Ipopt::Diverging_Iterates:
    case Ipopt::Error_In_Step_Computation:
      outcome = IpoptOutcome::Feasible;
      break;
    default:
      message = "Ipopt failed with status " + std::to_string(static_cast<int>(status));
      return IpoptOutcome::Failed;
  }
  if (out.x.size() != static_cast<std::size_t>(lp.cols)) {
    message =
        "Ipopt returned no solution (status " + std::to_string(static_cast<int>(status)) + ")";
    return IpoptOutcome::Failed;
  }
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    out.iterations = stats->IterationCount();
  }
  return outcome;
}

// the master as a Clp simplex: rows sum a x <= 1, maximisation, log silenced
class ClpMaster final : public DwMaster {
 public:
  explicit ClpMaster(int rows) {
    lp_.setLogLevel(0);
    lp_.resize(rows, 0);
    for (int r = 0; r < rows; ++r) {
      lp_.setRowLower(r, -COIN_DBL_MAX);
      lp_.setRowUpper(r, 1.0);
    }
    lp_.setOptimizationDirection(-1.0);
  }

  void add_column(int count, const int* rows, const double* coefficients, double profit) override {
    if (coefficients == nullptr) {
      ones_.assign(static_cast<std::size_t>(count), 1.0);
      coefficients = ones_.data();
    }
    lp_.addColumn(count, rows, coefficients, 0.0, 1.0, profit);
  }

  bool solve() override {
    lp_.primal();
    return lp_.isProvenOptimal();
  }

  double value() const override { return lp_.objectiveValue(); }
  double dual(int row) const override { return lp_.dualRowSolution()[row]; }
  double x(int column) const override { return lp_.primalColumnSolution()[column]; }

 private:
  ClpSimplex lp_;
  std::vector<double> ones_;
};

class PluginEngines final : public Engines {
 public:
  IpoptOutcome solve_lp(const SparseLp& lp, const IpoptOptions& options, LpSolution& out,
                        std::string& message) const override {
    try {
      return solve_with_ipopt(lp, options, out, message);
    } catch (const std::exception& e) {
      message = std::string("Ipopt: ") + e.what();
    } catch (...) {
      message = "Ipopt: unknown failure";
    }
    return IpoptOutcome::Failed;
  }

  std::unique_ptr<DwMaster> new_dw_master(int rows) const override {
    return std::make_unique<ClpMaster>(rows);
  }
};

}  // namespace
}  // namespace dta::solvers::lp_plugin

// the entry point the loader looks up (solvers/lp_engines.h): the engines if the caller was
// built against the same interface version, else null
extern "C" __attribute__((visibility("default"))) const dta::solvers::lp_plugin::Engines*
dta_lp_engines(int abi_version) {
  static const dta::solvers::lp_plugin::PluginEngines engines;
  if (abi_version != dta::solvers::lp_plugin::kAbiVersion) return nullptr;
  return &engines;
}
