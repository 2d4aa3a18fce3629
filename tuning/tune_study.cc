#include "tuning/tune_study.h"

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstdlib>

#include "model/capability_data.h"
#include "model/config.h"
#include "model/error.h"
#include "model/file_io.h"
#include "model/format.h"
#include "model/hash.h"
#include "model/progress.h"
#include "model/lists.h"
#include "model/random.h"
#include "model/seed_streams.h"
#include "sim/parallel.h"
#include "sim/sim_setup.h"
#include "tuning/tuner.h"

namespace dta {

namespace {

// the simulator options and area of a --config file (or the defaults), and a note of its source
struct BaseConfig {
  StudyConfig file;  // the configuration as read (the defaults without --config)
  SimOptions sim;
  Area area;
  std::string source = "defaults";
};

// `normalize`: the file's weights may sum to anything positive (they are scaled later)
BaseConfig read_base(const std::string& config, std::ostream& err, bool normalize = false) {
  BaseConfig b;
  if (config.empty()) return b;
  const ConfigFile file = load_config_file(config, ConfigOptions{.normalize_weights = normalize});
  const StudyConfig& cfg = file.config;
  b.file = cfg;
  apply_config(cfg, b.sim);
  b.area = cfg.area;
  // the file's hash goes into the run's fingerprint: a changed config is a different run
  b.source = config + " (" + file.hash + ")";
  if (!cfg.ignored_keys.empty()) {
    err << "dta: " << config << ": ignored keys without meaning here: " << join_names(cfg.ignored_keys) << "\n";
  }
  return b;
}

}  // namespace

std::string picked_config_text(const StudyConfig& base, const TuneReport& report, bool maximize,
                               AllocatorKind allocator) {
  if (report.repeats.empty()) throw Error("tune: no repeat finished, so no setting was picked");
  std::size_t best = 0;
  for (std::size_t i = 1; i < report.repeats.size(); ++i) {
    const double v = report.repeats[i].validation_picked, w = report.repeats[best].validation_picked;
    if (maximize ? v > w : v < w) best = i;
  }
  const RepeatResult& r = report.repeats[best];
  StudyConfig c = base;
  c.utility = r.picked.utility;
  c.cnp_auction_period = r.picked.cnp_period;
  return "# the setting `dta tune` picked for " + std::string(to_string(allocator)) + " (repeat " +
         std::to_string(best) + " of " + std::to_string(report.repeats.size()) + ", validation " +
         number_17g(r.validation_picked) + "): " + describe(r.picked) +
         "\n# use it with --config on run, bench, replay, gap, oracle and eval\n" + write_config(c);
}

std::vector<GeneratorFamily> parse_family_list(const std::string& text, Area area) {
  std::vector<GeneratorFamily> out;
  for (std::string item : split_names(text)) {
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

void apply_setting(TunedSetting& t, const std::string& assignment) {
  apply_assignment(parse_assignment(assignment), t.utility, t.cnp_period);
}

void apply_bound(ParamSpace& space, const std::string& text) {
  const std::size_t eq = text.find('='), colon = text.find(':');
  if (eq == std::string::npos || colon == std::string::npos || colon < eq) {
    throw Error("--bound '" + text + "': the form is NAME=LO:HI, e.g. m=0:500");
  }
  const TunedParam p = parse_tuned_param(text.substr(0, eq));
  const ParamBounds b{parse_finite_number(text.substr(eq + 1, colon - eq - 1), "--bound " + text),
                      parse_finite_number(text.substr(colon + 1), "--bound " + text)};
  switch (p) {
    case TunedParam::SigmoidM: space.m_bounds = b; break;
    case TunedParam::SigmoidS: space.s_bounds = b; break;
    case TunedParam::DMax: space.d_max_bounds = b; break;
    case TunedParam::CnpPeriod: space.cnp_period_bounds = b; break;
    default: throw Error("--bound '" + text + "': weights have no bounds of their own; use --weight-floor");
  }
}

void run_tune_study(const TuneStudyArgs& a, const std::string& data_dir, std::ostream& out, std::ostream& err_stream) {
  std::ostream none(nullptr);  // --quiet: the notes go nowhere
  std::ostream& err = a.quiet ? none : err_stream;
  const BaseConfig base = read_base(a.config, err);
  TuneOptions o;
  o.space.base.utility = base.sim.utility;
  o.space.base.cnp_period = base.sim.cnp_auction_period;
  for (const std::string& s : a.sets) apply_setting(o.space.base, s);
  o.space.free.fill(false);
  for (const std::string& name : split_names(a.free)) {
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
  o.pools.families = parse_family_list(a.family, base.area);
  o.pools.task_counts = parse_count_list(a.tasks, "--tasks");
  o.pools.robot_counts = parse_count_list(a.robots, "--robots");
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
  if (o.test < 1000) err << "dta tune: note: a test pool of " << o.test << " scenarios is below the recommended 1000\n";
  const CapabilityData data = CapabilityData::load(data_dir);
  SimPoolEvaluator evaluator(data, sim, allocator, o.objective, a.threads);
  ProgressMeter progress("tune", "runs", 0, !a.no_progress && !a.quiet);
  o.progress = &progress;
  const TuneReport r = run_tuning(o, evaluator);
  progress.finish();
  write_file_atomically((std::filesystem::path(a.out) / "best.cfg").string(),
                        picked_config_text(base.file, r, o.objective.maximize(), allocator));
  if (!a.quiet) out << r.markdown << "\n";
  char line[400];
  std::snprintf(line, sizeof line,
                "tune: %d evaluations logged in %.2f s wall time on %d threads; outputs in %s (best.cfg, result.json, "
                "report.md, evaluations*.csv, timing.json)\n",
                r.evaluations, r.wall_seconds,
                worker_count(a.threads), a.out.c_str());
  out << line;
}

void run_eval_study(const EvalStudyArgs& a, const std::string& data_dir, std::ostream& out, std::ostream& err_stream) {
  std::ostream none(nullptr);  // --quiet: the notes go nowhere
  std::ostream& err = a.quiet ? none : err_stream;
  const BaseConfig base = read_base(a.config, err, a.normalize);
  TunedSetting t;
  t.utility = base.sim.utility;
  t.cnp_period = base.sim.cnp_auction_period;
  for (const std::string& s : a.sets) apply_setting(t, s);
  if (a.normalize) t.utility.weights = t.utility.weights.normalized();
  t.utility.validate();
  const ObjectiveSpec objective = parse_objective(a.objective);
  const AllocatorKind allocator = parse_allocator(a.allocator);
  const CapabilityData data = CapabilityData::load(data_dir);
  Scenario scenario;
  std::uint64_t scenario_seed_value = 0;
  if (!a.scenario.empty()) {
    scenario = read_scenario_file(a.scenario, base.area);
    scenario_seed_value = fnv1a(a.scenario);
  } else {
    const std::vector<GeneratorFamily> f = parse_family_list(a.family, base.area);
    if (f.size() != 1) throw Error("eval: --family takes one family");
    if (a.tasks < 1 || a.robots < 1 || a.index < 0) throw Error("eval: --tasks, --robots >= 1 and --index >= 0");
    const ScenarioKey key{f.front(), a.tasks, a.robots, a.index};
    scenario_seed_value = scenario_seed(key, a.seed);
    scenario = generate_scenario_from_seed(key, scenario_seed_value, data);
  }
  const std::uint64_t rs = a.run_seed ? *a.run_seed : seed_streams::run_seed(scenario_seed_value);
  Metrics m;
  const std::optional<double> j = evaluate_one(scenario, data, base.sim, allocator, t, objective, rs, &m);
  // "%.17g": every double reads back exactly
  auto exact = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  out << "setting " << describe(t) << "\n";
  // an undefined metric (docs/model.md#metrics) has no line
  if (m.pct_complete) out << "pct_complete " << exact(*m.pct_complete) << "\n";
  if (m.fairness) out << "fairness " << exact(*m.fairness) << "\n";
  out << "communications " << static_cast<long long>(m.messages) << "\n";
  if (m.utility_achieved) out << "utility_achieved " << exact(*m.utility_achieved) << "\n";
  if (m.distance_per_task) out << "distance_per_task " << exact(*m.distance_per_task) << "\n";
  if (m.reactivity) out << "reactivity " << exact(*m.reactivity) << "\n";
  // irace minimises: -J for a maximised objective; an undefined objective is a large cost
  if (!j) {
    err << "dta eval: the objective is undefined for this run ("
        << (m.tasks_total == 0 ? "the scenario has no tasks" : "no task completed") << "); the cost is 1e12\n";
  }
  const double cost = j ? (objective.maximize() ? -*j : *j) : 1e12;
  out << exact(cost) << "\n";
}

}  // namespace dta
