// End-to-end tests of `dta scenario check` and `dta scenario show` on real files.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "model/scenario.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using dta::testing::run_dta;

const std::string kVerification = std::string(DTA_DATA_DIR) + "/verification/";
const std::string kMalformed = std::string(DTA_TESTS_DIR) + "/scenarios/malformed/";
const std::vector<std::string> kNames = {
    "basic",     "temporal", "capability",     "priority",
    "proximity", "rarity",   "duplicate_work", "two_robot_capability"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// the sidecar's `line:column: message`
std::string expected_error(const std::string& name) {
  std::string e = dta::testing::read_file(kMalformed + name + ".expected");
  while (!e.empty() && e.back() == '\n') e.pop_back();
  return e;
}

TEST(ScenarioCheck, AllVerificationScenariosAreValid) {
  std::vector<std::string> args = {"scenario", "check"};
  for (const std::string& n : kNames) args.push_back(kVerification + n + ".txt");
  auto r = run_dta(args);
  EXPECT_EQ(0, r.exit_code) << r.err;
  std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(kNames.size(), lines.size()) << r.out;
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    EXPECT_EQ(0u, lines[i].rfind(kVerification + kNames[i] + ".txt: valid: ", 0)) << lines[i];
  }
  EXPECT_EQ("", r.err);
}

TEST(ScenarioCheck, SummaryLineCountsEverything) {
  auto r = run_dta({"scenario", "check", kVerification + "duplicate_work.txt"});
  EXPECT_EQ(0, r.exit_code);
  EXPECT_EQ(
      kVerification +
          "duplicate_work.txt: valid: 2 robots, 2 tasks, 4 events (2 enters, 2 appears, 0 "
          "generates, 0 fails, 0 "
          "transmitted), time 1 to 2, area 800x600, capabilities: robots ELECTRO_OPTICAL; tasks "
          "ELECTRO_OPTICAL\n",
      r.out);
  // every kind of event, and a task no robot can do
  std::string dir = dta::testing::temp_dir();
  dta::testing::write_file(
      dir + "/all.txt",
      "area<1000, 1000>.\n"
      "0: UAV<0> enters at pt<900, 900> heading<0> with capability<EO> and rank<0>.\n"
      "1: T<0> appears at pt<1, 1> with priority<1> requiring capability<CHEMICAL>.\n"
      "2: UAV<0> generates T<1> at pt<2, 2> with priority<2> requiring capability<IR>.\n"
      "3: T<2> transmitted to UAV<0> from user pt<3, 3> with priority<3> requiring "
      "capability<EO>.\n"
      "7.5: UAV<0> fails.\n");
  r = run_dta({"scenario", "check", dir + "/all.txt"});
  EXPECT_EQ(0, r.exit_code) << r.err;
  EXPECT_EQ(dir +
                "/all.txt: valid: 1 robot, 3 tasks, 5 events (1 enters, 1 appears, 1 generates, 1 "
                "fails, 1 "
                "transmitted), time 0 to 7.5, area 1000x1000, capabilities: robots "
                "ELECTRO_OPTICAL; tasks "
                "ELECTRO_OPTICAL,INFRA_RED,CHEMICAL; 1 task no robot can do (T<0>)\n",
            r.out);
}

TEST(ScenarioCheck, MalformedFilePrintsItsExactErrorLineAndFails) {
  for (const std::string name :
       {"priority_six", "unterminated_command", "binary_garbage", "empty", "huge_number"}) {
    const std::string path = kMalformed + name + ".txt";
    auto r = run_dta({"scenario", "check", path});
    EXPECT_EQ(1, r.exit_code) << name;
    EXPECT_EQ(path + ":" + expected_error(name) + "\n", r.out);
    EXPECT_EQ("dta: error: 1 of 1 scenario files are invalid\n", r.err);
  }
}

TEST(ScenarioCheck, MixedFilesGiveOneLineEachInOrderAndFail) {
  const std::string good = kVerification + "basic.txt",
                    bad = kMalformed + "fails_before_enters.txt";
  auto r = run_dta({"scenario", "check", good, bad, "/nonexistent/none.txt", good});
  EXPECT_EQ(1, r.exit_code);
  std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(4u, lines.size()) << r.out;
  EXPECT_EQ(0u, lines[0].rfind(good + ": valid: ", 0));
  EXPECT_EQ(bad + ":" + expected_error("fails_before_enters"), lines[1]);
  EXPECT_EQ("/nonexistent/none.txt: cannot open file: No such file or directory", lines[2]);
  EXPECT_EQ(0u, lines[3].rfind(good + ": valid: ", 0));
  EXPECT_EQ("dta: error: 2 of 4 scenario files are invalid\n", r.err);
}

TEST(ScenarioCheck, AreaFlagAndConfigSetTheDefaultArea) {
  const std::string basic = kVerification + "basic.txt";
  // MR1 stands at x = 400: outside a 100 x 100 area
  auto r = run_dta({"scenario", "check", "--area", "100x100", basic});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos,
            r.out.find("x coordinate '400.0' is outside the area: x must be in [0, 100]"))
      << r.out;
  r = run_dta({"scenario", "check", "--area", "4000x3000", basic});
  EXPECT_EQ(0, r.exit_code);
  EXPECT_NE(std::string::npos, r.out.find("area 4000x3000"));
  r = run_dta({"scenario", "check", "--area", "big", basic});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_EQ(
      "dta: error: --area: expected WIDTHxHEIGHT with positive numbers, such as 800x600, found 'big'\n",
      r.err);
  // a configuration's World.Width / World.Height, overridden by --area
  std::string dir = dta::testing::temp_dir();
  dta::testing::write_file(dir + "/small.cfg", "World.Width = 300\nWorld.Height = 300\n");
  r = run_dta({"scenario", "check", "--config", dir + "/small.cfg", basic});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.out.find("x must be in [0, 300]")) << r.out;
  r = run_dta({"scenario", "check", "--config", dir + "/small.cfg", "--area", "800x600", basic});
  EXPECT_EQ(0, r.exit_code) << r.out;
}

TEST(ScenarioCheck, TheStudysRarityConfigNeedsNormalisation) {
  const std::string cfg = std::string(DTA_DATA_DIR) + "/configs/rarity.cfg";
  auto r = run_dta({"scenario", "check", "--config", cfg, kVerification + "rarity.txt"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find("the utility weights sum to 0.97, not 1")) << r.err;
  EXPECT_NE(std::string::npos, r.err.find("--normalize-weights")) << r.err;
  r = run_dta(
      {"scenario", "check", "--config", cfg, "--normalize-weights", kVerification + "rarity.txt"});
  EXPECT_EQ(0, r.exit_code) << r.err;
  // the ignored GUI/logging keys are named once
  EXPECT_EQ("dta: note: " + cfg +
                ": ignored keys of the study's GUI and logging: MobileRobotClassPath, AppShowGui, "
                "AppCycleDelay, "
                "AppLogStatistics, AppLogStatisticsFileName\n",
            r.err);
}

// the horizon that commands are noted against: the configuration's AppMaxCycles, from a file
// or from standard input alike (one read gives both the area and the horizon), and --max-cycles
// over it
TEST(ScenarioCheck, NotesCommandsPastTheConfiguredHorizon) {
  const std::string basic = kVerification + "basic.txt";
  const std::string dir = dta::testing::temp_dir();
  dta::testing::write_file(dir + "/short.cfg", "AppMaxCycles = 1\n");
  const std::string note = "commands are at or past the horizon of 1 cycles";
  auto r = run_dta({"scenario", "check", "--config", dir + "/short.cfg", basic});
  EXPECT_EQ(0, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find(note)) << r.err;
  r = run_dta({"scenario", "check", "--config", "-", basic}, "AppMaxCycles = 1\n");
  EXPECT_EQ(0, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find(note)) << r.err;
  r = run_dta({"scenario", "check", "--config", "-", "--max-cycles", "100000", basic}, "AppMaxCycles = 1\n");
  EXPECT_EQ(0, r.exit_code);
  EXPECT_EQ("", r.err);
}

TEST(ScenarioCheck, NeedsAtLeastOneFile) {
  auto r = run_dta({"scenario", "check"});
  EXPECT_NE(0, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find("FILE is required"));
  r = run_dta({"scenario", "check", "--help"});
  EXPECT_EQ(0, r.exit_code);
  EXPECT_NE(std::string::npos, r.out.find("--area"));
}

TEST(ScenarioCheck, DataDirIsUsedForSuitability) {
  // a matrix in which nothing can do anything: every task is one no robot can do
  std::string dir = dta::testing::temp_dir();
  dta::testing::write_file(dir + "/uav_survey.csv",
                           dta::testing::read_file(std::string(DTA_DATA_DIR) + "/uav_survey.csv"));
  std::string matrix = "robot\\task,EO,IR,SAR,C,N,B,M\n";
  for (const char* row : {"EO", "IR", "SAR", "C", "N", "B", "M"})
    matrix += std::string(row) + ",-1,-1,-1,-1,-1,-1,-1\n";
  dta::testing::write_file(dir + "/suitability.csv", matrix);
  auto r = run_dta({"--data-dir", dir, "scenario", "check", kVerification + "basic.txt"});
  EXPECT_EQ(0, r.exit_code) << r.err;
  EXPECT_NE(std::string::npos, r.out.find("; 2 tasks no robot can do (T<0>, T<1>)")) << r.out;
  // a broken data folder is an error naming the file and line
  dta::testing::write_file(dir + "/suitability.csv", "robot\\task,EO\n");
  r = run_dta({"--data-dir", dir, "scenario", "check", kVerification + "basic.txt"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_EQ("dta: error: " + dir + "/suitability.csv:1: expected 8 fields, found 2\n", r.err);
}

TEST(ScenarioShow, OutputReparsesEqualAndIsCanonical) {
  for (const std::string& n : kNames) {
    const std::string path = kVerification + n + ".txt";
    auto r = run_dta({"scenario", "show", path});
    ASSERT_EQ(0, r.exit_code) << r.err;
    EXPECT_EQ(read_scenario_file(path), parse_scenario(r.out, "shown")) << n;
    // showing the shown text gives it back unchanged
    std::string dir = dta::testing::temp_dir();
    dta::testing::write_file(dir + "/shown.txt", r.out);
    auto again = run_dta({"scenario", "show", dir + "/shown.txt"});
    EXPECT_EQ(r.out, again.out);
  }
  auto r = run_dta({"scenario", "show", kVerification + "rarity.txt"});
  EXPECT_EQ(
      "1.0: UAV<0> enters at pt<400.0, 300.0> heading<0.0> with speed<1.0> and "
      "capability<BOMB,MISSILE> and rank<0>.\n"
      "2.0: T<0> appears at pt<500.0, 400.0> with priority<1> requiring capability<MISSILE>.\n"
      "2.0: T<1> appears at pt<300.0, 200.0> with priority<1> requiring capability<BOMB>.\n",
      r.out);
}

TEST(ScenarioShow, AreaIsWrittenWhenNotTheDefault) {
  std::string dir = dta::testing::temp_dir();
  dta::testing::write_file(
      dir + "/wide.txt",
      "area<1600, 600>.\n1: UAV<0> enters at pt<1500, 1> heading<0> with speed<0.1> and "
      "capability<M> and rank<0>.\n");
  auto r = run_dta({"scenario", "show", dir + "/wide.txt"});
  EXPECT_EQ(0, r.exit_code) << r.err;
  EXPECT_EQ(
      "area<1600.0, 600.0>.\n1.0: UAV<0> enters at pt<1500.0, 1.0> heading<0.0> with speed<0.1> "
      "and "
      "capability<MISSILE> and rank<0>.\n",
      r.out);
  // with that area as the default, the command is left out
  r = run_dta({"scenario", "show", "--area", "1600x600", dir + "/wide.txt"});
  EXPECT_EQ(0u, r.out.rfind("1.0: UAV<0>", 0)) << r.out;
}

TEST(ScenarioShow, MalformedFileIsAnErrorWithItsPlace) {
  const std::string path = kMalformed + "duplicate_task_id.txt";
  auto r = run_dta({"scenario", "show", path});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_EQ("", r.out);
  EXPECT_EQ("dta: error: " + path + ":" + expected_error("duplicate_task_id") + "\n", r.err);
}

}  // namespace
}  // namespace dta
