#include "benchmarks/suites.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "model/config.h"
#include "model/error.h"
#include "model/format.h"
#include "model/lists.h"
#include "sim/allocator_registry.h"
#include "sim/sim_setup.h"

namespace dta {

namespace {

GeneratorFamily gen(CapabilityMode mode, bool central = false, Capability cap = Capability::Bomb) {
  GeneratorFamily g;
  g.mode = mode;
  g.central = central;
  g.capability = cap;
  return g;
}

// the four families of the study's comparison (docs/model.md#scenario-generation)
SuiteFamily homogeneous() {
  return {"homogeneous", "Homogeneous (BOMB)", gen(CapabilityMode::Single)};
}
SuiteFamily random_placed() {
  return {"random", "Heterogeneous, randomly placed (ANY)", gen(CapabilityMode::Any)};
}
SuiteFamily central() {
  return {"central", "Heterogeneous, centrally located (ANY, central start)", gen(CapabilityMode::Any, true)};
}
SuiteFamily multi() {
  return {"multi", "Heterogeneous, multi-capable (MULTI)", gen(CapabilityMode::Multi)};
}

const std::vector<int> kTasks = {1, 2, 5, 10, 25, 50, 100};
const std::vector<int> kRobots = {1, 2, 5, 10};

SuiteVariant plain(std::string name, AllocatorKind kind) {
  SuiteVariant v;
  v.name = std::move(name);
  v.allocator = kind;
  return v;
}
// the allocator as it is, named by its label in the registry ("UF")
SuiteVariant plain(AllocatorKind kind) { return plain(std::string(allocator_info(kind).label), kind); }

// "A, B and C"
std::string and_list(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  }
  return out;
}

SuiteVariant weighted(std::string name, double d, double p, double s, double r) {
  SuiteVariant v = plain(std::move(name), AllocatorKind::Utility);
  v.weights = UtilityWeights{d, p, s, r};
  return v;
}

std::vector<SuiteDef> build_suites() {
  std::vector<SuiteDef> out;

  SuiteDef comparison;
  comparison.name = "comparison";
  comparison.title = "Comparison of allocators (the study's main experiment)";
  comparison.description = "UF, RS, CNP and KS on the four families x tasks 1..100 x robots 1..10 x 50 scenarios";
  comparison.families = {homogeneous(), random_placed(), central(), multi()};
  comparison.task_counts = kTasks;
  comparison.robot_counts = kRobots;
  for (AllocatorKind k : kAllAllocators) comparison.variants.push_back(plain(k));
  out.push_back(comparison);

  SuiteDef weights;
  weights.name = "weights";
  weights.title = "Utility weights (UF, the study's five weight sets)";
  weights.description = "UF with all weights 0.25 and with each weight in turn 0.50 (others 0.17/0.17/0.16)";
  weights.families = comparison.families;
  weights.task_counts = kTasks;
  weights.robot_counts = kRobots;
  weights.variants = {weighted("UF w=0.25/0.25/0.25/0.25", 0.25, 0.25, 0.25, 0.25),
                      weighted("UF proximity 0.50", 0.50, 0.17, 0.17, 0.16),
                      weighted("UF priority 0.50", 0.17, 0.50, 0.17, 0.16),
                      weighted("UF suitability 0.50", 0.17, 0.17, 0.50, 0.16),
                      weighted("UF rarity 0.50", 0.17, 0.17, 0.16, 0.50)};
  weights.notes = {"Weights are (proximity, priority, suitability, rarity); a 0.50 weight leaves the others "
                   "0.17/0.17/0.16 in that order."};
  out.push_back(weights);

  SuiteDef proximity;
  proximity.name = "proximity";
  proximity.title = "Proximity function (UF, linear against sigmoid settings)";
  proximity.description = "UF with the linear proximity and the sigmoid with m in {125, 166.67, 250} x s in {50, 100, 150}";
  proximity.families = {homogeneous(), random_placed()};
  proximity.task_counts = kTasks;
  proximity.robot_counts = kRobots;
  {
    SuiteVariant lin = plain("UF linear", AllocatorKind::Utility);
    lin.proximity = ProximityKind::Linear;
    proximity.variants.push_back(lin);
    for (double m : {125.0, 166.67, 250.0}) {
      for (double s : {50.0, 100.0, 150.0}) {
        SuiteVariant v = plain("UF sigmoid m=" + number_g(m) + " s=" + number_g(s), AllocatorKind::Utility);
        v.proximity = ProximityKind::Sigmoid;
        v.sigmoid_m = m;
        v.sigmoid_s = s;
        proximity.variants.push_back(v);
      }
    }
  }
  proximity.notes = {
      "docs/model.md#utility-function: when every other term is equal (one capability, one priority, as in the homogeneous family), any "
      "increasing proximity function ranks tasks by distance alone, so m and s change nothing there; they matter "
      "only where proximity trades off against priority, suitability or rarity."};
  out.push_back(proximity);

  SuiteDef knapsack;
  knapsack.name = "knapsack";
  knapsack.title = "Utility function against the knapsack oracle (homogeneous)";
  knapsack.description = "UF against KS on the homogeneous family";
  knapsack.families = {homogeneous()};
  knapsack.task_counts = kTasks;
  knapsack.robot_counts = kRobots;
  knapsack.variants = {plain(AllocatorKind::Utility), plain(AllocatorKind::Knapsack)};
  out.push_back(knapsack);

  SuiteDef allocators;
  allocators.name = "allocators";
  allocators.title = "Every allocator: the study's four and the literature's baselines";
  // every registered allocator, in the registry's order: a new one joins this suite
  std::vector<std::string> labels;
  for (const AllocatorInfo& a : dta::allocators()) {
    allocators.variants.push_back(plain(a.kind));
    labels.emplace_back(a.label);
  }
  allocators.description = and_list(labels) + " on the four families x tasks 1..100 x robots 1..10";
  allocators.families = comparison.families;
  allocators.task_counts = kTasks;
  allocators.robot_counts = kRobots;
  allocators.notes = {
      "greedy and hungarian are central planners (fleet tracking free, messages only on changes); SSI runs a central "
      "auctioneer; uf-intent and CBBA are decentralised (docs/allocators.md)."};
  out.push_back(allocators);

  // a few communication ranges, the same for robots and for the central parties (at the centre)
  SuiteDef range;
  range.name = "range";
  range.title = "Limited communication range (robots and central parties alike)";
  range.description = "UF, CNP, CBBA and uf-intent with comm and central range unlimited, 400, 200 and 100";
  range.families = {homogeneous(), central()};
  range.task_counts = {10, 25, 50};
  range.robot_counts = {5, 10};
  range.scenarios_per_set = 20;
  for (const std::optional<double>& radius : {std::optional<double>(), std::optional<double>(400.0),
                                              std::optional<double>(200.0), std::optional<double>(100.0)}) {
    const std::string tag = radius ? " r=" + number_g(*radius) : " r=inf";
    for (SuiteVariant v : {plain(AllocatorKind::Utility), plain(AllocatorKind::ContractNet),
                           plain(AllocatorKind::Cbba), plain(AllocatorKind::UtilityIntent)}) {
      v.name += tag;
      v.comm_range = radius;
      v.central_range = radius;
      range.variants.push_back(v);
    }
  }
  range.notes = {"r: the radius of delivery between robots and between a robot and the broadcaster / contractor "
                 "at the area's centre; messages out of range are neither delivered nor counted."};
  out.push_back(range);

  return out;
}

// every simulator option that changes results, for the plan's fingerprint
void add_sim_settings(const SimOptions& o, std::vector<std::pair<std::string, std::string>>& s) {
  const UtilityParams& u = o.utility;
  s.emplace_back("weights", number_17g(u.weights.proximity) + "/" + number_17g(u.weights.priority) + "/" +
                                number_17g(u.weights.suitability) + "/" + number_17g(u.weights.rarity));
  s.emplace_back("proximity", std::string(to_string(u.proximity)));
  s.emplace_back("priority_fn", std::string(to_string(u.priority)));
  s.emplace_back("suitability_fn", std::string(to_string(u.suitability)));
  s.emplace_back("rarity_fn", std::string(to_string(u.rarity)));
  s.emplace_back("d_max", number_17g(u.d_max));
  s.emplace_back("sigmoid_m", number_17g(u.sigmoid_m));
  s.emplace_back("sigmoid_s", number_17g(u.sigmoid_s));
  s.emplace_back("default_speed", number_17g(o.default_speed));
  s.emplace_back("endurance", number_17g(o.endurance));
  s.emplace_back("max_cycles", std::to_string(o.max_cycles));
  s.emplace_back("cnp_auction_period", std::to_string(o.cnp_auction_period));
  s.emplace_back("cnp_completion_timeout", std::to_string(o.cnp_completion_timeout));
  s.emplace_back("transmitted_private", o.transmitted_private ? "true" : "false");
  s.emplace_back("message_loss", number_17g(o.message_loss));
  s.emplace_back("oracle", std::string(to_string(o.oracle)));
  s.emplace_back("hungarian_cost", std::string(to_string(o.hungarian_cost)));
  s.emplace_back("intent_margin", number_17g(o.intent_margin));
  s.emplace_back("cbba_bundle_size", std::to_string(o.cbba_bundle_size));
  s.emplace_back("cbba_discount", number_17g(o.cbba_discount));
  s.emplace_back("comm_range", number_17g(o.comm_range));
  s.emplace_back("central_range", number_17g(o.central_range));
  s.emplace_back("reactivity_from", std::string(to_string(o.reactivity_from)));
  // The order above is part of every bench folder's fingerprint, so it stays; the options of
  // allocators registered since follow, in the registry's order.
  for (const AllocatorInfo& a : dta::allocators()) {
    for (const AllocatorOption& option : a.options) {
      bool listed = false;
      for (const auto& kv : s) listed = listed || kv.first == option.field;
      if (listed) continue;
      const OptionValue v = option.get(o);
      if (const int* i = std::get_if<int>(&v)) s.emplace_back(option.field, std::to_string(*i));
      if (const double* d = std::get_if<double>(&v)) s.emplace_back(option.field, number_17g(*d));
      if (const std::string* name = std::get_if<std::string>(&v)) s.emplace_back(option.field, *name);
    }
  }
}

}  // namespace

const std::vector<SuiteDef>& suites() {
  static const std::vector<SuiteDef> all = build_suites();
  return all;
}

std::vector<std::string> read_bench_config(const std::string& config, bool normalize_weights, const SuiteDef& suite,
                                           SuiteRunOptions& opts, std::ostream& err) {
  const ConfigFile file = load_config_file(config, ConfigOptions{.normalize_weights = normalize_weights});
  const StudyConfig& cfg = file.config;
  apply_config(cfg, opts.sim);
  opts.area = cfg.area;
  opts.config_source = std::filesystem::path(config).filename().string() + " (" + file.hash + ")";
  if (!cfg.allocators.empty()) {
    err << "dta bench: " << config << ": MobileRobotType is ignored; the suite '" << suite.name
        << "' defines its allocators\n";
  }
  if (!cfg.scenario_files.empty()) err << "dta bench: " << config << ": ScenarioFileName is ignored (use --scenarios DIR)\n";
  if (!cfg.ignored_keys.empty()) {
    err << "dta bench: " << config << ": ignored keys without meaning here: " << join_names(cfg.ignored_keys) << "\n";
  }
  return cfg.plot_methods;
}

const SuiteDef& find_suite(std::string_view name) {
  for (const SuiteDef& s : suites()) {
    if (s.name == name) return s;
  }
  std::string names;
  for (const SuiteDef& s : suites()) names += (names.empty() ? "" : ", ") + s.name;
  throw Error("unknown suite '" + std::string(name) + "'; the suites are " + names);
}

namespace {

// a family of `preset` or of any suite by name, else the generator's family of that name
SuiteFamily family_named(const SuiteDef& preset, const std::string& name) {
  std::string key = name;
  for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const SuiteFamily& f : preset.families) {
    if (f.name == key) return f;
  }
  for (const SuiteDef& s : suites()) {
    for (const SuiteFamily& f : s.families) {
      if (f.name == key) return f;
    }
  }
  const std::string_view suffix = "_central";
  const bool central = key.size() > suffix.size() && key.ends_with(suffix);
  const std::string mode = central ? key.substr(0, key.size() - suffix.size()) : key;
  GeneratorFamily g;
  try {
    g = parse_capability_mode(mode, central);
  } catch (const Error& e) {
    throw Error("--family '" + name + "': neither a suite family (homogeneous, random, central, multi) nor a "
                "generator family (" + e.what() + ")");
  }
  // a generator family the study names keeps the study's name
  for (const SuiteDef& s : suites()) {
    for (const SuiteFamily& f : s.families) {
      if (f.generator == g) return f;
    }
  }
  return {g.name(), g.name() + " (generated)", g};
}

}  // namespace

SuiteDef choose_grid(const SuiteDef& preset, const SuiteGrid& grid) {
  SuiteDef s = preset;
  std::vector<std::string> changed;
  if (!grid.families.empty()) {
    s.families.clear();
    for (const std::string& name : grid.families) {
      SuiteFamily f = family_named(preset, name);
      for (const SuiteFamily& had : s.families) {
        if (had.name == f.name) throw Error("--family: '" + name + "' names the family " + f.name + " twice");
      }
      s.families.push_back(std::move(f));
    }
    std::vector<std::string> names;
    for (const SuiteFamily& f : s.families) names.push_back(f.name);
    changed.push_back("families " + join_names(names));
  }
  auto counts = [](const std::vector<int>& v) {
    std::string out;
    for (int n : v) out += (out.empty() ? "" : ",") + std::to_string(n);
    return out;
  };
  if (!grid.task_counts.empty()) {
    s.task_counts = grid.task_counts;
    changed.push_back("tasks " + counts(grid.task_counts));
  }
  if (!grid.robot_counts.empty()) {
    s.robot_counts = grid.robot_counts;
    changed.push_back("robots " + counts(grid.robot_counts));
  }
  if (!grid.allocators.empty()) {
    s.variants.clear();
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < grid.allocators.size(); ++i) {
      const AllocatorKind k = grid.allocators[i];
      for (std::size_t j = 0; j < i; ++j) {
        if (grid.allocators[j] == k) {
          throw Error("--allocator: " + std::string(allocator_info(k).label) + " is named twice");
        }
      }
      bool had = false;
      for (const SuiteVariant& v : preset.variants) {
        if (v.allocator != k) continue;
        s.variants.push_back(v);
        had = true;
      }
      if (!had) s.variants.push_back(plain(k));
      labels.emplace_back(allocator_info(k).label);
    }
    changed.push_back("allocators " + join_names(labels));
  }
  if (!changed.empty()) {
    std::string what;
    for (const std::string& c : changed) what += (what.empty() ? "" : "; ") + c;
    s.title += " (chosen grid: " + what + ")";
    s.notes.push_back("The grid was chosen on the command line over the suite '" + preset.name + "': " + what + ".");
  }
  return s;
}

void SuiteRunOptions::validate() const {
  if (scenarios_per_set < 0) {
    throw Error("--count must be >= 1 (got " + std::to_string(scenarios_per_set) + ")");
  }
  sim.validate();
  if (!std::isfinite(area.width) || !std::isfinite(area.height) || area.width <= 0.0 || area.height <= 0.0) {
    throw Error("area must have a finite, positive width and height");
  }
  try {
    check_appear_window(appear_window);
  } catch (const Error& e) {
    throw Error(std::string("--appear-window: ") + e.what());
  }
  if (!scenarios_dir.empty() && appear_window != kTaskAppearWindow) {
    throw Error("--appear-window: applies to generated scenarios only, not to the files of --scenarios");
  }
}

SimOptions variant_options(const SimOptions& base, const SuiteVariant& variant) {
  SimOptions o = base;
  if (variant.weights) o.utility.weights = *variant.weights;
  if (variant.proximity) o.utility.proximity = *variant.proximity;
  if (variant.sigmoid_m) o.utility.sigmoid_m = *variant.sigmoid_m;
  if (variant.sigmoid_s) o.utility.sigmoid_s = *variant.sigmoid_s;
  if (variant.comm_range) o.comm_range = *variant.comm_range;
  if (variant.central_range) o.central_range = *variant.central_range;
  return o;
}

// ---- plans ----

BenchPlan make_plan(const SuiteDef& suite, const SuiteRunOptions& options) {
  options.validate();
  const int per_set = options.scenarios_per_set > 0 ? options.scenarios_per_set : suite.scenarios_per_set;
  const Area area = options.area;
  BenchPlan plan;
  BenchMeta& meta = plan.meta;
  meta.suite = suite.name;
  meta.title = suite.title;
  meta.metrics = run_metric_columns();
  for (const SuiteVariant& v : suite.variants) {
    variant_options(options.sim, v).validate();
    meta.variants.push_back(v.name);
    meta.allocators.emplace_back(allocator_info(v.allocator).label);
  }
  meta.notes = suite.notes;
  plan.file_area = area;

  if (options.scenarios_dir.empty()) {
    // generated on the fly: family, tasks, robots, index
    meta.settings.emplace_back("scenarios", "generated");
    meta.settings.emplace_back("seed", std::to_string(options.seed));
    meta.settings.emplace_back("scenarios_per_set", std::to_string(per_set));
    for (std::size_t f = 0; f < suite.families.size(); ++f) {
      GeneratorFamily g = suite.families[f].generator;
      g.area = area;
      g.appear_window = options.appear_window;
      meta.families.push_back({suite.families[f].name, suite.families[f].label});
      plan.generators.push_back(g);
      for (int t : suite.task_counts) {
        for (int r : suite.robot_counts) {
          for (int i = 0; i < per_set; ++i) {
            const ScenarioKey key{g, t, r, i};
            plan.scenarios.push_back(
                {f, t, r, i, scenario_seed(key, options.seed), "", scenario_file_name(key, options.seed)});
          }
        }
      }
    }
  } else {
    // from a folder: each manifest family goes to the suite family generated the same way,
    // or becomes a family of its own
    const std::string manifest = options.scenarios_dir + "/manifest.csv";
    if (!std::filesystem::exists(manifest)) {
      throw Error(options.scenarios_dir + ": no manifest.csv (make the folder with `dta generate`)");
    }
    const std::vector<ManifestEntry> entries = read_manifest(manifest);
    meta.settings.emplace_back("scenarios", std::filesystem::absolute(options.scenarios_dir).lexically_normal().string());
    if (options.scenarios_per_set > 0) meta.settings.emplace_back("scenarios_per_set", std::to_string(per_set));
    std::map<std::string, std::size_t> family_of;  // manifest family -> plan family
    for (std::size_t f = 0; f < suite.families.size(); ++f) {
      GeneratorFamily g = suite.families[f].generator;
      g.area = area;
      family_of.emplace(g.name(), f);
      meta.families.push_back({suite.families[f].name, suite.families[f].label});
      plan.generators.push_back(g);
    }
    std::vector<std::vector<PlannedScenario>> by_family(meta.families.size());
    for (const ManifestEntry& e : entries) {
      if (options.scenarios_per_set > 0 && e.index >= per_set) continue;
      auto it = family_of.find(e.family);
      if (it == family_of.end()) {
        it = family_of.emplace(e.family, meta.families.size()).first;
        meta.families.push_back({e.family, e.family + " (from " + options.scenarios_dir + ")"});
        plan.generators.push_back(GeneratorFamily{});
        by_family.emplace_back();
      }
      const std::string file = options.scenarios_dir + "/" + e.file;
      by_family[it->second].push_back({it->second, e.tasks, e.robots, e.index, e.seed, file, file});
    }
    // families with no file in the folder are left out
    BenchPlan kept;
    kept.meta = meta;
    kept.meta.families.clear();
    kept.file_area = area;
    for (std::size_t f = 0; f < by_family.size(); ++f) {
      if (by_family[f].empty()) continue;
      const std::size_t nf = kept.meta.families.size();
      kept.meta.families.push_back(meta.families[f]);
      kept.generators.push_back(plan.generators[f]);
      for (PlannedScenario s : by_family[f]) {
        s.family = nf;
        kept.scenarios.push_back(std::move(s));
      }
    }
    if (kept.scenarios.empty()) throw Error(manifest + ": lists no scenario to run");
    plan = std::move(kept);
  }
  plan.meta.settings.emplace_back("area", number_17g(area.width) + "x" + number_17g(area.height));
  plan.meta.settings.emplace_back("appear_window", number_17g(options.appear_window));
  add_sim_settings(options.sim, plan.meta.settings);
  if (!options.config_source.empty()) plan.meta.settings.emplace_back("config", options.config_source);
  seal_plan(plan);
  return plan;
}

JobRunner make_runner(const SuiteDef& suite, const SuiteRunOptions& options, const CapabilityData& data) {
  std::vector<AllocatorKind> kinds;
  std::vector<SimOptions> sims;
  for (const SuiteVariant& v : suite.variants) {
    kinds.push_back(v.allocator);
    sims.push_back(variant_options(options.sim, v));
    sims.back().validate();
  }
  return [kinds, sims, &data](const Scenario& scenario, std::size_t variant, std::uint64_t seed) {
    return run_metric_values(run(scenario, data, kinds[variant], sims[variant], seed));
  };
}

}  // namespace dta
