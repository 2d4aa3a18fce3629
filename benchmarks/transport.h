// How the ranks of a distributed study talk: byte messages between numbered ranks
// (docs/model.md#distributed-runs). The harness's coordinator (benchmarks/harness.h) speaks
// through this interface only, so it runs the same over MPI (benchmarks/mpi_transport.h, the
// plugin loaded when dta runs under a launcher) and over in-process threads (tests).
//
//   dta::ThreadTransportHub hub(3);                 // ranks 0, 1 and 2 in one process
//   std::unique_ptr<dta::Transport> t1 = hub.endpoint(1);
//   t1->send(0, "hello");
//   std::optional<dta::TransportMessage> m =
//   hub.endpoint(0)->receive(std::chrono::milliseconds(100));
//
// Messages from one rank to another arrive in the order they were sent.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dta {

struct TransportMessage {
  int from = -1;      // the sending rank
  std::string bytes;  // the message as sent
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;  // 0 .. size() - 1; rank 0 coordinates
  virtual int size() const = 0;  // ranks in the job, >= 1
  // Sends `bytes` to rank `to`; throws dta::Error on a failure of the transport.
  virtual void send(int to, std::string_view bytes) = 0;
  // The next message sent to this rank by any rank, waiting at most `wait` for one to come;
  // nullopt when none came in that time. Throws dta::Error on a failure of the transport.
  virtual std::optional<TransportMessage> receive(std::chrono::milliseconds wait) = 0;
};

// The next message, however long it takes.
TransportMessage receive_blocking(Transport& transport);

// In-process ranks: one mailbox per rank, shared by the endpoints of one hub (which must
// outlive them). Each endpoint is used by one thread at a time, like an MPI rank.
class ThreadTransportHub {
 public:
  explicit ThreadTransportHub(int size);  // throws dta::Error if size < 1
  int size() const { return static_cast<int>(boxes_.size()); }
  std::unique_ptr<Transport> endpoint(int rank);  // throws dta::Error if rank is out of range

 private:
  friend class ThreadTransport;
  struct Box {
    std::mutex mu;
    std::condition_variable cv;
    std::deque<TransportMessage> queue;
  };
  std::vector<std::unique_ptr<Box>> boxes_;
};

}  // namespace dta
