// `dta tune` (search the utility parameters with NLopt, honest train/validation/test report)
// and `dta eval` (one setting, one scenario and seed, the cost last: irace's target-runner form).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "app/cli_util.h"
#include "app/commands.h"
#include "model/config.h"
#include "model/error.h"
#include "model/generator.h"
#include "model/hash.h"
#include "model/random.h"
#include "model/seed_streams.h"
#include "tuning/tuner.h"

namespace dta::app {

namespace {


std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

double to_double(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw Error(what + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<int> to_counts(const std::string& text, const std::string& what) {
  std::vector<int> out;
  for (const std::string& item : split(text, ',')) {
    const double v = to_double(item, what);
    if (v < 1 || v > 1e6 || v != std::floor(v)) throw Error(what + ": '" + item + "' is not a positive integer");
    out.push_back(static_cast<int>(v));
  }
  if (out.empty()) throw Error(what + ": the list is empty");
  return out;
}

// "ANY,ANY_central,MULTI": capability modes, "_central" (or "-central") puts robots at the centre
std::vector<GeneratorFamily> to_families(const std::string& text, Area area) {
  std::vector<GeneratorFamily> out;
  for (std::string item : split(text, ',')) {
    bool central = false;
    for (const char* suffix : {"_central", "-central", "_CENTRAL", "-CENTRAL"}) {
      const std::string s(suffix);
      if (item.size() > s.size() && item.compare(item.size() - s.size(), s.size(), s) == 0) {
        central = true;
        item.resize(item.size() - s.size());
      }
    }
    out.push_back(parse_capability_mode(item, central, area));
  }
  if (out.empty()) throw Error("--family: the list is empty");
  return out;
}

// NAME=VALUE settings of a TunedSetting
void apply_set(TunedSetting& t, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) throw Error("--set '" + assignment + "': the form is NAME=VALUE, e.g. m=200");
  const TunedParam p = parse_tuned_param(assignment.substr(0, eq));
  const double v = to_double(assignment.substr(eq + 1), "--set " + assignment.substr(0, eq));
  UtilityParams& u = t.utility;
  switch (p) {
    case TunedParam::WeightProximity: u.weights.proximity = v; break;
    case TunedParam::WeightPriority: u.weights.priority = v; break;
    case TunedParam::WeightSuitability: u.weights.suitability = v; break;
    case TunedParam::WeightRarity: u.weights.rarity = v; break;
    case TunedParam::SigmoidM: u.sigmoid_m = v; break;
    case TunedParam::SigmoidS: u.sigmoid_s = v; break;
    case TunedParam::DMax: u.d_max = v; break;
    case TunedParam::CnpPeriod:
      if (v < 1 || v != std::floor(v)) throw Error("--set cnp_period: must be a positive integer");
      t.cnp_period = static_cast<int>(v);
      break;
  }
}

// the simulator options and area of a --config file (or the defaults), and a note of its source
struct BaseConfig {
  SimOptions sim;
  Area area;
  std::string source = "defaults";
};

BaseConfig read_base(const std::string& config) {
  BaseConfig b;
  if (config.empty()) return b;
  const StudyConfig cfg = read_config_file(config);
  b.sim.utility = cfg.utility;
  b.sim.default_speed = cfg.default_speed;
  b.sim.endurance = cfg.endurance;
  b.sim.max_cycles = cfg.max_cycles;
  b.area = cfg.area;
  std::ifstream in(config, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  b.source = config + " (" + hex64(fnv1a(text.str())) + ")";
  if (!cfg.ignored_keys.empty()) {
    std::string keys;
    for (const std::string& k : cfg.ignored_keys) keys += (keys.empty() ? "" : ", ") + k;
    std::cerr << "dta: " << config << ": ignored keys without meaning here: " << keys << "\n";
  }
  return b;
}

struct TuneArgs {
  std::string family = "ANY,ANY_central,MULTI";
  std::string tasks = "1,2,5,10,25,50,100";
  std::string robots = "1,2,5,10";
  std::string objective = "pct_complete";
  std::string algorithm = "bobyqa";
  std::string local = "bobyqa";
  std::optional<double> global_share;
  int budget = 200;
  int train = 64;
  int validation = 500;
  int test = 2000;
  int candidates = 5;
  int repeat = 1;
  int bootstrap = 2000;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out = "tune-out";
  std::string config;
  std::string allocator = "uf";
  std::string free = "weights,m,s";
  std::vector<std::string> bounds;
  std::vector<std::string> sets;
  double weight_floor = 0.0;
  std::string simplex = "stick";
  bool no_random = false;
};

void apply_bound(ParamSpace& space, const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':');
  if (eq == std::string::npos || colon == std::string::npos || colon < eq) {
    throw Error("--bound '" + text + "': the form is NAME=LO:HI, e.g. m=0:500");
  }
  const TunedParam p = parse_tuned_param(text.substr(0, eq));
  const ParamBounds b{to_double(text.substr(eq + 1, colon - eq - 1), "--bound " + text),
                      to_double(text.substr(colon + 1), "--bound " + text)};
  switch (p) {
    case TunedParam::SigmoidM: space.m_bounds = b; break;
    case TunedParam::SigmoidS: space.s_bounds = b; break;
    case TunedParam::DMax: space.d_max_bounds = b; break;
    case TunedParam::CnpPeriod: space.cnp_period_bounds = b; break;
    default: throw Error("--bound '" + text + "': weights have no bounds of their own; use --weight-floor");
  }
}

void run_tune(const TuneArgs& a, const GlobalOptions& global) {
  const BaseConfig base = read_base(a.config);
  TuneOptions o;
  o.space.base.utility = base.sim.utility;
  o.space.base.cnp_period = base.sim.cnp_auction_period;
  for (const std::string& s : a.sets) apply_set(o.space.base, s);
  o.space.free.fill(false);
  for (const std::string& name : split(a.free, ',')) {
    if (name == "weights") {
      for (int i = 0; i < 4; ++i) o.space.free[static_cast<std::size_t>(i)] = true;
    } else {
      o.space.free[static_cast<std::size_t>(parse_tuned_param(name))] = true;
    }
  }
  for (const std::string& b : a.bounds) apply_bound(o.space, b);
  o.space.weight_floor = a.weight_floor;
  if (a.simplex == "stick") o.space.encoding = SimplexEncoding::StickBreaking;
  else if (a.simplex == "equality") o.space.encoding = SimplexEncoding::Equality;
  else throw Error("--simplex must be 'stick' or 'equality', got '" + a.simplex + "'");
  o.objective = parse_objective(a.objective);
  o.search.algorithm = parse_algorithm(a.algorithm);
  o.search.local = parse_algorithm(a.local);
  o.search.global_share = a.global_share;
  o.search.budget = a.budget;
  o.pools.families = to_families(a.family, base.area);
  o.pools.task_counts = to_counts(a.tasks, "--tasks");
  o.pools.robot_counts = to_counts(a.robots, "--robots");
  o.train = a.train;
  o.validation = a.validation;
  o.test = a.test;
  o.candidates = a.candidates;
  o.repeat = a.repeat;
  o.bootstrap = a.bootstrap;
  o.random_reference = !a.no_random;
  o.seed = a.seed;
  o.out_dir = a.out;
  const AllocatorKind allocator = parse_allocator(a.allocator);
  SimOptions sim = base.sim;
  sim.utility = o.space.base.utility;
  sim.cnp_auction_period = o.space.base.cnp_period;
  o.settings_text = "allocator " + std::string(to_string(allocator)) + "\nconfig " + base.source + "\nsim speed " +
                    std::to_string(sim.default_speed) + " endurance " + std::to_string(sim.endurance) + " cycles " +
                    std::to_string(sim.max_cycles);
  o.validate();
  if (o.test < 1000) {
    std::cerr << "dta tune: note: a test pool of " << o.test << " scenarios is below the recommended 1000\n";
  }
  const CapabilityData data = load_data(global);
  SimPoolEvaluator evaluator(data, sim, allocator, o.objective, a.threads);
  const TuneReport r = run_tuning(o, evaluator);
  std::cout << r.markdown << "\n";
  char line[400];
  std::snprintf(line, sizeof line,
                "tune: %d evaluations logged in %.2f s wall time on %d threads; outputs in %s (result.json, report.md, "
                "evaluations*.csv, timing.json)\n",
                r.evaluations, r.wall_seconds,
                a.threads > 0 ? a.threads : static_cast<int>(std::thread::hardware_concurrency()), a.out.c_str());
  std::cout << line;
}

struct EvalArgs {
  std::string scenario;  // a scenario file, or empty: generate from the key
  std::string family = "ANY";
  int tasks = 10;
  int robots = 5;
  int index = 0;
  std::uint64_t seed = 1;   // base seed of the generated scenario
  std::optional<std::uint64_t> run_seed;  // the run's seed (RS, message loss); default from the scenario
  std::vector<std::string> sets;
  bool normalize = false;
  std::string objective = "pct_complete";
  std::string allocator = "uf";
  std::string config;
};

void run_eval(const EvalArgs& a, const GlobalOptions& global) {
  const BaseConfig base = read_base(a.config);
  TunedSetting t;
  t.utility = base.sim.utility;
  t.cnp_period = base.sim.cnp_auction_period;
  for (const std::string& s : a.sets) apply_set(t, s);
  if (a.normalize) t.utility.weights = t.utility.weights.normalized();
  t.utility.validate();
  const ObjectiveSpec objective = parse_objective(a.objective);
  const AllocatorKind allocator = parse_allocator(a.allocator);
  const CapabilityData data = load_data(global);
  Scenario scenario;
  std::uint64_t scenario_seed_value = 0;
  if (!a.scenario.empty()) {
    scenario = read_scenario_file(a.scenario, base.area);
    scenario_seed_value = fnv1a(a.scenario);
  } else {
    const std::vector<GeneratorFamily> f = to_families(a.family, base.area);
    if (f.size() != 1) throw Error("eval: --family takes one family");
    if (a.tasks < 1 || a.robots < 1 || a.index < 0) throw Error("eval: --tasks, --robots >= 1 and --index >= 0");
    const ScenarioKey key{f.front(), a.tasks, a.robots, a.index};
    scenario_seed_value = scenario_seed(key, a.seed);
    scenario = generate_scenario_from_seed(key, scenario_seed_value, data);
  }
  const std::uint64_t rs = a.run_seed ? *a.run_seed : derive_seed(scenario_seed_value, {seed_streams::kRun});
  Metrics m;
  const std::optional<double> j = evaluate_one(scenario, data, base.sim, allocator, t, objective, rs, &m);
  std::printf("setting %s\n", describe(t).c_str());
  std::printf("pct_complete %.17g\nfairness %.17g\ncommunications %lld\n", m.pct_complete, m.fairness,
              static_cast<long long>(m.messages));
  if (m.utility_achieved) std::printf("utility_achieved %.17g\n", *m.utility_achieved);
  if (m.distance_per_task) std::printf("distance_per_task %.17g\n", *m.distance_per_task);
  if (m.reactivity) std::printf("reactivity %.17g\n", *m.reactivity);
  // the last line: the cost to minimise (irace minimises), -J for a maximised objective;
  // an undefined objective is a large cost
  if (!j) std::fprintf(stderr, "dta eval: the objective is undefined for this run (no task completed)\n");
  const double cost = j ? (objective.maximize() ? -*j : *j) : 1e12;
  std::printf("%.17g\n", cost);
}

}  // namespace

void add_tune_commands(CLI::App& root, const GlobalOptions& global) {
  auto ta = std::make_shared<TuneArgs>();
  CLI::App* tune = root.add_subcommand(
      "tune", "search the utility weights, m and s (and optionally D_max, the CNP period) with NLopt; "
              "train/validation/test pools; resumable");
  std::string algos;
  for (const auto& e : algorithms()) algos += "\n  " + std::string(e.names.front()) + ": " + std::string(e.description);
  std::string metrics;
  for (const auto& e : tune_metrics()) metrics += "\n  " + std::string(e.names.front()) + ": " + std::string(e.description);
  tune->add_option("--family", ta->family, "families, comma separated: BOMB (or another capability), ANY, MULTI, "
                                            "each optionally with _central")->capture_default_str();
  tune->add_option("--tasks", ta->tasks, "task counts the pools cycle through")->capture_default_str();
  tune->add_option("--robots", ta->robots, "robot counts the pools cycle through")->capture_default_str();
  tune->add_option("--objective", ta->objective, "a metric, or metric:weight,... (a maximised combination with "
                                                  "minimised metrics negated)" + metrics)->capture_default_str();
  tune->add_option("--algorithm", ta->algorithm, "search algorithm:" + algos)->capture_default_str();
  tune->add_option("--local", ta->local, "mlsl's local algorithm and the schedule's second stage")->capture_default_str();
  tune->add_option("--global-share", ta->global_share,
                   "global-then-local schedule: this share of the budget for the global --algorithm, the rest "
                   "for --local from its best point");
  tune->add_option("--budget", ta->budget, "evaluations of the search (each on the whole training pool)")
      ->capture_default_str()->check(CLI::Range(1, 10000000));
  tune->add_option("--train", ta->train, "scenarios of the training pool")->capture_default_str()->check(CLI::Range(1, 10000000));
  tune->add_option("--validation", ta->validation, "scenarios of the validation pool")->capture_default_str()->check(CLI::Range(1, 10000000));
  tune->add_option("--test", ta->test, "scenarios of the test pool (>= 1000 recommended)")->capture_default_str()->check(CLI::Range(2, 10000000));
  tune->add_option("--candidates", ta->candidates, "best distinct search points re-scored on validation")->capture_default_str()->check(CLI::Range(1, 1000));
  tune->add_option("--repeat", ta->repeat, "whole tunings with K search seeds and training pools")->capture_default_str()->check(CLI::Range(1, 1000));
  tune->add_option("--bootstrap", ta->bootstrap, "bootstrap resamples")->capture_default_str()->check(CLI::Range(100, 10000000));
  tune->add_option("--seed", ta->seed, "seed of the pools, the search and the bootstrap")->capture_default_str();
  tune->add_option("--threads", ta->threads, "worker threads (default: one per core)")->check(CLI::Range(0, 4096));
  tune->add_option("--out", ta->out, "output folder; rerun the same command to resume")->capture_default_str();
  tune->add_option("--config", ta->config, "a study configuration file (base weights, ranges, cycles, area)")->check(CLI::ExistingFile);
  tune->add_option("--allocator", ta->allocator, "the allocator whose results are optimised (uf, cnp, ...)")->capture_default_str();
  tune->add_option("--free", ta->free, "free parameters: weights (all four) or w_d,w_p,w_s,w_r, m, s, d_max, cnp_period; "
                                        "the others stay fixed at the base")->capture_default_str();
  tune->add_option("--bound", ta->bounds, "NAME=LO:HI for m (0:500), s (10:1000), d_max (100:1000), cnp_period (1:50)");
  tune->add_option("--set", ta->sets, "NAME=VALUE: base (and fixed) value of a parameter, e.g. m=200");
  tune->add_option("--weight-floor", ta->weight_floor, "every free weight >= this")->capture_default_str();
  tune->add_option("--simplex", ta->simplex, "weights encoding: stick (stick-breaking, any algorithm) or equality "
                                              "(cobyla with an equality constraint)")->capture_default_str();
  tune->add_flag("--no-random-reference", ta->no_random, "skip the random search with the same budget");
  tune->callback([ta, &global] { run_tune(*ta, global); });

  auto ea = std::make_shared<EvalArgs>();
  CLI::App* ev = root.add_subcommand(
      "eval", "one setting on one scenario and seed; prints the metrics and, last, the cost to minimise "
              "(-J for a maximised objective): irace's target-runner form");
  ev->add_option("--scenario", ea->scenario, "a scenario file (instead of a generated one)")->check(CLI::ExistingFile);
  ev->add_option("--family", ea->family, "family of the generated scenario")->capture_default_str();
  ev->add_option("--tasks", ea->tasks, "tasks of the generated scenario")->capture_default_str();
  ev->add_option("--robots", ea->robots, "robots of the generated scenario")->capture_default_str();
  ev->add_option("--index", ea->index, "index of the generated scenario in its set")->capture_default_str();
  ev->add_option("--seed", ea->seed, "base seed of the generated scenario")->capture_default_str();
  ev->add_option("--run-seed", ea->run_seed, "seed of the run (default: derived from the scenario's seed)");
  ev->add_option("--set", ea->sets, "NAME=VALUE: w_d, w_p, w_s, w_r, m, s, d_max, cnp_period");
  ev->add_flag("--normalize-weights", ea->normalize, "scale the four weights to sum to 1 (for tuners that draw them freely)");
  ev->add_option("--objective", ea->objective, "a metric, or metric:weight,...")->capture_default_str();
  ev->add_option("--allocator", ea->allocator, "the allocator")->capture_default_str();
  ev->add_option("--config", ea->config, "a study configuration file")->check(CLI::ExistingFile);
  ev->callback([ea, &global] { run_eval(*ea, global); });
}

}  // namespace dta::app
