#include "oracle/gap_study.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace dta {
namespace {

// a row of set (tasks 10, robots 2) with a bound-model MKP bound `mkp`, proven or not
GapRow row(std::int64_t mkp, bool proven, std::optional<bool> exact_proven, std::int64_t achieved) {
  GapRow r;
  r.name = "s";
  r.family = "any";
  r.tasks = 10;
  r.robots = 2;
  r.total = 10;
  r.bounds.eligible = 10;
  r.bounds.mkp = mkp;
  r.bounds.mkp_value = proven ? mkp : mkp - 1;
  r.bounds.mkp_proven = proven;
  r.exact_proven = exact_proven;
  r.achieved = {achieved};
  return r;
}

TEST(GapStudy, CountsProvenBoundsAndPlans) {
  GapStudy study;
  study.allocators = {"ks-exact"};
  study.rows.push_back(row(8, true, true, 6));
  study.rows.push_back(row(5, false, false, 4));
  study.rows.push_back(row(4, true, std::nullopt, 4));
  const std::vector<GapGroup> sets = gaps_by_set(study);
  ASSERT_EQ(1u, sets.size());
  EXPECT_EQ(3u, sets[0].scenarios);
  EXPECT_EQ(2u, sets[0].bounds_proven);  // the second row's bound is the solver's open-node bound
  EXPECT_EQ(2u, sets[0].exact_runs);     // the third row did not run the exact oracle
  EXPECT_EQ(1u, sets[0].exact_proven);
  // the gaps are taken against the valid bound whether proven or not
  EXPECT_DOUBLE_EQ(((8.0 - 6) / 8 + (5.0 - 4) / 5 + 0.0) / 3, sets[0].cells[0].mean);
  const std::string md = gap_markdown(study);
  EXPECT_NE(md.find("| any | 10 | 2 | 3 | 2 | 1/2 |"), std::string::npos) << md;
  const nlohmann::json j = nlohmann::json::parse(gap_json(study));
  EXPECT_EQ(2, j["sets"][0]["bounds_proven"].get<int>());
  EXPECT_EQ(1, j["sets"][0]["exact_proven"]["proven"].get<int>());
  EXPECT_FALSE(j["scenarios"][1]["exact_proven"].get<bool>());
  // the csv says per scenario whether the MKP bound and the exact plan were proven
  const std::string csv = gap_csv(study);
  EXPECT_NE(csv.find(",5,0,,,5,mkp,0,4,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace dta
