// The registry of allocators: names, kinds, options, and that every allocator runs.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "model/error.h"
#include "sim/allocator_registry.h"
#include "sim/sim_test_util.h"

namespace dta {
namespace {

using testing::data;

std::string error_of(std::string_view name) {
  try {
    find_allocator(name);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(AllocatorRegistry, NamesAndAliasesAreUnique) {
  std::set<std::string_view> seen;
  for (const AllocatorInfo& a : allocators()) {
    EXPECT_TRUE(seen.insert(a.name).second) << a.name;
    for (std::string_view alias : a.aliases) EXPECT_TRUE(seen.insert(alias).second) << alias;
    // "all" stands for the study's four in allocator lists
    EXPECT_NE(a.name, "all");
  }
}

TEST(AllocatorRegistry, EveryKindIsRegisteredOnceAtItsPlace) {
  ASSERT_EQ(kAllocatorKindCount, allocators().size());
  for (std::size_t i = 0; i < kAllocatorKindCount; ++i) {
    const auto kind = static_cast<AllocatorKind>(i);
    int found = 0;
    for (const AllocatorInfo& a : allocators()) found += a.kind == kind ? 1 : 0;
    EXPECT_EQ(1, found) << i;
    // allocator_info indexes the list by kind: each file's kind must match its line
    EXPECT_EQ(kind, allocator_info(kind).kind) << i;
  }
}

TEST(AllocatorRegistry, EveryInfoIsComplete) {
  for (const AllocatorInfo& a : allocators()) {
    SCOPED_TRACE(std::string(a.name));
    EXPECT_FALSE(a.label.empty());
    EXPECT_FALSE(a.description.empty());
    EXPECT_EQ(0u, a.reference.rfind("docs/model.md#", 0)) << a.reference;
    EXPECT_NE(nullptr, a.make_agent);
    EXPECT_NE(nullptr, a.make_coordinator);
    EXPECT_EQ(a.kind, parse_allocator(a.name));
    EXPECT_EQ(a.name, to_string(a.kind));
    for (std::string_view alias : a.aliases) EXPECT_EQ(a.kind, parse_allocator(alias));
  }
}

// every option has its functions, one flag across the registry, and its default passes its check
TEST(AllocatorRegistry, OptionsAreWellFormed) {
  std::set<std::string_view> flags, fields;
  for (const AllocatorInfo& a : allocators()) {
    for (const AllocatorOption& o : a.options) {
      SCOPED_TRACE(std::string(a.name) + " --" + std::string(o.flag));
      EXPECT_TRUE(flags.insert(o.flag).second);
      EXPECT_TRUE(fields.insert(o.field).second);
      EXPECT_FALSE(o.help.empty());
      ASSERT_NE(nullptr, o.set);
      ASSERT_NE(nullptr, o.get);
      const SimOptions defaults;
      if (o.check != nullptr) {
        EXPECT_NO_THROW(o.check(defaults));
      }
      // set(get()) is the identity, and the value is of the option's type
      SimOptions copy = defaults;
      const OptionValue v = o.get(defaults);
      EXPECT_EQ(static_cast<std::size_t>(o.type), v.index());
      o.set(copy, v);
      EXPECT_EQ(v, o.get(copy));
    }
  }
}

// SimOptions::validate checks every allocator's options, with the message naming the field
TEST(AllocatorRegistry, ValidateRunsTheOptionsChecks) {
  SimOptions o;
  o.cnp_auction_period = 0;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ("sim option cnp_auction_period = 0 must be at least 1", e.what());
  }
  o = SimOptions{};
  o.cbba_discount = 1.5;
  EXPECT_THROW(o.validate(), Error);
}

TEST(AllocatorRegistry, UnknownNameListsTheNamesAndGuessesANearMiss) {
  const std::string e = error_of("grredy");
  EXPECT_EQ(0u, e.rfind("unknown allocator 'grredy' (valid: uf, UtilityMobileRobot, rs, RandomMobileRobot,"));
  for (const AllocatorInfo& a : allocators()) EXPECT_NE(std::string::npos, e.find(std::string(a.name))) << a.name;
  EXPECT_NE(std::string::npos, e.find("did you mean 'greedy'?")) << e;
  EXPECT_NE(std::string::npos, error_of("CNPMobilRobot").find("did you mean 'CNPMobileRobot'?"));
  // far from every name: no guess
  const std::string far = error_of("nope");
  EXPECT_EQ(0u, far.rfind("unknown allocator 'nope' (valid: "));
  EXPECT_EQ(std::string::npos, far.find("did you mean")) << far;
  // the study's files may name a class with its package
  EXPECT_EQ(AllocatorKind::ContractNet, parse_allocator("some.package.CNPMobileRobot"));
}

// two robots, three tasks, one generated and one transmitted, a failure: every allocator runs it
// through the simulator, completes something and sends messages
TEST(AllocatorRegistry, EveryAllocatorRunsASmallScenario) {
  const CapabilitySet bomb{Capability::Bomb};
  ScenarioBuilder b;
  const RobotId r0 = b.robot(0.0, {100, 100}, bomb);
  const RobotId r1 = b.robot(0.0, {300, 100}, bomb);
  b.task(0.0, {120, 100}, 1, bomb);
  b.task(3.0, {280, 120}, 2, bomb);
  b.generated(5.0, r0, {150, 140}, 1, bomb);
  b.transmitted(8.0, r1, {250, 60}, 1, bomb);
  b.fails(400.0, r1);
  const Scenario s = b.build();
  SimOptions options;
  options.max_cycles = 1000;
  for (const AllocatorInfo& a : allocators()) {
    SCOPED_TRACE(std::string(a.name));
    const RunResult r = run(s, data(), a.kind, options, 7);
    EXPECT_EQ(4, r.metrics.tasks_total);
    EXPECT_GT(r.metrics.tasks_completed, 0);
    EXPECT_GT(r.metrics.messages, 0);
    // the same run twice is the same run
    EXPECT_EQ(r.metrics.messages, run(s, data(), a.kind, options, 7).metrics.messages);
  }
}

}  // namespace
}  // namespace dta
