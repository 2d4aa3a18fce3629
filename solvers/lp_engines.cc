// The loader of the LP-engines plugin (solvers/lp_engines.h).
#include "solvers/lp_engines.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "model/error.h"

#ifndef DTA_LP_ENGINES_BUILD_DIR
#define DTA_LP_ENGINES_BUILD_DIR ""
#endif

namespace dta::solvers::lp_plugin {
namespace {

constexpr const char* kFileName = "libdta_lp_engines.so";

// the folder part of a path ("" when it has none)
std::string folder_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

// the places to look, in order: beside the program, beside the object holding this code (the
// Python module, say), the build folder; each once
std::vector<std::string> candidate_folders() {
  std::vector<std::string> folders;
  auto add = [&](const std::string& folder) {
    if (folder.empty()) return;
    for (const std::string& f : folders) {
      if (f == folder) return;
    }
    folders.push_back(folder);
  };
  std::vector<char> buffer(4096);
  const ssize_t length = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (length > 0) add(folder_of(std::string(buffer.data(), static_cast<std::size_t>(length))));
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&candidate_folders), &info) != 0 &&
      info.dli_fname != nullptr) {
    add(folder_of(info.dli_fname));
  }
  add(DTA_LP_ENGINES_BUILD_DIR);
  return folders;
}

const Engines& load() {
  std::vector<std::string> paths;
  // $DTA_LP_ENGINES, when set, is the only place tried
  if (const char* forced = std::getenv("DTA_LP_ENGINES"); forced != nullptr && *forced != '\0') {
    paths.emplace_back(forced);
  } else {
    for (const std::string& folder : candidate_folders()) paths.push_back(folder + "/" + kFileName);
  }
  std::string tried;
  for (const std::string& path : paths) {
    if (access(path.c_str(), F_OK) != 0) {
      tried += (tried.empty() ? "" : ", ") + path + " (no such file)";
      continue;
    }
    // never closed: the engines live until the program ends
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      throw Error("cannot load the LP engines (Ipopt, Clp) from " + path + ": " +
                  (why != nullptr ? why : "unknown error"));
    }
    void* symbol = dlsym(handle, kEntryPoint);
    if (symbol == nullptr)
      throw Error("cannot load the LP engines: " + path + " has no entry point " + kEntryPoint);
    const Engines* engines = reinterpret_cast<EntryPoint>(symbol)(kAbiVersion);
    if (engines == nullptr) {
      throw Error("cannot load the LP engines: " + path +
                  " was built for another version of dta (interface " +
                  std::to_string(kAbiVersion) + " expected)");
    }
    return *engines;
  }
  throw Error(std::string("cannot find the LP engines (Ipopt, Clp), ") + kFileName +
              ", which LP bounds and column generation need; tried " + tried);
}

}  // namespace

const Engines& engines() {
  // a failed load throws, and the next call tries again (a static's initialisation that throws
  // is retried)
  static const Engines& loaded = load();
  return loaded;
}

}  // namespace dta::solvers::lp_plugin
