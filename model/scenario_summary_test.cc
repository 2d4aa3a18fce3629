#include "model/scenario_summary.h"

#include <gtest/gtest.h>

#include <sstream>

#include "model/capability_data.h"

namespace dta {
namespace {

TEST(ScenarioSummary, CountsEventsAndNamesTasksNoRobotCanDo) {
  const CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  const UtilityFunction uf(UtilityParams{}, data);
  const Scenario s = parse_scenario(
      "1.0: UAV<0> enters at pt<400.0, 300.0> heading<0.0> with speed<1.0> and capability<ELECTRO_OPTICAL> and rank<0>.\n"
      "2.0: T<0> appears at pt<300.0, 200.0> with priority<1> requiring capability<ELECTRO_OPTICAL>.\n"
      "2.5: T<1> appears at pt<500.0, 400.0> with priority<1> requiring capability<BOMB>.\n",
      "test");
  const std::string line = scenario_summary(s, uf);
  EXPECT_NE(line.find("1 robot, 2 tasks, 3 events (1 enters, 2 appears, 0 generates, 0 fails, 0 transmitted), "
                      "time 1 to 2.5, area 800x600"),
            std::string::npos)
      << line;
  // a bomb task is no job for an electro-optical camera (docs/model.md#suitability)
  EXPECT_NE(line.find("; 1 task no robot can do (T<1>)"), std::string::npos) << line;
}

TEST(CheckScenarioFiles, CountsTheInvalidFilesAndPrintsTheirErrors) {
  const CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  const UtilityFunction uf(UtilityParams{}, data);
  std::ostringstream out, err;
  const std::size_t invalid = check_scenario_files({std::string(DTA_DATA_DIR) + "/verification/basic.txt",
                                                    "/nonexistent/x.txt"},
                                                   Area{}, 10000, uf, out, err);
  EXPECT_EQ(invalid, 1u);
  EXPECT_NE(out.str().find("basic.txt: valid: 1 robot"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("/nonexistent/x.txt"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace dta
