#include "benchmarks/suites.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "benchmarks/bench_results.h"
#include "model/error.h"
#include "sim/allocator_registry.h"
#include "sim/scenario_builder.h"

namespace dta {
namespace {

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

TEST(Suites, TheStudysSuitesExist) {
  std::vector<std::string> names;
  for (const SuiteDef& s : suites()) names.push_back(s.name);
  EXPECT_EQ((std::vector<std::string>{"comparison", "weights", "proximity", "knapsack", "allocators", "range"}), names);
  EXPECT_THROW(find_suite("nosuch"), Error);
}

TEST(Suites, ComparisonIsTheStudysFullExperiment) {
  const SuiteDef& s = find_suite("comparison");
  BenchPlan plan = make_plan(s, SuiteRunOptions{});
  // 4 families x 7 task counts x 4 robot counts x 50 scenarios, each with 4 allocators
  EXPECT_EQ(4u * 7 * 4 * 50, plan.scenarios.size());
  EXPECT_EQ(4u * 7 * 4 * 50 * 4, plan.meta.jobs());
  EXPECT_EQ((std::vector<std::string>{"UF", "RS", "CNP", "KS"}), plan.meta.variants);
  ASSERT_EQ(4u, plan.generators.size());
  EXPECT_EQ("bomb", plan.generators[0].name());
  EXPECT_EQ("any", plan.generators[1].name());
  EXPECT_EQ("any_central", plan.generators[2].name());
  EXPECT_EQ("multi", plan.generators[3].name());
  // scenarios are keyed and seeded one by one, so every seed differs
  std::set<std::uint64_t> seeds;
  for (const PlannedScenario& p : plan.scenarios) seeds.insert(p.seed);
  EXPECT_EQ(plan.scenarios.size(), seeds.size());
  // the fingerprint follows the seed and the scenarios per set
  SuiteRunOptions other;
  other.seed = 2;
  EXPECT_NE(plan.meta.fingerprint, make_plan(s, other).meta.fingerprint);
  other = SuiteRunOptions{};
  other.scenarios_per_set = 2;
  BenchPlan small = make_plan(s, other);
  EXPECT_EQ(4u * 7 * 4 * 2, small.scenarios.size());
  EXPECT_NE(plan.meta.fingerprint, small.meta.fingerprint);
}

TEST(Suites, WeightSetsSumToOne) {
  const SuiteDef& s = find_suite("weights");
  ASSERT_EQ(5u, s.variants.size());
  for (const SuiteVariant& v : s.variants) {
    ASSERT_TRUE(v.weights.has_value());
    EXPECT_NEAR(1.0, v.weights->sum(), 1e-12) << v.name;
    EXPECT_NO_THROW(variant_options(SimOptions{}, v).validate());
  }
  // all 0.25, then each weight in turn 0.50
  EXPECT_EQ((UtilityWeights{0.25, 0.25, 0.25, 0.25}), *s.variants[0].weights);
  EXPECT_EQ(0.50, s.variants[1].weights->proximity);
  EXPECT_EQ(0.50, s.variants[2].weights->priority);
  EXPECT_EQ(0.50, s.variants[3].weights->suitability);
  EXPECT_EQ(0.50, s.variants[4].weights->rarity);
}

TEST(Suites, ProximityIsLinearAndNineSigmoids) {
  const SuiteDef& s = find_suite("proximity");
  ASSERT_EQ(1u + 3 * 3, s.variants.size());
  EXPECT_EQ(ProximityKind::Linear, variant_options(SimOptions{}, s.variants[0]).utility.proximity);
  std::set<std::pair<double, double>> ms;
  for (std::size_t i = 1; i < s.variants.size(); ++i) {
    const SimOptions o = variant_options(SimOptions{}, s.variants[i]);
    EXPECT_EQ(ProximityKind::Sigmoid, o.utility.proximity);
    ms.insert({o.utility.sigmoid_m, o.utility.sigmoid_s});
  }
  EXPECT_EQ(9u, ms.size());
  EXPECT_TRUE(ms.count({166.67, 150.0}));
  ASSERT_EQ(2u, s.families.size());
  EXPECT_EQ(CapabilityMode::Single, s.families[0].generator.mode);
  EXPECT_NE(CapabilityMode::Single, s.families[1].generator.mode);
  EXPECT_FALSE(s.notes.empty());
}

TEST(Suites, KnapsackIsUfAgainstKsOnHomogeneous) {
  const SuiteDef& s = find_suite("knapsack");
  ASSERT_EQ(2u, s.variants.size());
  EXPECT_EQ(AllocatorKind::Utility, s.variants[0].allocator);
  EXPECT_EQ(AllocatorKind::Knapsack, s.variants[1].allocator);
  ASSERT_EQ(1u, s.families.size());
  EXPECT_EQ("bomb", s.families[0].generator.name());
}

TEST(Suites, TheRunnerGivesOneValuePerColumnAndMatchesTheSimulator) {
  const SuiteDef& s = find_suite("comparison");
  SuiteRunOptions opts;
  opts.scenarios_per_set = 1;
  BenchPlan plan = make_plan(s, opts);
  JobRunner runner = make_runner(s, opts, data());
  const PlannedScenario& entry = plan.scenarios[plan.scenarios.size() / 2];
  const Scenario scenario = make_scenario(plan, entry, data());
  for (std::size_t v = 0; v < s.variants.size(); ++v) {
    const auto values = runner(scenario, v, run_seed(entry));
    ASSERT_EQ(plan.meta.metrics.size(), values.size());
    const RunResult direct = run(scenario, data(), s.variants[v].allocator, SimOptions{}, run_seed(entry));
    EXPECT_EQ(run_metric_values(direct), values) << s.variants[v].name;
    EXPECT_EQ(direct.metrics.pct_complete, values[1]);
    EXPECT_EQ(static_cast<double>(direct.metrics.messages), values[5]);
  }
}

// a run on a scenario without tasks has no % complete and no fairness (0/0, docs/model.md#metrics):
// runs.csv leaves the cells empty and the aggregates count the run as undefined, so the means are
// those of the other run alone (they were (100 + 50) / 2 and (1 + 0.5) / 2 when an empty scenario
// counted as 100% complete and fair)
TEST(Suites, ARunWithoutTasksIsUndefinedInTheAggregates) {
  const CapabilitySet bomb{Capability::Bomb};
  ScenarioBuilder empty;
  empty.robot(0.0, {100, 100}, bomb, 1.0);
  // one task done, one of the same priority that nobody can do: 50% and fairness 1/2
  ScenarioBuilder half;
  half.robot(0.0, {100, 100}, bomb, 1.0);
  half.task(2.0, {130, 100}, 1, bomb);
  half.task(2.0, {160, 100}, 1, {Capability::Chemical});
  const std::vector<Scenario> scenarios = {empty.build(), half.build()};

  BenchMeta meta;
  meta.suite = "unit";
  meta.families = {{"f", "F"}};
  meta.variants = {"uf"};
  meta.allocators = {"UF"};
  meta.metrics = run_metric_columns();
  meta.scenarios = scenarios.size();
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < meta.metrics.size(); ++i) {
      if (meta.metrics[i].name == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t pct = col("pct_complete"), fair = col("fairness");
  std::vector<RunRow> rows;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const RunResult r = run(scenarios[i], data(), AllocatorKind::Utility, SimOptions{}, 1);
    rows.push_back({.job = i,
                    .family = 0,
                    .index = 0,
                    .scenario_seed = 1,
                    .variant = 0,
                    .run = {.scenario = "s" + std::to_string(i), .allocator = "UF", .run_seed = 1,
                            .tasks = r.metrics.tasks_total, .robots = 1},
                    .values = run_metric_values(r)});
  }
  EXPECT_FALSE(rows[0].values[pct]);
  EXPECT_FALSE(rows[0].values[fair]);
  ASSERT_TRUE(rows[1].values[pct]);
  ASSERT_TRUE(rows[1].values[fair]);
  EXPECT_DOUBLE_EQ(50.0, *rows[1].values[pct]);
  EXPECT_DOUBLE_EQ(0.5, *rows[1].values[fair]);
  // the empty cells read back as undefined
  EXPECT_EQ(rows[0], parse_row(meta, format_row(meta, rows[0]), "row"));

  const BenchOutputs out = make_outputs(meta, rows, Shard{});
  const nlohmann::json agg = nlohmann::json::parse(out.aggregates_json);
  for (const char* name : {"pct_complete", "fairness"}) {
    SCOPED_TRACE(name);
    const nlohmann::json& m = agg.at("overall").at(0).at("metrics").at(name);
    EXPECT_EQ(1, m.at("count"));
    EXPECT_EQ(1, m.at("undefined"));
    EXPECT_DOUBLE_EQ(std::string(name) == "fairness" ? 0.5 : 50.0, m.at("mean").get<double>());
  }
  // the family table: 50.0 % complete, fairness 0.500, from the one run that has them
  EXPECT_NE(out.tables_md.find("| uf | "), std::string::npos) << out.tables_md;
  EXPECT_NE(out.tables_md.find(" 50.0 |"), std::string::npos) << out.tables_md;
  EXPECT_NE(out.tables_md.find(" 0.500 |"), std::string::npos) << out.tables_md;
}

// every allocator by name on the comparison's grid; the baselines' options are in the fingerprint
TEST(Suites, AllocatorsRunsEveryAllocator) {
  const SuiteDef& s = find_suite("allocators");
  std::set<AllocatorKind> kinds;
  for (const SuiteVariant& v : s.variants) kinds.insert(v.allocator);
  EXPECT_EQ(allocators().size(), kinds.size());
  EXPECT_EQ(s.families.size(), find_suite("comparison").families.size());
  SuiteRunOptions opts;
  opts.scenarios_per_set = 1;
  const BenchPlan a = make_plan(s, opts);
  for (const char* key : {"hungarian_cost", "intent_margin", "cbba_bundle_size", "cbba_discount", "comm_range",
                          "central_range"}) {
    bool found = false;
    for (const auto& kv : a.meta.settings) found = found || kv.first == key;
    EXPECT_TRUE(found) << key;
  }
  // a different range, margin or bundle size is a different fingerprint (resuming is refused)
  for (int change = 0; change < 3; ++change) {
    SuiteRunOptions other = opts;
    if (change == 0) other.sim.comm_range = 200.0;
    if (change == 1) other.sim.intent_margin = 0.1;
    if (change == 2) other.sim.cbba_bundle_size = 3;
    EXPECT_NE(a.meta.fingerprint, make_plan(s, other).meta.fingerprint) << change;
  }
}

// the allocators suite is the registry: every allocator under its label, in the registry's order;
// and every allocator option is in the fingerprint, so a changed option refuses to resume
TEST(Suites, AllocatorsSuiteAndFingerprintFollowTheRegistry) {
  const SuiteDef& s = find_suite("allocators");
  ASSERT_EQ(allocators().size(), s.variants.size());
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    EXPECT_EQ(allocators()[i].kind, s.variants[i].allocator);
    EXPECT_EQ(allocators()[i].label, s.variants[i].name);
  }
  SuiteRunOptions opts;
  opts.scenarios_per_set = 1;
  const BenchPlan plan = make_plan(find_suite("comparison"), opts);
  for (const AllocatorInfo& a : allocators()) {
    for (const AllocatorOption& o : a.options) {
      int found = 0;
      for (const auto& kv : plan.meta.settings) found += kv.first == o.field ? 1 : 0;
      EXPECT_EQ(1, found) << o.field;
    }
  }
}

// the range suite: each radius applied to robots and central parties alike
TEST(Suites, RangeVariantsSetTheRadius) {
  const SuiteDef& s = find_suite("range");
  ASSERT_EQ(4u * 4, s.variants.size());
  EXPECT_EQ("UF r=inf", s.variants[0].name);
  EXPECT_FALSE(s.variants[0].comm_range);
  const SimOptions o = variant_options(SimOptions{}, s.variants[15]);
  EXPECT_EQ("uf-intent r=100", s.variants[15].name);
  EXPECT_EQ(100.0, o.comm_range);
  EXPECT_EQ(100.0, o.central_range);
}

}  // namespace
}  // namespace dta
