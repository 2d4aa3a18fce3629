// End-to-end: the progress line of the long commands (model/progress.h) on a terminal, and its
// absence when standard error is piped or with --quiet or --no-progress. The terminal is a
// pseudo-terminal from util-linux's `script`; the command's standard output goes to a file, so
// only its standard error reaches the terminal. No check looks at a rate or a time: a meter
// that is shown always ends with its final line.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool have_script() { return std::system("command -v script >/dev/null 2>&1") == 0; }

// what `dta args...` shows on a terminal that is its standard error (and standard input)
struct TerminalRun {
  int exit_code = -1;
  std::string terminal;  // what the terminal received (the pty turns "\n" into "\r\n")
  std::string out;       // standard output, redirected to a file
};

TerminalRun run_on_terminal(const std::vector<std::string>& args) {
  const std::string dir = temp_dir();
  std::string line = quote(DTA_BINARY);
  for (const std::string& a : args) line += " " + quote(a);
  line += " >" + quote(dir + "/out");
  // script -q: no start and end notes; -e: its exit code is the command's; -c: the command
  const std::string cmd = "script -qec " + quote(line) + " /dev/null </dev/null >" + quote(dir + "/terminal") + " 2>&1";
  TerminalRun r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.terminal = read_file(dir + "/terminal");
  r.out = read_file(dir + "/out");
  return r;
}

const std::vector<std::string> kGap = {"gap",  "--family",    "ANY", "--tasks",   "1,2", "--robots", "1",
                                       "--count", "2",        "--allocator", "uf,rs", "--no-lp", "--threads", "2"};

std::vector<std::string> with(std::vector<std::string> args, const std::string& flag) {
  args.push_back(flag);
  return args;
}

TEST(ProgressCli, GapShowsItsLineOnATerminalOnly) {
  if (!have_script()) GTEST_SKIP() << "no `script` (util-linux) to make a terminal";
  const TerminalRun t = run_on_terminal(kGap);
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  // 2 task counts x 1 robot count x 2 scenarios, the final line whole
  EXPECT_TRUE(has(t.terminal, "gap: 4/4 scenarios (100.0%), ")) << t.terminal;
  EXPECT_TRUE(has(t.terminal, " scenarios/s, 0 s left")) << t.terminal;
  EXPECT_TRUE(has(t.out, "| uf |") || has(t.out, "uf")) << t.out;
  EXPECT_FALSE(has(t.out, "left")) << "the line is on standard error: " << t.out;

  // piped (standard error a file): no line
  const CommandResult piped = run_dta(kGap);
  ASSERT_EQ(0, piped.exit_code) << piped;
  EXPECT_FALSE(has(piped.err, "left")) << piped;
  EXPECT_EQ(piped.out, t.out) << "the line changes nothing else";

  for (const std::string flag : {"--quiet", "--no-progress"}) {
    const TerminalRun q = run_on_terminal(with(kGap, flag));
    ASSERT_EQ(0, q.exit_code) << flag << ": " << q.terminal;
    EXPECT_FALSE(has(q.terminal, "left")) << flag << ": " << q.terminal;
    EXPECT_EQ(q.out, t.out) << flag;
  }
}

TEST(ProgressCli, RunOverManyFilesShowsItsLine) {
  if (!have_script()) GTEST_SKIP() << "no `script` (util-linux) to make a terminal";
  const std::string dir = temp_dir();
  const CommandResult gen =
      run_dta({"generate", "--family", "ANY", "--tasks", "2", "--robots", "1", "--count", "3", "--out", dir});
  ASSERT_EQ(0, gen.exit_code) << gen;
  std::vector<std::string> args = {"run", "--allocator", "uf,rs"};
  // the generated files, as the manifest names them
  const std::string manifest = read_file(dir + "/manifest.csv");
  std::vector<std::string> files;
  for (std::size_t at = manifest.find('\n'); at != std::string::npos && at + 1 < manifest.size();
       at = manifest.find('\n', at + 1)) {
    const std::string row = manifest.substr(at + 1, manifest.find('\n', at + 1) - at - 1);
    files.push_back(dir + "/" + row.substr(0, row.find(',')));
  }
  ASSERT_EQ(3u, files.size()) << manifest;
  args.insert(args.end(), files.begin(), files.end());

  const TerminalRun t = run_on_terminal(args);
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_TRUE(has(t.terminal, "run: 6/6 runs (100.0%), ")) << t.terminal;
  EXPECT_TRUE(has(t.terminal, " s left")) << t.terminal;
  const CommandResult piped = run_dta(args);
  ASSERT_EQ(0, piped.exit_code) << piped;
  EXPECT_EQ("", piped.err);
  EXPECT_EQ(piped.out, t.out);
  for (const std::string flag : {"--quiet", "--no-progress"}) {
    const TerminalRun q = run_on_terminal(with(args, flag));
    ASSERT_EQ(0, q.exit_code) << flag << ": " << q.terminal;
    EXPECT_FALSE(has(q.terminal, "left")) << flag << ": " << q.terminal;
    EXPECT_EQ(q.out, t.out) << flag;
  }
  // one file's runs are quick: no line
  const TerminalRun one = run_on_terminal({"run", "--allocator", "uf,rs", files.front()});
  ASSERT_EQ(0, one.exit_code) << one.terminal;
  EXPECT_FALSE(has(one.terminal, "left")) << one.terminal;
}

TEST(ProgressCli, HardnessAndTuneShowTheirLines) {
  if (!have_script()) GTEST_SKIP() << "no `script` (util-linux) to make a terminal";
  // reduce: 1 class x 2 n x 1 m x 2 instances; the table rows still reach standard output
  const std::vector<std::string> reduce = {"hardness", "reduce", "--class", "unc", "--n", "6,8", "--m", "1", "--count", "2"};
  TerminalRun t = run_on_terminal(reduce);
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_TRUE(has(t.terminal, "hardness reduce: 4/4 instances (100.0%), ")) << t.terminal;
  EXPECT_TRUE(has(t.out, "| unc | 8 | 1 | 2 | 2 |")) << t.out;
  t = run_on_terminal(with(reduce, "--quiet"));
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_FALSE(has(t.terminal, "left")) << t.terminal;

  const std::vector<std::string> growth = {"hardness", "growth", "--class", "unc", "--n", "10", "--m", "2", "--count", "2"};
  t = run_on_terminal(growth);
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_TRUE(has(t.terminal, "hardness growth: 2/2 solves (100.0%), ")) << t.terminal;
  t = run_on_terminal(with(growth, "--no-progress"));
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_FALSE(has(t.terminal, "left")) << t.terminal;

  // online: the sets with robots at random and at the centre, on one line
  const std::vector<std::string> online = {"hardness", "online", "--tasks", "2", "--robots", "1", "--count", "2", "--no-lp"};
  t = run_on_terminal(online);
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_TRUE(has(t.terminal, "hardness online: 4/4 scenarios (100.0%), ")) << t.terminal;
  EXPECT_EQ(1u, [&] {
    std::size_t n = 0;
    for (std::size_t at = t.terminal.find("(100.0%)"); at != std::string::npos; at = t.terminal.find("(100.0%)", at + 1)) ++n;
    return n;
  }()) << t.terminal;

  // tune: every scenario run it planned is made (the total drops what a search leaves unspent)
  const std::string out = temp_dir();
  const std::vector<std::string> tune = {"tune",  "--family", "ANY", "--tasks", "2", "--robots", "1", "--budget", "4",
                                         "--train", "2", "--validation", "2", "--test", "4", "--candidates", "2",
                                         "--bootstrap", "100", "--threads", "1", "--out", out};
  t = run_on_terminal(tune);
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  const std::size_t at = t.terminal.find("(100.0%)");
  ASSERT_NE(at, std::string::npos) << t.terminal;
  const std::size_t start = t.terminal.rfind("tune: ", at);
  ASSERT_NE(start, std::string::npos) << t.terminal;
  const std::string counts = t.terminal.substr(start + 6, t.terminal.find(' ', start + 6) - start - 6);
  const std::size_t slash = counts.find('/');
  ASSERT_NE(slash, std::string::npos) << counts;
  EXPECT_EQ(counts.substr(0, slash), counts.substr(slash + 1)) << t.terminal;
  EXPECT_TRUE(has(t.out, "# ")) << "the report on standard output: " << t.out;
  // --quiet: the final line only, and on a rerun over the same folder (answered from its log) too
  t = run_on_terminal(with(tune, "--quiet"));
  ASSERT_EQ(0, t.exit_code) << t.terminal;
  EXPECT_FALSE(has(t.terminal, "left")) << t.terminal;
  EXPECT_FALSE(has(t.terminal, "note")) << t.terminal;
  EXPECT_EQ(0, t.out.rfind("tune: ", 0)) << t.out;
  EXPECT_EQ(1, std::count(t.out.begin(), t.out.end(), '\n')) << t.out;
}

}  // namespace
}  // namespace dta::testing
