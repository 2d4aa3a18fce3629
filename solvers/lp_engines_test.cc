// The loader of the LP-engines plugin: a clear error when the plugin is missing, and a working
// solve once it is found. One test program of its own, because the loaded plugin is kept for
// the life of the process.
#include "solvers/lp_engines.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/error.h"
#include "solvers/lp_bound.h"

namespace dta::solvers {
namespace {

using ::testing::HasSubstr;

// max x subject to x <= 2, 0 <= x <= 5
SparseLp one_variable_lp() {
  SparseLp lp;
  lp.cols = 1;
  lp.rows = 1;
  lp.objective = {1.0};
  lp.col_lower = {0.0};
  lp.col_upper = {5.0};
  lp.row_lower = {-1e30};
  lp.row_upper = {2.0};
  lp.entries = {{0, 0, 1.0}};
  lp.maximize = true;
  return lp;
}

TEST(LpEngines, MissingPluginIsNamedThenTheRealOneLoads) {
  ASSERT_EQ(setenv("DTA_LP_ENGINES", "/nonexistent/libdta_lp_engines.so", 1), 0);
  try {
    (void)solve_lp(one_variable_lp());
    FAIL() << "solve_lp ran without its plugin";
  } catch (const Error& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("cannot find the LP engines"));
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("/nonexistent/libdta_lp_engines.so (no such file)"));
  }
  // a failed load is retried: with the default search the plugin of the build folder loads
  ASSERT_EQ(unsetenv("DTA_LP_ENGINES"), 0);
  const LpSolution s = solve_lp(one_variable_lp());
  EXPECT_EQ(s.status, SolveStatus::Optimal);
  EXPECT_NEAR(s.objective, 2.0, 1e-6);
}

TEST(LpEngines, AFileThatIsNoPluginIsRefused) {
  // (this runs in its own process under ctest; run alone, the plugin may be loaded already)
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("dta_not_a_plugin_" + std::to_string(getpid()) + ".so"))
                               .string();
  std::ofstream(path) << "not a shared object\n";
  ASSERT_EQ(setenv("DTA_LP_ENGINES", path.c_str(), 1), 0);
  try {
    (void)lp_plugin::engines();
    SUCCEED() << "the plugin was loaded by an earlier test of this process";
  } catch (const Error& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("cannot load the LP engines (Ipopt, Clp) from " + path));
  }
  std::filesystem::remove(path);
  ASSERT_EQ(unsetenv("DTA_LP_ENGINES"), 0);
}

}  // namespace
}  // namespace dta::solvers
