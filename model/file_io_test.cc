// Whole-file reads and atomic writes: contents, replaced files, no temporary file left behind,
// stale temporaries of killed writers removed, live writers' left alone, errors named.
#include "model/file_io.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "model/error.h"

namespace dta {
namespace {

namespace fs = std::filesystem;

// a fresh folder under the system's temporary folder
fs::path fresh_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dta_file_io_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void touch(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// a PID that no process has: one at or above /proc/sys/kernel/pid_max, which the kernel never
// hands out (a reaped child's PID would do until a busy machine gives it to a new process
// between the reaping and the check)
pid_t dead_pid() {
  static int next = 0;
  long max = 4194304;  // the 64-bit kernels' upper bound, should the file be unreadable
  std::ifstream("/proc/sys/kernel/pid_max") >> max;
  return static_cast<pid_t>(max + next++);
}

TEST(FileIo, WriteThenReadGivesTheTextAndNoOtherFile) {
  const fs::path dir = fresh_folder("write");
  const std::string path = (dir / "out.csv").string();
  write_file_atomically(path, "a,b\n1,2\n");
  EXPECT_EQ("a,b\n1,2\n", read_file_text(path));
  write_file_atomically(path, "replaced\n", false);
  EXPECT_EQ("replaced\n", read_file_text(path));
  EXPECT_EQ(std::vector<std::string>{"out.csv"}, names_in(dir));
  fs::remove_all(dir);
}

TEST(FileIo, StaleTemporaryOfAKilledWriterIsRemovedOnTheNextWrite) {
  const fs::path dir = fresh_folder("stale");
  const std::string stale = "runs.csv.tmp" + std::to_string(dead_pid());
  // a live writer's (the parent process) of the same file, another file's, not a PID
  const std::string live = "runs.csv.tmp" + std::to_string(::getppid());
  const std::string other = "tables.md.tmp" + std::to_string(dead_pid());
  touch(dir / stale, "half a fi");
  touch(dir / live, "being written");
  touch(dir / other, "other");
  touch(dir / "runs.csv.tmpx1", "not a pid");
  write_file_atomically((dir / "runs.csv").string(), "whole\n");
  std::vector<std::string> expected = {"runs.csv", live, other, "runs.csv.tmpx1"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(expected, names_in(dir));
  EXPECT_EQ("whole\n", read_file_text((dir / "runs.csv").string()));
  fs::remove_all(dir);
}

TEST(FileIo, ErrorsNameThePathAndTheReason) {
  const fs::path dir = fresh_folder("errors");
  const std::string missing = (dir / "none" / "out.csv").string();
  try {
    write_file_atomically(missing, "x");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(missing + ": cannot write: No such file or directory", std::string(e.what()));
  }
  try {
    read_file_text(dir.string());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(dir.string() + ": cannot read: is a folder, not a file", std::string(e.what()));
  }
  EXPECT_TRUE(names_in(dir).empty());
  fs::remove_all(dir);
}


// the message of the dta::Error that `f` throws, or "no error"
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FileIo, InputTextStopsAtANulByteAndPastTheLimit) {
  const fs::path dir = fresh_folder("input");
  const std::string text_file = (dir / "s.txt").string();
  touch(text_file, "1.0: T<0> appears\n");
  EXPECT_EQ("1.0: T<0> appears\n", read_input_text(text_file));
  // the limit counts bytes: exactly at it is fine, one past it is not
  EXPECT_EQ("1.0: T<0> appears\n", read_input_text(text_file, 18));
  EXPECT_EQ(text_file + ": larger than the input limit of 17 bytes", error_of([&] { read_input_text(text_file, 17); }));
  // a NUL byte is placed by line and column (1-based), whatever follows
  const std::string binary = (dir / "b.bin").string();
  std::ofstream(binary, std::ios::binary) << std::string("ab\nc\0d", 6);
  EXPECT_EQ(binary + ":2:2: byte 0x00 (NUL): not a text file", error_of([&] { read_input_text(binary); }));
  // an endless stream of zeros ends at once instead of filling memory
  EXPECT_EQ("/dev/zero:1:1: byte 0x00 (NUL): not a text file", error_of([] { read_input_text("/dev/zero"); }));
  EXPECT_EQ(dir.string() + ": cannot read: is a folder, not a file", error_of([&] { read_input_text(dir.string()); }));
  EXPECT_EQ("<stdin>", input_name("-"));
  EXPECT_EQ("a.txt", input_name("a.txt"));
  fs::remove_all(dir);
}

TEST(FileIo, OutputsThatAreInputsOrEachOtherAreRefused) {
  const fs::path dir = fresh_folder("distinct");
  const std::string input = (dir / "s.txt").string();
  touch(input, "0: T<0> appears\n");
  const NamedPath scenario{"the scenario file", input};
  // the same file by name, by another spelling and through a hard link and a symbolic link
  const std::string spelled = (dir / "." / "s.txt").string();
  const std::string hard = (dir / "hard.txt").string();
  const std::string soft = (dir / "soft.txt").string();
  fs::create_hard_link(input, hard);
  fs::create_symlink(input, soft);
  for (const std::string& out : {input, spelled, hard, soft}) {
    EXPECT_EQ("--out " + out + " is the scenario file " + input + "; write the output elsewhere",
              error_of([&] { check_distinct_files({scenario}, {{"--out", out}}); }));
  }
  // two outputs not yet written, spelled differently
  const std::string fresh = (dir / "r.csv").string();
  const std::string fresh2 = (dir / "sub" / ".." / "r.csv").string();
  fs::create_directories(dir / "sub");
  EXPECT_EQ("--trace " + fresh2 + " is also --out " + fresh + "; give each output its own file",
            error_of([&] { check_distinct_files({scenario}, {{"--out", fresh}, {"--trace", fresh2}}); }));
  // distinct files, standard streams and devices pass
  EXPECT_EQ("no error", error_of([&] {
              check_distinct_files({scenario, {"the configuration", "-"}},
                                   {{"--out", fresh}, {"--trace", (dir / "t.csv").string()}});
            }));
  EXPECT_EQ("no error",
            error_of([&] { check_distinct_files({scenario}, {{"--out", "/dev/null"}, {"--trace", "/dev/null"}}); }));
  EXPECT_EQ("no error", error_of([&] { check_distinct_files({{"the scenario file", "-"}}, {{"--out", "-"}}); }));
  // and nothing was written or removed
  EXPECT_EQ("0: T<0> appears\n", read_file_text(input));
  EXPECT_FALSE(fs::exists(fresh));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dta
