// End-to-end tests of `dta tune` and `dta eval`: the real binary on tiny pools, and a tuning
// run SIGKILLed at random evaluations and restarted, which must end with the bytes of an
// uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "model/random.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using dta::testing::read_file;
using dta::testing::run_dta;
using dta::testing::run_dta_with_env;
using dta::testing::temp_dir;
using dta::testing::write_file;

std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') == std::string::npos ? 0 : t.rfind('\n') + 1);
}

int count_lines(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return 0;
  const std::string t = read_file(path);
  int n = 0;
  for (char c : t) n += c == '\n';
  return n;
}

// the log without its seconds and check columns (the only clock-dependent fields)
std::string log_without_times(const std::string& path) {
  std::stringstream in(read_file(path));
  std::string line, out;
  while (std::getline(in, line)) {
    const std::size_t c1 = line.rfind(',');
    const std::size_t c2 = line.rfind(',', c1 - 1);
    out += line.substr(0, c2) + "\n";
  }
  return out;
}

std::vector<std::string> tiny_tune(const std::string& out) {
  return {"tune",         "--family", "ANY",    "--tasks",      "10,25",   "--robots", "2,5",  "--budget",
          "24",           "--train",  "6",      "--validation", "8",       "--test",   "30",   "--candidates",
          "2",            "--bootstrap", "200", "--seed",       "5",       "--threads", "1",   "--out",
          out};
}

TEST(EvalCli, PrintsTheCostLastInTargetRunnerForm) {
  const auto r = run_dta({"eval", "--family", "ANY", "--tasks", "10", "--robots", "3", "--index", "2", "--seed", "7",
                          "--set", "m=200", "--set", "s=80"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  // pct_complete is maximised: the cost is its negative
  std::stringstream in(r.out);
  std::string line;
  double pct = -1.0;
  while (std::getline(in, line)) {
    if (line.rfind("pct_complete ", 0) == 0) pct = std::stod(line.substr(13));
  }
  ASSERT_GE(pct, 0.0);
  EXPECT_DOUBLE_EQ(-pct, std::stod(last_line(r.out)));
  EXPECT_NE(std::string::npos, r.out.find("m=200,s=80"));
  // the same call, the same output
  const auto again = run_dta({"eval", "--family", "ANY", "--tasks", "10", "--robots", "3", "--index", "2", "--seed",
                              "7", "--set", "m=200", "--set", "s=80"});
  EXPECT_EQ(r.out, again.out);
  // a minimised metric is its own cost
  const auto comm = run_dta({"eval", "--tasks", "5", "--robots", "2", "--objective", "communications"});
  ASSERT_EQ(0, comm.exit_code) << comm.err;
  EXPECT_GT(std::stod(last_line(comm.out)), 0.0);
}

// a scenario with robots and no task: % complete (the default objective) and fairness are
// undefined, so there is no cost to report: the documented 1e12 with a note naming the reason,
// never the -100 of "everything done"; a metric still defined there (communications) is scored
TEST(EvalCli, AScenarioWithoutTasksHasAnUndefinedObjective) {
  const std::string file = temp_dir() + "/no_tasks.txt";
  write_file(file, "1.0: UAV<0> enters at pt<100.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> and rank<0>.\n");
  for (const char* objective : {"pct_complete", "fairness", "pct_complete:1,communications:0.01"}) {
    SCOPED_TRACE(objective);
    const auto r = run_dta({"eval", "--scenario", file, "--objective", objective});
    ASSERT_EQ(0, r.exit_code) << r.err;
    EXPECT_EQ(1e12, std::stod(last_line(r.out)));
    EXPECT_NE(std::string::npos, r.err.find("the objective is undefined for this run (the scenario has no tasks)")) << r.err;
    // undefined metrics get no line, as distance_per_task and reactivity do not
    EXPECT_EQ(std::string::npos, r.out.find("pct_complete ")) << r.out;
    EXPECT_EQ(std::string::npos, r.out.find("fairness ")) << r.out;
    EXPECT_NE(std::string::npos, r.out.find("\ncommunications 0\n")) << r.out;
  }
  const auto comm = run_dta({"eval", "--scenario", file, "--objective", "communications"});
  ASSERT_EQ(0, comm.exit_code) << comm.err;
  EXPECT_EQ(0.0, std::stod(last_line(comm.out)));
  EXPECT_TRUE(comm.err.empty()) << comm.err;
}

TEST(EvalCli, BadInputIsAClearError) {
  const auto r = run_dta({"eval", "--set", "w_x=0.3"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find("unknown parameter 'w_x'"));
  const auto w = run_dta({"eval", "--set", "w_d=0.9"});  // weights no longer sum to 1
  EXPECT_EQ(1, w.exit_code);
  const auto n = run_dta({"eval", "--set", "w_d=0.9", "--normalize-weights"});
  EXPECT_EQ(0, n.exit_code) << n.err;
}

TEST(TuneCli, TinyRunWritesTheReport) {
  const std::string out = temp_dir() + "/tiny";
  const auto r = run_dta(tiny_tune(out));
  ASSERT_EQ(0, r.exit_code) << r.err;
  const std::string json = read_file(out + "/result.json");
  EXPECT_NE(std::string::npos, json.find("\"wilcoxon_p\""));
  EXPECT_NE(std::string::npos, read_file(out + "/report.md").find("Test pool, paired per scenario (30 pairs"));
  // header + references + search + random + validation rows
  EXPECT_GT(count_lines(out + "/evaluations.csv"), 1 + 5 + 24);
  // rerun: everything answered from the log, same bytes
  const auto again = run_dta(tiny_tune(out));
  ASSERT_EQ(0, again.exit_code) << again.err;
  EXPECT_EQ(json, read_file(out + "/result.json"));
  // a different command in the same folder is refused
  std::vector<std::string> other = tiny_tune(out);
  other[8] = "25";  // --budget
  const auto refused = run_dta(other);
  EXPECT_EQ(1, refused.exit_code);
  EXPECT_NE(std::string::npos, refused.err.find("different command"));
  const auto bad = run_dta({"tune", "--algorithm", "newuoa", "--out", temp_dir() + "/bad"});
  EXPECT_EQ(1, bad.exit_code);
  EXPECT_NE(std::string::npos, bad.err.find("unknown algorithm 'newuoa'"));
}

TEST(TuneCli, KilledAtRandomEvaluationsAndResumedEndsWithTheSameBytes) {
  const std::string full = temp_dir() + "/full";
  ASSERT_EQ(0, run_dta(tiny_tune(full)).exit_code);
  const int total_rows = count_lines(full + "/evaluations.csv");

  // each kill lands after a random number of the log's lines, by the preloaded shim
  // (tests/harness/kill_at.cc), not after a time that a loaded machine would stretch; every
  // other one tears the next line at a random byte
  const std::string dir = temp_dir() + "/killed";
  Rng rng(2026);
  for (int n = 0; n < 4; ++n) {
    // the writes still to come, one per missing line (a torn tail is none); the header is one
    const int left = total_rows - count_lines(dir + "/evaluations.csv");
    ASSERT_GT(left, 0);
    const auto k = rng.uniform_int(static_cast<std::uint64_t>(left));
    std::vector<std::string> env = {std::string("LD_PRELOAD=") + DTA_KILL_AT, "KILL_AT_WRITE=evaluations.csv",
                                    "KILL_AT_WRITE_AFTER=" + std::to_string(k)};
    if (n % 2 == 1) env.push_back("KILL_AT_TORN=" + std::to_string(rng.uniform_int(1000)));
    const auto killed = run_dta_with_env(env, tiny_tune(dir));
    ASSERT_EQ(128 + SIGKILL, killed.exit_code);
  }
  const auto r = run_dta(tiny_tune(dir));
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_EQ(read_file(full + "/result.json"), read_file(dir + "/result.json"));
  EXPECT_EQ(read_file(full + "/report.md"), read_file(dir + "/report.md"));
  EXPECT_EQ(log_without_times(full + "/evaluations.csv"), log_without_times(dir + "/evaluations.csv"));
}

}  // namespace
}  // namespace dta
