// The progress line of every command that can run long (`dta bench`, `tune`, `gap`,
// `hardness`, `run` over many files): how much is done, the rate and the time left, redrawn in
// place on standard error at most every quarter second, and a final line at the end.
//
//   dta::ProgressMeter meter("gap", "scenarios", jobs.size(), spec.progress);
//   dta::parallel_for(jobs.size(), threads, [&](std::size_t i) { work(i); meter.advance(); });
//   meter.finish();   // "gap: 60/60 scenarios (100.0%), 12.3 scenarios/s, 0 s left" and a newline
//
// The line is shown only when the meter is enabled and its file (standard error) is a terminal,
// so a piped or redirected command prints none of it. Every member may be called from any
// thread: workers count with advance(), a monitor thread may redraw with tick().
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>

namespace dta {

// Where the line goes. Tests give a file of their own and force `terminal`.
struct ProgressSink {
  std::FILE* file = stderr;
  std::optional<bool> terminal;     // unset: whether `file` is a terminal (isatty)
  double interval_seconds = 0.25;   // least time between two redraws (0: every update)
};

// "LABEL: DONE/TOTAL UNIT (P%), R UNIT/s, T s left": R is `counted` (the work done since the
// start, not what was found done) per second of `seconds`, T the rest at that rate ("?" before
// any rate is known, 0 once done reaches total).
std::string progress_text(const std::string& label, const std::string& unit, std::size_t done, std::size_t total,
                          std::size_t counted, double seconds);

class ProgressMeter {
 public:
  // `enabled` false, or a file that is not a terminal: the meter counts but prints nothing.
  ProgressMeter(std::string label, std::string unit, std::size_t total, bool enabled, ProgressSink sink = {});
  // a line left without finish() (an error on the way) is ended, so what follows starts afresh
  ~ProgressMeter();
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  bool shown() const { return shown_; }       // whether it prints at all
  std::size_t done() const { return done_.load(); }
  std::size_t total() const { return total_.load(); }

  void advance(std::size_t n = 1);  // n more done by work now (in the rate); redraws when due
  void skip(std::size_t n);         // n more found done (resumed from a log): not in the rate
  void set_total(std::size_t total);
  void tick();    // redraws when due (a monitor's heartbeat, so the rate and time left move)
  void clear();   // erases the line before other text goes to the terminal; redrawn when due
  void finish();  // the final line, once; later calls and updates print nothing

 private:
  void draw(bool final_line);  // with mu_ held
  void maybe_draw();

  std::string label_, unit_;
  bool shown_ = false;
  std::FILE* file_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::size_t> done_{0}, counted_{0}, total_{0};
  std::atomic<std::chrono::steady_clock::rep> next_draw_{0};  // since start_
  std::mutex mu_;
  std::size_t width_ = 0;   // of the line on screen (0: none)
  bool finished_ = false;
};

}  // namespace dta
