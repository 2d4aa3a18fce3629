// Whole-file reads and crash-safe writes shared by every layer: readers never see half a
// file, and errors name the path and the reason.
#pragma once

#include <string>
#include <string_view>

namespace dta {

// The whole file at `path`; throws dta::Error "path: cannot open file: <reason>" or
// "path: cannot read: <reason>" (a folder, an I/O error) rather than returning a short text.
std::string read_file_text(const std::string& path);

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

// Makes the folder `dir` and its parents if missing; throws dta::Error
// "dir: cannot create the folder: <reason>" (a path that cannot be a folder).
void make_output_folder(const std::string& dir);

}  // namespace dta
