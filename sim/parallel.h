// Runs one body on a number of worker threads and waits for all of them.
//
// In normal builds the workers are oneTBB tasks in an arena of that many threads. Under the
// thread sanitizer they are plain std::threads instead: Debian's libtbb is not built with
// -fsanitize=thread, so the sanitizer cannot see its synchronisation and reports TBB's own
// hand-offs (task nodes, the wait context, the ranges) as races. With std::thread every
// hand-off is one it sees, so what it reports is a race of ours. The bodies and what they
// share are the same in both builds.
//
// Usage:
//   std::atomic<std::size_t> next{0};
//   run_workers(threads, [&](int /*worker*/) {
//     for (std::size_t i; (i = next.fetch_add(1)) < n;) out[i] = work(i);
//   });
// The first exception thrown by a body is rethrown once every worker has stopped.
//
// parallel_for(count, threads, f) is that loop: every study (bench, gap, hardness online,
// run, tune) runs its jobs through it, so they share one pool and one error rule.
#pragma once

#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dta {

// the workers a call with `threads` runs on: threads, or for threads <= 0 the concurrency oneTBB
// sees (the cores this process may use); what progress and summary lines report
inline int worker_count(int threads) { return threads > 0 ? threads : tbb::info::default_concurrency(); }

// threads <= 0: the machine's concurrency
template <class Body>
void run_workers(int threads, Body&& body) {
  const int n = worker_count(threads);
#if defined(__SANITIZE_THREAD__)
  std::mutex mu;
  std::exception_ptr first;
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(n));
  for (int w = 0; w < n; ++w) {
    workers.emplace_back([&, w] {
      try {
        body(w);
      } catch (...) {
        const std::lock_guard lock(mu);
        if (!first) first = std::current_exception();
      }
    });
  }
  for (std::thread& t : workers) t.join();
  if (first) std::rethrow_exception(first);
#else
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(n));
  tbb::task_arena arena(n);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, n, 1),
        [&](const tbb::blocked_range<int>& r) {
          for (int w = r.begin(); w != r.end(); ++w) body(w);
        },
        tbb::simple_partitioner());
  });
#endif
}

// Calls f(i) for every i in [0, count) on min(threads, count) workers (threads <= 0: the
// machine's concurrency), each taking the next index until none is left, so results placed at
// their index do not depend on the thread count. Once a call throws, no worker takes another
// index, and the first exception is rethrown when all have stopped.
template <class F>
void parallel_for(std::size_t count, int threads, F&& f) {
  if (count == 0) return;
  const int n = worker_count(threads);
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(n), count));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  run_workers(workers, [&](int /*worker*/) {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count) break;
      try {
        f(i);
      } catch (...) {
        failed = true;
        throw;
      }
    }
  });
}

}  // namespace dta
