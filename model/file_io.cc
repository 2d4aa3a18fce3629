#include "model/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include "model/error.h"

namespace dta {

void write_all(int fd, std::string_view text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path + ": cannot write: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

void make_output_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
}

namespace {

// Everything `fd` holds, read in blocks. `text_only`: a NUL byte is an error placed by line and
// column as the parsers place theirs, and past `max_bytes` the read stops with an error.
std::string read_descriptor(int fd, const std::string& name, std::size_t max_bytes, bool text_only) {
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) throw Error(name + ": cannot read: is a folder, not a file");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(name + ": cannot read: " + std::strerror(errno));
    const std::size_t got = static_cast<std::size_t>(n);
    if (text_only) {
      if (const void* nul = std::memchr(buffer, '\0', got)) {
        text.append(buffer, static_cast<std::size_t>(static_cast<const char*>(nul) - buffer));
        const std::size_t line_start = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
        const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
        throw Error(name + ":" + std::to_string(line) + ":" + std::to_string(text.size() - line_start + 1) +
                    ": byte 0x00 (NUL): not a text file");
      }
      if (text.size() + got > max_bytes) {
        throw Error(name + ": larger than the input limit of " +
                    (max_bytes == kMaxInputBytes ? std::string("1 GiB") : std::to_string(max_bytes) + " bytes"));
      }
    }
    text.append(buffer, got);
  }
  return text;
}

// closes a descriptor this process opened when the read ends, by return or by error
struct OwnedDescriptor {
  int fd;
  bool owned;
  ~OwnedDescriptor() {
    if (owned) ::close(fd);
  }
};

}  // namespace

std::string read_file_text(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open file: " + std::strerror(errno));
  const OwnedDescriptor closer{fd, true};
  return read_descriptor(fd, path, 0, false);
}

std::string input_name(const std::string& path) { return path == "-" ? std::string("<stdin>") : path; }

std::string read_input_text(const std::string& path, std::size_t max_bytes) {
  const std::string name = input_name(path);
  const bool standard_input = path == "-";
  const int fd = standard_input ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(name + ": cannot open file: " + std::strerror(errno));
  const OwnedDescriptor closer{fd, !standard_input};
  return read_descriptor(fd, name, max_bytes, true);
}

namespace {

// removes the temporary files `NAME.tmpPID` beside `path` that a killed writer left (its
// process no longer exists); a live writer's file is left alone
void remove_stale_temporaries(const std::filesystem::path& path) {
  const std::string prefix = path.filename().string() + ".tmp";
  std::error_code ec;
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const auto pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) ::unlink(it->path().c_str());
  }
}

// writes `text` into an unnamed file of the folder of `path` (O_TMPFILE), then names it and
// renames it over `path`: a writer killed before the rename leaves nothing behind. False when
// the file system cannot make unnamed files (the caller then uses a named temporary file).
bool write_unnamed_then_rename(const std::string& path, std::string_view text, bool durable) {
#ifdef O_TMPFILE
  const std::filesystem::path p(path);
  const std::string folder = p.has_parent_path() ? p.parent_path().string() : std::string(".");
  const int fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  write_all(fd, text, path);
  if (durable && ::fsync(fd) != 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  // the name exists only between these two calls
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  ::unlink(tmp.c_str());
  if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) return false;
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(path + ": cannot rename into place: " + why);
  }
  return true;
#else
  (void)path;
  (void)text;
  (void)durable;
  return false;
#endif
}

}  // namespace

void write_file_atomically(const std::string& path_in, std::string_view text, bool durable) {
  // a symbolic link (/dev/stdout, a user's link) is followed: the rename replaces the file it
  // points to, never the link
  std::string path = path_in;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    std::error_code ec;
    const std::filesystem::path target = std::filesystem::canonical(path, ec);
    if (!ec) path = target.string();
  }
  // a device or pipe (/dev/stdout, /dev/full) is written in place: a temporary file renamed
  // over it would replace the device itself
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw Error(path + ": cannot write: is a folder");
    const int dev = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (dev < 0) throw Error(path + ": cannot write: " + std::strerror(errno));
    try {
      write_all(dev, text, path);
    } catch (const Error&) {
      ::close(dev);
      throw;
    }
    if (::close(dev) != 0) throw Error(path + ": cannot write: " + std::strerror(errno));
    return;
  }
  remove_stale_temporaries(path);
  if (write_unnamed_then_rename(path, text, durable)) return;
  // a named temporary file, renamed into place (a kill before the rename leaves it behind, for
  // the next write of the same file to remove)
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  try {
    write_all(fd, text, path);
  } catch (const Error&) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if ((durable && ::fsync(fd) != 0) || ::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw Error(path + ": cannot write: " + std::strerror(errno));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(path + ": cannot rename into place: " + why);
  }
}

namespace {

// What identifies a file for check_distinct_files; nullopt: never the same as another.
struct FileIdentity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string normal;  // absolute, normalised path (a file not there yet)
  bool operator==(const FileIdentity& o) const {
    return exists == o.exists && (exists ? device == o.device && inode == o.inode : normal == o.normal);
  }
};

std::optional<FileIdentity> identity_of(const std::string& path) {
  if (path.empty() || path == "-") return std::nullopt;
  FileIdentity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) return std::nullopt;
    id.exists = true;
    id.device = st.st_dev;
    id.inode = st.st_ino;
    return id;
  }
  std::error_code ec;
  const std::filesystem::path normal = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  id.normal = ec ? std::filesystem::absolute(path).lexically_normal().string() : normal.string();
  return id;
}

}  // namespace

void check_distinct_files(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  std::vector<std::optional<FileIdentity>> in_ids, out_ids;
  for (const NamedPath& p : inputs) in_ids.push_back(identity_of(p.path));
  for (const NamedPath& p : outputs) out_ids.push_back(identity_of(p.path));
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    if (!out_ids[o]) continue;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (in_ids[i] && *in_ids[i] == *out_ids[o]) {
        throw Error(outputs[o].what + " " + outputs[o].path + " is " + inputs[i].what + " " + inputs[i].path +
                    "; write the output elsewhere");
      }
    }
    for (std::size_t p = 0; p < o; ++p) {
      if (out_ids[p] && *out_ids[p] == *out_ids[o]) {
        throw Error(outputs[o].what + " " + outputs[o].path + " is also " + outputs[p].what + " " + outputs[p].path +
                    "; give each output its own file");
      }
    }
  }
}

}  // namespace dta
