#include "model/progress.h"

#include <unistd.h>

#include <utility>

#include "model/format.h"

namespace dta {

namespace {

using Clock = std::chrono::steady_clock;

// a rate with the digits it needs: 1234, 12.3, 0.25
std::string rate_text(double rate) {
  if (rate >= 100.0) return printf_number("%.0f", rate);
  if (rate >= 1.0) return printf_number("%.1f", rate);
  return printf_number("%.2f", rate);
}

}  // namespace

std::string progress_text(const std::string& label, const std::string& unit, std::size_t done, std::size_t total,
                          std::size_t counted, double seconds) {
  const double rate = seconds > 0.0 ? static_cast<double>(counted) / seconds : 0.0;
  const double pct = total ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  std::string left;
  if (done >= total) left = "0";
  else if (rate > 0.0) left = printf_number("%.0f", static_cast<double>(total - done) / rate);
  else left = "?";
  return label + ": " + std::to_string(done) + "/" + std::to_string(total) + " " + unit + " (" +
         printf_number("%.1f", pct) + "%), " + rate_text(rate) + " " + unit + "/s, " + left + " s left";
}

ProgressMeter::ProgressMeter(std::string label, std::string unit, std::size_t total, bool enabled, ProgressSink sink)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      file_(sink.file),
      interval_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(sink.interval_seconds))),
      start_(Clock::now()),
      total_(total) {
  shown_ = enabled && file_ != nullptr && sink.terminal.value_or(::isatty(::fileno(file_)) == 1);
  // a command done within the first interval shows only its final line
  next_draw_ = interval_.count();
}

ProgressMeter::~ProgressMeter() {
  const std::lock_guard lock(mu_);
  if (!finished_ && width_ > 0) {
    std::fputc('\n', file_);
    std::fflush(file_);
  }
}

void ProgressMeter::advance(std::size_t n) {
  done_.fetch_add(n);
  counted_.fetch_add(n);
  maybe_draw();
}

void ProgressMeter::skip(std::size_t n) {
  done_.fetch_add(n);
  maybe_draw();
}

void ProgressMeter::set_total(std::size_t total) {
  total_ = total;
  maybe_draw();
}

void ProgressMeter::tick() { maybe_draw(); }

void ProgressMeter::clear() {
  if (!shown_) return;
  const std::lock_guard lock(mu_);
  if (width_ == 0) return;
  std::fputs(("\r" + std::string(width_, ' ') + "\r").c_str(), file_);
  std::fflush(file_);
  width_ = 0;
}

void ProgressMeter::finish() {
  const std::lock_guard lock(mu_);
  if (finished_) return;
  finished_ = true;
  if (shown_) draw(true);
}

void ProgressMeter::maybe_draw() {
  if (!shown_) return;
  // the clock is read without the lock; a worker that finds the line not due goes on at once,
  // and one that finds another drawing does not wait for it
  if ((Clock::now() - start_).count() < next_draw_.load(std::memory_order_relaxed)) return;
  const std::unique_lock lock(mu_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  const Clock::rep now = (Clock::now() - start_).count();
  if (now < next_draw_.load()) return;
  next_draw_ = now + interval_.count();
  draw(false);
}

void ProgressMeter::draw(bool final_line) {
  const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::string text = progress_text(label_, unit_, done_.load(), total_.load(), counted_.load(), seconds);
  // "\r" returns to the line's start; spaces cover the end of a longer line drawn before
  std::string line = "\r" + text;
  if (text.size() < width_) line.append(width_ - text.size(), ' ');
  width_ = text.size();
  if (final_line) {
    line += '\n';
    width_ = 0;
  }
  std::fputs(line.c_str(), file_);
  std::fflush(file_);
}

}  // namespace dta
