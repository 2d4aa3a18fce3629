#include "model/config.h"
#include "model/test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "model/error.h"

namespace dta {
namespace {

using testing_util::error_of;

std::string config_error(const std::string& text, const ConfigOptions& options = {}) {
  return error_of([&] { parse_config(text, "c.cfg", options); });
}

const std::string kConfigs = std::string(DTA_DATA_DIR) + "/configs";

TEST(Config, EmptyTextGivesTheDefaults) {
  StudyConfig c = parse_config("", "empty.cfg");
  EXPECT_TRUE(c.allocators.empty());
  EXPECT_EQ(UtilityParams{}, c.utility);
  EXPECT_EQ(1.0, c.default_speed);
  EXPECT_EQ(1500.0, c.endurance);
  EXPECT_EQ(10000, c.max_cycles);
  EXPECT_EQ(Area{}, c.area);
  EXPECT_TRUE(c.scenario_files.empty());
  EXPECT_TRUE(c.ignored_keys.empty());
  EXPECT_TRUE(c.plot_methods.empty());
}

TEST(Config, ShippedDefaultLoadsCleanlyWithTheStudysFinalChoice) {
  const std::string path = kConfigs + "/default.cfg";
  StudyConfig c = read_config_file(path);
  ASSERT_EQ(4u, c.allocators.size());
  EXPECT_EQ("UtilityMobileRobot", c.allocators[0].value);
  EXPECT_EQ(path + ":5", c.allocators[0].where);
  EXPECT_EQ("KnapSackMobileRobot", c.allocators[3].value);
  EXPECT_EQ(UtilityParams{}, c.utility);
  EXPECT_EQ((UtilityWeights{0.50, 0.17, 0.17, 0.16}), c.utility.weights);
  EXPECT_EQ(1.0, c.default_speed);
  EXPECT_EQ(1500.0, c.endurance);
  EXPECT_EQ(10000, c.max_cycles);
  EXPECT_EQ((Area{800, 600}), c.area);
  EXPECT_TRUE(c.ignored_keys.empty());
}

TEST(Config, ShippedRarityConfigFailsOnItsWeightSumOfPoint97) {
  const std::string path = kConfigs + "/rarity.cfg";
  const std::string msg = error_of([&] { read_config_file(path); });
  EXPECT_EQ(path +
                ":17: the utility weights sum to 0.97, not 1 (proximity 0.5 + priority 0.15 + "
                "suitability 0.16 + "
                "rarity 0.16; set at lines 14, 15, 16, 17): correct them, or ask for normalisation "
                "(--normalize-weights) to scale them to sum to 1",
            msg);
}

TEST(Config, ShippedRarityConfigLoadsWhenNormalisationIsAskedFor) {
  const std::string path = kConfigs + "/rarity.cfg";
  StudyConfig c = read_config_file(path, ConfigOptions{.normalize_weights = true});
  EXPECT_DOUBLE_EQ(0.50 / 0.97, c.utility.weights.proximity);
  EXPECT_DOUBLE_EQ(0.15 / 0.97, c.utility.weights.priority);
  EXPECT_DOUBLE_EQ(0.16 / 0.97, c.utility.weights.suitability);
  EXPECT_DOUBLE_EQ(0.16 / 0.97, c.utility.weights.rarity);
  EXPECT_NEAR(1.0, c.utility.weights.sum(), 1e-12);
  ASSERT_EQ(1u, c.allocators.size());
  // the scenario path is relative to the configuration's folder
  ASSERT_EQ(1u, c.scenario_files.size());
  EXPECT_EQ(std::filesystem::path(std::string(DTA_DATA_DIR) + "/verification/rarity.txt")
                .lexically_normal(),
            std::filesystem::path(c.scenario_files[0]));
  EXPECT_TRUE(std::filesystem::exists(c.scenario_files[0]));
  EXPECT_EQ((std::vector<std::string>{"MobileRobotClassPath", "AppShowGui", "AppCycleDelay",
                                      "AppLogStatistics", "AppLogStatisticsFileName"}),
            c.ignored_keys);
  EXPECT_EQ(std::vector<std::string>{"UtilityMobileRobot"}, c.plot_methods);
}

TEST(Config, EveryKeyOfTheTableSetsItsField) {
  const std::string text =
      "MobileRobotType.0 = RandomMobileRobot\n"
      "MobileRobot.ProximityWeight = 0.25\n"
      "MobileRobot.PriorityWeight = 0.25\n"
      "MobileRobot.SuitabilityWeight = 0.25\n"
      "MobileRobot.RarityWeight = 0.25\n"
      "MobileRobot.ProximityCalculatorClassName = linear\n"
      "MobileRobot.PriorityCalculatorClassName = LinearPriorityCalculator\n"
      "MobileRobot.SuitabilityCalculatorClassName = simple\n"
      "MobileRobot.RarityCalculatorClassName = SimpleRarityCalculator\n"
      "MobileRobot.SigmoidProximityMValue = 166.67\n"
      "MobileRobot.SigmoidProximitySValue = 50\n"
      "MobileRobot.Speed = 2.5\n"
      "MobileRobot.MaxTaskRange = 400\n"
      "MobileRobot.Endurance = 900\n"
      "AppMaxCycles = 1234\n"
      "World.Width = 2000\n"
      "World.Height = 1000.5\n"
      "ScenarioFileName.0 = a.txt\n"
      "ScenarioFileName.1 = /abs/b.txt\n";
  StudyConfig c = parse_config(text, "dir/sub/c.cfg");
  ASSERT_EQ(1u, c.allocators.size());
  EXPECT_EQ("RandomMobileRobot", c.allocators[0].value);
  EXPECT_EQ("dir/sub/c.cfg:1", c.allocators[0].where);
  EXPECT_EQ((UtilityWeights{0.25, 0.25, 0.25, 0.25}), c.utility.weights);
  EXPECT_EQ(ProximityKind::Linear, c.utility.proximity);
  EXPECT_EQ(PriorityKind::Linear, c.utility.priority);
  EXPECT_EQ(SuitabilityKind::Simple, c.utility.suitability);
  EXPECT_EQ(RarityKind::Simple, c.utility.rarity);
  EXPECT_EQ(166.67, c.utility.sigmoid_m);
  EXPECT_EQ(50.0, c.utility.sigmoid_s);
  EXPECT_EQ(2.5, c.default_speed);
  EXPECT_EQ(400.0, c.utility.d_max);
  EXPECT_EQ(900.0, c.endurance);
  EXPECT_EQ(1234, c.max_cycles);
  EXPECT_EQ((Area{2000, 1000.5}), c.area);
  // relative paths are resolved against the configuration's folder (and made absolute)
  EXPECT_EQ(
      (std::vector<std::string>{
          std::filesystem::absolute("dir/sub/a.txt").lexically_normal().string(), "/abs/b.txt"}),
      c.scenario_files);
}

TEST(Config, CommentsSpacesAndListOrder) {
  const std::string text =
      "# a comment\n"
      "\n"
      "   MobileRobotType.1=CNPMobileRobot   # trailing comment\r\n"
      "\tMobileRobotType.0 =  UtilityMobileRobot\n";
  StudyConfig c = parse_config(text, "c.cfg");
  ASSERT_EQ(2u, c.allocators.size());
  EXPECT_EQ("UtilityMobileRobot", c.allocators[0].value);
  EXPECT_EQ("c.cfg:4", c.allocators[0].where);
  EXPECT_EQ("CNPMobileRobot", c.allocators[1].value);
  // no folder in the source name: scenario paths stay as written
  EXPECT_EQ(std::vector<std::string>{"x/y.txt"},
            parse_config("ScenarioFileName.0 = x/y.txt", "c.cfg").scenario_files);
}

TEST(Config, UnknownKeysAreErrorsWithTheirLine) {
  EXPECT_EQ(
      "c.cfg:2: unknown key 'MobileRobot.ProximityWieght' (see docs/model.md#configuration-files for the keys; a typo would "
      "silently run "
      "defaults)",
      config_error("AppMaxCycles = 10\nMobileRobot.ProximityWieght = 0.5\n"));
  EXPECT_NE(std::string::npos, config_error("Foo.3 = x\n").find("c.cfg:1: unknown key 'Foo.3'"));
}

TEST(Config, StudyGuiAndLoggingKeysAreAcceptedAndListed) {
  StudyConfig c = parse_config(
      "AppShowGui = true\nAppLogStatisticsDir = out\nMobileRobotClassPath = x.y\nPlotMethodNames.0 "
      "= a\n"
      "PlotMethodNames.1 = b\nAppWindow.0 = 1\n",
      "c.cfg");
  EXPECT_EQ((std::vector<std::string>{"AppShowGui", "AppLogStatisticsDir", "MobileRobotClassPath",
                                      "AppWindow.0"}),
            c.ignored_keys);
  EXPECT_EQ((std::vector<std::string>{"a", "b"}), c.plot_methods);
}

TEST(Config, BadValuesNameTheLineAndTheKey) {
  EXPECT_EQ("c.cfg:1: MobileRobot.Speed: 'fast' is not a finite number",
            config_error("MobileRobot.Speed = fast\n"));
  EXPECT_EQ("c.cfg:1: MobileRobot.Speed: 0 is outside [1e-06, 1e+09]", config_error("MobileRobot.Speed = 0\n"));
  EXPECT_EQ("c.cfg:1: MobileRobot.Endurance: 1e300 is outside [0, 1e+15]", config_error("MobileRobot.Endurance = 1e300\n"));
  EXPECT_EQ("c.cfg:1: MobileRobot.Endurance: 'nan' is not a finite number",
            config_error("MobileRobot.Endurance = nan\n"));
  EXPECT_EQ("c.cfg:1: MobileRobot.MaxTaskRange: '' is not a finite number",
            config_error("MobileRobot.MaxTaskRange =\n"));
  EXPECT_EQ("c.cfg:1: MobileRobot.SigmoidProximitySValue: -5 must be > 0",
            config_error("MobileRobot.SigmoidProximitySValue = -5\n"));
  EXPECT_EQ("c.cfg:1: World.Width: 0 is outside [0.001, 1e+09]", config_error("World.Width = 0\n"));
  EXPECT_EQ("c.cfg:1: World.Height: 1e308 is outside [0.001, 1e+09]", config_error("World.Height = 1e308\n"));
  EXPECT_EQ("c.cfg:1: AppMaxCycles: '1.5' is not an integer", config_error("AppMaxCycles = 1.5\n"));
  EXPECT_EQ("c.cfg:1: AppMaxCycles: 0 must be in 1..2147483647",
            config_error("AppMaxCycles = 0\n"));
  EXPECT_EQ("c.cfg:1: AppMaxCycles: 99999999999 must be in 1..2147483647",
            config_error("AppMaxCycles = 99999999999\n"));
  EXPECT_EQ(
      "c.cfg:2: MobileRobot.RarityWeight: weight -0.16 is negative (weights are >= 0 and sum to 1)",
      config_error("MobileRobot.PriorityWeight = 0.49\nMobileRobot.RarityWeight = -0.16\n"));
  EXPECT_EQ(
      "c.cfg:1: MobileRobot.ProximityCalculatorClassName: unknown proximity calculator 'Cubic' "
      "(valid: sigmoid, "
      "SigmoidProximityCalculator, linear, LinearProximityCalculator)",
      config_error("MobileRobot.ProximityCalculatorClassName = Cubic\n"));
  EXPECT_EQ("c.cfg:1: expected `key = value`, found no '='", config_error("MobileRobot.Speed 2\n"));
  EXPECT_EQ("c.cfg:1: expected `key = value`, found no key before '='", config_error(" = 2\n"));
  EXPECT_EQ("c.cfg:3: key 'MobileRobot.Speed' is given twice (first at line 1)",
            config_error("MobileRobot.Speed = 1\n\nMobileRobot.Speed = 2\n"));
  EXPECT_EQ("c.cfg:1: unexpected control byte in the line (not a text file?)",
            config_error("Mobile\x01Robot = 2\n"));
}

TEST(Config, WeightsMustSumToOneUnlessNormalised) {
  const std::string text =
      "MobileRobot.ProximityWeight = 0.25\nMobileRobot.PriorityWeight = 0.25\n";
  // 0.25 + 0.25 + 0.17 + 0.16 (the other two keep their defaults)
  EXPECT_EQ(
      "c.cfg:2: the utility weights sum to 0.83, not 1 (proximity 0.25 + priority 0.25 + "
      "suitability 0.17 + "
      "rarity 0.16; set at lines 1, 2): correct them, or ask for normalisation "
      "(--normalize-weights) to scale "
      "them to sum to 1",
      config_error(text));
  StudyConfig c = parse_config(text, "c.cfg", {.normalize_weights = true});
  EXPECT_DOUBLE_EQ(0.25 / 0.83, c.utility.weights.proximity);
  EXPECT_DOUBLE_EQ(0.17 / 0.83, c.utility.weights.suitability);
  // all zero cannot be normalised
  EXPECT_NE("", config_error("MobileRobot.ProximityWeight = 0\nMobileRobot.PriorityWeight = 0\n"
                             "MobileRobot.SuitabilityWeight = 0\nMobileRobot.RarityWeight = 0\n",
                             {.normalize_weights = true}));
}

TEST(Config, ListsMustRunFromZeroWithoutGaps) {
  EXPECT_EQ(
      "c.cfg:2: list MobileRobotType has a gap: MobileRobotType.1 is missing before "
      "MobileRobotType.2 (indices "
      "run from 0 without gaps)",
      config_error("MobileRobotType.0 = a\nMobileRobotType.2 = b\n"));
  EXPECT_EQ(
      "c.cfg:1: list ScenarioFileName has a gap: ScenarioFileName.0 is missing before "
      "ScenarioFileName.1 "
      "(indices run from 0 without gaps)",
      config_error("ScenarioFileName.1 = a.txt\n"));
  EXPECT_EQ(
      "c.cfg:1: list key 'MobileRobotType.x' needs a non-negative integer index "
      "(MobileRobotType.0, "
      "MobileRobotType.1, ...)",
      config_error("MobileRobotType.x = a\n"));
  EXPECT_NE("", config_error("MobileRobotType.-1 = a\n"));
  EXPECT_NE("", config_error("MobileRobotType. = a\n"));
  EXPECT_EQ("c.cfg:2: key 'MobileRobotType.0' is given twice (first at line 1)",
            config_error("MobileRobotType.0 = a\nMobileRobotType.0 = b\n"));
  EXPECT_EQ("c.cfg:1: MobileRobotType.0: empty value", config_error("MobileRobotType.0 =\n"));
}

TEST(Config, MissingFileIsAnError) {
  EXPECT_EQ("/nonexistent/x.cfg: cannot open configuration file",
            error_of([] { read_config_file("/nonexistent/x.cfg"); }));
}

}  // namespace
}  // namespace dta
