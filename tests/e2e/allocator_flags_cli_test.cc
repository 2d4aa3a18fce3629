// The allocator flags (app/allocator_flags.h: --comm-range, --central-range, --cbba-bundle-size,
// --cbba-discount, --intent-margin, --hungarian-cost) end to end on `dta run`, `verify`,
// `utility` and `bench`: a valid value is accepted and has its documented effect where that is
// cheap to see (counts derived by hand on tiny scenarios), a range beyond every distance gives
// the bytes of no flag, and every bad value is a one-line error with a non-zero exit and no
// output written.
//
// The default area is 800 x 600, so the broadcaster, contractor, oracle and planner sit at
// (400, 300). Distances below: hypot(100, 100) = 141.42, hypot(105, 105) = 148.49,
// hypot(205, 205) = 289.91.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/allocator_registry.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::CommandResult;
using testing::read_file;
using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

using Args = std::vector<std::string>;

std::string verification(const std::string& name) {
  return std::string(DTA_DATA_DIR) + "/verification/" + name + ".txt";
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

Args operator+(Args a, const Args& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// a scenario file of robot and task lines written into a fresh folder
std::string scenario_file(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name + ".txt";
  write_file(path, text);
  return path;
}

// R0 (BOMB) at (100, 100) and R1 (ELECTRO_OPTICAL) at (700, 500), 721 apart; each has one task
// 10 away that only it suits (T0 at (110, 100), T1 at (690, 500)). They never come near each
// other, so a small comm range stops every robot-to-robot message.
const std::string& far_apart() {
  static const std::string path = scenario_file(
      "far_apart",
      "0.0: UAV<0> enters at pt<100.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> "
      "and rank<0>.\n"
      "0.0: UAV<1> enters at pt<700.0, 500.0> heading<0.0> with speed<1.0> and "
      "capability<ELECTRO_OPTICAL> and rank<1>.\n"
      "0.0: T<0> appears at pt<110.0, 100.0> with priority<1> requiring capability<BOMB>.\n"
      "0.0: T<1> appears at pt<690.0, 500.0> with priority<1> requiring "
      "capability<ELECTRO_OPTICAL>.\n");
  return path;
}

// R0 at (100, 100), R1 at (300, 100), both BOMB; T0 at (110, 100), T1 at (120, 100)
const std::string& one_side() {
  static const std::string path = scenario_file(
      "one_side",
      "0.0: UAV<0> enters at pt<100.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> "
      "and rank<0>.\n"
      "0.0: UAV<1> enters at pt<300.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> "
      "and rank<1>.\n"
      "0.0: T<0> appears at pt<110.0, 100.0> with priority<1> requiring capability<BOMB>.\n"
      "0.0: T<1> appears at pt<120.0, 100.0> with priority<1> requiring capability<BOMB>.\n");
  return path;
}

// one robot at (100, 100) heading for T0 at (300, 100); at cycle 50 (the robot at x = 150)
// T1 appears at (160, 100), 10 away against T0's 150
const std::string& closer_task_later() {
  static const std::string path = scenario_file(
      "closer_task_later",
      "0.0: UAV<0> enters at pt<100.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> "
      "and rank<0>.\n"
      "0.0: T<0> appears at pt<300.0, 100.0> with priority<1> requiring capability<BOMB>.\n"
      "50.0: T<1> appears at pt<160.0, 100.0> with priority<1> requiring capability<BOMB>.\n");
  return path;
}

// `dta run ... --format json`, parsed; the run must succeed
nlohmann::json run_json(const Args& args) {
  const CommandResult r = run_dta(Args{"run"} + args + Args{"--format", "json"});
  EXPECT_EQ(0, r.exit_code) << r.err;
  if (r.exit_code != 0) return nlohmann::json::array();
  return nlohmann::json::parse(r.out);
}

// the run of one allocator in a JSON array of runs
const nlohmann::json& of(const nlohmann::json& runs, const std::string& allocator) {
  for (const nlohmann::json& r : runs) {
    if (r["allocator"] == std::string(allocator_info(parse_allocator(allocator)).label)) return r;
  }
  static const nlohmann::json none = nlohmann::json::object();
  ADD_FAILURE() << "no run of " << allocator;
  return none;
}

int msgs(const nlohmann::json& run, const std::string& type) {
  return run["msg_" + type].get<int>();
}

// ---------------------------------------------------------------------------------------------
// dta run

// a radius larger than any distance of the area changes no byte of the results or the trace,
// for every allocator, on scenarios with co-located and with far-apart robots
TEST(AllocatorFlagsCli, HugeRangesEqualNoFlagByteForByte) {
  const std::string dir = temp_dir();
  const Args common = {verification("duplicate_work"),
                       verification("temporal"),
                       far_apart(),
                       one_side(),
                       "--allocator",
                       "uf,rs,cnp,ks,greedy,hungarian,uf-intent,ssi,cbba"};
  const CommandResult plain = run_dta(Args{"run"} + common + Args{"--trace", dir + "/plain.csv"});
  const CommandResult huge =
      run_dta(Args{"run"} + common +
              Args{"--comm-range", "1e9", "--central-range", "1e9", "--trace", dir + "/huge.csv"});
  const CommandResult infinite =
      run_dta(Args{"run"} + common + Args{"--comm-range", "inf", "--central-range", "inf"});
  ASSERT_EQ(0, plain.exit_code) << plain.err;
  ASSERT_EQ(0, huge.exit_code) << huge.err;
  ASSERT_EQ(0, infinite.exit_code) << infinite.err;
  EXPECT_EQ(1u + 4 * 9, lines(plain.out).size());
  EXPECT_EQ(plain.out, huge.out);
  EXPECT_EQ(plain.out, infinite.out);
  EXPECT_EQ(read_file(dir + "/plain.csv"), read_file(dir + "/huge.csv"));
}

// far_apart with comm range 1e-6: every robot-to-robot send is out of range and counted there,
// not in messages. The broadcaster is unlimited: 2 tasks x 2 robots = 4 announcements either
// way, and each robot completes its own task at cycle 10 either way.
//   uf:        task_completed to the broadcaster and to the other robot: 2 x (1 + 1), of which
//              the 2 to the other robot are out of range
//   uf-intent: also one intent per robot when it takes its task (2), out of range
//   cbba:      unlimited, 3 cbba_bids (R0 and R1 in cycle 0, R0 again in cycle 1 on learning
//              R1's claim on T1); limited, R0 and R1 send once in cycle 0 (2 out of range) and
//              never hear each other, so nothing changes again
TEST(AllocatorFlagsCli, CommRangeBelowEveryDistanceStopsRobotToRobotMessages) {
  const nlohmann::json u = run_json({far_apart(), "--allocator", "uf,uf-intent,cbba"});
  const nlohmann::json r =
      run_json({far_apart(), "--allocator", "uf,uf-intent,cbba", "--comm-range", "1e-6"});
  ASSERT_EQ(3u, r.size());
  EXPECT_EQ(2 * (1 + 1), msgs(of(u, "uf"), "task_completed"));
  EXPECT_EQ(2 * 1, msgs(of(r, "uf"), "task_completed"));
  EXPECT_EQ(2, of(r, "uf")["messages_out_of_range"]);
  EXPECT_EQ(2, msgs(of(u, "uf-intent"), "intent"));
  EXPECT_EQ(0, msgs(of(r, "uf-intent"), "intent"));
  EXPECT_EQ(2 + 2, of(r, "uf-intent")["messages_out_of_range"]);
  EXPECT_EQ(3, msgs(of(u, "cbba"), "cbba_bids"));
  EXPECT_EQ(0, msgs(of(r, "cbba"), "cbba_bids"));
  EXPECT_EQ(2 + 2, of(r, "cbba")["messages_out_of_range"]);
  for (const std::string a : {"uf", "uf-intent", "cbba"}) {
    SCOPED_TRACE(a);
    EXPECT_EQ(0, of(u, a)["messages_out_of_range"]);
    EXPECT_EQ(2 * 2, msgs(of(r, a), "task_announce"));
    EXPECT_EQ(2 * 2 + 2, of(r, a)["messages"]);
    for (int t = 0; t < 2; ++t) {
      EXPECT_EQ(10, of(r, a)["task_records"][t]["completion_cycle"]);
      EXPECT_EQ(t, of(r, a)["task_records"][t]["completed_by"]);
    }
  }
}

// basic (UF): the robot is at the centre when both tasks are announced (cycle 2), and 141.42
// from it at each completion (at (300, 200) and (500, 400)). Central range 10: the 2
// announcements arrive, the 2 completion reports to the broadcaster do not; the run is the same
TEST(AllocatorFlagsCli, CentralRangeDropsOnlyTheFarReports) {
  const nlohmann::json u = run_json({verification("basic"), "--allocator", "uf"});
  const nlohmann::json r =
      run_json({verification("basic"), "--allocator", "uf", "--central-range", "10"});
  ASSERT_EQ(1u, r.size());
  EXPECT_EQ(2 + 2, u[0]["messages"]);
  EXPECT_EQ(2, msgs(r[0], "task_announce"));
  EXPECT_EQ(0, msgs(r[0], "task_completed"));
  EXPECT_EQ(2, r[0]["messages"]);
  EXPECT_EQ(2, r[0]["messages_out_of_range"]);
  EXPECT_EQ(u[0]["task_records"], r[0]["task_records"]);
}

// one_side, cbba. L = 5: in cycle 0 R0 builds [T0, T1] (bids R l^10, R l^20) and sends (1); R1
// cannot outbid (T0 at l^190, T1 at l^180) and sends once, R0 being new to it (2); R1 never
// moves. L = 1: R0 builds [T0] and sends (1); R1 wins T1 at l^180 and sends (2); in cycle 1 R0
// learns of R1's claim and sends (3). R0 completes T0 at cycle 10 and in the same cycle appends
// T1 (reached at 20, l^20 > l^180) and sends (4); R1, deciding after it, loses T1 and sends (5),
// having moved in cycles 0..9. T1 is done by R0 at 20 either way.
TEST(AllocatorFlagsCli, CbbaBundleSizeOneLetsTheFarRobotChaseUntilOutbid) {
  const nlohmann::json five = run_json({one_side(), "--allocator", "cbba"});
  const nlohmann::json one =
      run_json({one_side(), "--allocator", "cbba", "--cbba-bundle-size", "1"});
  const nlohmann::json five_again =
      run_json({one_side(), "--allocator", "cbba", "--cbba-bundle-size", "5"});
  ASSERT_EQ(1u, one.size());
  EXPECT_EQ(five, five_again);
  EXPECT_EQ(2, msgs(five[0], "cbba_bids"));
  EXPECT_EQ(5, msgs(one[0], "cbba_bids"));
  EXPECT_EQ(2 * 2 + 5 + 2 * (1 + 1), one[0]["messages"]);
  EXPECT_DOUBLE_EQ(0.0, five[0]["robot_records"][1]["distance_moved"].get<double>());
  EXPECT_DOUBLE_EQ(10.0, one[0]["robot_records"][1]["distance_moved"].get<double>());
  for (const nlohmann::json* r : {&five, &one}) {
    EXPECT_EQ(0, (*r)[0]["task_records"][1]["completed_by"]);
    EXPECT_EQ(10 + 10, (*r)[0]["task_records"][1]["completion_cycle"]);
  }
}

// proximity (one robot at the centre, T0 148.49 away, T1 141.42, equal rewards). lambda 0.99:
// T1 scores more (reached sooner) and goes first; lambda 1: the scores are equal and the lower
// task id goes first. The routes: 141.42 + 289.91 against 148.49 + 289.91.
TEST(AllocatorFlagsCli, CbbaDiscountOneTiesEqualRewards) {
  const nlohmann::json d = run_json({verification("proximity"), "--allocator", "cbba"});
  const nlohmann::json one =
      run_json({verification("proximity"), "--allocator", "cbba", "--cbba-discount", "1"});
  ASSERT_EQ(1u, one.size());
  EXPECT_LT(d[0]["task_records"][1]["completion_cycle"].get<int>(),
            d[0]["task_records"][0]["completion_cycle"].get<int>());
  EXPECT_LT(one[0]["task_records"][0]["completion_cycle"].get<int>(),
            one[0]["task_records"][1]["completion_cycle"].get<int>());
  EXPECT_NEAR(std::hypot(100.0, 100.0) + std::hypot(205.0, 205.0),
              d[0]["robot_records"][0]["distance_moved"].get<double>(), 1e-9);
  EXPECT_NEAR(std::hypot(105.0, 105.0) + std::hypot(205.0, 205.0),
              one[0]["robot_records"][0]["distance_moved"].get<double>(), 1e-9);
}

// closer_task_later, uf-intent. Margin 0 (default): at cycle 50 T1 (10 away) beats T0 (150
// away) and the robot switches: T1 done at 50 + 10, T0 at 60 + 140, 200 moved. Margin 0.5: the
// gain is w_d (D(10) - D(150)) < w_d = 0.5 (every other term equal), so it keeps T0: T0 done
// at 200, then T1 at 200 + 140, 340 moved.
TEST(AllocatorFlagsCli, IntentMarginKeepsTheTarget) {
  const nlohmann::json d = run_json({closer_task_later(), "--allocator", "uf-intent"});
  const nlohmann::json zero =
      run_json({closer_task_later(), "--allocator", "uf-intent", "--intent-margin", "0"});
  const nlohmann::json kept =
      run_json({closer_task_later(), "--allocator", "uf-intent", "--intent-margin", "0.5"});
  ASSERT_EQ(1u, kept.size());
  EXPECT_EQ(d, zero);
  EXPECT_EQ(50 + 10, d[0]["task_records"][1]["completion_cycle"]);
  EXPECT_EQ(60 + 140, d[0]["task_records"][0]["completion_cycle"]);
  EXPECT_DOUBLE_EQ(200.0, d[0]["robot_records"][0]["distance_moved"].get<double>());
  EXPECT_EQ(200, kept[0]["task_records"][0]["completion_cycle"]);
  EXPECT_EQ(200 + 140, kept[0]["task_records"][1]["completion_cycle"]);
  EXPECT_DOUBLE_EQ(200.0 + 140.0, kept[0]["robot_records"][0]["distance_moved"].get<double>());
}

// priority (one robot at the centre, T0 priority 3 and T1 priority 1, both 141.42 away).
// utility: T1 first (the higher priority), as greedy; distance: both orders cost the same and
// the solver takes T0 first, so the two tasks' completion cycles swap.
TEST(AllocatorFlagsCli, HungarianCostDistanceIgnoresPriority) {
  const nlohmann::json u = run_json({verification("priority"), "--allocator", "hungarian,greedy"});
  const nlohmann::json named = run_json(
      {verification("priority"), "--allocator", "hungarian", "--hungarian-cost", "utility"});
  const nlohmann::json d = run_json(
      {verification("priority"), "--allocator", "hungarian", "--hungarian-cost", "distance"});
  ASSERT_EQ(1u, d.size());
  EXPECT_EQ(of(u, "hungarian"), named[0]);
  EXPECT_EQ(of(u, "hungarian")["task_records"], of(u, "greedy")["task_records"]);
  const nlohmann::json& ut = of(u, "hungarian")["task_records"];
  EXPECT_LT(ut[1]["completion_cycle"].get<int>(), ut[0]["completion_cycle"].get<int>());
  EXPECT_EQ(ut[1]["completion_cycle"], d[0]["task_records"][0]["completion_cycle"]);
  EXPECT_EQ(ut[0]["completion_cycle"], d[0]["task_records"][1]["completion_cycle"]);
}

// ---------------------------------------------------------------------------------------------
// dta verify, dta utility (UF unless told)

// verify runs UF: the cbba, uf-intent and hungarian parameters and a huge range change nothing.
// Central range 10: in temporal T1 appears at cycle 50, when the robot (on its way to T0 since
// cycle 2) is more than 10 from the centre, so it never hears of T1 and temporal fails; in the
// other seven every task is announced at cycle 2, the robots still at the centre.
TEST(AllocatorFlagsCli, VerifyTakesTheFlags) {
  const CommandResult plain = run_dta({"verify"});
  ASSERT_EQ(0, plain.exit_code) << plain.err;
  for (const Args& flags : {Args{"--comm-range", "1e9", "--central-range", "1e9"},
                            Args{"--cbba-bundle-size", "1"}, Args{"--cbba-discount", "0.5"},
                            Args{"--intent-margin", "0.3"}, Args{"--hungarian-cost", "distance"}}) {
    SCOPED_TRACE(flags[0]);
    const CommandResult r = run_dta(Args{"verify"} + flags);
    EXPECT_EQ(0, r.exit_code) << r.err;
    EXPECT_EQ(plain.out, r.out);
  }
  const CommandResult r = run_dta({"verify", "--central-range", "10"});
  EXPECT_EQ(1, r.exit_code);
  const std::vector<std::string> out = lines(r.out);
  ASSERT_EQ(8u, out.size()) << r.out;
  int failed = 0;
  for (const std::string& l : out) {
    if (l.rfind("FAIL ", 0) == 0) {
      ++failed;
      EXPECT_EQ(0u, l.rfind("FAIL temporal: ", 0)) << l;
    } else {
      EXPECT_EQ(0u, l.rfind("PASS ", 0)) << l;
    }
  }
  EXPECT_EQ(1, failed);
  EXPECT_NE(r.err.find("1 of 8 verification scenarios failed"), std::string::npos) << r.err;
}

// temporal at cycle 60: unlimited, the robot knows T0 and T1; central range 10, T0 only (see
// above). The other flags are taken by utility too.
TEST(AllocatorFlagsCli, UtilityTakesTheFlags) {
  const Args at60 = {"utility", "--scenario", verification("temporal"), "--robot", "0",
                     "--time",  "60"};
  const CommandResult plain = run_dta(at60);
  const CommandResult limited = run_dta(at60 + Args{"--central-range", "10"});
  ASSERT_EQ(0, plain.exit_code) << plain.err;
  ASSERT_EQ(0, limited.exit_code) << limited.err;
  EXPECT_NE(plain.out.find(" T<0> "), std::string::npos) << plain.out;
  EXPECT_NE(plain.out.find(" T<1> "), std::string::npos) << plain.out;
  EXPECT_NE(limited.out.find(" T<0> "), std::string::npos) << limited.out;
  EXPECT_EQ(limited.out.find(" T<1> "), std::string::npos) << limited.out;
  EXPECT_EQ(plain.out, run_dta(at60 + Args{"--comm-range", "1e9", "--central-range", "1e9"}).out);
  for (const Args& flags :
       {Args{"--allocator", "cbba", "--cbba-bundle-size", "1", "--cbba-discount", "0.9"},
        Args{"--allocator", "uf-intent", "--intent-margin", "0.2"},
        Args{"--allocator", "hungarian", "--hungarian-cost", "distance"}}) {
    SCOPED_TRACE(flags[1]);
    const CommandResult r = run_dta(at60 + flags);
    EXPECT_EQ(0, r.exit_code) << r.err;
    EXPECT_NE(r.out.find("UAV<0>"), std::string::npos) << r.out;
  }
}

// ---------------------------------------------------------------------------------------------
// dta bench

// the rows of runs.csv by job number: variant and the metric columns
struct BenchRows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string column(std::size_t row, const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return rows[row][c];
    }
    ADD_FAILURE() << "no column " << name;
    return "";
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

BenchRows bench_rows(const std::string& dir) {
  BenchRows b;
  const std::vector<std::string> l = lines(read_file(dir + "/runs.csv"));
  if (l.empty()) return b;
  b.header = split(l[0]);
  for (std::size_t i = 1; i < l.size(); ++i) b.rows.push_back(split(l[i]));
  return b;
}

// the scenarios of the run tests above as a bench folder, one set each (index = its place):
// 0 far_apart, 1 one_side, 2 proximity, 3 closer_task_later, 4 priority
const std::string& bench_scenarios() {
  static const std::string dir = [] {
    const std::string d = temp_dir();
    const std::vector<std::pair<std::string, std::string>> files = {
        {far_apart(), "2,2"},
        {one_side(), "2,2"},
        {verification("proximity"), "2,1"},
        {closer_task_later(), "2,1"},
        {verification("priority"), "2,1"}};
    std::string manifest = "file,family,tasks,robots,index,seed\n";
    for (std::size_t i = 0; i < files.size(); ++i) {
      const std::string name = "s" + std::to_string(i) + ".txt";
      write_file(d + "/" + name, read_file(files[i].first));
      manifest += name + ",hand," + files[i].second + "," + std::to_string(i) + ",0\n";
    }
    write_file(d + "/manifest.csv", manifest);
    return d;
  }();
  return dir;
}

// `dta bench allocators` on them (5 x 9 runs) with the flags; the output folder
std::string bench(const Args& flags) {
  const std::string out = temp_dir() + "/bench";
  const CommandResult r = run_dta(Args{"bench", "allocators", "--scenarios", bench_scenarios(),
                                       "--threads", "1", "--quiet", "--no-progress", "--out", out} +
                                  flags);
  EXPECT_EQ(0, r.exit_code) << r.err;
  return out;
}

// the rows that differ between two runs of the bench, as "index variant"
std::vector<std::string> changed_rows(const BenchRows& base, const BenchRows& other) {
  std::vector<std::string> out;
  EXPECT_EQ(base.rows.size(), other.rows.size());
  for (std::size_t i = 0; i < std::min(base.rows.size(), other.rows.size()); ++i) {
    if (base.rows[i] != other.rows[i])
      out.push_back(base.column(i, "index") + " " + base.column(i, "variant"));
  }
  return out;
}

// the row of scenario `index` and `variant`
std::size_t row_of(const BenchRows& b, int index, const std::string& variant) {
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    if (b.column(i, "index") == std::to_string(index) && b.column(i, "variant") == variant)
      return i;
  }
  ADD_FAILURE() << "no row " << index << " " << variant;
  return 0;
}

// each flag moves exactly the runs it moves with `dta run` (the tests above), by the same counts
TEST(AllocatorFlagsCli, BenchTakesTheFlags) {
  const std::string base_dir = bench({});
  const BenchRows base = bench_rows(base_dir);
  ASSERT_EQ(5u * 9, base.rows.size());

  // huge ranges: the same runs and tables to the byte; the settings record the radius
  const std::string huge = bench({"--comm-range", "1e9", "--central-range", "1e9"});
  EXPECT_EQ(read_file(base_dir + "/runs.csv"), read_file(huge + "/runs.csv"));
  EXPECT_EQ(read_file(base_dir + "/tables.md"), read_file(huge + "/tables.md"));
  const std::string settings = nlohmann::json::parse(read_file(huge + "/bench.json")).dump();
  EXPECT_NE(settings.find("[\"comm_range\",\"1000000000\"]"), std::string::npos) << settings;

  // comm range 1e-6: only the runs with two robots that have robot-to-robot messages move; the
  // central allocators (CNP, greedy, hungarian, SSI) have none. On far_apart the out-of-range
  // counts of the run test: 2 completions to the other robot (UF, and RS and KS, whose robots
  // each suit one task only), plus 2 intents (uf-intent) or 2 cbba_bids (CBBA)
  const BenchRows tiny = bench_rows(bench({"--comm-range", "1e-6"}));
  for (const std::string& c : changed_rows(base, tiny)) {
    EXPECT_TRUE(c.rfind("0 ", 0) == 0 || c.rfind("1 ", 0) == 0) << c;
    for (const std::string central : {" CNP", " greedy", " hungarian", " SSI"}) {
      EXPECT_EQ(std::string::npos, c.find(central)) << c;
    }
  }
  for (const auto& [variant, out_of_range] : std::vector<std::pair<std::string, int>>{
           {"UF", 2}, {"RS", 2}, {"KS", 2}, {"uf-intent", 2 + 2}, {"CBBA", 2 + 2}}) {
    EXPECT_EQ(std::to_string(out_of_range),
              tiny.column(row_of(tiny, 0, variant), "messages_out_of_range"))
        << variant;
    EXPECT_EQ("0", base.column(row_of(base, 0, variant), "messages_out_of_range")) << variant;
  }
  EXPECT_EQ("0", tiny.column(row_of(tiny, 0, "CBBA"), "msg_cbba_bids"));
  EXPECT_EQ("0", tiny.column(row_of(tiny, 0, "uf-intent"), "msg_intent"));

  // each parameter moves only its allocator's run on the scenario where `dta run` showed it
  const BenchRows one = bench_rows(bench({"--cbba-bundle-size", "1"}));
  EXPECT_EQ(std::vector<std::string>{"1 CBBA"}, changed_rows(base, one));
  EXPECT_EQ("5", one.column(row_of(one, 1, "CBBA"), "msg_cbba_bids"));
  // lambda 1 also on closer_task_later: T1 (appearing 10 away at cycle 50) no longer scores
  // more than T0 at the head of the bundle (both R), so the robot keeps T0 first, as uf-intent
  // with a margin does; T1 is appended after it
  const BenchRows undiscounted = bench_rows(bench({"--cbba-discount", "1"}));
  EXPECT_EQ((std::vector<std::string>{"2 CBBA", "3 CBBA"}), changed_rows(base, undiscounted));
  // the last completion at 200 + 140 (cycles_run: 1 + the last cycle anything happened)
  EXPECT_EQ("201", base.column(row_of(base, 3, "CBBA"), "cycles_run"));
  EXPECT_EQ(std::to_string(1 + 200 + 140),
            undiscounted.column(row_of(undiscounted, 3, "CBBA"), "cycles_run"));
  const BenchRows margin = bench_rows(bench({"--intent-margin", "0.5"}));
  EXPECT_EQ(std::vector<std::string>{"3 uf-intent"}, changed_rows(base, margin));
  EXPECT_EQ(std::to_string(1 + 200 + 140),
            margin.column(row_of(margin, 3, "uf-intent"), "cycles_run"));
  const std::string dist = bench({"--hungarian-cost", "distance"});
  EXPECT_EQ(std::vector<std::string>{"4 hungarian"}, changed_rows(base, bench_rows(dist)));
  EXPECT_NE(nlohmann::json::parse(read_file(dist + "/bench.json"))
                .dump()
                .find("[\"hungarian_cost\",\"distance\"]"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// bad values


// one bad value of one flag
struct Bad {
  std::string flag;  // without the dashes
  std::string value;
};

std::vector<Bad> bad_values() {
  std::vector<Bad> v;
  for (const std::string range : {"comm-range", "central-range"}) {
    for (const std::string x : {"-1", "0", "-inf", "nan", "abc"}) v.push_back({range, x});
  }
  for (const std::string x : {"0", "-3", "1.5", "nan", "abc"}) v.push_back({"cbba-bundle-size", x});
  for (const std::string x : {"0", "-0.5", "1.5", "1.0000001", "inf", "nan", "abc"})
    v.push_back({"cbba-discount", x});
  for (const std::string x : {"-0.1", "-inf", "inf", "nan", "abc"})
    v.push_back({"intent-margin", x});
  return v;
}

// the command of each subcommand with a bad flag; its output (a file or folder under dir)
// must not exist afterwards
struct Command {
  Args args;
  std::string out;  // "" when it prints to standard output only
};

std::vector<Command> commands(const std::string& dir) {
  return {
      {{"run", verification("basic"), "--allocator", "uf,cbba,hungarian,uf-intent", "--out",
        dir + "/r.csv", "--trace", dir + "/t.csv"},
       dir + "/r.csv"},
      {{"verify"}, ""},
      {{"utility", "--scenario", verification("basic"), "--robot", "0", "--time", "3"}, ""},
      {{"bench", "allocators", "--count", "1", "--quiet", "--no-progress", "--out",
        dir + "/b"},
       dir + "/b"},
  };
}

// exit code 1 or 2, nothing on standard output, one "dta: error:" line and the folder of the
// command's outputs left empty
void expect_clean_error(const CommandResult& r, const std::string& dir) {
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << r.err;
  EXPECT_EQ("", r.out);
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(1u, err.size()) << r.err;
  EXPECT_EQ(0u, err[0].rfind("dta: error: ", 0)) << r.err;
  for (const char* bad : {"terminate called", "internal error", "Usage:", "what():"}) {
    EXPECT_EQ(std::string::npos, r.err.find(bad)) << r.err;
  }
  for (const auto& e : std::filesystem::directory_iterator(dir))
    ADD_FAILURE() << "left behind: " << e.path();
}

// the error names the flag: as given (--comm-range, CLI11's conversion errors) or as the
// option it sets (comm_range, SimOptions::validate)
bool names_flag(const std::string& err, const std::string& flag) {
  std::string field = flag;
  for (char& c : field) c = c == '-' ? '_' : c;
  return err.find("--" + flag) != std::string::npos || err.find(field) != std::string::npos;
}

TEST(AllocatorFlagsCli, BadValuesAreOneLineErrorsNamingTheFlag) {
  for (const Bad& b : bad_values()) {
    const std::string dir = temp_dir();
    for (const Command& c : commands(dir)) {
      SCOPED_TRACE(c.args[0] + " --" + b.flag + " '" + b.value + "'");
      const CommandResult r = run_dta(c.args + Args{"--" + b.flag, b.value});
      expect_clean_error(r, dir);
      EXPECT_TRUE(names_flag(lines(r.err).empty() ? "" : lines(r.err)[0], b.flag)) << r.err;
      if (!c.out.empty()) {
        EXPECT_FALSE(std::filesystem::exists(c.out));
      }
    }
  }
}

// an unknown cost name: a clean error that says the name and the valid ones
TEST(AllocatorFlagsCli, UnknownHungarianCostIsAOneLineError) {
  for (const std::string name : {"nope", "Utility", "distance,utility"}) {  // "": BadInputEmptyValue
    const std::string dir = temp_dir();
    for (const Command& c : commands(dir)) {
      SCOPED_TRACE(c.args[0] + " --hungarian-cost '" + name + "'");
      const CommandResult r = run_dta(c.args + Args{"--hungarian-cost", name});
      expect_clean_error(r, dir);
      EXPECT_NE(r.err.find("'" + name + "'"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("utility, distance"), std::string::npos) << r.err;
    }
  }
}

// the unknown cost name's message says which flag it came from
TEST(AllocatorFlagsCli, UnknownHungarianCostNamesTheFlag) {
  const CommandResult r = run_dta({"run", verification("basic"), "--hungarian-cost", "nope"});
  EXPECT_NE(0, r.exit_code);
  EXPECT_TRUE(names_flag(r.err, "hungarian-cost")) << r.err;
}

}  // namespace
}  // namespace dta
