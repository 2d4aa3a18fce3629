#include "model/generator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "model/error.h"

namespace dta {
namespace {

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

// many scenarios of one family pooled together (fixed seed 42)
struct Pool {
  std::vector<Task> tasks;
  std::vector<Robot> robots;
};
Pool pool(GeneratorFamily family, int tasks, int robots, int scenarios) {
  Pool p;
  for (int i = 0; i < scenarios; ++i) {
    Scenario s = generate_scenario(ScenarioKey{family, tasks, robots, i}, 42, data());
    p.tasks.insert(p.tasks.end(), s.tasks().begin(), s.tasks().end());
    p.robots.insert(p.robots.end(), s.robots().begin(), s.robots().end());
  }
  return p;
}

// a count of `hits` among `n` draws is within 4.5 binomial standard deviations of n * p
// (a two-sided miss chance of about 7e-6 per check, far below one flaky run in the suite's life)
void expect_binomial(std::size_t hits, std::size_t n, double p, const std::string& what) {
  const double expected = static_cast<double>(n) * p;
  const double sd = std::sqrt(static_cast<double>(n) * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(hits), expected, 4.5 * sd) << what;
}

// uniform on [lo, hi): every value inside, and each of 10 equal bins holding 1/10 of the draws
void expect_uniform(const std::vector<double>& values, double lo, double hi, const std::string& what) {
  std::array<std::size_t, 10> bins{};
  for (double v : values) {
    ASSERT_GE(v, lo) << what;
    ASSERT_LT(v, hi) << what;
    std::size_t b = static_cast<std::size_t>((v - lo) / (hi - lo) * 10.0);
    ++bins[std::min<std::size_t>(b, 9)];
  }
  for (std::size_t b = 0; b < 10; ++b) expect_binomial(bins[b], values.size(), 0.1, what + " bin " + std::to_string(b));
  // the mean of a uniform is (lo + hi) / 2 with standard error (hi - lo) / sqrt(12 n)
  double sum = 0.0;
  for (double v : values) sum += v;
  const double se = (hi - lo) / std::sqrt(12.0 * static_cast<double>(values.size()));
  EXPECT_NEAR(sum / static_cast<double>(values.size()), (lo + hi) / 2.0, 4.5 * se) << what;
}

GeneratorFamily family(CapabilityMode mode, bool central = false) {
  GeneratorFamily f;
  f.mode = mode;
  f.central = central;
  return f;
}

// ---- counts, order, ids ----

TEST(Generator, ExactCountsDenseIdsAndTimeOrder) {
  for (int tasks : {1, 2, 7, 100}) {
    for (int robots : {1, 3, 10}) {
      Scenario s = generate_scenario(ScenarioKey{family(CapabilityMode::Multi), tasks, robots, 3}, 5, data());
      ASSERT_EQ(s.tasks().size(), static_cast<std::size_t>(tasks));
      ASSERT_EQ(s.robots().size(), static_cast<std::size_t>(robots));
      ASSERT_EQ(s.events().size(), static_cast<std::size_t>(tasks + robots));
      for (std::size_t e = 1; e < s.events().size(); ++e) EXPECT_LE(s.events()[e - 1].time, s.events()[e].time);
      for (std::size_t i = 1; i < s.tasks().size(); ++i) EXPECT_LE(s.tasks()[i - 1].appear_time, s.tasks()[i].appear_time);
      for (std::size_t i = 1; i < s.robots().size(); ++i) EXPECT_LE(s.robots()[i - 1].enter_time, s.robots()[i].enter_time);
    }
  }
}

TEST(Generator, RejectsBadCounts) {
  EXPECT_THROW(generate_scenario(ScenarioKey{family(CapabilityMode::Any), 0, 1, 0}, 1, data()), Error);
  EXPECT_THROW(generate_scenario(ScenarioKey{family(CapabilityMode::Any), 1, 0, 0}, 1, data()), Error);
  GeneratorOptions o;
  o.count = 0;
  EXPECT_THROW(o.validate(), Error);
  o = GeneratorOptions{};
  o.task_counts = {1, -2};
  EXPECT_THROW(o.validate(), Error);
}

TEST(Generator, SameKeySameScenarioOtherIndexOther) {
  ScenarioKey k{family(CapabilityMode::Any), 10, 5, 7};
  EXPECT_EQ(generate_scenario(k, 9, data()), generate_scenario(k, 9, data()));
  ScenarioKey k2 = k;
  k2.index = 8;
  EXPECT_NE(generate_scenario(k, 9, data()), generate_scenario(k2, 9, data()));
  EXPECT_NE(generate_scenario(k, 9, data()), generate_scenario(k, 10, data()));
  // a family differing only in the central flag gets its own stream
  ScenarioKey k3 = k;
  k3.family.central = true;
  EXPECT_NE(scenario_seed(k, 9), scenario_seed(k3, 9));
}

// a wider or narrower appear window scales the appear times and nothing else: the same seed,
// positions, capabilities and priorities (docs/model.md#scenario-generation)
TEST(Generator, AppearWindowScalesTheAppearTimesOnly) {
  ScenarioKey k{family(CapabilityMode::Any), 25, 5, 3};
  const Scenario base = generate_scenario(k, 4, data());
  ScenarioKey wide = k;
  wide.family.appear_window = 5000.0;
  EXPECT_EQ(scenario_seed(k, 4), scenario_seed(wide, 4));
  const Scenario s = generate_scenario(wide, 4, data());
  ASSERT_EQ(base.tasks().size(), s.tasks().size());
  for (std::size_t i = 0; i < s.tasks().size(); ++i) {
    EXPECT_NEAR(s.tasks()[i].appear_time, 2.0 * base.tasks()[i].appear_time, 1e-9) << i;
    EXPECT_LT(s.tasks()[i].appear_time, 5000.0);
    EXPECT_EQ(s.tasks()[i].position, base.tasks()[i].position) << i;
    EXPECT_EQ(s.tasks()[i].priority, base.tasks()[i].priority) << i;
    EXPECT_EQ(s.tasks()[i].required, base.tasks()[i].required) << i;
  }
  EXPECT_EQ(s.robots(), base.robots());
  for (double bad : {0.0, -1.0, 2e15, std::nan("")}) {
    ScenarioKey b = k;
    b.family.appear_window = bad;
    EXPECT_THROW(generate_scenario(b, 4, data()), Error) << bad;
  }
  GenerateFlags flags;
  flags.caps = "ANY";
  flags.appear_window = -5.0;
  try {
    generator_options_of(flags);
    FAIL() << "a negative window was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--appear-window: "), std::string::npos) << e.what();
  }
  flags.appear_window = 1000.0;
  EXPECT_EQ(generator_options_of(flags).family.appear_window, 1000.0);
}

// ---- the distributions of docs/model.md#scenario-generation ----

TEST(GeneratorStatistics, TimesPositionsHeadingsAreUniform) {
  // 200 scenarios x 100 tasks = 20000 tasks, 200 x 50 = 10000 robots
  Pool p = pool(family(CapabilityMode::Any), 100, 50, 200);
  std::vector<double> appear, tx, ty, enter, rx, ry, heading;
  for (const Task& t : p.tasks) {
    appear.push_back(t.appear_time);
    tx.push_back(t.position.x);
    ty.push_back(t.position.y);
  }
  for (const Robot& r : p.robots) {
    enter.push_back(r.enter_time);
    rx.push_back(r.position.x);
    ry.push_back(r.position.y);
    heading.push_back(r.heading);
    ASSERT_TRUE(r.speed.has_value());
    EXPECT_EQ(1.0, *r.speed);
  }
  expect_uniform(appear, 0.0, 2500.0, "task appear time");
  expect_uniform(tx, 0.0, 800.0, "task x");
  expect_uniform(ty, 0.0, 600.0, "task y");
  expect_uniform(enter, 0.0, 500.0, "robot enter time");
  expect_uniform(rx, 0.0, 800.0, "robot x");
  expect_uniform(ry, 0.0, 600.0, "robot y");
  expect_uniform(heading, 0.0, 360.0, "robot heading");
}

TEST(GeneratorStatistics, CustomAreaAndCentralStart) {
  GeneratorFamily f = family(CapabilityMode::Single, /*central=*/true);
  f.area = Area{2000.0, 1000.0};
  Pool p = pool(f, 50, 10, 100);
  std::vector<double> tx, ty;
  for (const Task& t : p.tasks) {
    tx.push_back(t.position.x);
    ty.push_back(t.position.y);
  }
  expect_uniform(tx, 0.0, 2000.0, "task x in a 2000 wide area");
  expect_uniform(ty, 0.0, 1000.0, "task y in a 1000 high area");
  for (const Robot& r : p.robots) EXPECT_EQ((Vec2{2000.0 / 2, 1000.0 / 2}), r.position);
}

TEST(GeneratorStatistics, HomogeneousIsPriorityOneAndTheCapability) {
  GeneratorFamily f = family(CapabilityMode::Single);
  f.capability = Capability::Bomb;
  Pool p = pool(f, 25, 5, 20);
  for (const Task& t : p.tasks) {
    EXPECT_EQ(1, t.priority);
    EXPECT_EQ(CapabilitySet{Capability::Bomb}, t.required);
  }
  for (const Robot& r : p.robots) EXPECT_EQ(CapabilitySet{Capability::Bomb}, r.capabilities);
}

TEST(GeneratorStatistics, PriorityFollowsTheBellCurve) {
  Pool p = pool(family(CapabilityMode::Any), 100, 1, 200);  // 20000 tasks
  std::array<std::size_t, 5> hits{};
  for (const Task& t : p.tasks) {
    ASSERT_GE(t.priority, 1);
    ASSERT_LE(t.priority, 5);
    ++hits[static_cast<std::size_t>(t.priority - 1)];
  }
  // P(p) = exp(-(p-3)^2/2) / (1 + 2 e^-1/2 + 2 e^-2)
  const double z = 1.0 + 2.0 * std::exp(-0.5) + 2.0 * std::exp(-2.0);
  for (int prio = 1; prio <= 5; ++prio) {
    const double expected = std::exp(-0.5 * (prio - 3) * (prio - 3)) / z;
    expect_binomial(hits[static_cast<std::size_t>(prio - 1)], p.tasks.size(), expected,
                    "priority " + std::to_string(prio));
  }
}

// survey counts n_c: EO 296, IR 292, SAR 21, C 4, N 4, B 10, M 135; sum 762
double survey_share(Capability c) {
  double total = 0.0;
  for (Capability k : kAllCapabilities) total += data().count(k);
  return data().count(c) / total;
}

TEST(GeneratorStatistics, CapabilitiesWeightedBySurveyCount) {
  EXPECT_DOUBLE_EQ(10.0 / (296 + 292 + 21 + 4 + 4 + 10 + 135), survey_share(Capability::Bomb));
  Pool p = pool(family(CapabilityMode::Any), 100, 50, 200);
  std::map<Capability, std::size_t> task_hits, robot_hits;
  for (const Task& t : p.tasks) {
    ASSERT_EQ(1, t.required.size());
    ++task_hits[t.required.members()[0]];
  }
  for (const Robot& r : p.robots) {
    ASSERT_EQ(1, r.capabilities.size());
    ++robot_hits[r.capabilities.members()[0]];
  }
  for (Capability c : kAllCapabilities) {
    expect_binomial(task_hits[c], p.tasks.size(), survey_share(c), "task capability " + std::string(short_name(c)));
    expect_binomial(robot_hits[c], p.robots.size(), survey_share(c), "robot capability " + std::string(short_name(c)));
  }
}

TEST(GeneratorStatistics, MultiDrawsTwoDistinctWithoutReplacement) {
  Pool p = pool(family(CapabilityMode::Multi), 1, 50, 400);  // 20000 robots
  std::map<std::uint8_t, std::size_t> pair_hits;
  for (const Robot& r : p.robots) {
    ASSERT_EQ(2, r.capabilities.size());  // distinct
    ++pair_hits[r.capabilities.bits()];
  }
  // P({a, b}) = p_a p_b / (1 - p_a) + p_b p_a / (1 - p_b): a first then b, or b first then a
  for (std::size_t i = 0; i < kAllCapabilities.size(); ++i) {
    for (std::size_t j = i + 1; j < kAllCapabilities.size(); ++j) {
      const Capability a = kAllCapabilities[i], b = kAllCapabilities[j];
      const double pa = survey_share(a), pb = survey_share(b);
      const double expected = pa * pb / (1.0 - pa) + pb * pa / (1.0 - pb);
      const std::uint8_t bits = CapabilitySet{a, b}.bits();
      expect_binomial(pair_hits[bits], p.robots.size(), expected,
                      "pair " + std::string(short_name(a)) + "+" + std::string(short_name(b)));
    }
  }
  // tasks of MULTI still need one capability
  for (const Task& t : p.tasks) EXPECT_EQ(1, t.required.size());
}

TEST(Generator, RankIsOrderOfEntryAmongTheSameCapabilities) {
  for (int i = 0; i < 20; ++i) {
    Scenario s = generate_scenario(ScenarioKey{family(CapabilityMode::Any), 3, 10, i}, 3, data());
    std::map<std::uint8_t, int> next;
    for (const Robot& r : s.robots()) EXPECT_EQ(next[r.capabilities.bits()]++, r.rank);
  }
}

// ---- names, sets, files ----

TEST(Generator, FamilyNamesAndModes) {
  EXPECT_EQ("bomb", parse_capability_mode("BOMB", false).name());
  EXPECT_EQ("bomb", parse_capability_mode("B", false).name());
  EXPECT_EQ("infra_red_central", parse_capability_mode("INFRA_RED", true).name());
  EXPECT_EQ("any", parse_capability_mode("ANY", false).name());
  EXPECT_EQ("any_central", parse_capability_mode("any", true).name());
  EXPECT_EQ("multi", parse_capability_mode("MULTI", false).name());
  EXPECT_THROW(parse_capability_mode("LASER", false), Error);
  ScenarioKey k{parse_capability_mode("ANY", false), 10, 5, 7};
  EXPECT_EQ("any_t10_r5_i007_s1.txt", scenario_file_name(k, 1));
}

TEST(Generator, KeysCoverEverySetExactly) {
  GeneratorOptions o;
  o.task_counts = {1, 5};
  o.robot_counts = {2, 3, 4};
  o.count = 4;
  std::vector<ScenarioKey> keys = scenario_keys(o);
  ASSERT_EQ(2u * 3u * 4u, keys.size());
  std::set<std::tuple<int, int, int>> seen;
  for (const ScenarioKey& k : keys) seen.insert({k.tasks, k.robots, k.index});
  EXPECT_EQ(keys.size(), seen.size());
}

std::map<std::string, std::string> folder_contents(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    out[e.path().filename().string()] = s.str();
  }
  return out;
}

TEST(Generator, SameSeedGivesByteIdenticalFilesAndAManifest) {
  const auto root = std::filesystem::temp_directory_path() / ("dta-gen-test-" + std::to_string(::getpid()));
  GeneratorOptions o;
  o.task_counts = {1, 10};
  o.robot_counts = {2};
  o.count = 3;
  o.seed = 77;
  o.family = parse_capability_mode("MULTI", false);
  auto a = generate_to_directory(o, data(), (root / "a").string());
  auto b = generate_to_directory(o, data(), (root / "b").string());
  auto ca = folder_contents((root / "a").string()), cb = folder_contents((root / "b").string());
  EXPECT_EQ(ca, cb);
  ASSERT_EQ(2u * 1u * 3u + 1u, ca.size());  // six scenarios and the manifest
  ASSERT_EQ(6u, a.size());

  // the manifest reads back, and each file is the scenario regenerated alone from its key
  auto m = read_manifest((root / "a" / "manifest.csv").string());
  ASSERT_EQ(a.size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(a[i].file, m[i].file);
    EXPECT_EQ(a[i].seed, m[i].seed);
    EXPECT_EQ("multi", m[i].family);
    ScenarioKey key{o.family, m[i].tasks, m[i].robots, m[i].index};
    EXPECT_EQ(scenario_seed(key, 77), m[i].seed);
    Scenario regenerated = generate_scenario(key, 77, data());
    EXPECT_EQ(write_scenario(regenerated), ca[m[i].file]);
    EXPECT_EQ(regenerated, read_scenario_file((root / "a" / m[i].file).string()));
  }

  // another seed changes the files
  o.seed = 78;
  generate_to_directory(o, data(), (root / "c").string());
  EXPECT_NE(ca["multi_t10_r2_i000_s77.txt"], folder_contents((root / "c").string())["multi_t10_r2_i000_s78.txt"]);
  std::filesystem::remove_all(root);
}

TEST(Generator, ManifestErrorsNameTheLine) {
  const auto path = std::filesystem::temp_directory_path() / ("dta-manifest-" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << "file,family,tasks,robots,index,seed\nx.txt,any,1,2,3\n";
  }
  try {
    read_manifest(path.string());
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(":2: expected 6 fields"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(GeneratorOptionsOf, ReadsThePositionalFormOrTheFlagsButNotBoth) {
  GenerateFlags f;
  f.positional = {"1,2", "3", "BOMB", "1"};
  const GeneratorOptions o = generator_options_of(f);
  EXPECT_EQ(o.task_counts, (std::vector<int>{1, 2}));
  EXPECT_EQ(o.robot_counts, (std::vector<int>{3}));
  EXPECT_TRUE(o.family.central);
  f.caps = "ANY";
  EXPECT_THROW(generator_options_of(f), Error);  // both forms
  f.positional = {"1", "1", "BOMB", "2"};
  f.caps.clear();
  EXPECT_THROW(generator_options_of(f), Error);  // CENTRAL is 0 or 1
  GenerateFlags named;
  EXPECT_THROW(generator_options_of(named), Error);  // --family is required
  named.caps = "MULTI";
  named.area = "100x50";
  const GeneratorOptions n = generator_options_of(named);
  EXPECT_EQ(n.task_counts, (std::vector<int>{1, 2, 5, 10, 25, 50, 100}));
  EXPECT_EQ(n.family.area.width, 100.0);
}

}  // namespace
}  // namespace dta
