// The progress meter (model/progress.h) counted by the workers of sim/parallel.h, as every
// study's runner counts it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "model/progress.h"
#include "sim/parallel.h"

namespace dta {
namespace {

std::string read_back(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

TEST(ProgressParallel, WorkersAdvanceEveryJobOnce) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  constexpr std::size_t kJobs = 3000;
  {
    ProgressMeter meter("run", "runs", kJobs, true, ProgressSink{.file = f, .terminal = true, .interval_seconds = 0.0});
    parallel_for(kJobs, 2, [&](std::size_t) { meter.advance(); });
    EXPECT_EQ(meter.done(), kJobs);
    meter.finish();
  }
  const std::string out = read_back(f);
  std::fclose(f);
  // the last line is the final one, whole, and the only one ended by a newline
  const std::string last = out.substr(out.rfind('\r') + 1);
  EXPECT_EQ(last.rfind("run: 3000/3000 runs (100.0%), ", 0), 0u) << last;
  EXPECT_NE(last.find(" 0 s left"), std::string::npos) << last;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
  EXPECT_EQ(out.back(), '\n');
}

TEST(ProgressParallel, AFailingJobLeavesTheLineEnded) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  try {
    ProgressMeter meter("gap", "scenarios", 100, true, ProgressSink{.file = f, .terminal = true, .interval_seconds = 0.0});
    parallel_for(100, 2, [&](std::size_t i) {
      if (i == 50) throw std::runtime_error("bad scenario");
      meter.advance();
    });
    FAIL() << "the job's error is rethrown";
  } catch (const std::runtime_error&) {
  }
  const std::string out = read_back(f);
  std::fclose(f);
  // the meter unwound with the error: its line ends, so the error message starts a line
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back(), '\n');
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1);
}

}  // namespace
}  // namespace dta
