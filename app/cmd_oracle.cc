// `dta oracle`, `dta gap`, `dta hardness`: plans of the oracles, optimality gaps of the
// allocators against valid bounds, and how hard the instances are (docs/model.md#models-oracles-and-bounds).
#include <filesystem>
#include <iostream>
#include <string>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "benchmarks/gap_runner.h"
#include "benchmarks/hardness_runner.h"
#include "model/file_io.h"
#include "oracle/oracles.h"

namespace dta::app {

namespace {

// ---------------------------------------------------------------------------------------------
// the flags shared by the three commands

void add_model_flags(CLI::App* cmd, OracleFlags& f) {
  add_setting_flags(cmd, f.setting);
  cmd->add_option("--profit", f.profit, "what a task is worth: count (1) or priority (60/p)")->default_val("count");
  cmd->add_option("--endurance", f.setting.endurance,
                  "E: every robot's travel budget (distance units; default: the configuration's, else 1500)");
  cmd->add_option("--max-cycles", f.setting.max_cycles,
                  "horizon of the runs and of the route oracle (cycles; default: the configuration's, else 10000)");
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

// --no-progress and --quiet of a study whose flags `f` has both
template <typename Flags>
void add_progress_flags(CLI::App* cmd, Flags& f, const std::string& what) {
  cmd->add_flag("--no-progress", f.no_progress,
                "no progress line of " + what + " (shown on standard error when it is a terminal)");
  cmd->add_flag("--quiet", f.quiet, "the table only: no progress line and no notes on standard error");
}

// ---------------------------------------------------------------------------------------------
// dta oracle

struct OracleArgs {
  std::string scenario;
  std::string oracle = "firstfit";
  std::string format = "text";
  bool json = false;  // --json, the old spelling of --format json
  OracleFlags model;
};

void run_oracle(const OracleArgs& a, const GlobalOptions& global) {
  const SimSetup setting = oracle_setting_of(a.model, std::cerr);
  const OracleKind kind = parse_oracle(a.oracle);
  const OracleOptions o = oracle_options_of(a.model, setting.options);
  const CapabilityData data = load_data(global);
  const UtilityFunction utility(setting.options.utility, data);
  const Scenario s = read_scenario_file(a.scenario, setting.area);
  const OracleResult r = make_oracle_plan(kind, s, utility, o);
  check_plan(r.plan, s);
  std::cout << format_oracle_plan(kind, r, s, o.model.profit, a.format == "json");
}

}  // namespace

void add_oracle_commands(CLI::App& root, const GlobalOptions& global) {
  // dta oracle
  {
    auto a = std::make_shared<OracleArgs>();
    CLI::App* cmd = root.add_subcommand("oracle", "plan a scenario with an oracle (firstfit, exact, route) and print the plan");
    cmd->add_option("SCENARIO", a->scenario, "scenario file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--oracle", a->oracle, "firstfit, exact or route")->default_val("firstfit");
    cmd->add_option("--format", a->format, "text or json")->default_val("text")->check(CLI::IsMember({"text", "json"}));
    cmd->add_flag("--json", a->json, "deprecated: use --format json")->group("");
    add_model_flags(cmd, a->model);
    cmd->callback([a, &global] {
      if (a->json) {
        deprecation_note("--json", "--format json");
        a->format = "json";
      }
      run_oracle(*a, global);
    });
  }
  // dta gap
  {
    auto a = std::make_shared<GapFlags>();
    CLI::App* cmd = root.add_subcommand(
        "gap", "optimality gaps: each allocator's completed value against the best valid upper bound, per scenario");
    cmd->add_option("SCENARIO", a->scenarios, "scenario files (or generate with --family)");
    cmd->add_option("--family", a->family, "generate: BOMB (or any capability), ANY or MULTI");
    cmd->add_flag("--central", a->central, "generate: robots start at the area's centre");
    cmd->add_option("--tasks", a->tasks, "generate: task counts, comma separated")->default_val("1,2,5,10");
    cmd->add_option("--robots", a->robots, "generate: robot counts, comma separated")->default_val("1,2,5");
    cmd->add_option("--count", a->count, "generate: scenarios per set")->default_val(10)->check(CLI::Range(1, 999999));
    cmd->add_option("--seed", a->seed, "generate: base seed of the scenarios")->default_val(1);
    cmd->add_option("--run-seed", a->run_seed,
                    "seed of every run (RS streams, message loss); default: derived from each scenario's seed");
    cmd->add_option("--threads", a->threads, "worker threads (0: one per core)")->default_val(0)->check(CLI::Range(0, 4096));
    cmd->add_option("--out", a->out, "write gap.csv, gap.json and gap.md here");
    cmd->add_option("--format", a->format, "standard output: md (the tables, default), csv (gap.csv) or json (gap.json)")
        ->check(CLI::IsMember({"md", "csv", "json"}));
    cmd->add_option("--allocator", a->allocators,
                    "columns, comma separated: ks-firstfit, ks-exact, ks-route (KS planned by that oracle) and any "
                    "allocator of dta run:" + allocators_help())
        ->default_val("uf,rs,cnp,ks-firstfit,ks-exact,ks-route");
    add_deprecated_option(cmd, "--allocators", "--allocator", a->allocators);
    cmd->add_flag("--no-lp", a->no_lp, "skip the Ipopt LP bound");
    add_progress_flags(cmd, *a, "the scenarios");
    add_model_flags(cmd, a->model);
    cmd->callback([a, &global] {
      const GapStudySpec spec = gap_spec_of(*a, std::cerr);
      if (!a->out.empty()) {
        const std::vector<NamedPath> inputs = scenario_inputs(spec.files, a->model.setting);
        const std::filesystem::path dir(a->out);
        check_distinct_files(inputs, {{"--out's", (dir / "gap.csv").string()},
                                      {"--out's", (dir / "gap.json").string()},
                                      {"--out's", (dir / "gap.md").string()}});
      }
      const CapabilityData data = load_data(global);
      const GapStudy study = run_gap_study(spec, data);
      check_gap_chain(study);
      write_gap_outputs(study, a->out);
      std::cout << (a->format == "csv" ? gap_csv(study) : a->format == "json" ? gap_json(study) : gap_markdown(study));
    });
  }
  // dta hardness
  {
    CLI::App* hard = root.add_subcommand("hardness", "how hard the instances are: the MKP reduction, solver growth, gaps");
    hard->require_subcommand(1);

    auto r = std::make_shared<ReductionFlags>();
    CLI::App* red = hard->add_subcommand(
        "reduce", "the reduction of docs/model.md#knapsack-view: MKP instances become one-base scenarios; the exact oracle must return the MKP optimum");
    red->add_option("--file", r->file, "one MKP instance file (docs/solvers.md#instance-files) instead of generated ones")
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
    add_progress_flags(red, *r, "the instances");
    red->callback([r, &global] {
      std::vector<NamedPath> outputs = {{"--write-scenario", r->write_scenario}};
      if (!r->out.empty()) outputs.push_back({"--out's", (std::filesystem::path(r->out) / "reduction.csv").string()});
      check_distinct_files({{"--file", r->file}}, outputs);
      run_reduction_command(*r, load_data(global), std::cout);
    });

    auto g = std::make_shared<GrowthFlags>();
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
    add_progress_flags(gr, *g, "the solves");
    gr->callback([g] { run_growth_command(*g, std::cout); });

    auto o = std::make_shared<GapFlags>();
    CLI::App* on = hard->add_subcommand(
        "online", "the online allocators' gap against hardness: tasks per robot, central start or not");
    on->add_option("--family", o->family, "ANY, MULTI or a capability")->default_val("ANY");
    on->add_option("--tasks", o->tasks, "task counts")->default_val("2,5,10");
    on->add_option("--robots", o->robots, "robot counts")->default_val("1,2,3");
    on->add_option("--count", o->count, "scenarios per set")->default_val(10)->check(CLI::Range(1, 999999));
    on->add_option("--seed", o->seed, "base seed of the scenarios")->default_val(1);
    on->add_option("--run-seed", o->run_seed,
                   "seed of every run (RS streams, message loss); default: derived from each scenario's seed");
    on->add_option("--threads", o->threads, "worker threads (0: one per core)")->default_val(0)->check(CLI::Range(0, 4096));
    on->add_option("--out", o->out, "write online.csv here");
    on->add_flag("--no-lp", o->no_lp, "skip the Ipopt LP bound");
    add_progress_flags(on, *o, "the scenarios");
    add_model_flags(on, o->model);
    on->callback([o, &global] {
      const CapabilityData data = load_data(global);
      run_online_study(gap_spec_of(*o, std::cerr), data, std::cout, o->out);
    });
  }
}

}  // namespace dta::app
