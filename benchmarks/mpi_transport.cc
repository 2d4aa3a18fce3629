#include "benchmarks/mpi_transport.h"

#include <dlfcn.h>
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "benchmarks/mpi_plugin_api.h"
#include "model/error.h"

namespace dta {

namespace {

// the plugin's functions, found by name
struct PluginApi {
  int (*api_version)() = nullptr;
  int (*init)(int*, int*) = nullptr;
  int (*send)(int, const char*, long long) = nullptr;
  int (*probe)(int*, long long*) = nullptr;
  int (*recv)(int, char*, long long) = nullptr;
  int (*finalize)() = nullptr;
  void (*abort)(int) = nullptr;
  const char* (*error)() = nullptr;
};

template <typename F>
void find_symbol(void* handle, const char* name, F& slot, const std::string& path) {
  void* p = ::dlsym(handle, name);
  if (p == nullptr) throw Error(path + ": not a dta MPI plugin (no " + name + ")");
  slot = reinterpret_cast<F>(p);
}

class MpiTransport final : public Transport {
 public:
  MpiTransport(PluginApi api, int rank, int size) : api_(api), rank_(rank), size_(size) {}
  ~MpiTransport() override { api_.finalize(); }  // the plugin stays loaded: MPI is not unloadable
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void send(int to, std::string_view bytes) override {
    if (api_.send(to, bytes.data(), static_cast<long long>(bytes.size())) != 0)
      failed("sending to rank " + std::to_string(to));
  }
  std::optional<TransportMessage> receive(std::chrono::milliseconds wait) override {
    // polls, so a waiting rank leaves the processor to the ranks that compute: a few yields,
    // then sleeps that double from 10 us to 1 ms
    const auto deadline = std::chrono::steady_clock::now() + wait;
    auto pause = std::chrono::microseconds(10);
    for (int polls = 0;; ++polls) {
      int from = -1;
      long long len = 0;
      const int rc = api_.probe(&from, &len);
      if (rc < 0) failed("waiting for a message");
      if (rc == 1) {
        TransportMessage m{from, std::string(static_cast<std::size_t>(len), '\0')};
        if (api_.recv(from, m.bytes.data(), len) != 0)
          failed("receiving from rank " + std::to_string(from));
        return m;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      if (polls < 100) {
        sched_yield();
      } else {
        std::this_thread::sleep_for(pause);
        pause = std::min(pause * 2, std::chrono::microseconds(1000));
      }
    }
  }

 private:
  [[noreturn]] void failed(const std::string& what) const {
    throw Error("MPI rank " + std::to_string(rank_) + ": " + what + ": " + api_.error());
  }
  PluginApi api_;
  int rank_, size_;
};

// the text SIGTERM prints: set once, before the handler is installed
char sigterm_text[1024];
std::size_t sigterm_length = 0;

extern "C" void on_sigterm(int /*signal*/) {
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, sigterm_text, sigterm_length);
  ::_exit(143);
}

}  // namespace

void print_on_sigterm(const std::string& message) {
  sigterm_length = std::min(message.size(), sizeof sigterm_text);
  std::copy_n(message.data(), sigterm_length, sigterm_text);
  struct sigaction action {};
  action.sa_handler = on_sigterm;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGTERM, &action, nullptr);
}

LauncherInfo launcher_from_env() {
  LauncherInfo info;
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* v = std::getenv(name);
    if (v == nullptr) continue;
    const std::string_view text(v);
    int size = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), size);
    if (ec != std::errc() || end != text.data() + text.size() || size < 1) {
      throw Error(std::string("the MPI launcher's ") + name + " is '" + v +
                  "', not a number of ranks >= 1");
    }
    return LauncherInfo{true, size, std::string(name) + "=" + v};
  }
  for (const char* name : {"PMI_RANK", "PMIX_RANK"}) {
    if (const char* v = std::getenv(name))
      return LauncherInfo{true, -1, std::string(name) + "=" + v};
  }
  return info;
}

std::string mpi_plugin_path() {
  if (const char* p = std::getenv("DTA_MPI_PLUGIN"); p != nullptr && *p != '\0') return p;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "libdta_mpi.so";
  return (self.parent_path() / "libdta_mpi.so").string();
}

std::unique_ptr<Transport> open_mpi_transport(bool forced) {
  const LauncherInfo launcher = launcher_from_env();
  if (!launcher.launched && !forced) return nullptr;
  const std::string path = mpi_plugin_path();
  // global symbols: Open MPI loads components of its own that resolve against libmpi. Deep
  // binding: the plugin's MPI_* calls go to its libmpi, not to the MPI stand-ins of the
  // sequential MUMPS that Ipopt brings into the program (its MPI_Comm_rank always says 0).
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_DEEPBIND);
  if (handle == nullptr) {
    if (!forced && launcher.size == 1) return nullptr;  // a job of one rank is one process
    const char* why = ::dlerror();
    throw Error(std::string(forced ? "--mpi"
                                   : "running under an MPI launcher (" + launcher.variable + ")") +
                ", but the MPI plugin " + path + " cannot be loaded (" +
                (why ? why : "unknown reason") +
                "); build dta with MPI (Debian: libopenmpi-dev) so libdta_mpi.so is built next to "
                "it, point "
                "DTA_MPI_PLUGIN at it, or run without the launcher");
  }
  PluginApi api;
  find_symbol(handle, "dta_mpi_api_version", api.api_version, path);
  if (api.api_version() != DTA_MPI_API_VERSION) {
    throw Error(path + ": MPI plugin interface " + std::to_string(api.api_version()) +
                ", this dta needs " + std::to_string(DTA_MPI_API_VERSION) +
                "; rebuild it with this dta");
  }
  find_symbol(handle, "dta_mpi_init", api.init, path);
  find_symbol(handle, "dta_mpi_send", api.send, path);
  find_symbol(handle, "dta_mpi_probe", api.probe, path);
  find_symbol(handle, "dta_mpi_recv", api.recv, path);
  find_symbol(handle, "dta_mpi_finalize", api.finalize, path);
  find_symbol(handle, "dta_mpi_abort", api.abort, path);
  find_symbol(handle, "dta_mpi_error", api.error, path);
  int rank = -1, size = 0;
  if (api.init(&rank, &size) != 0) throw Error(path + ": starting MPI failed: " + api.error());
  return std::make_unique<MpiTransport>(api, rank, size);
}

}  // namespace dta
