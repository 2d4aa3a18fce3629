#include "tuning/search.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>

#include "model/error.h"
#include "model/random.h"
#include "model/seed_streams.h"

namespace dta {

const std::vector<NamedValue<Algorithm>>& algorithms() {
  static const std::vector<NamedValue<Algorithm>> table = {
      {Algorithm::Bobyqa, {"bobyqa"}, "local: BOBYQA quadratic trust-region models (default)"},
      {Algorithm::Sbplx, {"sbplx"}, "local: Subplex (Nelder-Mead on subspaces)"},
      {Algorithm::Cobyla, {"cobyla"}, "local: COBYLA linear models; takes the simplex as an equality constraint"},
      {Algorithm::NelderMead, {"neldermead"}, "local: Nelder-Mead simplex (a baseline)"},
      {Algorithm::Crs2, {"crs2"}, "global: controlled random search with local mutation (CRS2-LM)"},
      {Algorithm::DirectL, {"direct-l"}, "global: DIRECT-L, deterministic, locally biased"},
      {Algorithm::Esch, {"esch"}, "global: ESCH evolutionary algorithm"},
      {Algorithm::Isres, {"isres"}, "global: ISRES evolution strategy"},
      {Algorithm::Mlsl, {"mlsl"}, "global: MLSL (low-discrepancy starts) around a local algorithm"},
      {Algorithm::Random, {"random"}, "reference: uniform random points in the box"},
  };
  return table;
}

Algorithm parse_algorithm(std::string_view name) { return lookup_name(algorithms(), name, "algorithm"); }

std::string_view to_string(Algorithm a) { return name_of(algorithms(), a); }

bool is_local(Algorithm a) {
  return a == Algorithm::Bobyqa || a == Algorithm::Sbplx || a == Algorithm::Cobyla || a == Algorithm::NelderMead;
}

void SearchOptions::validate() const {
  if (budget < 1) throw Error("search: budget must be >= 1 evaluation");
  if (!is_local(local)) {
    throw Error("search: the local algorithm must be one of bobyqa, sbplx, cobyla, neldermead (got '" +
                std::string(to_string(local)) + "')");
  }
  if (global_share) {
    if (!(*global_share > 0.0 && *global_share < 1.0)) throw Error("search: global_share must lie in (0, 1)");
    if (is_local(algorithm) || algorithm == Algorithm::Random) {
      throw Error("search: a global-then-local schedule needs a global first algorithm (crs2, direct-l, esch, isres, "
                  "mlsl), not '" + std::string(to_string(algorithm)) + "'");
    }
  }
}

void SearchProblem::validate() const {
  const std::size_t n = lower.size();
  if (n == 0) throw Error("search: the problem has no free variable");
  if (upper.size() != n || x0.size() != n || step.size() != n) throw Error("search: bounds, x0 and step differ in size");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(lower[i] < upper[i])) throw Error("search: variable " + std::to_string(i) + " has lower >= upper");
    if (!(x0[i] >= lower[i] && x0[i] <= upper[i])) throw Error("search: x0 lies outside the box");
    if (!(step[i] > 0.0)) throw Error("search: initial steps must be > 0");
  }
  if (!objective) throw Error("search: no objective");
}

namespace {

nlopt::algorithm nlopt_code(Algorithm a) {
  switch (a) {
    case Algorithm::Bobyqa: return nlopt::LN_BOBYQA;
    case Algorithm::Sbplx: return nlopt::LN_SBPLX;
    case Algorithm::Cobyla: return nlopt::LN_COBYLA;
    case Algorithm::NelderMead: return nlopt::LN_NELDERMEAD;
    case Algorithm::Crs2: return nlopt::GN_CRS2_LM;
    case Algorithm::DirectL: return nlopt::GN_DIRECT_L;
    case Algorithm::Esch: return nlopt::GN_ESCH;
    case Algorithm::Isres: return nlopt::GN_ISRES;
    case Algorithm::Mlsl: return nlopt::G_MLSL_LDS;
    case Algorithm::Random: break;
  }
  throw Error("search: the random search is not an NLopt algorithm");
}

std::string result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "budget";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    case nlopt::FAILURE: return "failure";
    case nlopt::INVALID_ARGS: return "invalid_args";
    case nlopt::OUT_OF_MEMORY: return "out_of_memory";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff_limited";
    case nlopt::FORCED_STOP: return "forced_stop";
    default: return "unknown";
  }
}

// the state shared with the C callbacks: counts, best point, and the exception to carry
struct Callback {
  const SearchProblem* problem = nullptr;
  SearchResult* result = nullptr;
  nlopt::opt* opt = nullptr;
  int limit = 0;                // evaluations allowed in all (this stage included)
  std::exception_ptr error;     // the first exception thrown by the objective or constraint
  bool has_best = false;
};

bool better(double a, double b, bool maximize) { return maximize ? a > b : a < b; }

double evaluate(Callback& cb, const std::vector<double>& x) {
  const double v = cb.problem->objective(x);
  SearchResult& r = *cb.result;
  ++r.evaluations;
  r.xs.push_back(x);
  r.values.push_back(v);
  const SearchProblem& p = *cb.problem;
  const double violation = p.equality ? std::fabs(p.equality(x)) : 0.0;
  const double tol = p.equality_tolerance;
  // feasible points beat infeasible ones; among infeasible ones the smaller violation wins
  bool take = !cb.has_best;
  if (!take) {
    const bool feasible = violation <= tol, best_feasible = r.best_violation <= tol;
    if (feasible && best_feasible) take = better(v, r.best_value, p.maximize);
    else if (feasible != best_feasible) take = feasible;
    else take = violation < r.best_violation;
  }
  if (take) {
    cb.has_best = true;
    r.best_value = v;
    r.best_x = x;
    r.best_violation = violation;
  }
  return v;
}

// exceptions never cross NLopt's C code: catch, record, force_stop, rethrow after optimize
double objective_callback(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto& cb = *static_cast<Callback*>(data);
  try {
    if (cb.error) return 0.0;
    if (cb.result->evaluations >= cb.limit) {
      cb.opt->force_stop();
      return cb.result->best_value;
    }
    return evaluate(cb, std::vector<double>(x, x + n));
  } catch (...) {
    cb.error = std::current_exception();
    cb.opt->force_stop();
    return 0.0;
  }
}

double equality_callback(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto& cb = *static_cast<Callback*>(data);
  try {
    if (cb.error) return 0.0;
    return cb.problem->equality(std::vector<double>(x, x + n));
  } catch (...) {
    cb.error = std::current_exception();
    cb.opt->force_stop();
    return 0.0;
  }
}

nlopt::opt make_opt(Algorithm a, const SearchProblem& p, int maxeval) {
  const auto n = static_cast<unsigned>(p.lower.size());
  nlopt::opt opt(nlopt_code(a), n);
  opt.set_lower_bounds(p.lower);
  opt.set_upper_bounds(p.upper);
  opt.set_maxeval(maxeval);
  // converged when steps shrink below a millionth of the values: the budget is the usual stop
  opt.set_xtol_rel(1e-6);
  if (is_local(a)) opt.set_initial_step(p.step);
  // ESCH, CRS2 and ISRES default to a population tied to n; keep NLopt's defaults
  return opt;
}

// one NLopt stage from x0 with at most `stage_budget` evaluations; returns the result code name
std::string run_stage(Algorithm a, Algorithm local, const SearchProblem& p, std::vector<double> x0, int stage_budget,
                      SearchResult& r) {
  nlopt::opt opt = make_opt(a, p, stage_budget);
  Callback cb;
  cb.problem = &p;
  cb.result = &r;
  cb.opt = &opt;
  cb.limit = r.evaluations + stage_budget;
  cb.has_best = r.evaluations > 0;
  if (a == Algorithm::Mlsl) {
    // each local search gets a tenth of the budget (at least 10 evaluations)
    nlopt::opt loc = make_opt(local, p, std::max(10, stage_budget / 10));
    loc.set_xtol_rel(1e-4);
    opt.set_local_optimizer(loc);
  }
  if (p.maximize) opt.set_max_objective(objective_callback, &cb);
  else opt.set_min_objective(objective_callback, &cb);
  if (p.equality) {
    if (a != Algorithm::Cobyla && a != Algorithm::Isres) {
      throw Error("search: an equality constraint needs cobyla (or isres), not '" + std::string(to_string(a)) + "'");
    }
    opt.add_equality_constraint(equality_callback, &cb, p.equality_tolerance);
  }
  double f = 0.0;
  std::string termination;
  try {
    termination = result_name(opt.optimize(x0, f));
  } catch (const nlopt::forced_stop&) {
    termination = r.evaluations >= cb.limit ? "budget" : "forced_stop";
  } catch (const nlopt::roundoff_limited&) {
    termination = "roundoff_limited";
  } catch (const std::invalid_argument& e) {
    if (!cb.error) throw Error(std::string("search: NLopt rejected the problem: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (!cb.error) termination = std::string("failure: ") + e.what();
  }
  if (cb.error) std::rethrow_exception(cb.error);
  return termination;
}

}  // namespace

SearchResult search(const SearchProblem& problem, const SearchOptions& options) {
  options.validate();
  problem.validate();
  SearchResult r;
  nlopt::srand(options.seed);
  if (options.algorithm == Algorithm::Random) {
    // the start point, then uniform points in the box
    Rng rng(derive_seed(options.seed, {seed_streams::kRandomSearch}));
    Callback cb;
    cb.problem = &problem;
    cb.result = &r;
    std::vector<double> x = problem.x0;
    for (int k = 0; k < options.budget; ++k) {
      if (k > 0) {
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = rng.uniform(problem.lower[i], problem.upper[i]);
      }
      evaluate(cb, x);
    }
    r.termination = "budget";
    return r;
  }
  if (options.global_share) {
    // global stage, then the local algorithm from the best point with what is left
    const int global_budget = std::max(1, static_cast<int>(std::lround(*options.global_share * options.budget)));
    const std::string t1 = run_stage(options.algorithm, options.local, problem, problem.x0, global_budget, r);
    const int left = options.budget - r.evaluations;
    if (left > 0 && !r.best_x.empty()) {
      const std::string t2 = run_stage(options.local, options.local, problem, r.best_x, left, r);
      r.termination = t1 + " then " + t2;
    } else {
      r.termination = t1;
    }
    return r;
  }
  r.termination = run_stage(options.algorithm, options.local, problem, problem.x0, options.budget, r);
  // converged early: restart from the best point while that keeps improving
  double before = r.values.empty() ? 0.0 : r.values.front();
  while (options.restart_local && is_local(options.algorithm) && r.evaluations < options.budget &&
         r.termination != "budget" && r.termination != "forced_stop" && better(r.best_value, before, problem.maximize)) {
    before = r.best_value;
    r.termination = run_stage(options.algorithm, options.local, problem, r.best_x, options.budget - r.evaluations, r);
    ++r.restarts;
  }
  return r;
}

}  // namespace dta
