// End-to-end: `dta instance generate --problem lap` and `dta solve lap` on real files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "solvers/assignment.h"
#include "solvers/assignment_io.h"
#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

const std::string kLapFiles = std::string(DTA_TESTS_DIR) + "/solvers/lap/";

TEST(SolveLapCli, ClassicFileText) {
  const CommandResult r = run_dta({"solve", "lap", kLapFiles + "classic_4x4.lap"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  // the file's optimum: rows 0..3 to columns 1, 0, 2, 3 at 2 + 6 + 1 + 4
  EXPECT_NE(std::string::npos, r.out.find("problem: lap\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("status: optimal\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("value: " + std::to_string(2 + 6 + 1 + 4) + "\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("bound: 13\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("assignment: 1 0 2 3\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("time: ")) << r.out;
}

TEST(SolveLapCli, MaximizeTallRealJson) {
  const CommandResult r = run_dta({"solve", "lap", kLapFiles + "tall_real_3x2.lap", "--maximize", "--format", "json"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ("optimal", j.at("status"));
  // row 2 -> column 0 and row 0 -> column 1; row 1 left out
  EXPECT_DOUBLE_EQ(0.75 + 0.25, j.at("value").get<double>());
  EXPECT_EQ((std::vector<int>{1, -1, 0}), j.at("assignment").get<std::vector<int>>());
  EXPECT_GE(j.at("seconds").get<double>(), 0.0);
}

TEST(SolveLapCli, InfeasibleIsReportedNotAnError) {
  const CommandResult r = run_dta({"solve", "lap", kLapFiles + "infeasible_3x3.lap", "--format", "json"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ("infeasible", j.at("status"));
  EXPECT_TRUE(j.at("value").is_null());
}

TEST(SolveLapCli, BoundIsALowerBoundAtEveryMagnitude) {
  // 1 beside 1e100: the optimum is 1 + 1, and the printed bound must not exceed it
  for (const std::string big : {"1e16", "1e50", "1e100"}) {
    const std::string file = temp_dir() + "/wide.lap";
    write_file(file, "2 2\n" + big + " 1\n1 " + big + "\n");
    const CommandResult r = run_dta({"solve", "lap", file, "--format", "json"});
    ASSERT_EQ(0, r.exit_code) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ("optimal", j.at("status")) << big;
    EXPECT_DOUBLE_EQ(1 + 1, j.at("value").get<double>()) << big;
    EXPECT_LE(j.at("bound").get<double>(), 1 + 1) << big;
    EXPECT_DOUBLE_EQ(1 + 1, j.at("bound").get<double>()) << big;
  }
}

TEST(SolveLapCli, BadFileNamesTheLine) {
  const std::string file = temp_dir() + "/bad.lap";
  write_file(file, "2 2\n1 2\n3 oops\n");
  const CommandResult r = run_dta({"solve", "lap", file});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find(file + ":3: column 1: 'oops'")) << r.err;
}

TEST(SolveLapCli, GenerateThenSolveMatchesTheLibrary) {
  const std::string dir = temp_dir();
  for (const std::string costs : {"int", "real"}) {
    const std::string file = dir + "/" + costs + ".lap";
    const CommandResult g = run_dta({"instance", "generate", "--problem", "lap", "--n", "30", "--m", "50", "--range",
                                     "100", "--costs", costs, "--seed", "4", "--out", file});
    ASSERT_EQ(0, g.exit_code) << g.err;
    const solvers::AssignmentInstance lap = solvers::read_assignment_file(file);
    ASSERT_EQ(30, lap.rows);
    ASSERT_EQ(50, lap.cols);
    for (double c : lap.cost) EXPECT_LT(c, costs == "int" ? 100.0 : 1.0);
    const CommandResult r = run_dta({"solve", "lap", file, "--format", "json"});
    ASSERT_EQ(0, r.exit_code) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ("optimal", j.at("status"));
    EXPECT_DOUBLE_EQ(solvers::solve_assignment(lap).total_cost, j.at("value").get<double>());
    EXPECT_NEAR(j.at("value").get<double>(), j.at("bound").get<double>(), 1e-9);
  }
  // the same flags print the same matrix on standard output
  const std::vector<std::string> args = {"instance", "generate", "--problem", "lap", "--n", "5", "--m", "4", "--seed", "2"};
  const CommandResult a = run_dta(args);
  ASSERT_EQ(0, a.exit_code) << a.err;
  EXPECT_EQ(a.out, run_dta(args).out);
  EXPECT_EQ(0u, a.out.find("5 4\n")) << a.out;
}

TEST(SolveLapCli, GenerateRejectsUnknownCosts) {
  const CommandResult r = run_dta({"instance", "generate", "--problem", "lap", "--costs", "complex"});
  EXPECT_NE(0, r.exit_code);
}

}  // namespace
}  // namespace dta::testing
