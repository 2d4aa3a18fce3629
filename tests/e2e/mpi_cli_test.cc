// `dta bench` over MPI ranks (docs/model.md#distributed-runs): the files of a job of three
// oversubscribed ranks are those of one process, byte for byte; the launcher's variables
// without the plugin give a clear error.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "model/test_util.h"
#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kGrid = {"bench",   "comparison", "--count",  "2",
                                        "--tasks", "1,5",        "--robots", "1,2"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

using testing_util::sorted_lines;

// standard output without its last line (the summary, which names the ranks and the time)
std::string without_last_line(const std::string& text) {
  const std::size_t end = text.rfind('\n', text.size() >= 2 ? text.size() - 2 : 0);
  return end == std::string::npos ? "" : text.substr(0, end + 1);
}

// the plugin's absence must not be what a test sees instead of the launcher's error
const std::string kNoPlugin = "DTA_MPI_PLUGIN=/nonexistent/libdta_mpi.so";

TEST(MpiCli, ALauncherOfSeveralRanksWithoutThePluginIsAClearError) {
  const std::string out = temp_dir() + "/out";
  CommandResult r =
      run_dta_with_env({"OMPI_COMM_WORLD_SIZE=3", kNoPlugin}, with(kGrid, {"--out", out}));
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos,
            r.err.find("running under an MPI launcher (OMPI_COMM_WORLD_SIZE=3)"));
  EXPECT_NE(std::string::npos, r.err.find("/nonexistent/libdta_mpi.so cannot be loaded"));
  EXPECT_FALSE(fs::exists(out));

  r = run_dta_with_env({"PMIX_RANK=0", kNoPlugin}, with(kGrid, {"--out", out}));
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find("(PMIX_RANK=0)"));

  r = run_dta_with_env({kNoPlugin}, with(kGrid, {"--out", out, "--mpi"}));
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find("--mpi, but the MPI plugin"));

  r = run_dta_with_env({"OMPI_COMM_WORLD_SIZE=three", kNoPlugin}, with(kGrid, {"--out", out}));
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find("OMPI_COMM_WORLD_SIZE is 'three'"));
  EXPECT_FALSE(fs::exists(out));
}

// only bench spreads over ranks: any other command under a launcher of several ranks would run
// once per rank on the same files, so it is refused before it starts (and writes nothing)
TEST(MpiCli, OtherCommandsAreRefusedUnderSeveralRanks) {
  const std::string out = temp_dir() + "/gen";
  CommandResult r = run_dta_with_env({"OMPI_COMM_WORLD_SIZE=3"},
                                     {"generate", "--family", "ANY", "--tasks", "2", "--robots", "1",
                                      "--count", "1", "--out", out});
  EXPECT_EQ(2, r.exit_code) << r;
  EXPECT_NE(std::string::npos,
            r.err.find("dta: error: generate: runs as one process; under an MPI launcher of 3 ranks "
                       "(OMPI_COMM_WORLD_SIZE=3) only `dta bench` spreads its work over the ranks"))
      << r;
  EXPECT_FALSE(fs::exists(out));
  r = run_dta_with_env({"PMI_SIZE=2"}, {"--data-dir", temp_dir(), "gap", "--family", "ANY"});
  EXPECT_EQ(2, r.exit_code) << r;
  EXPECT_NE(std::string::npos, r.err.find("dta: error: gap: runs as one process")) << r;
  // one rank, or no launcher: the command runs
  r = run_dta_with_env({"OMPI_COMM_WORLD_SIZE=1"}, {"generate", "--family", "ANY", "--tasks", "2", "--robots",
                                                    "1", "--count", "1", "--out", out, "--quiet"});
  EXPECT_EQ(0, r.exit_code) << r;
}

TEST(MpiCli, AJobOfOneRankWithoutThePluginIsOneProcess) {
  const std::string dir = temp_dir();
  CommandResult one = run_dta(with(kGrid, {"--out", dir + "/one", "--quiet"}));
  ASSERT_EQ(0, one.exit_code);
  CommandResult r = run_dta_with_env({"OMPI_COMM_WORLD_SIZE=1", kNoPlugin},
                                     with(kGrid, {"--out", dir + "/launched", "--quiet"}));
  ASSERT_EQ(0, r.exit_code);
  EXPECT_EQ(read_file(dir + "/one/runs.csv"), read_file(dir + "/launched/runs.csv"));
}

TEST(MpiCli, ThreeRanksWriteTheBytesOfOneProcess) {
  if (std::string(DTA_MPIRUN).empty())
    GTEST_SKIP() << "mpirun not found (Debian: openmpi-bin); no MPI run tested";
  if (std::string(DTA_MPI_PLUGIN_FILE).empty()) {
    GTEST_SKIP() << "dta was built without MPI (Debian: libopenmpi-dev), so there is no "
                    "libdta_mpi.so to test";
  }
  const std::string dir = temp_dir();
  CommandResult one = run_dta(with(kGrid, {"--out", dir + "/one", "--threads", "2"}));
  ASSERT_EQ(0, one.exit_code);
  // as root Open MPI wants both the flag and the variables
  CommandResult job = run_program(
      {"OMPI_ALLOW_RUN_AS_ROOT=1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"},
      with({DTA_MPIRUN, "--allow-run-as-root", "--oversubscribe", "-n", "3", DTA_BINARY},
           with(kGrid, {"--out", dir + "/job"})));
  ASSERT_EQ(0, job.exit_code);
  EXPECT_NE(std::string::npos, job.out.find("on 3 MPI ranks x 1 threads")) << job.out;
  EXPECT_EQ(without_last_line(one.out), without_last_line(job.out));
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir + "/one")) {
    const std::string name = e.path().filename().string();
    if (name == ".lock") continue;
    const std::string ours = read_file(e.path().string()), theirs = read_file(dir + "/job/" + name);
    if (name == "runs.log") {
      // the rows in the order they finished: the same lines
      EXPECT_EQ(sorted_lines(ours), sorted_lines(theirs));
    } else {
      EXPECT_EQ(ours, theirs) << name;
    }
    ++files;
  }
  EXPECT_EQ(5u, files);  // runs.csv, aggregates.json, tables.md, bench.json, runs.log
}

}  // namespace
}  // namespace dta::testing
