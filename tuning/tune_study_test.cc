#include "tuning/tune_study.h"

#include <gtest/gtest.h>

#include "model/error.h"

namespace dta {
namespace {

TEST(ParseFamilyList, ReadsCentralSuffixesAndSkipsEmptyItems) {
  const std::vector<GeneratorFamily> f = parse_family_list("ANY,,ANY_central,MULTI-CENTRAL", Area{});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_FALSE(f[0].central);
  EXPECT_TRUE(f[1].central);
  EXPECT_TRUE(f[2].central);
  EXPECT_EQ(f[2].mode, CapabilityMode::Multi);
  EXPECT_THROW(parse_family_list(",", Area{}), Error);
}

TEST(ApplySetting, SetsOneParameterAndNamesTheFlagOnError) {
  TunedSetting t;
  apply_setting(t, "m=200");
  apply_setting(t, "cnp_period=4");
  EXPECT_EQ(t.utility.sigmoid_m, 200.0);
  EXPECT_EQ(t.cnp_period, 4);
  EXPECT_THROW(apply_setting(t, "m"), Error);
  EXPECT_THROW(apply_setting(t, "cnp_period=1.5"), Error);
  try {
    apply_setting(t, "s=abc");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--set s: 'abc' is not a finite number");
  }
}

TEST(ApplyBound, SetsTheBoundsOfOneParameterButNoWeight) {
  ParamSpace space;
  apply_bound(space, "s=20:400");
  EXPECT_EQ(space.s_bounds.lo, 20.0);
  EXPECT_EQ(space.s_bounds.hi, 400.0);
  EXPECT_THROW(apply_bound(space, "s=20"), Error);
  EXPECT_THROW(apply_bound(space, "w_d=0:1"), Error);
}

}  // namespace
}  // namespace dta
