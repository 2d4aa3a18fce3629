// A test fixture, never linked into dta: preloaded (LD_PRELOAD) into the real `dta` binary by
// the kill-and-resume tests, it sends the process SIGKILL at a point defined by the program's
// progress instead of by wall time, so that every kill lands where it was aimed on any machine
// and under any load. The program itself has no test-only code path: the shim sits between it
// and libc's write(2) and rename(2).
//
// Environment (all optional; without KILL_AT_WRITE or KILL_AT_RENAME the shim passes through):
//   KILL_AT_WRITE=NAMES        colon-separated fnmatch patterns of a file's base name (the name
//                              an open descriptor's /proc/self/fd link points to)
//   KILL_AT_WRITE_AFTER=K      let K write calls to such files through; kill at the next one
//   KILL_AT_TORN=R             (with KILL_AT_WRITE) before the kill, write 1 + R % (n - 1) of
//                              that call's n bytes: a torn line at a chosen offset inside it, as a
//                              kill in the middle of the write would leave; unset or negative:
//                              the call writes nothing
//   KILL_AT_RENAME=NAMES       colon-separated fnmatch patterns of a rename's target base name
//   KILL_AT_RENAME_AFTER=N     let N such renames through; kill just before the next one
// Writers of the results logs issue one write(2) per line, so "K writes" is "K whole lines".
#include <dlfcn.h>
#include <fnmatch.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

using WriteFn = ssize_t (*)(int, const void*, size_t);
using RenameFn = int (*)(const char*, const char*);

struct KillPoint {
  const char* patterns = nullptr;  // null: this kind of kill is off
  long after = -1;                 // calls let through before the kill
  std::atomic<long> seen{0};
};

KillPoint g_write;
KillPoint g_rename;
long g_torn = -1;

long env_long(const char* name, long fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  return *end == '\0' ? x : fallback;
}

__attribute__((constructor)) void read_environment() {
  g_write.patterns = std::getenv("KILL_AT_WRITE");
  g_write.after = env_long("KILL_AT_WRITE_AFTER", 0);
  g_torn = env_long("KILL_AT_TORN", -1);
  g_rename.patterns = std::getenv("KILL_AT_RENAME");
  g_rename.after = env_long("KILL_AT_RENAME_AFTER", 0);
  // the variables are for this process only, not for anything it starts
  unsetenv("LD_PRELOAD");
}

WriteFn real_write() {
  static const auto fn = reinterpret_cast<WriteFn>(dlsym(RTLD_NEXT, "write"));
  return fn;
}

RenameFn real_rename() {
  static const auto fn = reinterpret_cast<RenameFn>(dlsym(RTLD_NEXT, "rename"));
  return fn;
}

const char* base_name(const char* path) {
  const char* slash = std::strrchr(path, '/');
  return slash ? slash + 1 : path;
}

// whether NAME matches one of the colon-separated patterns
bool matches(const char* patterns, const char* name) {
  char pattern[PATH_MAX];
  const char* p = patterns;
  for (;;) {
    const char* colon = std::strchr(p, ':');
    const std::size_t len = colon ? static_cast<std::size_t>(colon - p) : std::strlen(p);
    if (len > 0 && len < sizeof pattern) {
      std::memcpy(pattern, p, len);
      pattern[len] = '\0';
      if (fnmatch(pattern, name, 0) == 0) return true;
    }
    if (!colon) return false;
    p = colon + 1;
  }
}

[[noreturn]] void die() {
  kill(getpid(), SIGKILL);
  for (;;) pause();
}

// the calls after the aimed one, on other threads, wait for the kill: nothing lands behind a
// torn line that the aimed kill did not put there
bool reached(KillPoint& point) {
  const long k = point.seen.fetch_add(1);
  if (k > point.after) die();
  return k == point.after;
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buf, size_t n) {
  if (g_write.patterns != nullptr && n > 0) {
    char link[64];
    std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    char path[PATH_MAX];
    const ssize_t len = readlink(link, path, sizeof path - 1);
    if (len > 0) {
      path[len] = '\0';
      if (matches(g_write.patterns, base_name(path)) && reached(g_write)) {
        if (g_torn >= 0 && n > 1) {
          real_write()(fd, buf, 1 + static_cast<size_t>(g_torn) % (n - 1));
        }
        die();
      }
    }
  }
  return real_write()(fd, buf, n);
}

extern "C" int rename(const char* from, const char* to) {
  if (g_rename.patterns != nullptr && matches(g_rename.patterns, base_name(to)) && reached(g_rename)) die();
  return real_rename()(from, to);
}
