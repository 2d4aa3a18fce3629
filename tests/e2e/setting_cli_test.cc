// One setting on every command, end to end with the real binary: `dta tune` writes the setting
// it picked as best.cfg; run, bench, replay, gap, oracle and eval take it with --config, and a
// value changed in the file gives the same output as the same value given by --set (or the
// command's own flag) over the original file, and a different output than the original file.
// Also the outputs that would overwrite an input or each other, refused before anything is
// written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/format.h"
#include "model/generator.h"
#include "model/scenario.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::CommandResult;
using testing::read_file;
using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

namespace fs = std::filesystem;

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// a generated ANY scenario: 20 tasks, 3 robots
std::string scenario_file(const std::string& dir, std::uint64_t seed) {
  ScenarioKey key;
  key.family.mode = CapabilityMode::Any;
  key.tasks = 20;
  key.robots = 3;
  const std::string path = dir + "/any_" + std::to_string(seed) + ".txt";
  write_file(path, write_scenario(generate_scenario(key, seed, data())));
  return path;
}

// `text` with the line of `key` replaced by "key = value"
std::string with_key(const std::string& text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n" + key + " = ");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = text.find('\n', at + 1);
  return text.substr(0, at + 1) + key + " = " + value + text.substr(end);
}

// the page's embedded data, without the generation time or anything else that is not the runs
std::string page_runs(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t a = html.find(open);
  if (a == std::string::npos) return {};
  const std::size_t from = a + open.size();
  return html.substr(from, html.find("</script>", from) - from);
}

// A tiny tuning, then its best.cfg through every command. A changed D_max (the farthest task a
// robot answers, which changes every UF run) or endurance (which changes every plan) is given
// once in the file and once as a flag; the two must agree, and differ from the file as tuned.
TEST(SettingCli, TunedConfigTravelsThroughEveryCommand) {
  const std::string dir = temp_dir();
  CommandResult r = run_dta({"tune", "--family", "ANY", "--tasks", "5", "--robots", "2", "--budget", "4", "--train", "4",
                             "--validation", "4", "--test", "4", "--candidates", "1", "--bootstrap", "100",
                             "--no-random-reference", "--threads", "1", "--out", dir + "/tune"});
  ASSERT_EQ(0, r.exit_code);
  const std::string best = dir + "/tune/best.cfg";
  ASSERT_TRUE(fs::exists(best)) << r;
  EXPECT_TRUE(has(r.out, "best.cfg")) << r;
  const std::string tuned = read_file(best);
  // the file holds the setting result.json names as picked, exactly
  const nlohmann::json picked = nlohmann::json::parse(read_file(dir + "/tune/result.json"))["repeats"][0]["picked"];
  EXPECT_TRUE(has(tuned, "MobileRobot.ProximityWeight = " + shortest_number(picked["w_d"].get<double>()) + "\n"))
      << tuned;
  EXPECT_TRUE(has(tuned, "MobileRobot.SigmoidProximitySValue = " + shortest_number(picked["s"].get<double>()) + "\n"))
      << tuned;
  EXPECT_TRUE(has(tuned, "ContractNet.AuctionPeriod = " + std::to_string(picked["cnp_period"].get<int>()) + "\n"))
      << tuned;

  const std::string narrow = dir + "/narrow.cfg";
  write_file(narrow, with_key(tuned, "MobileRobot.MaxTaskRange", "60"));
  const std::string short_range = dir + "/short.cfg";
  write_file(short_range, with_key(tuned, "MobileRobot.Endurance", "250"));
  const std::string s1 = scenario_file(dir, 3), s2 = scenario_file(dir, 4);

  // dta run: the results as CSV
  auto run_out = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"run", s1, s2, "--allocator", "uf,cnp"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult c = run_dta(args);
    EXPECT_EQ(0, c.exit_code) << c;
    return c.out;
  };
  const std::string run_tuned = run_out({"--config", best});
  EXPECT_EQ(run_out({"--config", narrow}), run_out({"--config", best, "--set", "d_max=60"}));
  EXPECT_NE(run_out({"--config", narrow}), run_tuned);
  // every value of the file as --set over the defaults gives the file's runs
  std::vector<std::string> sets = {"--set", "w_d=" + shortest_number(picked["w_d"].get<double>()),
                                   "--set", "w_p=" + shortest_number(picked["w_p"].get<double>()),
                                   "--set", "w_s=" + shortest_number(picked["w_s"].get<double>()),
                                   "--set", "w_r=" + shortest_number(picked["w_r"].get<double>()),
                                   "--set", "m=" + shortest_number(picked["m"].get<double>()),
                                   "--set", "s=" + shortest_number(picked["s"].get<double>()),
                                   "--set", "d_max=" + shortest_number(picked["d_max"].get<double>()),
                                   "--set", "cnp_period=" + std::to_string(picked["cnp_period"].get<int>())};
  EXPECT_EQ(run_out(sets), run_tuned);

  // dta bench on the two files: runs.csv
  const std::string set_dir = dir + "/set";
  ASSERT_EQ(0, run_dta({"generate", "--family", "ANY", "--tasks", "20", "--robots", "3", "--count", "2", "--seed", "5",
                        "--out", set_dir})
                   .exit_code);
  int bench_count = 0;
  auto bench_out = [&](std::vector<std::string> extra) {
    const std::string out = dir + "/bench" + std::to_string(bench_count++);
    std::vector<std::string> args = {"bench", "comparison", "--scenarios", set_dir, "--threads", "1", "--quiet",
                                     "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult c = run_dta(args);
    EXPECT_EQ(0, c.exit_code) << c;
    return read_file(out + "/runs.csv");
  };
  const std::string bench_narrow = bench_out({"--config", narrow});
  EXPECT_EQ(bench_narrow, bench_out({"--config", best, "--set", "d_max=60"}));
  EXPECT_NE(bench_narrow, bench_out({"--config", best}));

  // dta replay: the runs embedded in the page
  int page_count = 0;
  auto replay_out = [&](std::vector<std::string> extra) {
    const std::string out = dir + "/page" + std::to_string(page_count++) + ".html";
    std::vector<std::string> args = {"replay", s1, "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult c = run_dta(args);
    EXPECT_EQ(0, c.exit_code) << c;
    return page_runs(read_file(out));
  };
  const std::string page_narrow = replay_out({"--config", narrow});
  EXPECT_FALSE(page_narrow.empty());
  EXPECT_EQ(page_narrow, replay_out({"--config", best, "--set", "d_max=60"}));
  EXPECT_NE(page_narrow, replay_out({"--config", best}));

  // dta gap: the UF column and KS planned by firstfit
  int gap_count = 0;
  auto gap_out = [&](std::vector<std::string> extra) {
    const std::string out = dir + "/gap" + std::to_string(gap_count++);
    std::vector<std::string> args = {"gap", s1, s2, "--allocator", "uf,ks-firstfit", "--no-lp", "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult c = run_dta(args);
    EXPECT_EQ(0, c.exit_code) << c;
    return read_file(out + "/gap.csv");
  };
  const std::string gap_narrow = gap_out({"--config", narrow});
  EXPECT_EQ(gap_narrow, gap_out({"--config", best, "--set", "d_max=60"}));
  EXPECT_NE(gap_narrow, gap_out({"--config", best}));
  const std::string gap_short = gap_out({"--config", short_range});
  EXPECT_EQ(gap_short, gap_out({"--config", best, "--endurance", "250"}));
  EXPECT_NE(gap_short, gap_out({"--config", best}));

  // dta oracle: the plan of the exact oracle
  auto oracle_out = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"oracle", s1, "--oracle", "exact", "--format", "json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult c = run_dta(args);
    EXPECT_EQ(0, c.exit_code) << c;
    nlohmann::json j = nlohmann::json::parse(c.out, nullptr, false);
    j.erase("seconds");
    return j.dump();
  };
  const std::string plan_short = oracle_out({"--config", short_range});
  EXPECT_EQ(plan_short, oracle_out({"--config", best, "--endurance", "250"}));
  EXPECT_NE(plan_short, oracle_out({"--config", best}));

  // dta eval: the metrics it prints
  auto eval_out = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"eval", "--scenario", s1};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult c = run_dta(args);
    EXPECT_EQ(0, c.exit_code) << c;
    return c.out;
  };
  const std::string eval_narrow = eval_out({"--config", narrow});
  EXPECT_EQ(eval_narrow, eval_out({"--config", best, "--set", "d_max=60"}));
  EXPECT_NE(eval_narrow, eval_out({"--config", best}));
}

// --set is checked the same way everywhere: a known name, a number, one value per flag (so a
// scenario file after it stays a scenario file), and weights that no longer sum to 1 ask for
// --normalize-weights
TEST(SettingCli, SetAssignmentsAreCheckedAndOrdered) {
  const std::string dir = temp_dir();
  const std::string s = scenario_file(dir, 9);
  CommandResult r = run_dta({"run", "--set", "d_mx=3", s});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_TRUE(has(r.err, "--set d_mx=3: unknown parameter 'd_mx'")) << r;
  EXPECT_TRUE(has(r.err, "did you mean 'd_max'")) << r;
  r = run_dta({"gap", s, "--set", "s=abc"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_TRUE(has(r.err, "--set s: 'abc' is not a finite number")) << r;
  r = run_dta({"bench", "comparison", "--set", "cnp_period=1.5", "--out", dir + "/b"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_TRUE(has(r.err, "--set cnp_period: must be a positive integer")) << r;
  EXPECT_FALSE(fs::exists(dir + "/b/runs.csv"));
  r = run_dta({"replay", s, "--set", "w_d=0.9", "--out", dir + "/p.html"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_TRUE(has(r.err, "sum")) << r;
  EXPECT_FALSE(fs::exists(dir + "/p.html"));
  // normalised, the same weights in any scale give the same runs; the later --set wins
  const CommandResult a = run_dta({"run", s, "--set", "w_d=0.9", "--normalize-weights"});
  const CommandResult b = run_dta({"run", s, "--set", "w_d=0.1", "--set", "w_d=0.9", "--set", "w_p=0.17",
                                   "--normalize-weights"});
  ASSERT_EQ(0, a.exit_code) << a;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, run_dta({"run", s}).out);
  // a file whose weights sum to 0.97 loads wherever --normalize-weights is given
  const std::string rarity = std::string(DTA_DATA_DIR) + "/configs/rarity.cfg";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"eval", "--scenario", s}, {"run", s}, {"gap", s, "--no-lp"}}) {
    std::vector<std::string> with = args;
    with.insert(with.end(), {"--config", rarity, "--normalize-weights"});
    r = run_dta(with);
    EXPECT_EQ(0, r.exit_code) << r;
    with.pop_back();
    r = run_dta(with);
    EXPECT_EQ(1, r.exit_code) << r;
    EXPECT_TRUE(has(r.err, "--normalize-weights")) << r;
  }
}

// An output that is an input or another output of the same command is refused by identity,
// before anything runs: the file is left as it was and no output appears.
TEST(SettingCli, OutputsNeverOverwriteInputsOrEachOther) {
  const std::string dir = temp_dir();
  const std::string s = scenario_file(dir, 11);
  const std::string original = read_file(s);
  const std::string link = dir + "/link.txt";
  fs::create_symlink(s, link);
  const std::string hard = dir + "/hard.txt";
  fs::create_hard_link(s, hard);
  const std::string cfg = dir + "/c.cfg";
  write_file(cfg, "AppMaxCycles = 500\n");
  const std::string out = dir + "/r.csv";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"run", s, "--out", s}, "--out " + s + " is the scenario file " + s},
      {{"run", s, "--trace", s}, "--trace " + s + " is the scenario file " + s},
      {{"run", s, "--out", link}, "--out " + link + " is the scenario file " + s},
      {{"run", s, "--out", hard}, "--out " + hard + " is the scenario file " + s},
      {{"run", s, "--out", dir + "/./any_11.txt"}, "is the scenario file " + s},
      {{"run", s, "--config", cfg, "--trace", cfg}, "--trace " + cfg + " is the configuration " + cfg},
      {{"run", s, "--out", out, "--trace", out}, "--trace " + out + " is also --out " + out},
      {{"replay", s, "--out", s}, "--out " + s + " is the scenario file " + s},
      {{"replay", s, "--config", cfg, "--out", cfg}, "--out " + cfg + " is the configuration " + cfg},
      {{"gap", dir + "/gap.csv", "--out", dir}, "--out's " + dir + "/gap.csv is the scenario file"},
  };
  fs::copy_file(s, dir + "/gap.csv");
  for (const Case& c : cases) {
    const CommandResult r = run_dta(c.args);
    EXPECT_EQ(1, r.exit_code) << r;
    EXPECT_TRUE(has(r.err, c.message)) << "expected: " << c.message << "\n" << r;
    EXPECT_TRUE(has(r.err, "dta: error: ")) << r;
  }
  EXPECT_EQ(original, read_file(s));
  EXPECT_EQ("AppMaxCycles = 500\n", read_file(cfg));
  EXPECT_FALSE(fs::exists(out));
  // distinct outputs, and two outputs to /dev/null, still run
  CommandResult r = run_dta({"run", s, "--out", out, "--trace", dir + "/t.csv"});
  EXPECT_EQ(0, r.exit_code) << r;
  EXPECT_TRUE(fs::exists(out));
  r = run_dta({"run", s, "--out", "/dev/null", "--trace", "/dev/null"});
  EXPECT_EQ(0, r.exit_code) << r;
}

// One name per concept: the old spellings (generate --caps, gap --allocators, oracle --json)
// give what the new ones give, with one note on standard error each; --threads 0 is one per core
// on run as everywhere.
TEST(SettingCli, OldSpellingsStillWorkWithANote) {
  const std::string dir = temp_dir();
  CommandResult now = run_dta({"generate", "--family", "MULTI", "--tasks", "5", "--robots", "2", "--count", "1",
                               "--out", dir + "/new"});
  CommandResult old = run_dta({"generate", "--caps", "MULTI", "--tasks", "5", "--robots", "2", "--count", "1",
                               "--out", dir + "/old"});
  ASSERT_EQ(0, now.exit_code) << now;
  ASSERT_EQ(0, old.exit_code) << old;
  EXPECT_EQ("", now.err);
  EXPECT_EQ("dta: note: --caps is deprecated; use --family\n", old.err);
  EXPECT_EQ(read_file(dir + "/new/manifest.csv"), read_file(dir + "/old/manifest.csv"));
  const std::string s = scenario_file(dir, 21);
  now = run_dta({"gap", s, "--allocator", "uf,cnp", "--no-lp"});
  old = run_dta({"gap", s, "--allocators", "uf,cnp", "--no-lp"});
  ASSERT_EQ(0, now.exit_code) << now;
  EXPECT_EQ(now.out, old.out);
  EXPECT_EQ("dta: note: --allocators is deprecated; use --allocator\n", old.err);
  // the old spellings stay out of the help
  const CommandResult help = run_dta({"gap", "--help"});
  EXPECT_FALSE(has(help.out, "--allocators")) << help;
  EXPECT_TRUE(has(help.out, "--allocator")) << help;
  now = run_dta({"run", s, "--threads", "0"});
  ASSERT_EQ(0, now.exit_code) << now;
  EXPECT_EQ(now.out, run_dta({"run", s, "--threads", "1"}).out);
}

}  // namespace
}  // namespace dta
