// The reproduction report from hand-made aggregates: each finding's verdict follows the means,
// each table puts the study's value beside ours, and bad inputs are named.
#include "benchmarks/reproduction.h"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/error.h"
#include "model/file_io.h"

namespace dta {
namespace {

using json = nlohmann::json;

const std::vector<std::string> kFamilies = {"homogeneous", "random", "central", "multi"};
const std::vector<std::string> kMetricNames = {"reactivity", "pct_complete", "distance_per_task", "messages",
                                               "fairness"};

std::string study_text() { return read_file_text(std::string(DTA_DATA_DIR) + "/study/results.json"); }

// aggregates.json of a suite: every (family, variant) with the same means unless `set` changes
// them; the pooled entries take the same values
class Aggregates {
 public:
  explicit Aggregates(std::vector<std::string> variants, std::vector<std::string> families = kFamilies)
      : variants_(std::move(variants)), families_(std::move(families)) {}
  void set(const std::string& family, const std::string& variant, const std::string& metric, double mean) {
    means_[family + "|" + variant + "|" + metric] = mean;
  }
  std::string text() const {
    json doc = {{"suite", "x"}, {"families", json::array()}, {"overall", json::array()}};
    for (const std::string& v : variants_) {
      doc["overall"].push_back({{"variant", v}, {"metrics", metrics("", v)}});
      for (const std::string& f : families_) {
        doc["families"].push_back({{"family", f}, {"variant", v}, {"metrics", metrics(f, v)}});
      }
    }
    return doc.dump();
  }

 private:
  json metrics(const std::string& family, const std::string& variant) const {
    json m = json::object();
    for (const std::string& name : kMetricNames) {
      const auto it = means_.find(family + "|" + variant + "|" + name);
      const double mean = it == means_.end() ? 100.0 : it->second;
      m[name] = {{"mean", mean}, {"count", 10}, {"ci95_low", mean - 1.0}, {"ci95_high", mean + 1.0}};
    }
    return m;
  }
  std::vector<std::string> variants_, families_;
  std::map<std::string, double> means_;
};

std::vector<std::string> sigmoid_variants() {
  std::vector<std::string> v = {"UF linear"};
  for (const char* m : {"125", "166.67", "250"}) {
    for (const char* s : {"50", "100", "150"}) v.push_back(std::string("UF sigmoid m=") + m + " s=" + s);
  }
  return v;
}

struct Inputs {
  Aggregates comparison{{"UF", "RS", "CNP", "KS"}};
  Aggregates knapsack{{"UF", "KS"}, {"homogeneous"}};
  Aggregates weights{{"UF w=0.25/0.25/0.25/0.25", "UF proximity 0.50", "UF priority 0.50", "UF suitability 0.50",
                      "UF rarity 0.50"}};
  Aggregates proximity{sigmoid_variants(), {"homogeneous", "random"}};
  std::map<std::string, std::string> texts() const {
    return {{"comparison", comparison.text()},
            {"knapsack", knapsack.text()},
            {"weights", weights.text()},
            {"proximity", proximity.text()}};
  }
};

// the report's line of the finding that starts with `start`
std::string finding_line(const std::string& md, const std::string& start) {
  const std::size_t at = md.find("| " + start);
  if (at == std::string::npos) return "";
  return md.substr(at, md.find('\n', at) - at);
}

TEST(Reproduction, VerdictsFollowTheMeansFamilyByFamily) {
  Inputs in;
  // %TC UF > RS > CNP in homogeneous and random only
  for (const std::string& f : {std::string("homogeneous"), std::string("random")}) {
    in.comparison.set(f, "UF", "pct_complete", 80);
    in.comparison.set(f, "RS", "pct_complete", 60);
    in.comparison.set(f, "CNP", "pct_complete", 40);
  }
  // CNP's messages 70x UF's everywhere
  for (const std::string& f : kFamilies) {
    in.comparison.set(f, "UF", "messages", 100);
    in.comparison.set(f, "CNP", "messages", 7000);
  }
  // the sigmoid moves %TC by 2 points in the random family only
  in.proximity.set("random", "UF sigmoid m=250 s=150", "pct_complete", 102);
  const std::string md = reproduction_report(study_text(), "data/study/results.json", in.texts(), "dta reproduce --count 1");
  EXPECT_NE(md.find("Reproduce with `dta reproduce --count 1`"), std::string::npos);
  EXPECT_NE(finding_line(md, "% tasks complete: UF > RS > CNP").find("| partly (2 of 4: homogeneous, random) |"),
            std::string::npos)
      << finding_line(md, "% tasks complete");
  EXPECT_NE(finding_line(md, "CNP sends 50-90 times").find("| reproduced |"), std::string::npos)
      << finding_line(md, "CNP sends");
  EXPECT_NE(finding_line(md, "CNP sends 50-90 times").find("homogeneous: 70x"), std::string::npos);
  // every mean equal: nobody is strictly better, so the orderings fail
  EXPECT_NE(finding_line(md, "fairness: UF > RS > CNP").find("| not reproduced |"), std::string::npos);
  EXPECT_NE(finding_line(md, "the sigmoid's m and s").find("| partly (1 of 2: homogeneous) |"), std::string::npos)
      << finding_line(md, "the sigmoid's m and s");
}

TEST(Reproduction, TablesPutTheStudyBesideOurInterval) {
  Inputs in;
  in.comparison.set("homogeneous", "UF", "reactivity", 259.5);   // the study's 259.1 inside 258.5 .. 260.5
  in.comparison.set("homogeneous", "RS", "reactivity", 200.0);   // 279.3 outside
  const std::string md = reproduction_report(study_text(), "data/study/results.json", in.texts(), "dta reproduce");
  for (const char* heading : {"## Table 5.1: ", "## Table 5.2: ", "## Table 5.3: ", "## Table 5.4: ", "## Table 5.5: ",
                              "## Table 5.6: ", "## Table 5.7: ", "## Findings"}) {
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  }
  EXPECT_NE(md.find("| UF | reactivity (cycles) | 259.1 | 259.5 | 258.5 .. 260.5 | 0.4 | yes |"), std::string::npos);
  EXPECT_NE(md.find("| RS | reactivity (cycles) | 279.3 | 200.0 | 199.0 .. 201.0 | -79.3 | no |"), std::string::npos);
  EXPECT_NE(md.find("| KS | % tasks complete | 43.89 | 100.00 |"), std::string::npos);
}

TEST(Reproduction, SensitivityCountsTheFamiliesOfEachFinding) {
  Inputs in;
  Aggregates changed({"UF", "RS", "CNP", "KS"});
  for (const std::string& f : kFamilies) {  // %TC UF > RS > CNP everywhere once the option changes
    changed.set(f, "UF", "pct_complete", 80);
    changed.set(f, "RS", "pct_complete", 60);
    changed.set(f, "CNP", "pct_complete", 40);
  }
  changed.set("", "CNP", "messages", 5000);
  changed.set("", "UF", "pct_complete", 64);
  const std::vector<SensitivityRun> runs = {{"horizon 5000", "the horizon", changed.text()}};
  const std::string md = reproduction_report(study_text(), "data/study/results.json", in.texts(), "x", runs);
  EXPECT_NE(md.find("## Sensitivity"), std::string::npos);
  EXPECT_NE(md.find("| horizon 5000 | the horizon |"), std::string::npos);
  EXPECT_NE(md.find("| % tasks complete: UF > RS > CNP in every family | 0 of 4 | 4 of 4 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| CNP / UF messages | 1 | 50 |"), std::string::npos) << md;
  // the study's UF %TC is the mean of its four family tables, (79.53 + 63.12 + 50.72 + 64.01) / 4 = 64.345 (shown 64.34);
  // the changed setting's pooled 64 +- 1 holds it, the default's 100 does not
  EXPECT_NE(md.find("## What the options leave unexplained"), std::string::npos);
  EXPECT_NE(md.find("| UF | % tasks complete | 64.34 | 100.00 | horizon 5000 | 64.00 | 63.00 .. 65.00 | yes |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| RS | reactivity (cycles) | 268.1 | 100.0 | default | 100.0 | 99.0 .. 101.0 | no |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("11 of 12 differences stay unexplained by the options tried."), std::string::npos) << md;
  // without runs, no section
  EXPECT_EQ(std::string::npos, reproduction_report(study_text(), "s", in.texts(), "x").find("## Sensitivity"));
}

// UF - RS and UF - CNP scenario by scenario: the mean difference, its t interval and the pairs;
// a pair where one side leaves the metric undefined is left out
TEST(Reproduction, PairedDifferencesPerFamily) {
  Inputs in;
  std::string csv = "job,family,tasks,robots,index,variant,pct_complete,distance_per_task,reactivity,fairness\n";
  const double uf[] = {50, 60, 70}, rs[] = {40, 55, 62}, cnp[] = {50, 60, 70};
  int job = 0;
  for (const char* fam : {"homogeneous", "random"}) {
    for (int i = 0; i < 3; ++i) {
      const std::string key = std::string(fam) + ",5,2," + std::to_string(i) + ",";
      const std::string dist = i == 0 ? "" : "100";  // RS completed nothing in scenario 0
      csv += std::to_string(job++) + "," + key + "UF," + std::to_string(uf[i]) + ",90,10,0.5\n";
      csv += std::to_string(job++) + "," + key + "RS," + std::to_string(rs[i]) + "," + dist + ",12,0.25\n";
      csv += std::to_string(job++) + "," + key + "CNP," + std::to_string(cnp[i]) + ",100,10,0.5\n";
    }
  }
  const std::string md = reproduction_report(study_text(), "s", in.texts(), "x", {}, csv);
  EXPECT_NE(md.find("| difference | metric | homogeneous | random |"), std::string::npos) << md;
  // differences 10, 5, 8: mean 7.67, sd 2.52, t(0.975, 2) = 4.303: half width 6.25, so 1.415 .. 13.918
  EXPECT_NE(md.find("| UF - RS | % tasks complete | 7.67 (1.42 .. 13.92; 3) | 7.67 (1.42 .. 13.92; 3) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| UF - RS | distance per completed task | -10.0 (-10.0 .. -10.0; 2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| UF - CNP | % tasks complete | 0.00 (0.00 .. 0.00; 3) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| UF - CNP | fairness | 0.000 (0.000 .. 0.000; 3) |"), std::string::npos) << md;
  // without the runs, no section
  EXPECT_EQ(std::string::npos, reproduction_report(study_text(), "s", in.texts(), "x").find("## Paired"));
  // a short row and a missing column are named
  try {
    reproduction_report(study_text(), "s", in.texts(), "x", {}, csv + "99,random,5,2\n");
    FAIL() << "a short row was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("comparison/runs.csv:20: 4 fields"), std::string::npos) << e.what();
  }
  try {
    reproduction_report(study_text(), "s", in.texts(), "x", {}, "job,family\n");
    FAIL() << "a header without the metrics was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("comparison/runs.csv:1: no column 'tasks'"), std::string::npos) << e.what();
  }
}

TEST(Reproduction, BadInputsAreNamed) {
  Inputs in;
  auto texts = in.texts();
  texts.erase("weights");
  try {
    reproduction_report(study_text(), "data/study/results.json", texts, "x");
    FAIL() << "a missing suite was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no aggregates of the suite 'weights'"), std::string::npos) << e.what();
  }
  texts = in.texts();
  texts["comparison"] = Aggregates({"UF", "RS"}).text();  // no CNP
  try {
    reproduction_report(study_text(), "data/study/results.json", texts, "x");
    FAIL() << "a missing variant was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("comparison/aggregates.json: no "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("variant 'CNP'"), std::string::npos) << e.what();
  }
  texts = in.texts();
  texts["knapsack"] = "{not json";
  EXPECT_THROW(reproduction_report(study_text(), "data/study/results.json", texts, "x"), Error);
  json study = json::parse(study_text());
  study["tables"][0]["rows"][0]["values"].erase(0);
  try {
    reproduction_report(study.dump(), "data/study/results.json", in.texts(), "x");
    FAIL() << "a short row was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("data/study/results.json: table 5.4: 4 values for 5 metrics"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace dta
