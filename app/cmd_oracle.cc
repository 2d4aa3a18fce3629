// `dta oracle`, `dta gap`, `dta hardness`: plans of the oracles, optimality gaps of the
// allocators against valid bounds, and how hard the instances are (docs/model.md#models-oracles-and-bounds).
#include <iostream>
#include <sstream>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/lists.h"
#include "benchmarks/gap_runner.h"
#include "benchmarks/hardness_runner.h"
#include "model/error.h"
#include "model/generator.h"
#include "oracle/oracles.h"

namespace dta::app {

namespace {

// "a,b,,c" -> {a, b, c}
std::vector<std::string> name_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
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
// dta gap, dta hardness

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

// the study the flags describe: its scenarios (files, or a generated set), columns and options
GapStudySpec gap_spec(const GapArgs& a) {
  GapStudySpec spec;
  spec.bounds.oracle = oracle_options(a.model);
  spec.bounds.mkp.node_limit = a.model.mkp_node_limit;
  spec.bounds.mkp.time_limit_seconds = a.model.time_limit;
  spec.bounds.lp = !a.no_lp;
  spec.sim.endurance = a.model.endurance;
  spec.sim.max_cycles = a.model.max_cycles;
  spec.allocators = name_list(a.allocators);
  spec.files = a.scenarios;
  spec.threads = a.threads;
  if (!a.family.empty()) {
    GeneratorOptions g;
    // with files too, an empty generator: run_gap_study refuses the pair
    if (a.scenarios.empty()) {
      g.family = parse_capability_mode(a.family, a.central);
      g.task_counts = parse_count_list(a.tasks, "--tasks");
      g.robot_counts = parse_count_list(a.robots, "--robots");
      g.count = a.count;
      g.seed = a.seed;
    }
    spec.generate = g;
  }
  return spec;
}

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

void run_reduce(const ReduceArgs& a, const GlobalOptions& global) {
  const CapabilityData data = load_data(global);
  if (!a.file.empty()) {
    run_reduction_file(a.file, a.write_scenario, data, std::cout);
    return;
  }
  ReductionStudySpec s;
  s.priority = parse_profit_kind(a.profit) == ProfitKind::Priority;
  s.classes = name_list(a.classes);
  s.n = parse_count_list(a.n, "--n");
  s.m = parse_count_list(a.m, "--m");
  s.count = a.count;
  s.seed = a.seed;
  s.range = a.range;
  s.out = a.out;
  run_reduction_study(s, data, std::cout);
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

void run_growth(const GrowthArgs& a) {
  GrowthStudySpec s;
  s.solvers = name_list(a.solvers);
  s.classes = name_list(a.classes);
  s.capacities = a.capacities;
  s.n = parse_count_list(a.n, "--n");
  s.m = parse_count_list(a.m, "--m");
  s.count = a.count;
  s.seed = a.seed;
  s.range = a.range;
  s.node_limit = a.node_limit;
  s.time_limit = a.time_limit;
  s.out = a.out;
  run_growth_study(s, std::cout);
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
      const CapabilityData data = load_data(global);
      const GapStudy study = run_gap_study(gap_spec(*a), data);
      check_gap_chain(study);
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
      const CapabilityData data = load_data(global);
      GapArgs args = *o;
      args.allocators = "uf,rs,cnp,ks-firstfit,ks-exact";
      run_online_study(gap_spec(args), data, std::cout, o->out);
    });
  }
}

}  // namespace dta::app
