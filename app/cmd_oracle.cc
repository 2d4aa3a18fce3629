// `dta oracle`, `dta gap`, `dta hardness`: plans of the oracles, optimality gaps of the
// allocators against valid bounds, and how hard the instances are (docs/model.md#models-oracles-and-bounds).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/error.h"
#include "model/generator.h"
#include "model/random.h"
#include "oracle/bounds.h"
#include "oracle/gap_study.h"
#include "oracle/oracles.h"
#include "oracle/reduction.h"
#include "sim/run.h"
#include "solvers/instance_generator.h"
#include "solvers/instance_io.h"
#include "solvers/mkp.h"

namespace dta::app {

namespace {



std::vector<std::string> name_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}


// a temporary name, then rename: a reader never sees a half-written file
void write_text(const std::string& path, const std::string& text) { write_file_atomically(path, text); }

// runs f(0..count-1) on `threads` workers (0: one per core); results go where f puts them
template <typename F>
void parallel_for(std::size_t count, int threads, F f) {
  std::size_t workers = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  workers = std::max<std::size_t>(1, std::min(workers, count));
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::string error;
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        f(i);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty()) error = e.what();
        next = count;
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!error.empty()) throw Error(error);
}

// ---------------------------------------------------------------------------------------------
// the flags shared by the three commands

struct ModelFlags {
  std::string profit = "count";
  double endurance = 1500.0;
  int max_cycles = 10000;
  double resolution = 0.01;
  std::int64_t node_limit = 500'000;
  std::int64_t mkp_node_limit = 200;
  double time_limit = 0.0;
  int lagrangian_iterations = 300;
  int integer_iterations = 30;
  int route_tasks = 14;
  int route_robots = 3;
};

void add_model_flags(CLI::App* cmd, ModelFlags& f) {
  cmd->add_option("--profit", f.profit, "what a task is worth: count (1) or priority (60/p)")->default_val("count");
  cmd->add_option("--endurance", f.endurance, "E: every robot's travel budget (distance units)")->default_val(1500.0);
  cmd->add_option("--max-cycles", f.max_cycles, "horizon of the runs and of the route oracle (cycles)")->default_val(10000);
  cmd->add_option("--resolution", f.resolution, "distance units per integer weight unit of the models")->default_val(0.01);
  cmd->add_option("--node-limit", f.node_limit,
                  "exact oracle: node limit of the generalised-assignment branch and bound, per scenario (0: none)")
      ->default_val(500'000)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--mkp-node-limit", f.mkp_node_limit,
                  "node limit of the MKP solver (exact oracle with one start point, bound model), per scenario (0: none)")
      ->default_val(200)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--time-limit", f.time_limit,
                  "wall-time limit of each exact solve, seconds (0: none; results then depend on the machine)")
      ->default_val(0.0)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--lagrangian-iterations", f.lagrangian_iterations,
                  "exact oracle: subgradient iterations of the lagrangian bound at the root (0: surrogate bound only)")
      ->default_val(300)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--integer-iterations", f.integer_iterations,
                  "exact oracle: further root iterations with 0-1 knapsacks in the lagrangian (0: none)")
      ->default_val(30)
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--route-max-tasks", f.route_tasks, "route oracle: the most tasks it takes (<= 16)")->default_val(14);
  cmd->add_option("--route-max-robots", f.route_robots, "route oracle: the most robots it takes (<= 8)")->default_val(3);
}

OracleOptions oracle_options(const ModelFlags& f) {
  OracleOptions o;
  o.model.profit = parse_profit_kind(f.profit);
  o.model.endurance = f.endurance;
  o.model.resolution = f.resolution;
  o.exact.node_limit = f.node_limit;
  o.exact.time_limit_seconds = f.time_limit;
  o.exact.lagrangian_iterations = f.lagrangian_iterations;
  o.exact.integer_iterations = f.integer_iterations;
  o.exact.mkp.node_limit = f.mkp_node_limit;
  o.exact.mkp.time_limit_seconds = f.time_limit;
  o.route.max_tasks = f.route_tasks;
  o.route.max_robots = f.route_robots;
  o.max_cycles = f.max_cycles;
  o.validate();
  return o;
}

// ---------------------------------------------------------------------------------------------
// dta oracle

struct OracleArgs {
  std::string scenario;
  std::string oracle = "firstfit";
  bool json = false;
  ModelFlags model;
};

void run_oracle(const OracleArgs& a, const GlobalOptions& global) {
  const CapabilityData data = load_data(global);
  const UtilityFunction utility(UtilityParams{}, data);
  const Scenario s = read_scenario_file(a.scenario);
  const OracleKind kind = parse_oracle(a.oracle);
  const OracleOptions o = oracle_options(a.model);
  const OracleResult r = make_oracle_plan(kind, s, utility, o);
  check_plan(r.plan, s);
  const std::string status = kind == OracleKind::FirstFit ? "heuristic" : std::string(solvers::to_string(r.status));
  if (a.json) {
    std::cout << "{\"oracle\": \"" << to_string(kind) << "\", \"profit\": \"" << to_string(o.model.profit)
              << "\", \"objective\": " << r.objective << ", \"status\": \"" << status << "\"";
    if (r.upper_bound) std::cout << ", \"upper_bound\": " << *r.upper_bound;
    std::cout << ", \"nodes\": " << r.nodes << ", \"plan\": [";
    for (std::size_t j = 0; j < r.plan.robots.size(); ++j) {
      std::cout << (j ? ", " : "") << "[";
      for (std::size_t k = 0; k < r.plan.robots[j].size(); ++k) std::cout << (k ? ", " : "") << r.plan.robots[j][k].value;
      std::cout << "]";
    }
    std::cout << "]}\n";
    return;
  }
  for (std::size_t j = 0; j < r.plan.robots.size(); ++j) {
    std::cout << "UAV<" << j << ">:";
    for (TaskId t : r.plan.robots[j]) std::cout << " T<" << t.value << ">";
    std::cout << "\n";
  }
  std::cout << "objective: " << r.objective << " (" << to_string(o.model.profit) << ", " << r.plan.task_count() << " of "
            << s.tasks().size() << " tasks)\n";
  std::cout << "status: " << status;
  if (r.upper_bound) std::cout << ", upper bound " << *r.upper_bound;
  if (kind == OracleKind::Exact) std::cout << (r.solved_as_mkp ? ", solved as an MKP" : ", solved as a generalised assignment");
  std::cout << ", nodes " << r.nodes << "\n";
}

// ---------------------------------------------------------------------------------------------
// dta gap

struct GapArgs {
  std::vector<std::string> scenarios;
  std::string family;
  bool central = false;
  std::string tasks = "1,2,5,10";
  std::string robots = "1,2,5";
  int count = 10;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out;
  std::string allocators = "uf,rs,cnp,ks-firstfit,ks-exact,ks-route";
  bool no_lp = false;
  ModelFlags model;
};

// one scenario of the study, before it is run
struct GapJob {
  GapRow row;
  std::string file;      // empty: generate
  ScenarioKey key;
  std::uint64_t seed = 0;
};

// the columns an allocator name stands for
struct AllocatorColumn {
  AllocatorKind kind = AllocatorKind::Utility;
  std::optional<OracleKind> oracle;
};

AllocatorColumn parse_column(const std::string& name) {
  if (name.rfind("ks-", 0) == 0) return {AllocatorKind::Knapsack, parse_oracle(name.substr(3))};
  const AllocatorKind k = parse_allocator(name);
  if (k == AllocatorKind::Knapsack) return {k, OracleKind::FirstFit};
  return {k, std::nullopt};
}

std::vector<GapJob> gap_jobs(const GapArgs& a) {
  std::vector<GapJob> jobs;
  if (!a.scenarios.empty()) {
    if (!a.family.empty()) throw Error("gap: give scenario files or --family, not both");
    for (std::size_t i = 0; i < a.scenarios.size(); ++i) {
      GapJob j;
      j.file = a.scenarios[i];
      j.row.name = std::filesystem::path(j.file).filename().string();
      j.row.family = "file";
      j.row.index = static_cast<int>(i);
      jobs.push_back(j);
    }
    return jobs;
  }
  if (a.family.empty()) throw Error("gap: give scenario files or --family F (BOMB, ANY, MULTI, ...)");
  GeneratorOptions g;
  g.family = parse_capability_mode(a.family, a.central);
  g.task_counts = parse_counts(a.tasks, "--tasks");
  g.robot_counts = parse_counts(a.robots, "--robots");
  g.count = a.count;
  g.seed = a.seed;
  g.validate();
  for (const ScenarioKey& k : scenario_keys(g)) {
    GapJob j;
    j.key = k;
    j.seed = scenario_seed(k, a.seed);
    j.row.name = scenario_file_name(k, a.seed);
    j.row.family = g.family.name();
    j.row.tasks = k.tasks;
    j.row.robots = k.robots;
    j.row.index = k.index;
    j.row.central = g.family.central;
    jobs.push_back(j);
  }
  return jobs;
}

GapStudy run_gap_study(const GapArgs& a, const GlobalOptions& global) {
  const CapabilityData data = load_data(global);
  const UtilityFunction utility(UtilityParams{}, data);
  BoundOptions bo;
  bo.oracle = oracle_options(a.model);
  bo.mkp.node_limit = a.model.mkp_node_limit;
  bo.mkp.time_limit_seconds = a.model.time_limit;
  bo.lp = !a.no_lp;
  SimOptions sim;
  sim.endurance = a.model.endurance;
  sim.max_cycles = a.model.max_cycles;
  sim.validate();

  GapStudy study;
  study.profit = bo.oracle.model.profit;
  study.allocators = name_list(a.allocators);
  if (study.allocators.empty()) throw Error("gap: --allocators is empty");
  std::vector<AllocatorColumn> columns;
  for (const std::string& n : study.allocators) columns.push_back(parse_column(n));

  std::vector<GapJob> jobs = gap_jobs(a);
  parallel_for(jobs.size(), a.threads, [&](std::size_t i) {
    GapJob& job = jobs[i];
    const Scenario s = job.file.empty() ? generate_scenario_from_seed(job.key, job.seed, data) : read_scenario_file(job.file);
    GapRow& row = job.row;
    if (!job.file.empty()) {
      row.tasks = static_cast<int>(s.tasks().size());
      row.robots = static_cast<int>(s.robots().size());
    }
    for (const Task& t : s.tasks()) row.total += task_profit(study.profit, t.priority);
    row.bounds = compute_bounds(s, utility, bo);
    const std::uint64_t run_seed = derive_seed(job.seed, {0x676170});
    for (const AllocatorColumn& c : columns) {
      std::optional<std::int64_t> value;
      if (c.kind == AllocatorKind::Knapsack && c.oracle == OracleKind::Route &&
          !route_oracle_applies(s, bo.oracle.route)) {
        row.achieved.push_back(value);
        continue;
      }
      RunResult r;
      if (c.kind == AllocatorKind::Knapsack) {
        const OracleResult plan = make_oracle_plan(*c.oracle, s, utility, bo.oracle);
        if (*c.oracle == OracleKind::Exact) row.exact_proven = plan.status == solvers::SolveStatus::Optimal;
        r = run_with_plan(s, data, plan.plan, sim, run_seed);
      } else {
        r = run(s, data, c.kind, sim, run_seed);
      }
      std::int64_t v = 0;
      for (const TaskRecord& t : r.tasks) {
        if (t.completion_cycle) v += task_profit(study.profit, t.priority);
      }
      value = v;
      row.achieved.push_back(value);
    }
  });
  for (GapJob& j : jobs) study.rows.push_back(std::move(j.row));
  return study;
}

void write_gap_outputs(const GapStudy& study, const std::string& out) {
  if (out.empty()) return;
  make_folder(out);
  write_text((std::filesystem::path(out) / "gap.csv").string(), gap_csv(study));
  write_text((std::filesystem::path(out) / "gap.json").string(), gap_json(study));
  write_text((std::filesystem::path(out) / "gap.md").string(), gap_markdown(study));
}

// the chain every row must satisfy; a violation is a bug worth stopping for
void check_chain(const GapStudy& study) {
  for (const GapRow& r : study.rows) {
    const std::int64_t b = r.bounds.best();
    for (std::size_t a = 0; a < r.achieved.size(); ++a) {
      if (r.achieved[a] && *r.achieved[a] > b) {
        throw Error("gap: " + r.name + ": " + study.allocators[a] + " completed " + std::to_string(*r.achieved[a]) +
                    ", above the bound " + std::to_string(b) + " (" + r.bounds.best_name() + ")");
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// dta hardness

struct ReduceArgs {
  std::string file;
  std::string write_scenario;
  std::string classes = "unc,wcor,scor,iscor,ss";
  std::string n = "6,10,14";
  std::string m = "1,2,3";
  int count = 10;
  std::uint64_t seed = 1;
  std::string profit = "count";
  std::int64_t range = 100;
  std::string out;
};

solvers::InstanceClass parse_class(const std::string& name) {
  const auto c = solvers::parse_instance_class(name);
  if (!c) throw Error("unknown instance class '" + name + "' (expected " + solvers::instance_class_names() + ")");
  return *c;
}

void run_reduce(const ReduceArgs& a, const GlobalOptions& global) {
  const CapabilityData data = load_data(global);
  const UtilityFunction utility(UtilityParams{}, data);
  if (!a.file.empty()) {
    const solvers::MkpInstance mkp = solvers::read_mkp_file(a.file);
    const ReducedScenario red = scenario_from_mkp(mkp);
    if (!a.write_scenario.empty()) {
      write_text(a.write_scenario, "# from " + a.file + "; capacities per robot:" +
                                       [&] {
                                         std::string c;
                                         for (double x : red.options.model.capacities) c += " " + std::to_string(static_cast<long long>(x));
                                         return c;
                                       }() + "\n" + write_scenario(red.scenario, red.scenario.area()));
    }
    const OracleResult o = oracle_exact(red.scenario, utility, red.options);
    const solvers::MkpResult direct = solvers::solve_mkp(mkp);
    std::cout << "mkp optimum: " << direct.value << " (" << std::string(solvers::to_string(direct.status)) << ")\n";
    std::cout << "exact oracle on the scenario: " << o.objective * red.profit_unit << " (" << std::string(solvers::to_string(o.status))
              << ", " << to_string(red.options.model.profit) << ")\n";
    if (o.objective * red.profit_unit != direct.value) throw Error("reduction: the values differ");
    std::cout << "equal: yes\n";
    return;
  }
  const bool priority = parse_profit_kind(a.profit) == ProfitKind::Priority;
  std::ostringstream csv;
  csv << "class,n,m,seed,mkp_value,oracle_value,equal,mkp_seconds,oracle_seconds\n";
  std::cout << "| class | n | m | instances | equal | mean MKP optimum |\n|---|---:|---:|---:|---:|---:|\n";
  int mismatches = 0;
  for (const std::string& cn : name_list(a.classes)) {
    const solvers::InstanceClass c = parse_class(cn);
    for (int n : parse_counts(a.n, "--n")) {
      for (int m : parse_counts(a.m, "--m")) {
        int equal = 0;
        double sum = 0.0;
        for (int k = 0; k < a.count; ++k) {
          solvers::GeneratorOptions g;
          g.instance_class = c;
          g.n = n;
          g.m = m;
          g.range = a.range;
          g.seed = derive_seed(a.seed, {static_cast<std::uint64_t>(c), static_cast<std::uint64_t>(n),
                                        static_cast<std::uint64_t>(m), static_cast<std::uint64_t>(k)});
          solvers::MkpInstance mkp = solvers::generate_mkp(g);
          Rng rng(g.seed);
          for (std::int64_t& p : mkp.profits) {
            p = priority ? task_profit(ProfitKind::Priority, 1 + static_cast<int>(rng.uniform_int(5))) : 1;
          }
          const ReducedScenario red = scenario_from_mkp(mkp);
          const OracleResult o = oracle_exact(red.scenario, utility, red.options);
          const solvers::MkpResult d = solvers::solve_mkp(mkp);
          const bool same = o.objective * red.profit_unit == d.value && o.status == solvers::SolveStatus::Optimal &&
                            d.status == solvers::SolveStatus::Optimal;
          equal += same ? 1 : 0;
          mismatches += same ? 0 : 1;
          sum += static_cast<double>(d.value);
          csv << cn << ',' << n << ',' << m << ',' << g.seed << ',' << d.value << ',' << o.objective * red.profit_unit
              << ',' << (same ? 1 : 0) << ',' << d.seconds << ',' << o.seconds << '\n';
        }
        char mean[32];
        std::snprintf(mean, sizeof mean, "%.2f", a.count > 0 ? sum / a.count : 0.0);
        std::cout << "| " << cn << " | " << n << " | " << m << " | " << a.count << " | " << equal << " | " << mean << " |\n";
      }
    }
  }
  if (!a.out.empty()) {
    make_folder(a.out);
    write_text((std::filesystem::path(a.out) / "reduction.csv").string(), csv.str());
  }
  if (mismatches > 0) throw Error("reduction: " + std::to_string(mismatches) + " instances where the exact oracle and the MKP solver differ");
  std::cout << "every instance: the exact oracle on the scenario returned the MKP optimum\n";
}

struct GrowthArgs {
  std::string classes = "unc,wcor,scor,iscor,ss";
  std::string n = "20,40,80,160";
  std::string m = "2,5,10";
  int count = 5;
  std::uint64_t seed = 1;
  std::int64_t range = 1000;
  std::int64_t node_limit = 1'000'000;
  double time_limit = 2.0;
  std::string capacities = "sim";
  std::string solvers = "mkp";
  std::string out;
};

// the solvers `dta hardness growth` measures
enum class GrowthSolver {
  Mkp,  // mkp: solvers::solve_mkp (bound and bound, bin completion)
  Gap,  // gap: solvers::solve_gap's own search on the same instance (no hand-off to solve_mkp)
};

GrowthSolver parse_growth_solver(const std::string& name) {
  if (name == "mkp") return GrowthSolver::Mkp;
  if (name == "gap") return GrowthSolver::Gap;
  throw Error("growth: unknown solver '" + name + "' (expected mkp or gap)");
}

// one solve of the growth study: how it ended and what it cost
struct GrowthSolve {
  solvers::SolveStatus status = solvers::SolveStatus::Optimal;
  std::int64_t value = 0;
  std::int64_t upper_bound = 0;
  std::int64_t nodes = 0;
  double seconds = 0.0;
};

GrowthSolve growth_solve(GrowthSolver solver, const solvers::MkpInstance& mkp, const GrowthArgs& a) {
  if (solver == GrowthSolver::Mkp) {
    solvers::MkpOptions o;
    o.node_limit = a.node_limit;
    o.time_limit_seconds = a.time_limit;
    const solvers::MkpResult r = solvers::solve_mkp(mkp, o);
    return {r.status, r.value, r.upper_bound, r.nodes, r.seconds};
  }
  solvers::GapInstance g;
  g.profits = mkp.profits;
  g.capacities = mkp.capacities;
  for (int i = 0; i < mkp.items(); ++i) {
    for (int j = 0; j < mkp.knapsacks(); ++j) {
      g.weights.push_back(mkp.weights[static_cast<std::size_t>(i)]);
      if (!mkp.allowed.empty()) g.allowed.push_back(mkp.may_assign(i, j));
    }
  }
  solvers::GapOptions o;
  o.node_limit = a.node_limit;
  o.time_limit_seconds = a.time_limit;
  o.use_mkp = false;
  const solvers::GapResult r = solvers::solve_gap(g, o);
  return {r.status, r.value, r.upper_bound, r.nodes, r.seconds};
}

void run_growth(const GrowthArgs& a) {
  if (a.node_limit < 0) throw Error("growth: --node-limit must be >= 0");
  if (!(a.time_limit >= 0.0)) throw Error("growth: --time-limit must be >= 0");
  std::ostringstream csv;
  csv << "solver,class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds\n";
  std::cout << "| solver | class | n | m | instances | proven | limit hit | mean nodes | median seconds | max seconds | "
               "mean gap to bound |\n"
               "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const auto cap = solvers::parse_capacity_kind(a.capacities);
  if (!cap) throw Error("unknown capacities '" + a.capacities + "' (expected " + solvers::capacity_kind_names() + ")");
  std::vector<GrowthSolver> solver_list;
  for (const std::string& sn : name_list(a.solvers)) solver_list.push_back(parse_growth_solver(sn));
  if (solver_list.empty()) throw Error("growth: --solver is empty");
  for (GrowthSolver solver : solver_list) {
    const char* sname = solver == GrowthSolver::Mkp ? "mkp" : "gap";
    for (const std::string& cn : name_list(a.classes)) {
      const solvers::InstanceClass c = parse_class(cn);
      for (int n : parse_counts(a.n, "--n")) {
        for (int m : parse_counts(a.m, "--m")) {
          std::vector<double> secs;
          double nodes = 0.0, gap = 0.0;
          int proven = 0;
          for (int k = 0; k < a.count; ++k) {
            solvers::GeneratorOptions g;
            g.instance_class = c;
            g.capacities = *cap;
            g.n = n;
            g.m = m;
            g.range = a.range;
            g.seed = derive_seed(a.seed, {static_cast<std::uint64_t>(c), static_cast<std::uint64_t>(n),
                                          static_cast<std::uint64_t>(m), static_cast<std::uint64_t>(k)});
            solvers::MkpInstance mkp;
            try {
              mkp = solvers::generate_mkp(g);
            } catch (const Error&) {
              break;  // no instance of this shape exists for the generator (too few items per knapsack)
            }
            const GrowthSolve r = growth_solve(solver, mkp, a);
            secs.push_back(r.seconds);
            nodes += static_cast<double>(r.nodes);
            proven += r.status == solvers::SolveStatus::Optimal ? 1 : 0;
            gap += r.upper_bound > 0 ? static_cast<double>(r.upper_bound - r.value) / static_cast<double>(r.upper_bound) : 0.0;
            csv << sname << ',' << cn << ',' << a.capacities << ',' << n << ',' << m << ',' << g.seed << ','
                << std::string(solvers::to_string(r.status)) << ',' << r.value << ',' << r.upper_bound << ',' << r.nodes
                << ',' << r.seconds << '\n';
          }
          if (secs.empty()) {
            std::cout << "| " << sname << " | " << cn << " | " << n << " | " << m
                      << " | 0 | - | - | - | - | - | - |  (the generator has no instance)\n";
            continue;
          }
          std::sort(secs.begin(), secs.end());
          const double count = static_cast<double>(secs.size());
          char line[200];
          std::snprintf(line, sizeof line, " %d | %d | %.0f | %.4f | %.4f | %.2f%% |", proven,
                        static_cast<int>(secs.size()) - proven, nodes / count, secs[secs.size() / 2], secs.back(),
                        100.0 * gap / count);
          std::cout << "| " << sname << " | " << cn << " | " << n << " | " << m << " | " << secs.size() << " |" << line
                    << std::endl;
        }
      }
    }
  }
  if (!a.out.empty()) {
    make_folder(a.out);
    write_text((std::filesystem::path(a.out) / "growth.csv").string(), csv.str());
  }
}

}  // namespace

void add_oracle_commands(CLI::App& root, const GlobalOptions& global) {
  // dta oracle
  {
    auto a = std::make_shared<OracleArgs>();
    CLI::App* cmd = root.add_subcommand("oracle", "plan a scenario with an oracle (firstfit, exact, route) and print the plan");
    cmd->add_option("SCENARIO", a->scenario, "scenario file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--oracle", a->oracle, "firstfit, exact or route")->default_val("firstfit");
    cmd->add_flag("--json", a->json, "print the plan as JSON");
    add_model_flags(cmd, a->model);
    cmd->callback([a, &global] { run_oracle(*a, global); });
  }
  // dta gap
  {
    auto a = std::make_shared<GapArgs>();
    CLI::App* cmd = root.add_subcommand(
        "gap", "optimality gaps: each allocator's completed value against the best valid upper bound, per scenario");
    cmd->add_option("SCENARIO", a->scenarios, "scenario files (or generate with --family)");
    cmd->add_option("--family", a->family, "generate: BOMB (or any capability), ANY or MULTI");
    cmd->add_flag("--central", a->central, "generate: robots start at the area's centre");
    cmd->add_option("--tasks", a->tasks, "generate: task counts, comma separated")->default_val("1,2,5,10");
    cmd->add_option("--robots", a->robots, "generate: robot counts, comma separated")->default_val("1,2,5");
    cmd->add_option("--count", a->count, "generate: scenarios per set")->default_val(10)->check(CLI::Range(1, 999999));
    cmd->add_option("--seed", a->seed, "generate: base seed; also seeds the runs")->default_val(1);
    cmd->add_option("--threads", a->threads, "worker threads (0: one per core)")->default_val(0)->check(CLI::Range(0, 4096));
    cmd->add_option("--out", a->out, "write gap.csv, gap.json and gap.md here");
    cmd->add_option("--allocators", a->allocators,
                    "columns: any allocator of dta run (uf, rs, cnp, ...), ks-firstfit, ks-exact, ks-route")
        ->default_val("uf,rs,cnp,ks-firstfit,ks-exact,ks-route");
    cmd->add_flag("--no-lp", a->no_lp, "skip the Ipopt LP bound");
    add_model_flags(cmd, a->model);
    cmd->callback([a, &global] {
      const GapStudy study = run_gap_study(*a, global);
      check_chain(study);
      write_gap_outputs(study, a->out);
      std::cout << gap_markdown(study);
    });
  }
  // dta hardness
  {
    CLI::App* hard = root.add_subcommand("hardness", "how hard the instances are: the MKP reduction, solver growth, gaps");
    hard->require_subcommand(1);

    auto r = std::make_shared<ReduceArgs>();
    CLI::App* red = hard->add_subcommand(
        "reduce", "the reduction of docs/model.md#knapsack-view: MKP instances become one-base scenarios; the exact oracle must return the MKP optimum");
    red->add_option("--file", r->file, "one MKP instance file (solvers/instance_io.h) instead of generated ones")
        ->check(CLI::ExistingFile);
    red->add_option("--write-scenario", r->write_scenario, "with --file: write the scenario here");
    red->add_option("--class", r->classes, "instance classes, comma separated: unc, wcor, scor, iscor, ss")
        ->default_val("unc,wcor,scor,iscor,ss");
    red->add_option("--n", r->n, "item counts")->default_val("6,10,14");
    red->add_option("--m", r->m, "knapsack counts")->default_val("1,2,3");
    red->add_option("--count", r->count, "instances per (class, n, m)")->default_val(10)->check(CLI::Range(1, 999999));
    red->add_option("--seed", r->seed, "base seed")->default_val(1);
    red->add_option("--profit", r->profit, "count (equal profits) or priority (profits 60/p, p random)")->default_val("count");
    red->add_option("--range", r->range, "weights up to about this (distance units)")->default_val(100);
    red->add_option("--out", r->out, "write reduction.csv here");
    red->callback([r, &global] { run_reduce(*r, global); });

    auto g = std::make_shared<GrowthArgs>();
    CLI::App* gr = hard->add_subcommand("growth", "runtime and nodes of the exact solvers against n, m and the class");
    gr->add_option("--class", g->classes, "instance classes, comma separated")->default_val("unc,wcor,scor,iscor,ss");
    gr->add_option("--n", g->n, "item counts")->default_val("20,40,80,160");
    gr->add_option("--m", g->m, "knapsack counts")->default_val("2,5,10");
    gr->add_option("--count", g->count, "instances per cell")->default_val(5)->check(CLI::Range(1, 999999));
    gr->add_option("--seed", g->seed, "base seed")->default_val(1);
    gr->add_option("--range", g->range, "R of the generator")->default_val(1000);
    gr->add_option("--capacities", g->capacities, "sim or dis")->default_val("sim");
    gr->add_option("--node-limit", g->node_limit, "node limit per solve (0: none)")->default_val(1'000'000);
    gr->add_option("--time-limit", g->time_limit, "wall-time limit per solve, seconds (0: none)")->default_val(2.0);
    gr->add_option("--solver", g->solvers, "solvers, comma separated: mkp (solve_mkp), gap (solve_gap's own search)")
        ->default_val("mkp");
    gr->add_option("--out", g->out, "write growth.csv here");
    gr->callback([g] { run_growth(*g); });

    auto o = std::make_shared<GapArgs>();
    CLI::App* on = hard->add_subcommand(
        "online", "the online allocators' gap against hardness: tasks per robot, central start or not");
    on->add_option("--family", o->family, "ANY, MULTI or a capability")->default_val("ANY");
    on->add_option("--tasks", o->tasks, "task counts")->default_val("2,5,10");
    on->add_option("--robots", o->robots, "robot counts")->default_val("1,2,3");
    on->add_option("--count", o->count, "scenarios per set")->default_val(10)->check(CLI::Range(1, 999999));
    on->add_option("--seed", o->seed, "base seed")->default_val(1);
    on->add_option("--threads", o->threads, "worker threads (0: one per core)")->default_val(0)->check(CLI::Range(0, 4096));
    on->add_option("--out", o->out, "write online.csv here");
    on->add_flag("--no-lp", o->no_lp, "skip the Ipopt LP bound");
    add_model_flags(on, o->model);
    on->callback([o, &global] {
      // the same sets with robots placed at random and at the centre
      GapStudy all;
      for (bool central : {false, true}) {
        GapArgs a = *o;
        a.central = central;
        a.allocators = "uf,rs,cnp,ks-firstfit,ks-exact";
        GapStudy s = run_gap_study(a, global);
        check_chain(s);
        all.allocators = s.allocators;
        all.profit = s.profit;
        for (GapRow& row : s.rows) all.rows.push_back(std::move(row));
      }
      std::vector<std::string> keys;
      for (const GapRow& row : all.rows) {
        char k[64];
        std::snprintf(k, sizeof k, "%s, %6.2f tasks/robot", row.central ? "central" : "random",
                      static_cast<double>(row.tasks) / row.robots);
        keys.push_back(k);
      }
      std::vector<GapGroup> groups = gaps_by(all, keys);
      std::stable_sort(groups.begin(), groups.end(), [](const GapGroup& x, const GapGroup& y) { return x.family < y.family; });
      std::cout << "Mean gap against the best bound by start and tasks per robot (profit " << to_string(all.profit)
                << ")\n\n"
                << gap_table(all, groups, "start, load");
      if (!o->out.empty()) {
        make_folder(o->out);
        write_text((std::filesystem::path(o->out) / "online.csv").string(), gap_csv(all));
      }
    });
  }
}

}  // namespace dta::app
