// Bad input everywhere: every subcommand of the real `dta` binary with unknown flags, missing
// files, folders where files are expected, unreadable files, out-of-range numbers, empty inputs
// and a full disk. Each case must end with exit code 2 (a command line that cannot be run) or 1
// (bad input) and one error line "dta: error: ..." on stderr, never a crash, a stack trace, a
// help dump or a file left at the output path.
//
// The unreadable file is /proc/self/mem: the tests run as root, so chmod 000 stops nothing, but
// reading /proc/self/mem from offset 0 fails with EIO for every user (the first page of the
// address space is never mapped), and it neither blocks (as a FIFO would) nor is missing.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

// one case: a name, the arguments ({D} stands for the case's folder), and the path (under {D})
// where the command would have written a file or folder, which must not exist afterwards
struct Case {
  std::string name;
  std::vector<std::string> args;
  std::string must_not_exist;
};

constexpr const char* kUnreadable = "/proc/self/mem";
constexpr const char* kPrefix = "dta: error: ";

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// the shared inputs: a valid scenario, an empty file, a folder, valid solver instances
std::string make_inputs() {
  const std::string d = temp_dir();
  write_file(d + "/good.txt", testing::read_file(std::string(DTA_DATA_DIR) + "/verification/basic.txt"));
  write_file(d + "/empty.txt", "");
  std::filesystem::create_directories(d + "/folder");
  write_file(d + "/kp.txt", "3 1\n10 4\n7 3\n5 2\n6\n");
  write_file(d + "/mkp.txt", "3 2\n10 4\n7 3\n5 2\n6 4\n");
  write_file(d + "/lap.txt", "2 2\n1 2\n3 4\n");
  const auto bench = run_dta({"bench", "comparison", "--count", "1", "--quiet", "--no-progress", "--out",
                              d + "/bench"});
  if (bench.exit_code != 0) ADD_FAILURE() << "bench for the plot cases failed: " << bench.err;
  return d;
}

const std::string& inputs() {
  static const std::string d = make_inputs();
  return d;
}

// every subcommand, every kind of bad input that applies to it
std::vector<Case> cases() {
  const std::string good = "{I}/good.txt", empty = "{I}/empty.txt", folder = "{I}/folder";
  const std::string out = "{D}/out", nested = "{I}/good.txt/out";  // nested: under a plain file
  std::vector<Case> c;
  auto add = [&](std::string name, std::vector<std::string> args, std::string must_not_exist = "") {
    c.push_back(Case{std::move(name), std::move(args), std::move(must_not_exist)});
  };
  // a missing file, a folder, an unreadable file and (unless `empty_ok`) an empty file
  auto file_cases = [&](const std::string& what, const std::vector<std::string>& before,
                        const std::vector<std::string>& after, const std::string& target, bool empty_ok = false) {
    for (const auto& [kind, path] : std::vector<std::pair<std::string, std::string>>{
             {"missing", "{I}/none.txt"}, {"folder", folder}, {"unreadable", kUnreadable}, {"empty", empty}}) {
      if (empty_ok && kind == "empty") continue;
      std::vector<std::string> a = before;
      a.push_back(path);
      a.insert(a.end(), after.begin(), after.end());
      add(what + " " + kind, a, target);
    }
  };

  // scenario check / show (an empty configuration file is all defaults, model/config_test.cc)
  add("scenario unknown flag", {"scenario", "check", good, "--bogus"});
  file_cases("scenario check", {"scenario", "check"}, {}, "");
  file_cases("scenario show", {"scenario", "show"}, {}, "");
  file_cases("scenario check --config", {"scenario", "check", good, "--config"}, {}, "", true);
  add("scenario check area out of range", {"scenario", "check", good, "--area", "0x-5"});

  // run / verify / utility
  add("run unknown flag", {"run", good, "--bogus"});
  file_cases("run", {"run"}, {"--out", out + ".csv"}, out + ".csv");
  file_cases("run --config", {"run", good, "--out", out + ".csv", "--config"}, {}, out + ".csv", true);
  add("run max-cycles out of range", {"run", good, "--max-cycles", "-5", "--out", out + ".csv"}, out + ".csv");
  add("run max-cycles overflow", {"run", good, "--max-cycles", "99999999999999"});
  add("run message-loss out of range", {"run", good, "--message-loss", "1.5", "--out", out + ".csv"}, out + ".csv");
  add("run auction-period zero", {"run", good, "--auction-period", "0"});
  add("run unknown allocator", {"run", good, "--allocator", "nope", "--out", out + ".csv"}, out + ".csv");
  add("run out to full disk", {"run", good, "--out", "/dev/full"});
  add("run trace to full disk", {"run", good, "--trace", "/dev/full"});
  add("run out under a file", {"run", good, "--out", nested + ".csv"});
  add("verify unknown flag", {"verify", "--bogus"});
  add("verify missing folder", {"verify", "--dir", "{I}/none"});
  add("verify folder is a file", {"verify", "--dir", good});
  add("verify empty folder", {"verify", "--dir", folder});
  add("verify max-cycles zero", {"verify", "--max-cycles", "0"});
  add("utility unknown flag", {"utility", "--scenario", good, "--robot", "0", "--time", "1", "--bogus"});
  file_cases("utility", {"utility", "--robot", "0", "--time", "1", "--scenario"}, {}, "");
  add("utility robot out of range", {"utility", "--scenario", good, "--robot", "-1", "--time", "1"});
  add("utility time out of range", {"utility", "--scenario", good, "--robot", "0", "--time", "-3"});

  // generate / bench / merge
  add("generate unknown flag", {"generate", "--family", "ANY", "--bogus"});
  add("generate count zero", {"generate", "--family", "ANY", "--count", "0", "--out", out}, out);
  add("generate negative tasks", {"generate", "--family", "ANY", "--tasks", "-1", "--out", out}, out);
  add("generate empty task list", {"generate", "--family", "ANY", "--tasks", "", "--out", out}, out);
  add("generate unknown family", {"generate", "--family", "NOPE", "--out", out}, out);
  add("generate out under a file", {"generate", "--family", "ANY", "--tasks", "1", "--robots", "1", "--count", "1",
                                    "--out", nested});
  add("generate out to full disk", {"generate", "--family", "ANY", "--tasks", "1", "--robots", "1", "--count", "1",
                                    "--out", "/dev/full"});
  add("bench unknown flag", {"bench", "comparison", "--bogus"});
  add("bench unknown suite", {"bench", "nope", "--out", out}, out);
  add("bench scenarios-per-set zero", {"bench", "comparison", "--count", "0", "--out", out}, out);
  add("bench threads negative", {"bench", "comparison", "--threads", "-1", "--out", out}, out);
  add("bench shard out of range", {"bench", "comparison", "--shard", "5/4", "--out", out}, out);
  add("bench scenarios missing", {"bench", "comparison", "--scenarios", "{I}/none", "--out", out}, out);
  add("bench scenarios a file", {"bench", "comparison", "--scenarios", good, "--out", out}, out);
  add("bench scenarios without manifest", {"bench", "comparison", "--scenarios", folder, "--out", out}, out);
  file_cases("bench --config", {"bench", "comparison", "--count", "1", "--out", out, "--config"}, {}, out, true);
  add("bench out under a file", {"bench", "comparison", "--count", "1", "--quiet", "--no-progress",
                                 "--out", nested});
  add("bench out on a device", {"bench", "comparison", "--count", "1", "--quiet", "--no-progress",
                                "--out", "/dev/full"});
  add("merge unknown flag", {"merge", folder, "--out", out, "--bogus"});
  add("merge missing folder", {"merge", "{I}/none", "--out", out}, out);
  add("merge a file", {"merge", good, "--out", out}, out);
  add("merge empty folder", {"merge", folder, "--out", out}, out);

  // oracle / gap / hardness
  add("oracle unknown flag", {"oracle", good, "--bogus"});
  file_cases("oracle", {"oracle"}, {}, "");
  add("oracle unknown oracle", {"oracle", good, "--oracle", "nope"});
  add("oracle endurance negative", {"oracle", good, "--endurance", "-1"});
  add("oracle resolution zero", {"oracle", good, "--resolution", "0"});
  add("oracle route tasks out of range", {"oracle", good, "--oracle", "route", "--route-max-tasks", "99"});
  add("gap unknown flag", {"gap", good, "--bogus"});
  file_cases("gap", {"gap", "--no-lp", "--out", out}, {}, out);
  add("gap count negative", {"gap", "--family", "ANY", "--count", "-1", "--no-lp", "--out", out}, out);
  add("gap threads negative", {"gap", good, "--threads", "-2", "--no-lp", "--out", out}, out);
  add("gap out under a file", {"gap", good, "--no-lp", "--out", nested});
  add("gap out on a device", {"gap", good, "--no-lp", "--out", "/dev/full"});
  add("hardness unknown flag", {"hardness", "growth", "--bogus"});
  file_cases("hardness reduce --file", {"hardness", "reduce", "--out", out, "--file"}, {}, out);
  add("hardness reduce n negative", {"hardness", "reduce", "--n", "-1", "--m", "1", "--count", "1", "--out", out}, out);
  add("hardness reduce write-scenario to full disk",
      {"hardness", "reduce", "--file", "{I}/mkp.txt", "--profit", "count", "--write-scenario", "/dev/full"});
  add("hardness reduce out under a file", {"hardness", "reduce", "--n", "6", "--m", "1", "--count", "1", "--out", nested});
  add("hardness growth count negative", {"hardness", "growth", "--count", "-1", "--out", out}, out);
  add("hardness growth unknown class", {"hardness", "growth", "--class", "nope", "--out", out}, out);
  add("hardness growth out under a file", {"hardness", "growth", "--n", "10", "--m", "2", "--count", "1", "--out", nested});
  add("hardness online count zero", {"hardness", "online", "--count", "0", "--no-lp", "--out", out}, out);
  add("hardness online out on a device", {"hardness", "online", "--tasks", "2", "--robots", "1", "--count", "1",
                                          "--no-lp", "--out", "/dev/full"});

  // tune / eval
  add("tune unknown flag", {"tune", "--bogus"});
  add("tune budget zero", {"tune", "--budget", "0", "--out", out}, out);
  add("tune global share out of range", {"tune", "--global-share", "2", "--out", out}, out);
  add("tune unknown algorithm", {"tune", "--algorithm", "nope", "--out", out}, out);
  add("tune bad bound", {"tune", "--bound", "m=5:1", "--out", out}, out);
  file_cases("tune --config", {"tune", "--budget", "2", "--out", out, "--config"}, {}, out, true);
  add("tune out under a file", {"tune", "--budget", "2", "--train", "1", "--validation", "1", "--test", "1000", "--out",
                                nested});
  add("eval unknown flag", {"eval", "--bogus"});
  file_cases("eval --scenario", {"eval", "--scenario"}, {}, "");
  add("eval tasks negative", {"eval", "--tasks", "-1"});
  add("eval unknown parameter", {"eval", "--set", "nope=1"});
  add("eval unknown objective", {"eval", "--objective", "nope"});

  // solve / instance generate
  for (const std::string p : {"kp", "mkp", "lap"}) {
    add("solve " + p + " unknown flag", {"solve", p, "{I}/" + p + ".txt", "--bogus"});
    file_cases("solve " + p, {"solve", p}, {}, "");
  }
  add("solve kp time limit negative", {"solve", "kp", "{I}/kp.txt", "--time-limit", "-1"});
  add("solve mkp node limit negative", {"solve", "mkp", "{I}/mkp.txt", "--node-limit", "-1"});
  add("solve kp unknown format", {"solve", "kp", "{I}/kp.txt", "--format", "xml"});
  add("instance generate unknown flag", {"instance", "generate", "--bogus"});
  add("instance generate n zero", {"instance", "generate", "--problem", "kp", "--n", "0", "--out", out + ".kp"},
      out + ".kp");
  add("instance generate range out of range",
      {"instance", "generate", "--problem", "kp", "--range", "-4", "--out", out + ".kp"}, out + ".kp");
  add("instance generate probability out of range",
      {"instance", "generate", "--problem", "mkp", "--allow-probability", "3", "--out", out + ".mkp"}, out + ".mkp");
  add("instance generate out to full disk", {"instance", "generate", "--problem", "kp", "--out", "/dev/full"});
  add("instance generate out under a file", {"instance", "generate", "--problem", "lap", "--out", nested});

  // plot (a real, small bench folder made once for the options that need one)
  const std::string results = "{I}/bench";
  add("plot unknown flag", {"plot", results, "--bogus"});
  add("plot missing folder", {"plot", "{I}/none", "--out", out}, out);
  add("plot a file", {"plot", good, "--out", out}, out);
  add("plot empty folder", {"plot", folder, "--out", out}, out);
  add("plot unknown format", {"plot", results, "--format", "bmp", "--out", out}, out);
  add("plot width negative", {"plot", results, "--width", "-5", "--out", out}, out);
  add("plot unknown method", {"plot", results, "--method", "nope", "--out", out}, out);
  file_cases("plot --config", {"plot", results, "--out", out, "--config"}, {}, out, true);
  add("plot out under a file", {"plot", results, "--out", nested});

  // negative seeds: CLI11 alone reads -1 into an unsigned seed as 2^64 - 1
  add("run seed negative", {"run", good, "--run-seed", "-1", "--out", out + ".csv"}, out + ".csv");
  add("utility seed negative", {"utility", "--scenario", good, "--robot", "0", "--time", "1", "--run-seed", "-1"});
  add("generate seed negative", {"generate", "--family", "ANY", "--seed", "-1", "--out", out}, out);
  add("bench seed negative", {"bench", "comparison", "--seed", "-1", "--out", out}, out);
  add("gap seed negative", {"gap", "--family", "ANY", "--seed", "-1", "--no-lp", "--out", out}, out);
  add("gap run-seed negative", {"gap", "--family", "ANY", "--run-seed", "-1", "--no-lp", "--out", out}, out);
  add("hardness online run-seed negative", {"hardness", "online", "--run-seed", "-2", "--no-lp", "--out", out}, out);
  add("hardness reduce seed negative", {"hardness", "reduce", "--seed", "-3", "--out", out}, out);
  add("hardness growth seed negative", {"hardness", "growth", "--seed", "-1", "--out", out}, out);
  add("hardness online seed negative", {"hardness", "online", "--seed", " -1", "--no-lp", "--out", out}, out);
  add("tune seed negative", {"tune", "--seed", "-1", "--out", out}, out);
  add("eval seed negative", {"eval", "--seed", "-1"});
  add("eval run-seed negative", {"eval", "--run-seed", "-1"});
  add("instance generate seed negative", {"instance", "generate", "--problem", "kp", "--seed", "-1", "--out", out + ".kp"},
      out + ".kp");
  add("replay seed negative", {"replay", good, "--run-seed", "-1", "--out", out + ".html"}, out + ".html");

  // the global option and the root
  add("root unknown subcommand", {"nope"});
  add("root no subcommand", {});
  add("data-dir missing", {"--data-dir", "{I}/none", "verify"});
  add("data-dir a file", {"--data-dir", good, "verify"});
  add("data-dir without the data", {"--data-dir", folder, "verify"});
  return c;
}

// gtest prints a failing case by its name and arguments
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name << ":";
  for (const std::string& a : c.args) *os << " " << a;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ClearOneLineErrorNonZeroExitNoOutputFile) {
  const Case& c = GetParam();
  const std::string d = temp_dir();
  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(replace_all(replace_all(a, "{D}", d), "{I}", inputs()));
  const auto r = run_dta(args);
  EXPECT_TRUE(r.exit_code == 1 || r.exit_code == 2) << r.err;
  // one line, in one style
  const std::vector<std::string> err = lines(r.err);
  ASSERT_EQ(1u, err.size()) << r.err;
  EXPECT_EQ(0u, err[0].rfind(kPrefix, 0)) << r.err;
  EXPECT_GT(err[0].size(), std::string(kPrefix).size());
  for (const char* bad : {"terminate called", "internal error", "Usage:", "what():", "Aborted", "filesystem error"}) {
    EXPECT_EQ(std::string::npos, r.err.find(bad)) << r.err;
  }
  // nothing left where the output would have gone, not even a temporary file beside it
  if (!c.must_not_exist.empty()) {
    const std::string path = replace_all(c.must_not_exist, "{D}", d);
    EXPECT_FALSE(std::filesystem::exists(path)) << path;
    for (const auto& e : std::filesystem::directory_iterator(d)) ADD_FAILURE() << "left behind: " << e.path();
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string n;
  for (char ch : info.param.name) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(EveryCommand, BadInput, ::testing::ValuesIn(cases()), case_name);

// A command line that cannot run is one "dta: error:" line and exit code 2: an unknown
// subcommand or flag names the nearest known one, a missing subcommand lists them, and each
// points to the help of the command it reached. Bad input read by the program is exit code 1;
// --help and --version still print their text and exit 0.
TEST(UsageErrors, OneLineNamingTheNearestKnownWordAndTheHelp) {
  const std::string good = inputs() + "/good.txt";
  struct Usage {
    std::vector<std::string> args;
    std::string line;  // the whole of standard error
  };
  const std::vector<Usage> cases = {
      {{"generat"}, "dta: error: unknown subcommand 'generat' of `dta` (valid: scenario, solve, instance, generate, bench, "
                    "reproduce, merge, tune, eval, run, verify, utility, oracle, gap, hardness, plot, replay); did you mean "
                    "'generate'? (see `dta --help`)"},
      {{"hardness", "grwth"}, "dta: error: unknown subcommand 'grwth' of `dta hardness` (valid: reduce, growth, "
                              "online); did you mean 'growth'? (see `dta hardness --help`)"},
      {{"run", good, "--alocator", "uf"},
       "dta: error: unknown flag '--alocator' of `dta run`; did you mean '--allocator'? (see `dta run --help`)"},
      {{"run", good, "--frobnicate=3"}, "dta: error: unknown flag '--frobnicate' of `dta run` (see `dta run --help`)"},
      {{}, "dta: error: `dta` needs a subcommand: scenario, solve, instance, generate, bench, reproduce, merge, tune, eval, "
           "run, verify, utility, oracle, gap, hardness, plot, replay (see `dta --help`)"},
      {{"hardness"}, "dta: error: `dta hardness` needs a subcommand: reduce, growth, online (see `dta hardness --help`)"},
  };
  for (const Usage& c : cases) {
    const auto r = run_dta(c.args);
    EXPECT_EQ(2, r.exit_code) << r;
    EXPECT_EQ(c.line + "\n", r.err) << r;
    EXPECT_EQ("", r.out) << r;
  }
  // a file CLI11 checks for is a usage error, one the program reads a bad-input error
  auto r = run_dta({"oracle", inputs() + "/none.txt"});
  EXPECT_EQ(2, r.exit_code) << r;
  EXPECT_EQ(0u, r.err.rfind("dta: error: ", 0)) << r;
  EXPECT_NE(std::string::npos, r.err.find("none.txt")) << r;
  r = run_dta({"run", inputs() + "/none.txt"});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_EQ(0u, r.err.rfind("dta: error: ", 0)) << r;
  r = run_dta({"run", "--help"});
  EXPECT_EQ(0, r.exit_code) << r;
  EXPECT_NE(std::string::npos, r.out.find("Usage:")) << r;
  r = run_dta({"--version"});
  EXPECT_EQ(0, r.exit_code) << r;
  EXPECT_EQ(0u, r.out.rfind("dta ", 0)) << r;
}

// the negative seed's message names the flag and the value
TEST(BadInputSeed, NegativeSeedNamesTheFlagAndTheValue) {
  const auto r = run_dta({"bench", "comparison", "--seed", "-1", "--out", temp_dir() + "/out"});
  EXPECT_EQ(2, r.exit_code) << r.err;  // a value CLI11 rejects: a usage error
  EXPECT_EQ("dta: error: --seed: must be a non-negative integer, got '-1' (see `dta bench --help`)",
            lines(r.err).at(0))
      << r.err;
}

// an empty value is an error naming the flag, for optional numbers (which CLI11 would leave
// unset, silently meaning the default), counts, lists, names and paths alike
TEST(BadInputEmptyValue, EveryKindOfOptionRejectsAnEmptyValue) {
  const std::string good = inputs() + "/good.txt";
  const std::string out = temp_dir() + "/out";
  // (the empty check runs before the option's own range, number or emptiness check)
  const std::string empty = ": must not be empty";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"run", good, "--comm-range", ""}, "--comm-range" + empty},
      {{"run", good, "--max-cycles", " "}, "--max-cycles" + empty},
      {{"run", good, "--allocator", ""}, "--allocator" + empty},
      {{"bench", "comparison", "--seed", "", "--out", out}, "--seed" + empty},
      {{"bench", "comparison", "--out", ""}, "--out" + empty},
      {{"utility", "--scenario", good, "--robot", "0", "--time", ""}, "--time" + empty},
      // options with a validator of their own: CLI::Range of an int, of a double, NonNegativeNumber
      {{"instance", "generate", "--problem", "mkp", "--n", "", "--out", out}, "--n" + empty},
      {{"gap", "--family", "ANY", "--count", "", "--no-lp", "--out", out}, "--count" + empty},
      {{"bench", "comparison", "--threads", " ", "--out", out}, "--threads" + empty},
      {{"run", good, "--threads", "", "--out", out}, "--threads" + empty},
      {{"solve", "kp", inputs() + "/kp.txt", "--time-limit", ""}, "--time-limit" + empty},
      {{"oracle", good, "--node-limit", ""}, "--node-limit" + empty},
      {{"generate", "--family", "ANY", "--tasks", "", "--out", out}, "--tasks" + empty},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(message);
    const auto r = run_dta(args);
    EXPECT_EQ(2, r.exit_code) << r.err;  // a value CLI11 rejects: a usage error
    EXPECT_EQ(0u, lines(r.err).at(0).rfind(kPrefix + message + " (see `dta ", 0)) << r.err;
    EXPECT_EQ("", r.out);
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

// standard output on a full disk: every printing command says so and fails
TEST(BadInputStdout, FullDiskIsAnErrorForEveryPrintingCommand) {
  const std::string good = inputs() + "/good.txt";
  const std::vector<std::string> commands = {
      "scenario show " + good, "scenario check " + good, "run " + good,     "verify",
      "utility --scenario " + good + " --robot 0 --time 1",           "oracle " + good,
      "eval",                  "solve kp " + inputs() + "/kp.txt",    "solve lap " + inputs() + "/lap.txt",
      "instance generate --problem mkp"};
  for (const std::string& cmd : commands) {
    SCOPED_TRACE(cmd);
    const std::string err_path = temp_dir() + "/err";
    const int status = std::system((std::string(DTA_BINARY) + " " + cmd + " > /dev/full 2> " + err_path).c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_NE(0, WEXITSTATUS(status));
    const std::vector<std::string> err = lines(testing::read_file(err_path));
    ASSERT_EQ(1u, err.size());
    EXPECT_EQ("dta: error: writing standard output failed", err[0]);
  }
}

// the devices stay devices: no command renamed a file over /dev/full; --out /dev/stdout
// reaches a redirected file or a pipe and leaves the link /dev/stdout in place
TEST(BadInputDevices, DevicesAndLinksStayWhatTheyAre) {
  const std::string good = inputs() + "/good.txt", file = temp_dir() + "/redirected.csv";
  const std::string run = std::string(DTA_BINARY) + " run " + good + " --out /dev/stdout";
  ASSERT_EQ(0, std::system((run + " > " + file).c_str()));
  EXPECT_EQ(0u, testing::read_file(file).rfind("scenario,allocator,", 0));
  ASSERT_EQ(0, std::system((run + " | grep -q '^scenario,allocator,'").c_str()));
  EXPECT_TRUE(std::filesystem::is_symlink("/dev/stdout"));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}


// endless and binary inputs end at once with an error naming the byte; `-` reads standard input
TEST(BadInputStreams, EndlessOrBinaryInputIsRejectedAndDashReadsStandardInput) {
  const std::string nul = "/dev/zero:1:1: byte 0x00 (NUL): not a text file";
  for (const std::string cmd : {"scenario show", "solve kp", "solve mkp", "solve lap"}) {
    SCOPED_TRACE(cmd);
    std::vector<std::string> args;
    std::istringstream words(cmd);
    for (std::string w; words >> w;) args.push_back(w);
    args.push_back("/dev/zero");
    const testing::CommandResult r = run_dta(args);
    EXPECT_EQ(1, r.exit_code) << r.err;
    EXPECT_EQ("dta: error: " + nul + "\n", r.err);
  }
  // check prints one line per file, the error in place of the summary
  const testing::CommandResult checked = run_dta({"scenario", "check", "/dev/zero"});
  EXPECT_EQ(1, checked.exit_code);
  EXPECT_EQ(nul + "\n", checked.out);
  const std::string scenario = "1.0: UAV<0> enters at pt<10, 10> heading<0> with speed<1> and capability<EO> and rank<0>.\n";
  const testing::CommandResult shown = run_dta({"scenario", "show", "-"}, scenario);
  ASSERT_EQ(0, shown.exit_code) << shown.err;
  EXPECT_NE(std::string::npos, shown.out.find("UAV<0> enters at pt<10")) << shown.out;
  // errors in standard input are placed as in a file
  const testing::CommandResult bad = run_dta({"scenario", "check", "-"}, "1.0: UAV<0> flies.\n");
  EXPECT_EQ(1, bad.exit_code);
  EXPECT_EQ(0u, bad.out.find("<stdin>:1:")) << bad.out;
  const testing::CommandResult kp = run_dta({"solve", "kp", "-"}, "2 1\n3 2\n4 3\n4\n");
  ASSERT_EQ(0, kp.exit_code) << kp.err;
  EXPECT_NE(std::string::npos, kp.out.find("value: 4\n")) << kp.out;
}


// the generator stops where the readers stop, and its errors name the flags
TEST(BadInputGenerate, SizesBeyondTheReadersNameTheFlag) {
  struct SizeCase {
    std::vector<std::string> args;
    std::string flag;
  };
  const std::vector<SizeCase> cases = {
      {{"--problem", "lap", "--n", "1000000000", "--m", "1000000000"}, "--n"},
      {{"--problem", "lap", "--n", "20000", "--m", "20000"}, "--n, --m"},
      {{"--problem", "mkp", "--n", "100", "--m", "2000000"}, "--m"},
      {{"--problem", "mkp", "--n", "100000", "--m", "100000", "--allow-probability", "0.5"}, "--n, --m"},
      {{"--problem", "kp", "--n", "100000000", "--range", "1000000000000"}, "--n, --range"},
      {{"--problem", "kp", "--range", "5"}, "--range"},
  };
  for (const SizeCase& c : cases) {
    std::vector<std::string> args = {"instance", "generate"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const testing::CommandResult r = run_dta(args);
    SCOPED_TRACE(::testing::Message() << c.flag << ": " << r.err);
    EXPECT_NE(0, r.exit_code);
    // the first line names the flag: "dta: error: --n, --m: ..." or CLI11's "--n: Value ..."
    const std::string first = r.err.substr(0, r.err.find('\n'));
    EXPECT_TRUE(first.rfind("dta: error: " + c.flag + ":", 0) == 0 || first.rfind(c.flag + ":", 0) == 0);
    EXPECT_EQ(std::string::npos, r.err.find("GeneratorOptions"));
    EXPECT_EQ(std::string::npos, r.err.find("bad_alloc"));
    EXPECT_TRUE(r.out.empty());
  }
}

}  // namespace
}  // namespace dta
