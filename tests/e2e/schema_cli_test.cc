// The result schema of docs/model.md#result-schema end to end: `dta bench` and `dta run` on the
// same scenarios give the same rows (a runs.csv row is the bench's keys and then the `dta run`
// row of its scenario, allocator and run seed), and `dta plot` draws a `dta run` CSV.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "benchmarks/result_schema.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::read_file;
using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// a CSV row without its first n fields (the scenario names here hold no comma)
std::string drop_fields(const std::string& row, int n) {
  std::size_t at = 0;
  for (int i = 0; i < n; ++i) at = row.find(',', at) + 1;
  return row.substr(at);
}

std::vector<std::string> fields(const std::string& row) { return split_csv_line(row, "row"); }

// a small grid: ANY (random capabilities, so the allocators differ) x tasks {2, 5} x robots {1, 3}
// x 2 scenarios
const std::string& grid() {
  static const std::string dir = [] {
    const std::string d = temp_dir() + "/grid";
    const CommandResult g = run_dta({"generate", "--family", "ANY", "--tasks", "2,5", "--robots", "1,3", "--count", "2",
                                     "--seed", "3", "--out", d});
    EXPECT_EQ(0, g.exit_code) << g;
    return d;
  }();
  return dir;
}

// the bench rows of a suite on the grid: header and rows
std::vector<std::string> bench_rows(const std::string& suite) {
  const std::string out = temp_dir() + "/" + suite;
  const CommandResult b = run_dta({"bench", suite, "--scenarios", grid(), "--threads", "2", "--quiet", "--no-progress",
                                   "--out", out});
  EXPECT_EQ(0, b.exit_code) << b;
  return lines(read_file(out + "/runs.csv"));
}

// `dta run` of every scenario of the bench rows with the allocators and the run seed of its rows:
// (scenario, allocator) -> the run's row; the header in `header`
std::map<std::pair<std::string, std::string>, std::string> run_rows(const std::vector<std::string>& bench,
                                                                      std::string& header) {
  std::map<std::string, std::string> seed_of;  // scenario -> run_seed
  for (std::size_t i = 1; i < bench.size(); ++i) {
    const std::vector<std::string> f = fields(bench[i]);
    seed_of.emplace(f[5], f[7]);
  }
  std::map<std::pair<std::string, std::string>, std::string> out;
  for (const auto& [scenario, seed] : seed_of) {
    const CommandResult r = run_dta({"run", scenario, "--allocator", "uf,rs,cnp,ks,cbba,uf-intent", "--seed", seed});
    EXPECT_EQ(0, r.exit_code) << r;
    const std::vector<std::string> l = lines(r.out);
    if (l.empty()) continue;
    header = l[0];
    for (std::size_t i = 1; i < l.size(); ++i) {
      const std::vector<std::string> f = fields(l[i]);
      out[{f[0], f[1]}] = l[i];
    }
  }
  return out;
}

TEST(ResultSchemaCli, BenchAndRunGiveTheSameRowsForEveryScenarioAndAllocator) {
  const std::vector<std::string> bench = bench_rows("comparison");
  ASSERT_EQ(1u + 8 * 4, bench.size());
  std::string run_header;
  const auto runs = run_rows(bench, run_header);
  ASSERT_EQ(8u * 6, runs.size());
  EXPECT_EQ(run_header, run_columns_header(run_metric_columns()));
  EXPECT_EQ("job,family,index,scenario_seed,variant," + run_header, bench[0]);
  for (std::size_t i = 1; i < bench.size(); ++i) {
    const std::vector<std::string> f = fields(bench[i]);
    ASSERT_EQ(f[4], f[6]) << bench[i];  // the comparison's variants are the allocators themselves
    EXPECT_EQ(0u, f[5].rfind(grid() + "/any_t", 0)) << bench[i];
    const auto it = runs.find({f[5], f[6]});
    ASSERT_NE(it, runs.end()) << bench[i];
    // every column of the run, its metric values to the last digit
    EXPECT_EQ(it->second, drop_fields(bench[i], 5)) << bench[i];
  }
}

// a variant with changed parameters: `allocator` is its allocator's label, `variant` its name;
// the unlimited range is the allocator as it is, so those rows are `dta run`'s
TEST(ResultSchemaCli, AVariantRowNamesItsAllocator) {
  const std::vector<std::string> bench = bench_rows("range");
  ASSERT_EQ(1u + 8 * 16, bench.size());
  std::string run_header;
  const auto runs = run_rows(bench, run_header);
  std::size_t unlimited = 0, limited = 0;
  for (std::size_t i = 1; i < bench.size(); ++i) {
    const std::vector<std::string> f = fields(bench[i]);
    const std::string& variant = f[4];
    const std::string& allocator = f[6];
    ASSERT_EQ(variant.substr(0, allocator.size() + 3), allocator + " r=") << bench[i];
    if (variant == allocator + " r=inf") {
      const auto it = runs.find({f[5], allocator});
      ASSERT_NE(it, runs.end()) << bench[i];
      EXPECT_EQ(it->second, drop_fields(bench[i], 5)) << bench[i];
      ++unlimited;
    } else {
      ++limited;
    }
  }
  EXPECT_EQ(8u * 4, unlimited);
  EXPECT_EQ(8u * 12, limited);
}

// the JSON of `dta run`: the CSV's columns as keys, the same values
TEST(ResultSchemaCli, RunJsonHoldsTheCsvValues) {
  const std::string scenario = grid() + "/any_t5_r3_i001_s3.txt";
  const CommandResult c = run_dta({"run", scenario, "--allocator", "uf,cnp", "--seed", "9"});
  const CommandResult j = run_dta({"run", scenario, "--allocator", "uf,cnp", "--seed", "9", "--format", "json"});
  ASSERT_EQ(0, c.exit_code) << c;
  ASSERT_EQ(0, j.exit_code) << j;
  const std::vector<std::string> l = lines(c.out);
  ASSERT_EQ(3u, l.size());
  const std::vector<std::string> header = fields(l[0]);
  const nlohmann::json runs = nlohmann::json::parse(j.out);
  ASSERT_EQ(2u, runs.size());
  for (std::size_t r = 0; r < 2; ++r) {
    const std::vector<std::string> f = fields(l[r + 1]);
    ASSERT_EQ(header.size(), f.size());
    for (std::size_t k = 0; k < header.size(); ++k) {
      const nlohmann::json& v = runs[r].at(header[k]);
      if (v.is_string()) {
        EXPECT_EQ(f[k], v.get<std::string>()) << header[k];
      } else if (v.is_null()) {
        EXPECT_EQ("", f[k]) << header[k];
      } else if (v.is_number_integer()) {
        EXPECT_EQ(f[k], std::to_string(v.get<long long>())) << header[k];
      } else {
        EXPECT_EQ(std::stod(f[k]), v.get<double>()) << header[k];
      }
    }
  }
}

TEST(ResultSchemaCli, PlotDrawsTheCsvOfDtaRun) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const std::string dir = temp_dir();
  std::vector<std::string> args = {"run"};
  for (const auto& e : fs::directory_iterator(grid())) {
    if (e.path().extension() == ".txt") args.push_back(e.path().string());
  }
  for (const std::string a : {"--allocator", "uf,cnp", "--out"}) args.push_back(a);
  args.push_back(dir + "/r.csv");
  const CommandResult r = run_dta(args);
  ASSERT_EQ(0, r.exit_code) << r;
  const CommandResult p = run_dta({"plot", dir + "/r.csv", "--out", dir + "/p"});
  ASSERT_EQ(0, p.exit_code) << p;
  // 10 charts with a series per allocator, 10 by robot count for each of the 2 allocators
  EXPECT_NE(p.out.find("plot: 30 bench charts in " + dir + "/p"), std::string::npos) << p;
  EXPECT_TRUE(fs::exists(dir + "/p/run_pct_complete_vs_tasks.png"));
  EXPECT_TRUE(fs::exists(dir + "/p/run_pct_complete_vs_tasks_mr_CNP.png"));
  const std::string dat = read_file(dir + "/p/run_pct_complete_vs_tasks.dat");
  EXPECT_NE(dat.find("# series 0: UF"), std::string::npos) << dat;
  EXPECT_NE(dat.find("# series 1: CNP"), std::string::npos) << dat;
  // the columns of an older dta run: a clear error
  write_file(dir + "/old.csv", "scenario,allocator,seed,tasks_total,tasks_completed\na.txt,uf,1,2,2\n");
  const CommandResult old = run_dta({"plot", dir + "/old.csv", "--out", dir + "/q"});
  EXPECT_EQ(1, old.exit_code) << old;
  EXPECT_NE(old.err.find("older dta run"), std::string::npos) << old;
}

}  // namespace
}  // namespace dta
