#include "model/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace dta {
namespace {

// a temporary file the meter writes to, read back whole
class Capture {
 public:
  Capture() : file_(std::tmpfile()) {}
  ~Capture() { std::fclose(file_); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::FILE* file() const { return file_; }
  std::string text() const {
    std::fflush(file_);
    std::rewind(file_);
    std::string s;
    for (int c; (c = std::fgetc(file_)) != EOF;) s += static_cast<char>(c);
    return s;
  }

 private:
  std::FILE* file_;
};

// a sink on `c` that counts as a terminal (or not) and redraws on every update
ProgressSink sink_of(const Capture& c, bool terminal = true) {
  return ProgressSink{.file = c.file(), .terminal = terminal, .interval_seconds = 0.0};
}

// what a terminal would show last: the text after the last carriage return, trailing spaces cut
std::string last_line(const std::string& out) {
  std::string s = out.substr(out.rfind('\r') + 1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\n')) s.pop_back();
  return s;
}

TEST(ProgressText, RateAndTimeLeft) {
  EXPECT_EQ(progress_text("gap", "scenarios", 30, 60, 30, 10.0),
            "gap: 30/60 scenarios (50.0%), 3.0 scenarios/s, 10 s left");
  EXPECT_EQ(progress_text("bench", "runs", 1000, 4000, 1000, 0.5), "bench: 1000/4000 runs (25.0%), 2000 runs/s, 2 s left");
  EXPECT_EQ(progress_text("tune", "runs", 1, 5, 1, 4.0), "tune: 1/5 runs (20.0%), 0.25 runs/s, 16 s left");
}

TEST(ProgressText, WorkFoundDoneIsNotInTheRate) {
  // 50 done, of which 40 resumed from a log: 10 in 5 s is 2 per second, 50 left take 25 s
  EXPECT_EQ(progress_text("bench", "runs", 50, 100, 10, 5.0), "bench: 50/100 runs (50.0%), 2.0 runs/s, 25 s left");
}

TEST(ProgressText, UnknownRateDoneAndEmpty) {
  EXPECT_EQ(progress_text("run", "runs", 0, 8, 0, 0.0), "run: 0/8 runs (0.0%), 0.00 runs/s, ? s left");
  EXPECT_EQ(progress_text("run", "runs", 8, 8, 8, 2.0), "run: 8/8 runs (100.0%), 4.0 runs/s, 0 s left");
  EXPECT_EQ(progress_text("run", "runs", 0, 0, 0, 1.0), "run: 0/0 runs (100.0%), 0.00 runs/s, 0 s left");
}

TEST(ProgressMeter, DrawsEachUpdateAndAFinalLine) {
  Capture c;
  {
    ProgressMeter m("gap", "scenarios", 3, true, sink_of(c));
    EXPECT_TRUE(m.shown());
    m.advance();
    m.advance(2);
    m.finish();
    EXPECT_EQ(m.done(), 3u);
  }
  const std::string out = c.text();
  // two redraws in place, then the final line with its newline
  EXPECT_EQ(std::count(out.begin(), out.end(), '\r'), 3) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_EQ(out.back(), '\n');
  EXPECT_TRUE(std::regex_search(out, std::regex("^\rgap: 1/3 scenarios \\(33\\.3%\\), [0-9.]+ scenarios/s, [0-9?]+ s left")))
      << out;
  EXPECT_TRUE(std::regex_match(last_line(out), std::regex("gap: 3/3 scenarios \\(100\\.0%\\), [0-9.]+ scenarios/s, 0 s left")))
      << out;
}

TEST(ProgressMeter, FinishPrintsOnceAndLaterUpdatesNothing) {
  Capture c;
  ProgressMeter m("run", "runs", 2, true, sink_of(c));
  m.advance(2);
  m.finish();
  const std::string once = c.text();
  m.finish();
  m.advance();
  m.tick();
  m.clear();
  EXPECT_EQ(c.text(), once);
  EXPECT_EQ(std::count(once.begin(), once.end(), '\n'), 1);
}

TEST(ProgressMeter, DisabledOrNotATerminalPrintsNothing) {
  for (bool enabled : {false, true}) {
    Capture c;
    {
      ProgressMeter m("gap", "scenarios", 2, enabled, sink_of(c, /*terminal=*/!enabled));
      EXPECT_FALSE(m.shown());
      m.advance();
      m.tick();
      m.clear();
      m.advance();
      m.finish();
      EXPECT_EQ(m.done(), 2u);
    }
    EXPECT_EQ(c.text(), "") << "enabled " << enabled;
  }
  // a regular file is no terminal: what a piped or redirected command has
  Capture c;
  {
    ProgressMeter m("gap", "scenarios", 1, true, ProgressSink{.file = c.file(), .terminal = std::nullopt, .interval_seconds = 0.0});
    EXPECT_FALSE(m.shown());
    m.advance();
    m.finish();
  }
  EXPECT_EQ(c.text(), "");
}

TEST(ProgressMeter, SkippedWorkCountsAsDoneButNotInTheRate) {
  Capture c;
  ProgressMeter m("bench", "runs", 10, true, sink_of(c));
  m.skip(10);
  m.finish();
  // all ten found done, none run: no rate
  EXPECT_EQ(last_line(c.text()), "bench: 10/10 runs (100.0%), 0.00 runs/s, 0 s left");
}

TEST(ProgressMeter, SetTotalChangesTheCount) {
  Capture c;
  ProgressMeter m("tune", "runs", 100, true, sink_of(c));
  m.advance(40);
  m.set_total(40);
  m.finish();
  EXPECT_TRUE(std::regex_match(last_line(c.text()), std::regex("tune: 40/40 runs \\(100\\.0%\\), .* 0 s left")))
      << c.text();
}

TEST(ProgressMeter, ALongerLineIsCoveredAndClearErases) {
  Capture c;
  ProgressMeter m("x", "runs", 1000, true, sink_of(c));
  m.advance(100);   // x: 100/1000 runs (10.0%), ...
  m.set_total(100); // x: 100/100 runs (100.0%), ..., 0 s left: may be shorter
  const std::string drawn = c.text();
  m.clear();
  const std::string cleared = c.text().substr(drawn.size());
  ASSERT_EQ(drawn.find('\r'), 0u);
  const std::size_t second = drawn.find('\r', 1);
  ASSERT_NE(second, std::string::npos) << drawn;
  const std::string one = drawn.substr(1, second - 1), two = drawn.substr(second + 1);
  // the redraw reaches at least to where the line before it ended
  EXPECT_GE(two.size(), one.size()) << drawn;
  EXPECT_EQ(two.size(), std::max(one.size(), last_line(drawn).size())) << drawn;
  // clear: the last text's width of spaces between two carriage returns
  EXPECT_EQ(cleared, "\r" + std::string(last_line(drawn).size(), ' ') + "\r");
  m.clear();
  EXPECT_EQ(c.text().size(), drawn.size() + cleared.size()) << "nothing on screen: nothing to clear";
}

TEST(ProgressMeter, AnUnfinishedLineIsEndedOnDestruction) {
  Capture c;
  {
    ProgressMeter m("gap", "scenarios", 5, true, sink_of(c));
    m.advance();
  }
  const std::string out = c.text();
  EXPECT_EQ(out.back(), '\n');
  EXPECT_TRUE(std::regex_match(last_line(out), std::regex("gap: 1/5 scenarios .* s left"))) << out;
  // nothing drawn: nothing to end
  Capture quiet;
  { ProgressMeter m("gap", "scenarios", 5, true, ProgressSink{.file = quiet.file(), .terminal = true, .interval_seconds = 60.0}); }
  EXPECT_EQ(quiet.text(), "");
}

TEST(ProgressMeter, TheFirstIntervalShowsOnlyTheFinalLine) {
  Capture c;
  ProgressMeter m("gap", "scenarios", 4, true, ProgressSink{.file = c.file(), .terminal = true, .interval_seconds = 60.0});
  for (int i = 0; i < 4; ++i) m.advance();
  m.tick();
  EXPECT_EQ(c.text(), "");
  m.finish();
  EXPECT_TRUE(std::regex_match(c.text(), std::regex("\rgap: 4/4 scenarios \\(100\\.0%\\), .* 0 s left\n"))) << c.text();
}

TEST(ProgressMeter, ThreadsAdvanceWithoutLosingCounts) {
  Capture c;
  constexpr int kThreads = 4, kEach = 1000;
  ProgressMeter m("run", "runs", kThreads * kEach, true, sink_of(c));
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t) {
    workers.emplace_back([&] {
      for (int i = 0; i < kEach; ++i) m.advance();
    });
  }
  for (std::thread& w : workers) w.join();
  m.finish();
  EXPECT_EQ(m.done(), static_cast<std::size_t>(kThreads * kEach));
  const std::string out = c.text();
  // every redraw whole: each starts with "\r" and holds one full line of text
  std::size_t lines = 0;
  for (std::size_t at = out.find('\r'); at != std::string::npos; at = out.find('\r', at + 1)) {
    const std::size_t end = out.find('\r', at + 1);
    const std::string one = out.substr(at + 1, end == std::string::npos ? std::string::npos : end - at - 1);
    EXPECT_TRUE(std::regex_search(one, std::regex("^run: [0-9]+/4000 runs \\([0-9.]+%\\), [0-9.]+ runs/s, [0-9?]+ s left *\n?$")))
        << one;
    ++lines;
  }
  EXPECT_GE(lines, 1u);
  EXPECT_TRUE(std::regex_match(last_line(out), std::regex("run: 4000/4000 runs \\(100\\.0%\\), .* 0 s left")));
}

}  // namespace
}  // namespace dta
