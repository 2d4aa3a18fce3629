// Scenario ids end to end (docs/model.md#entities): files whose ids are sparse and out of file
// order are read, and every output (`dta scenario`, `run` CSV, JSON and trace, `verify`,
// `utility`, `oracle`, `replay`) names the file's ids; renumbering the ids of a file in a way
// that keeps their order changes nothing but the ids printed.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::read_file;
using testing::run_dta;
using testing::temp_dir;
using testing::write_file;
using IdMap = std::function<long long(long long)>;

std::string verification(const std::string& name) { return std::string(DTA_DATA_DIR) + "/verification/" + name + ".txt"; }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// the text with every UAV<n> renamed to UAV<robot(n)> and every T<n> to T<task(n)>, comments
// (the `# expect:` lines) included
std::string renumber(const std::string& text, const IdMap& robot, const IdMap& task) {
  static const std::regex id(R"((UAV|T)<(\d+)>)");
  std::string out;
  std::size_t last = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), id), end; it != end; ++it) {
    const long long n = std::stoll((*it)[2].str());
    out += text.substr(last, static_cast<std::size_t>(it->position()) - last);
    out += (*it)[1].str() == "UAV" ? "UAV<" + std::to_string(robot(n)) + ">" : "T<" + std::to_string(task(n)) + ">";
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + text.substr(last);
}

const IdMap kRobots = [](long long n) { return 3 * n + 5; };
const IdMap kTasks = [](long long n) { return 7 * n + 2; };

// UAV<1> enters before UAV<0>, the first task is T<7>, the ids have gaps; T<42> needs what no
// robot has
const std::string kSparse =
    "1.0: UAV<1> enters at pt<100.0, 100.0> heading<0.0> with capability<ELECTRO_OPTICAL> and rank<0>.\n"
    "1.0: UAV<0> enters at pt<700.0, 500.0> heading<0.0> with speed<2.0> and capability<ELECTRO_OPTICAL> and rank<0>.\n"
    "2.0: T<7> appears at pt<150.0, 100.0> with priority<1> requiring capability<ELECTRO_OPTICAL>.\n"
    "2.0: T<3> appears at pt<650.0, 500.0> with priority<2> requiring capability<ELECTRO_OPTICAL>.\n"
    "3.0: T<42> appears at pt<400.0, 300.0> with priority<3> requiring capability<BOMB>.\n"
    "4.0: UAV<40> enters at pt<400.0, 300.0> heading<0.0> with capability<ELECTRO_OPTICAL> and rank<0>.\n";

TEST(IdsCli, SparseOutOfOrderIdsAreValidAndShownAsWritten) {
  const std::string dir = temp_dir();
  write_file(dir + "/sparse.txt", kSparse);
  const auto check = run_dta({"scenario", "check", dir + "/sparse.txt"});
  ASSERT_EQ(0, check.exit_code) << check;
  EXPECT_TRUE(has(check.out, "sparse.txt: valid: 3 robots, 3 tasks, 6 events")) << check.out;
  EXPECT_TRUE(has(check.out, "1 task no robot can do (T<42>)")) << check.out;
  const auto show = run_dta({"scenario", "show", dir + "/sparse.txt"});
  ASSERT_EQ(0, show.exit_code) << show;
  EXPECT_EQ(kSparse, show.out);
}

TEST(IdsCli, DuplicateIdsAreErrorsWithTheirPlace) {
  const std::string file = std::string(DTA_TESTS_DIR) + "/scenarios/malformed/duplicate_robot_id_out_of_order.txt";
  const auto r = run_dta({"scenario", "check", file});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_EQ(file + ":4:10: duplicate robot id UAV<4>: it entered at line 2\n", r.out);
}

TEST(IdsCli, VerifyReadsExpectationsInTheFilesIds) {
  const std::string dir = temp_dir();
  for (const std::string name : {"basic", "temporal", "capability", "priority", "proximity", "rarity", "duplicate_work",
                                 "two_robot_capability"}) {
    const std::string text = renumber(read_file(verification(name)), kRobots, kTasks);
    EXPECT_TRUE(has(text, "# expect: UAV<5> completes ")) << name;
    write_file(dir + "/" + name + ".txt", text);
  }
  const auto r = run_dta({"verify", "--dir", dir});
  EXPECT_EQ(0, r.exit_code) << r;
  ASSERT_EQ(8u, lines(r.out).size()) << r;
  for (const std::string& row : lines(r.out)) EXPECT_EQ(0u, row.rfind("PASS ", 0)) << row;
  // a wrong expectation is reported in the file's ids
  write_file(dir + "/basic.txt", read_file(dir + "/basic.txt") + "# expect: UAV<5> completes T<9>, T<2>\n");
  const auto w = run_dta({"verify", "--dir", dir});
  EXPECT_EQ(1, w.exit_code) << w;
  EXPECT_TRUE(has(w.out, "FAIL basic: UAV<5> completes T<9>, T<2>: got T<2> at cycle 144, T<9> at cycle 427")) << w.out;
}

// `dta run` on a set of files and on the same files renumbered: the same metrics, and the JSON
// records and the trace name the renumbered ids
TEST(IdsCli, RunOutputsAreTheSameModuloTheRenaming) {
  const std::string a = temp_dir() + "/a", b = temp_dir() + "/b";
  std::vector<std::string> files_a, files_b;
  const std::string generated = temp_dir();
  const auto gen = run_dta({"generate", "--family", "MULTI", "--tasks", "15", "--robots", "4", "--count", "1", "--seed", "3",
                            "--out", generated});
  ASSERT_EQ(0, gen.exit_code) << gen;
  std::vector<std::pair<std::string, std::string>> texts = {
      {"basic.txt", read_file(verification("basic"))},
      {"duplicate_work.txt", read_file(verification("duplicate_work"))},
      {"two_robot_capability.txt", read_file(verification("two_robot_capability"))},
      {"sparse.txt", kSparse}};
  for (const auto& entry : std::filesystem::directory_iterator(generated)) {
    if (entry.path().extension() == ".txt") texts.emplace_back(entry.path().filename().string(), read_file(entry.path().string()));
  }
  ASSERT_EQ(5u, texts.size());
  std::filesystem::create_directories(a);
  std::filesystem::create_directories(b);
  for (const auto& [name, text] : texts) {
    write_file(a + "/" + name, text);
    write_file(b + "/" + name, renumber(text, kRobots, kTasks));
    files_a.push_back(a + "/" + name);
    files_b.push_back(b + "/" + name);
  }
  const std::string every = "uf,rs,cnp,ks,greedy,hungarian,ssi,uf-intent,cbba";
  const auto run_set = [&](const std::vector<std::string>& files, const std::string& dir, const std::string& format) {
    std::vector<std::string> args = {"run"};
    args.insert(args.end(), files.begin(), files.end());
    args.insert(args.end(), {"--allocator", every, "--seed", "4", "--message-loss", "0.1", "--format", format, "--out",
                             dir + "/out." + format, "--trace", dir + "/trace.csv"});
    return run_dta(args);
  };
  // CSV: the same rows but for the folder in the scenario column
  ASSERT_EQ(0, run_set(files_a, a, "csv").exit_code);
  ASSERT_EQ(0, run_set(files_b, b, "csv").exit_code);
  std::string csv_b = read_file(b + "/out.csv");
  for (std::size_t at; (at = csv_b.find(b + "/")) != std::string::npos;) csv_b.replace(at, b.size(), a);
  EXPECT_EQ(read_file(a + "/out.csv"), csv_b);
  EXPECT_EQ(1u + 5 * 9, lines(csv_b).size());
  // the trace: robot and task columns renamed
  const std::vector<std::string> ta = lines(read_file(a + "/trace.csv")), tb = lines(read_file(b + "/trace.csv"));
  ASSERT_EQ(ta.size(), tb.size());
  ASSERT_GT(ta.size(), 1000u);
  EXPECT_EQ("scenario,allocator,cycle,event,robot,task,x,y", ta[0]);
  const auto fields = [](const std::string& row) {
    std::vector<std::string> f;
    std::stringstream in(row);
    for (std::string x; std::getline(in, x, ',');) f.push_back(x);
    if (!row.empty() && row.back() == ',') f.emplace_back();
    return f;
  };
  int renamed = 0;
  for (std::size_t i = 1; i < ta.size(); ++i) {
    std::vector<std::string> x = fields(ta[i]), y = fields(tb[i]);
    ASSERT_EQ(8u, x.size()) << ta[i];
    ASSERT_EQ(8u, y.size()) << tb[i];
    if (!x[4].empty()) x[4] = std::to_string(kRobots(std::stoll(x[4])));
    if (!x[5].empty()) x[5] = std::to_string(kTasks(std::stoll(x[5])));
    renamed += x[4].empty() && x[5].empty() ? 0 : 1;
    x[0].replace(0, a.size(), b);
    ASSERT_EQ(x, y) << ta[i] << "\n" << tb[i];
  }
  EXPECT_GT(renamed, 1000);
  // JSON: records by the file's ids, otherwise the same
  ASSERT_EQ(0, run_set(files_a, a, "json").exit_code);
  ASSERT_EQ(0, run_set(files_b, b, "json").exit_code);
  nlohmann::json ja = nlohmann::json::parse(read_file(a + "/out.json"));
  const nlohmann::json jb = nlohmann::json::parse(read_file(b + "/out.json"));
  ASSERT_EQ(5u * 9, ja.size());
  for (nlohmann::json& run : ja) {
    std::string name = run["scenario"].get<std::string>();
    run["scenario"] = name.replace(0, a.size(), b);
    for (nlohmann::json& t : run["task_records"]) {
      t["id"] = kTasks(t["id"].get<long long>());
      if (!t["completed_by"].is_null()) t["completed_by"] = kRobots(t["completed_by"].get<long long>());
    }
    for (nlohmann::json& r : run["robot_records"]) r["id"] = kRobots(r["id"].get<long long>());
  }
  EXPECT_EQ(ja, jb);
  // the sparse file's records: robots 0, 1, 40 renumbered, in id order
  const nlohmann::json& sparse_uf = jb[3 * 9];
  ASSERT_EQ(b + "/sparse.txt", sparse_uf["scenario"].get<std::string>());
  EXPECT_EQ(5, sparse_uf["robot_records"][0]["id"].get<int>());
  EXPECT_EQ(8, sparse_uf["robot_records"][1]["id"].get<int>());
  EXPECT_EQ(125, sparse_uf["robot_records"][2]["id"].get<int>());
  EXPECT_EQ(23, sparse_uf["task_records"][0]["id"].get<int>());  // T<3>
}

TEST(IdsCli, UtilityOracleAndReplayNameTheFilesIds) {
  const std::string dir = temp_dir();
  write_file(dir + "/sparse.txt", kSparse);
  // UAV<40> entered at 4 at the centre: by cycle 5 it knows T<3> and T<7> (the BOMB task is not
  // its to do)
  const auto u = run_dta({"utility", "--scenario", dir + "/sparse.txt", "--robot", "40", "--time", "5"});
  ASSERT_EQ(0, u.exit_code) << u;
  EXPECT_EQ(0u, u.out.rfind("UAV<40> (ELECTRO_OPTICAL), uf, at cycle 5", 0)) << u.out;
  EXPECT_TRUE(has(u.out, " T<3> ")) << u.out;
  EXPECT_TRUE(has(u.out, " T<42> ")) << u.out;
  const auto none = run_dta({"utility", "--scenario", dir + "/sparse.txt", "--robot", "2", "--time", "5"});
  EXPECT_EQ(1, none.exit_code) << none;
  EXPECT_TRUE(has(none.err, "--robot 2: the scenario has no UAV<2> (its robots: UAV<0>, UAV<1>, UAV<40>)")) << none.err;
  const auto early = run_dta({"utility", "--scenario", dir + "/sparse.txt", "--robot", "40", "--time", "3"});
  EXPECT_EQ(1, early.exit_code) << early;
  EXPECT_TRUE(has(early.err, "UAV<40> has not entered by cycle 3")) << early.err;
  // the oracle's plan: UAV<0>, of speed 2, does both tasks; one line a robot, in id order
  const auto o = run_dta({"oracle", dir + "/sparse.txt", "--oracle", "route"});
  ASSERT_EQ(0, o.exit_code) << o;
  EXPECT_EQ(0u, o.out.rfind("UAV<0>: T<3> T<7>\nUAV<1>:\nUAV<40>:\nobjective: 2 (count, 2 of 3 tasks)\n", 0)) << o.out;
  const auto oj = run_dta({"oracle", dir + "/sparse.txt", "--oracle", "route", "--format", "json"});
  ASSERT_EQ(0, oj.exit_code) << oj;
  const nlohmann::json j = nlohmann::json::parse(oj.out);
  EXPECT_EQ((std::vector<int>{0, 1, 40}), j["robots"].get<std::vector<int>>());
  EXPECT_EQ((std::vector<std::vector<int>>{{3, 7}, {}, {}}), j["plan"].get<std::vector<std::vector<int>>>());
  // the replay page holds the file's ids
  const auto r = run_dta({"replay", dir + "/sparse.txt", "--allocator", "uf", "--out", dir + "/r.html"});
  ASSERT_EQ(0, r.exit_code) << r;
  const std::string html = read_file(dir + "/r.html");
  EXPECT_TRUE(has(html, "\"robots\":[[0,1],[1,1],[40,1]],\"tasks\":[[3,2,1,6500,5000],[7,1,1,1500,1000],[42,3,32,4000,3000]]"))
      << html.substr(0, 600);
}

}  // namespace
}  // namespace dta
