// The allocator registry (sim/allocator_registry.h) as `dta run` shows it: --help lists every
// allocator and its options, unknown names are errors that list the known ones.
#include <gtest/gtest.h>

#include <string>

#include "sim/allocator_registry.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

std::string verification(const std::string& name) {
  return std::string(DTA_DATA_DIR) + "/verification/" + name + ".txt";
}

TEST(AllocatorRegistryCli, RunHelpListsEveryAllocatorAndItsOptions) {
  const auto r = run_dta({"run", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const AllocatorInfo& a : allocators()) {
    SCOPED_TRACE(std::string(a.name));
    // one line per allocator: its name, its aliases in brackets, its description
    const std::size_t at = r.out.find("  " + std::string(a.name) + (a.aliases.empty() ? ": " : " ("));
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::size_t line_end = r.out.find('\n', at);
    EXPECT_NE(r.out.substr(at, line_end - at).find(std::string(a.description)), std::string::npos) << r.out;
    for (const AllocatorOption& o : a.options) {
      EXPECT_NE(r.out.find("--" + std::string(o.flag)), std::string::npos) << o.flag;
    }
  }
}

TEST(AllocatorRegistryCli, UnknownNamesListTheKnownOnes) {
  const auto a = run_dta({"run", verification("basic"), "--allocator", "uf,hungarain"});
  EXPECT_EQ(a.exit_code, 1);
  EXPECT_NE(a.err.find("unknown allocator 'hungarain' (valid: uf, UtilityMobileRobot, rs"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("did you mean 'hungarian'?"), std::string::npos) << a.err;
  // the config file's MobileRobotType names go through the same registry
  const std::string dir = temp_dir();
  const std::string cfg = dir + "/study.cfg";
  write_file(cfg, "MobileRobotType.0 = UtilityMobilRobot\nScenarioFileName.0 = " + verification("basic") + "\n");
  const auto c = run_dta({"run", "--config", cfg});
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_NE(c.err.find("study.cfg:1: "), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("unknown allocator 'UtilityMobilRobot' (valid: uf, UtilityMobileRobot"), std::string::npos)
      << c.err;
  EXPECT_NE(c.err.find("did you mean 'UtilityMobileRobot'?"), std::string::npos) << c.err;
}

// every allocator by its name and by each alias gives the same row, named by its name
TEST(AllocatorRegistryCli, AliasesRunAsTheirAllocator) {
  for (const AllocatorInfo& a : allocators()) {
    for (std::string_view alias : a.aliases) {
      const auto by_name = run_dta({"run", verification("basic"), "--allocator", std::string(a.name)});
      const auto by_alias = run_dta({"run", verification("basic"), "--allocator", std::string(alias)});
      ASSERT_EQ(by_name.exit_code, 0) << by_name.err;
      EXPECT_EQ(by_name.out, by_alias.out) << alias;
    }
  }
}

}  // namespace
}  // namespace dta
