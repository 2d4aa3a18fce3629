#include <gtest/gtest.h>

#include "model/config.h"

namespace dta {
namespace {

TEST(WriteConfig, RoundTripsEveryField) {
  const std::string text =
      "MobileRobotType.0 = UtilityMobileRobot\n"
      "MobileRobotType.1 = cnp\n"
      "MobileRobot.ProximityWeight = 0.4\n"
      "MobileRobot.PriorityWeight = 0.3\n"
      "MobileRobot.SuitabilityWeight = 0.2\n"
      "MobileRobot.RarityWeight = 0.1\n"
      "MobileRobot.ProximityCalculatorClassName = LinearProximityCalculator\n"
      "MobileRobot.SigmoidProximityMValue = 166.67\n"
      "MobileRobot.SigmoidProximitySValue = 50\n"
      "MobileRobot.MaxTaskRange = 400\n"
      "MobileRobot.Speed = 2.5\n"
      "MobileRobot.Endurance = 1200\n"
      "AppMaxCycles = 5000\n"
      "ContractNet.AuctionPeriod = 7\n"
      "World.Width = 1000\n"
      "World.Height = 700\n"
      "ScenarioFileName.0 = a.txt\n"
      "PlotMethodNames.0 = createPercentTasksCompleteVsNumTasksChart\n"
      "AppShowGui = true\n";
  const StudyConfig first = parse_config(text, "first.cfg");
  const StudyConfig second = parse_config(write_config(first), "second.cfg");
  ASSERT_EQ(second.allocators.size(), 2u);
  EXPECT_EQ(second.allocators[0].value, "UtilityMobileRobot");
  EXPECT_EQ(second.allocators[1].value, "cnp");
  EXPECT_EQ(second.utility, first.utility);
  EXPECT_EQ(second.utility.proximity, ProximityKind::Linear);
  EXPECT_EQ(second.utility.sigmoid_m, 166.67);
  EXPECT_EQ(second.default_speed, 2.5);
  EXPECT_EQ(second.endurance, 1200.0);
  EXPECT_EQ(second.max_cycles, 5000);
  EXPECT_EQ(second.cnp_auction_period, 7);
  EXPECT_EQ(second.area, (Area{1000.0, 700.0}));
  EXPECT_EQ(second.scenario_files, first.scenario_files);
  EXPECT_EQ(second.plot_methods, first.plot_methods);
  EXPECT_EQ(second.ignored_keys, first.ignored_keys);
}

TEST(WriteConfig, DefaultsRoundTrip) {
  const StudyConfig defaults;
  const StudyConfig back = parse_config(write_config(defaults), "defaults.cfg");
  EXPECT_EQ(back.utility, defaults.utility);
  EXPECT_EQ(back.max_cycles, defaults.max_cycles);
  EXPECT_TRUE(back.allocators.empty());
}

}  // namespace
}  // namespace dta
