#include "model/results_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "model/error.h"
#include "model/file_io.h"
#include "model/hash.h"

namespace dta {

std::string ResultsLog::line(std::string_view row) {
  std::string l(row);
  l += ',';
  l += hex64(fnv1a(row));
  l += '\n';
  return l;
}

ResultsLog::ResultsLog(std::string path, std::string header, BadLine bad, const Accept& accept,
                       const Mismatch& mismatch)
    : path_(std::move(path)) {
  // a log that exists but cannot be read is an error, never a new log written over it
  std::string text;
  existed_ = std::filesystem::exists(path_);
  if (existed_) text = read_file_text(path_);
  // the header and the kept rows: what the file must hold after the repair
  std::string kept_text = header + "\n";
  bool repair = !existed_;
  const std::size_t first_end = text.find('\n');
  if (first_end == std::string::npos) {
    // a new or empty file, or a torn header: nothing was finished
    repair = true;
  } else {
    if (std::string_view(text).substr(0, first_end) != header) {
      throw Error(mismatch(std::string_view(text).substr(0, first_end)));
    }
    std::size_t pos = first_end + 1;
    int line_no = 1;
    while (pos < text.size()) {
      ++line_no;
      const std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) {
        // the torn last line of a killed writer
        ++dropped_;
        repair = true;
        break;
      }
      const std::string_view l(text.data() + pos, end - pos);
      pos = end + 1;
      const std::size_t comma = l.rfind(',');
      const bool intact = comma != std::string_view::npos && l.size() - comma - 1 == 16 &&
                          hex64(fnv1a(l.substr(0, comma))) == l.substr(comma + 1);
      if (intact && accept(l.substr(0, comma), line_no)) {
        kept_text.append(l.data(), l.size());
        kept_text += '\n';
        ++kept_;
        continue;
      }
      ++dropped_;
      repair = true;
      if (bad == BadLine::CutHere) {
        // every line after it goes too
        for (std::size_t p = pos; p < text.size();) {
          const std::size_t e = text.find('\n', p);
          ++dropped_;
          if (e == std::string::npos) break;
          p = e + 1;
        }
        break;
      }
    }
  }
  if (repair) write_file_atomically(path_, kept_text);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw Error(path_ + ": cannot open for appending: " + std::strerror(errno));
}

ResultsLog::~ResultsLog() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsLog::append(std::string_view row) const { write_all(fd_, line(row), path_); }

void ResultsLog::sync() const { ::fdatasync(fd_); }

void ResultsLog::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw Error(path_ + ": cannot close: " + std::strerror(errno));
}

}  // namespace dta
