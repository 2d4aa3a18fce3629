// Whole-file reads and crash-safe writes shared by every layer: readers never see half a
// file, and errors name the path and the reason.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dta {

// The whole file at `path`; throws dta::Error "path: cannot open file: <reason>" or
// "path: cannot read: <reason>" (a folder, an I/O error) rather than returning a short text.
std::string read_file_text(const std::string& path);

// the largest input file the readers of scenarios, configurations and solver instances take
constexpr std::size_t kMaxInputBytes = std::size_t{1} << 30;  // 1 GiB

// An input file of text (a scenario, a configuration, a solver instance): `-` reads standard
// input. Stops reading, with dta::Error "NAME:LINE:COLUMN: byte 0x00 (NUL): not a text file" or
// "NAME: larger than the input limit of 1 GiB", at the first NUL byte or past the limit, so an
// endless or binary stream (/dev/zero, a device) ends with an error instead of filling memory.
// NAME is input_name(path); `max_bytes` lowers the limit (tests).
std::string read_input_text(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// how errors name an input: the path, or "<stdin>" for `-`
std::string input_name(const std::string& path);

// Writes `text` to `path` atomically (a temporary file in the same folder, then rename), so a
// reader never sees half a file; `durable` also fsyncs it before the rename (power loss). The
// temporary file is unnamed (O_TMPFILE) until just before the rename, so a writer killed
// meanwhile leaves nothing; where the file system cannot, it is `path.tmpPID`, and a stale one
// of a dead process is removed by the next write of `path`. A symbolic link is followed (the
// file it names is replaced); a device or pipe such as /dev/full or /dev/stdout is written in
// place.
void write_file_atomically(const std::string& path, std::string_view text, bool durable = true);

// Writes all of `text` to the open descriptor `fd`, retrying short writes and EINTR (with
// O_APPEND one call keeps a line whole); throws dta::Error "path: cannot write: <reason>".
void write_all(int fd, std::string_view text, const std::string& path);

// A file a command reads or writes, with what names it in messages ("--out", "the scenario file").
struct NamedPath {
  std::string what;
  std::string path;
};

// Refuses a command whose outputs would overwrite one of its inputs or each other: throws
// dta::Error "--out s.txt is the scenario file s.txt; write the output elsewhere" (or "... is
// also --trace ...") before anything is written. Two paths are the same file when they name one
// existing regular file (device and inode, so links and other spellings count), or, for a file
// not there yet, when their absolute, normalised forms agree. Standard input and output (`-`)
// and files that are not regular (devices, pipes: /dev/null may take several outputs) are never
// the same as anything.
void check_distinct_files(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs);

// Makes the folder `dir` and its parents if missing; throws dta::Error
// "dir: cannot create the folder: <reason>" (a path that cannot be a folder).
void make_output_folder(const std::string& dir);

}  // namespace dta
