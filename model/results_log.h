// The append-only results log of every resumable study (`dta bench`'s runs.log, `dta tune`'s
// evaluations*.csv): a header line, then one line per finished result, each the row's text,
// a comma and the row's checksum (16 hex digits of FNV-1a, model/hash.h).
//
//   dta::ResultsLog log(dir + "/runs.log", header, dta::ResultsLog::BadLine::Drop,
//                       [&](std::string_view row, int line) { return keep(row); },
//                       [&](std::string_view first) { return "holds another study: " + std::string(first); });
//   log.append(row);   // from any thread: one write(2) on an O_APPEND descriptor
//   log.sync();        // fdatasync, at intervals
//   log.close();
//
// Durability: a row is appended with a single write(2), so a process killed at any moment
// leaves whole lines and at most one torn last line. Opening the log reads it back, checks
// every line's checksum, asks the caller whether to keep each intact row (a duplicate, a row
// of another study), and repairs the file when anything was dropped: the header and the kept
// rows are written to a temporary file renamed over the log, so the next append starts on a
// whole line and a reader never sees the repair half done. The repaired file holds exactly the
// bytes the uninterrupted writer would have written up to its last kept row.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace dta {

class ResultsLog {
 public:
  // What a corrupt line (torn, bad checksum) or a row `accept` rejects does to the rows after it.
  enum class BadLine {
    Drop,     // only it is dropped: rows are keyed, so a dropped one is simply redone
    CutHere,  // it and every line after it are dropped: row k answers the k-th request, so
              // nothing after a gap can be used
  };
  // Whether to keep an intact row (its text without the checksum; `line` counts from 1, the
  // header). Called in file order, once per row, only while the log is opened.
  using Accept = std::function<bool(std::string_view row, int line)>;
  // The error message for a log whose first line is `first_line` instead of the header.
  using Mismatch = std::function<std::string(std::string_view first_line)>;

  // Opens the log at `path`, creating it with `header` (one line, no line break) if it is
  // missing or empty, and repairing it as above; throws dta::Error(mismatch(first line)) for a
  // log of another header and dta::Error naming the path on I/O errors.
  ResultsLog(std::string path, std::string header, BadLine bad, const Accept& accept, const Mismatch& mismatch);
  ~ResultsLog();  // closes quietly; call close() to see an error
  ResultsLog(const ResultsLog&) = delete;
  ResultsLog& operator=(const ResultsLog&) = delete;

  const std::string& path() const { return path_; }
  bool existed() const { return existed_; }       // the file was there before this open
  std::size_t kept() const { return kept_; }      // rows read back and kept
  std::size_t dropped() const { return dropped_; } // torn, corrupt or rejected lines dropped on opening

  // Appends one row (no line break in it) and its checksum with one write(2); safe to call
  // from several threads at once.
  void append(std::string_view row) const;
  // fdatasync: the rows appended so far survive a power loss
  void sync() const;
  // closes the descriptor; throws dta::Error if the system reports a failed write
  void close();

  // the line the log holds for `row`: "row,checksum\n"
  static std::string line(std::string_view row);

 private:
  std::string path_;
  int fd_ = -1;
  bool existed_ = false;
  std::size_t kept_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace dta
