#include "model/lists.h"

#include <gtest/gtest.h>

#include "model/error.h"

namespace dta {
namespace {

TEST(SplitNames, SkipsEmptyItems) {
  EXPECT_EQ(split_names("a,b,,c,"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(split_names("").empty());
}

TEST(ParseCountList, ReadsPositiveIntegersAndNamesTheFlag) {
  EXPECT_EQ(parse_count_list("1,2,5,10", "--tasks"), (std::vector<int>{1, 2, 5, 10}));
  EXPECT_EQ(parse_count_list("1000000", "--tasks"), (std::vector<int>{1000000}));
  for (const char* bad : {"0", "1,,2", "1.5", "x", "1000001", "-1"}) {
    try {
      parse_count_list(bad, "--robots");
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--robots: ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(parse_count_list("", "--n"), Error);
}

TEST(ParseArea, ReadsWidthByHeight) {
  const Area a = parse_area("800X600.5");
  EXPECT_EQ(a.width, 800.0);
  EXPECT_EQ(a.height, 600.5);
  for (const char* bad : {"800", "x600", "800x", "0x600", "800x-1", "800x600x1", "infxinf"}) {
    EXPECT_THROW(parse_area(bad), Error) << bad;
  }
}

}  // namespace
}  // namespace dta
