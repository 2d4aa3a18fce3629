// The verification scenarios of docs/model.md#verification-scenarios (data/verification), as `dta verify` checks them.
#include "sim/verification.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "model/error.h"
#include "sim/sim_test_util.h"

namespace dta {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Verification : public ::testing::TestWithParam<std::string> {};

TEST_P(Verification, ExpectationsHoldWithUF) {
  const std::string path = std::string(DTA_DATA_DIR) + "/verification/" + GetParam() + ".txt";
  const std::string text = read(path);
  ASSERT_FALSE(text.empty()) << path;
  const Scenario s = parse_scenario(text, path);
  const VerificationResult v = check_verification(s, parse_expectations(text, path), testing::data(), SimOptions{});
  EXPECT_TRUE(v.pass) << (v.failures.empty() ? "" : v.failures.front());
}

INSTANTIATE_TEST_SUITE_P(Spec10, Verification, ::testing::ValuesIn(verification_names()));

// duplicate work: both robots head for T1, then both for T2; MR1 completes both
TEST(VerificationDetail, DuplicateWorkBothRobotsChaseBothTasks) {
  const std::string path = std::string(DTA_DATA_DIR) + "/verification/duplicate_work.txt";
  const Scenario s = parse_scenario(read(path), path);
  testing::Recorder rec;
  run(s, testing::data(), AllocatorKind::Utility, SimOptions{}, 1, &rec);
  std::vector<int> targets[2];
  for (const TraceEvent& e : rec.events) {
    if (e.kind == TraceKind::TargetSet) targets[e.robot->value].push_back(e.task->value);
  }
  EXPECT_EQ(targets[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(targets[1], (std::vector<int>{0, 1}));
}

TEST(VerificationDetail, ParsesAndRejectsExpectations) {
  const auto e = parse_expectations("# x\n# expect: UAV<0> completes T<1>, T<0>\n# expect: UAV<1> completes nothing\n", "f");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].robot, 0);
  EXPECT_EQ(e[0].completes, (std::vector<std::int64_t>{1, 0}));
  EXPECT_TRUE(e[1].completes.empty());
  EXPECT_THROW(parse_expectations("# expect: UAV<0> does T<1>\n", "f"), Error);
  EXPECT_THROW(parse_expectations("# expect: UAV<0> completes T<1> T<2>\n", "f"), Error);
  EXPECT_THROW(parse_expectations("# nothing expected here\n", "f"), Error);
  // ids as the file writes them, up to the largest
  const auto big = parse_expectations("# expect: UAV<2147483647> completes T<40>, T<7>\n", "f");
  EXPECT_EQ(big[0].robot, 2147483647);
  EXPECT_EQ(big[0].completes, (std::vector<std::int64_t>{40, 7}));
  EXPECT_THROW(parse_expectations("# expect: UAV<2147483648> completes nothing\n", "f"), Error);
}

// the expectations name the file's ids: a renumbered scenario with renumbered expectations
// passes, and the report names the file's ids
TEST(VerificationDetail, ExpectationsNameTheFilesIds) {
  const std::string path = std::string(DTA_DATA_DIR) + "/verification/priority.txt";
  const Scenario s = parse_scenario(read(path), path);
  const auto f = [](std::int64_t n) { return 3 * n + 5; };
  const Scenario r = relabel(s, f, f);
  // UAV<0> completes T<1>, T<0> in the original
  EXPECT_TRUE(check_verification(r, parse_expectations("# expect: UAV<5> completes T<8>, T<5>\n", "x"), testing::data(),
                                 SimOptions{}).pass);
  const VerificationResult wrong =
      check_verification(r, parse_expectations("# expect: UAV<5> completes T<5>, T<8>\n", "x"), testing::data(), SimOptions{});
  ASSERT_EQ(1u, wrong.failures.size());
  EXPECT_EQ("UAV<5> completes T<5>, T<8>: got T<8> at cycle ", wrong.failures[0].substr(0, 47)) << wrong.failures[0];
  EXPECT_NE(std::string::npos, wrong.failures[0].find(", T<5> at cycle ")) << wrong.failures[0];
  // the old ids are no longer there
  const VerificationResult old =
      check_verification(r, parse_expectations("# expect: UAV<0> completes T<1>, T<0>\n", "x"), testing::data(), SimOptions{});
  EXPECT_EQ((std::vector<std::string>{"UAV<0> completes T<1>, T<0>: the scenario has no such robot"}), old.failures);
  const VerificationResult no_task =
      check_verification(r, parse_expectations("# expect: UAV<5> completes T<8>, T<6>\n", "x"), testing::data(), SimOptions{});
  EXPECT_EQ((std::vector<std::string>{"UAV<5> completes T<8>, T<6>: the scenario has no task T<6>"}), no_task.failures);
}

// a wrong expectation is reported, naming what happened
TEST(VerificationDetail, FailureNamesWhatHappened) {
  const std::string path = std::string(DTA_DATA_DIR) + "/verification/basic.txt";
  const Scenario s = parse_scenario(read(path), path);
  const VerificationResult v = check_verification(s, parse_expectations("# expect: UAV<0> completes T<1>, T<0>\n", "x"),
                                                  testing::data(), SimOptions{});
  EXPECT_FALSE(v.pass);
  ASSERT_EQ(v.failures.size(), 1u);
  EXPECT_NE(v.failures[0].find("got T<0> at cycle"), std::string::npos) << v.failures[0];
}

TEST(VerifyFolder, PassesTheShippedScenariosAndFailsAMissingFolder) {
  const CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  std::ostringstream out;
  verify_folder(std::string(DTA_DATA_DIR) + "/verification", data, SimOptions{}, Area{}, out);
  EXPECT_EQ(out.str().rfind("PASS basic\n", 0), 0u) << out.str();
  std::ostringstream missing;
  EXPECT_THROW(verify_folder("/nonexistent", data, SimOptions{}, Area{}, missing), Error);
  EXPECT_NE(missing.str().find("FAIL basic: /nonexistent/basic.txt: cannot read the file\n"), std::string::npos);
}

}  // namespace
}  // namespace dta
