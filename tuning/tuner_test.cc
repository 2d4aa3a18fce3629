#include "tuning/tuner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "model/error.h"
#include "model/random.h"

namespace dta {
namespace {

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("dta_tuner_test_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

// the log without its seconds column (the only field that depends on the clock), nor the check
std::string log_without_times(const std::string& path) {
  std::stringstream in(slurp(path));
  std::string line, out;
  while (std::getline(in, line)) {
    // drop the last two fields: seconds, check
    const std::size_t c1 = line.rfind(',');
    const std::size_t c2 = line.rfind(',', c1 - 1);
    out += line.substr(0, c2) + "\n";
  }
  return out;
}

// a cheap deterministic stand-in for the simulator: a smooth top at w_d = 0.3, w_p = 0.3,
// m = 150 plus per-scenario noise from the scenario's seed (common random numbers)
std::optional<double> cheap(const TunedSetting& t, const PoolEntry& e) {
  const UtilityWeights& w = t.utility.weights;
  Rng rng(e.scenario_seed);
  const double noise = rng.uniform(-1.0, 1.0);
  const double dm = (t.utility.sigmoid_m - 150.0) / 500.0;
  return 60.0 - 200.0 * (w.proximity - 0.3) * (w.proximity - 0.3) - 100.0 * (w.priority - 0.3) * (w.priority - 0.3) -
         50.0 * dm * dm + noise;
}

GeneratorFamily family(CapabilityMode mode) {
  GeneratorFamily f;
  f.mode = mode;
  return f;
}

TuneOptions small_options(const std::string& out) {
  TuneOptions o;
  o.pools.families = {family(CapabilityMode::Any)};
  o.pools.task_counts = {5, 10};
  o.pools.robot_counts = {2};
  o.search.budget = 40;
  o.train = 8;
  o.validation = 20;
  o.test = 60;
  o.candidates = 3;
  o.bootstrap = 200;
  o.seed = 17;
  o.out_dir = out;
  return o;
}

TEST(Pools, DisjointAndDeterministic) {
  PoolSpec spec;
  spec.families = {family(CapabilityMode::Any), family(CapabilityMode::Multi)};
  const auto train = make_pool(spec, PoolKind::Train, 200, 1);
  const auto val = make_pool(spec, PoolKind::Validation, 200, 1);
  const auto test = make_pool(spec, PoolKind::Test, 1000, 1);
  const auto train_again = make_pool(spec, PoolKind::Train, 200, 1);
  const auto train_other = make_pool(spec, PoolKind::Train, 200, 1, /*stream=*/1);
  std::set<std::uint64_t> seen;
  for (const auto* pool : {&train, &val, &test, &train_other}) {
    for (const auto& e : *pool) EXPECT_TRUE(seen.insert(e.scenario_seed).second);
  }
  for (std::size_t i = 0; i < train.size(); ++i) EXPECT_EQ(train[i].scenario_seed, train_again[i].scenario_seed);
  // entry i cycles families first, then the (tasks, robots) sets
  EXPECT_EQ(CapabilityMode::Any, train[0].key.family.mode);
  EXPECT_EQ(CapabilityMode::Multi, train[1].key.family.mode);
  EXPECT_EQ(1, train[0].key.tasks);
  EXPECT_EQ(2, train[2].key.robots);
  EXPECT_EQ(1, train[2 * 28].key.index);
}

TEST(Objective, ParsesSingleMetricsAndCombinations) {
  const ObjectiveSpec a = parse_objective("pct_complete");
  EXPECT_TRUE(a.maximize());
  const ObjectiveSpec b = parse_objective("distance_per_task");
  EXPECT_FALSE(b.maximize());
  const ObjectiveSpec c = parse_objective("pct_complete:1,communications:0.01");
  EXPECT_TRUE(c.maximize());
  Metrics m;
  m.pct_complete = 80.0;
  m.messages = 300;
  EXPECT_DOUBLE_EQ(1 * 80.0 - 0.01 * 300, *c.score(m));
  EXPECT_FALSE(b.score(m).has_value());  // no completed task: undefined
  EXPECT_DOUBLE_EQ(0.0, *parse_objective("utility_achieved").score(m));
  EXPECT_EQ("pct_complete:1,communications:0.01", c.text());
  EXPECT_THROW(parse_objective("pct"), Error);
  EXPECT_THROW(parse_objective("pct_complete:x"), Error);
}

TEST(Tuner, ImprovesTheCheapObjectiveOnTheTestPool) {
  const std::string dir = fresh_dir("improves");
  FunctionPoolEvaluator ev(cheap);
  const TuneReport r = run_tuning(small_options(dir), ev);
  ASSERT_EQ(1u, r.repeats.size());
  const RepeatResult& rr = r.repeats[0];
  // the default (w_d 0.5, w_p 0.17, m 250) is far from the top: a clear gain
  EXPECT_GT(rr.train_picked, rr.train_default + 5.0);
  EXPECT_GT(rr.test.mean, 5.0);
  EXPECT_GT(rr.test.t_ci.low, 0.0);
  EXPECT_LT(rr.test.wilcoxon.p_value, 1e-6);
  EXPECT_EQ(60u, rr.test.n);
  EXPECT_EQ(40, rr.search_evaluations);
  EXPECT_EQ(40, rr.random_evaluations);
  EXPECT_EQ(5, rr.reference_evaluations);  // the default and four other study sets
  EXPECT_EQ(1 + 3 + 1, rr.validation_evaluations);  // default, candidates, the random best
  EXPECT_EQ(5 + 40 + 40 + 5, r.evaluations);
  EXPECT_TRUE(std::filesystem::exists(dir + "/report.md"));
  const auto j = nlohmann::json::parse(slurp(dir + "/result.json"));
  EXPECT_EQ("pct_complete", j["objective"]);
  // one log row per evaluation plus the header
  std::stringstream log(slurp(dir + "/evaluations.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(log, line)) ++rows;
  EXPECT_EQ(1 + r.evaluations, rows);
}

TEST(Tuner, SameSeedSameResultBitForBit) {
  FunctionPoolEvaluator ev(cheap);
  TuneOptions o = small_options(fresh_dir("same_a"));
  o.search.algorithm = Algorithm::Crs2;
  const TuneReport a = run_tuning(o, ev);
  o.out_dir = fresh_dir("same_b");
  const TuneReport b = run_tuning(o, ev);
  EXPECT_EQ(a.json, b.json);
  EXPECT_EQ(a.markdown, b.markdown);
}

// an evaluator that dies after `limit` pool evaluations, like a killed process
class Dying : public PoolEvaluator {
 public:
  explicit Dying(int limit) : limit_(limit) {}
  std::vector<std::optional<double>> scores(const TunedSetting& t, const std::vector<PoolEntry>& pool) override {
    if (++calls_ > limit_) throw std::runtime_error("killed");
    return inner_.scores(t, pool);
  }

 private:
  FunctionPoolEvaluator inner_{cheap};
  int limit_;
  int calls_ = 0;
};

TEST(Tuner, ResumedRunEndsAsAnUninterruptedOne) {
  for (Algorithm alg : {Algorithm::Bobyqa, Algorithm::Isres}) {
    const std::string full_dir = fresh_dir(std::string("full_") + std::string(to_string(alg)));
    TuneOptions o = small_options(full_dir);
    o.search.algorithm = alg;
    o.repeat = 2;
    FunctionPoolEvaluator ev(cheap);
    const TuneReport full = run_tuning(o, ev);

    const std::string dir = fresh_dir(std::string("resumed_") + std::string(to_string(alg)));
    o.out_dir = dir;
    Rng rng(99);
    int kills = 0;
    for (;;) {
      Dying dying(1 + static_cast<int>(rng.uniform_int(60)));
      try {
        run_tuning(o, dying);
        break;
      } catch (const std::runtime_error& e) {
        ASSERT_STREQ("killed", e.what());
        ++kills;
        // sometimes leave a torn last line, as a kill in the middle of a write would
        if (kills % 2 == 0) {
          std::ofstream(dir + "/evaluations-r0.csv", std::ios::app) << "12,search,,0.1";
        }
      }
      ASSERT_LT(kills, 200);
    }
    EXPECT_GT(kills, 2);
    EXPECT_EQ(full.json, slurp(dir + "/result.json")) << to_string(alg);
    EXPECT_EQ(full.markdown, slurp(dir + "/report.md"));
    EXPECT_EQ(log_without_times(full_dir + "/evaluations-r0.csv"), log_without_times(dir + "/evaluations-r0.csv"));
    EXPECT_EQ(log_without_times(full_dir + "/evaluations-r1.csv"), log_without_times(dir + "/evaluations-r1.csv"));
    // a last run over the finished log evaluates nothing new
    FunctionPoolEvaluator again(cheap);
    const TuneReport replay = run_tuning(o, again);
    EXPECT_EQ(full.evaluations, replay.evaluations);
    EXPECT_EQ(full.json, replay.json);
  }
}

TEST(Tuner, AFolderOfAnotherCommandIsRefused) {
  const std::string dir = fresh_dir("other");
  FunctionPoolEvaluator ev(cheap);
  TuneOptions o = small_options(dir);
  o.search.budget = 10;
  o.random_reference = false;
  run_tuning(o, ev);
  o.search.budget = 11;
  EXPECT_THROW(run_tuning(o, ev), Error);
}

TEST(Tuner, ProgressCountsEveryScenarioRunUpToItsTotal) {
  for (bool random_reference : {true, false}) {
    for (Algorithm alg : {Algorithm::Bobyqa, Algorithm::Random}) {
      const std::string dir = fresh_dir(std::string("progress_") + std::string(to_string(alg)) +
                                        (random_reference ? "_random" : ""));
      TuneOptions o = small_options(dir);
      o.search.algorithm = alg;
      o.random_reference = random_reference;
      o.repeat = 2;
      o.candidates = 50;  // more than the search finds distinct: the total drops the rest
      ProgressMeter meter("tune", "runs", 0, false);
      o.progress = &meter;
      FunctionPoolEvaluator ev(cheap);
      run_tuning(o, ev);
      EXPECT_GT(meter.done(), 0u);
      EXPECT_EQ(meter.done(), meter.total()) << to_string(alg) << " random " << random_reference;
      // a rerun over the finished log answers from it: all of it skipped, again to the total
      ProgressMeter again("tune", "runs", 0, false);
      o.progress = &again;
      run_tuning(o, ev);
      EXPECT_EQ(again.done(), meter.done());
      EXPECT_EQ(again.total(), meter.total());
      // the evaluator stops counting when the call returns
      ev.scores(o.space.base, make_pool(o.pools, PoolKind::Test, 5, 1));
      EXPECT_EQ(again.done(), meter.done());
    }
  }
}

TEST(Tuner, CobylaWithTheEqualityEncoding) {
  FunctionPoolEvaluator ev(cheap);
  TuneOptions o = small_options(fresh_dir("cobyla"));
  o.space.encoding = SimplexEncoding::Equality;
  o.search.algorithm = Algorithm::Cobyla;
  o.search.budget = 60;
  const TuneReport r = run_tuning(o, ev);
  EXPECT_EQ(1.0, r.repeats[0].picked.utility.weights.sum());
  EXPECT_GT(r.repeats[0].test.mean, 5.0);
  o.search.algorithm = Algorithm::Bobyqa;
  EXPECT_THROW(o.validate(), Error);
}

}  // namespace
}  // namespace dta

namespace dta {
namespace {

// the real simulator: results do not depend on the number of threads, and the search's best
// on train is at least the default (the search starts from it)
TEST(SimPoolEvaluator, ThreadCountDoesNotChangeScores) {
  const CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  PoolSpec spec;
  spec.families = {family(CapabilityMode::Any), family(CapabilityMode::Multi)};
  spec.task_counts = {10, 25};
  spec.robot_counts = {3};
  const auto pool = make_pool(spec, PoolKind::Train, 12, 3);
  const ObjectiveSpec objective;
  SimPoolEvaluator one(data, SimOptions{}, AllocatorKind::Utility, objective, 1);
  SimPoolEvaluator two(data, SimOptions{}, AllocatorKind::Utility, objective, 2);
  TunedSetting t;
  t.utility.sigmoid_m = 180.0;
  const auto a = one.scores(t, pool), b = two.scores(t, pool);
  EXPECT_EQ(a, b);
  for (const auto& s : a) {
    ASSERT_TRUE(s.has_value());
    EXPECT_GE(*s, 0.0);
    EXPECT_LE(*s, 100.0);
  }
}

TEST(SimPoolEvaluator, TuningTheSimulatorOnATinyPool) {
  const CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  TuneOptions o = small_options(fresh_dir("sim"));
  o.pools.task_counts = {10, 25};
  o.pools.robot_counts = {2, 5};
  o.search.budget = 15;
  o.random_reference = false;
  SimPoolEvaluator ev(data, SimOptions{}, AllocatorKind::Utility, o.objective, 2);
  const TuneReport r = run_tuning(o, ev);
  const RepeatResult& rr = r.repeats[0];
  EXPECT_GE(rr.best_search_train, rr.train_default);
  EXPECT_EQ(15, rr.search_evaluations);
  EXPECT_EQ(60u, rr.test.n);
  EXPECT_EQ(1.0, rr.picked.utility.weights.sum());
}

}  // namespace
}  // namespace dta
