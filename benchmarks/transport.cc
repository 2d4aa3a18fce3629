#include "benchmarks/transport.h"

#include "model/error.h"

namespace dta {

TransportMessage receive_blocking(Transport& transport) {
  for (;;) {
    if (std::optional<TransportMessage> m = transport.receive(std::chrono::milliseconds(1000)))
      return std::move(*m);
  }
}

class ThreadTransport final : public Transport {
 public:
  ThreadTransport(ThreadTransportHub& hub, int rank) : hub_(hub), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return hub_.size(); }
  void send(int to, std::string_view bytes) override {
    if (to < 0 || to >= size()) {
      throw Error("transport: rank " + std::to_string(rank_) + " sends to rank " +
                  std::to_string(to) + " of " + std::to_string(size()));
    }
    ThreadTransportHub::Box& box = *hub_.boxes_[static_cast<std::size_t>(to)];
    {
      const std::lock_guard lock(box.mu);
      box.queue.push_back(TransportMessage{rank_, std::string(bytes)});
    }
    box.cv.notify_one();
  }
  std::optional<TransportMessage> receive(std::chrono::milliseconds wait) override {
    ThreadTransportHub::Box& box = *hub_.boxes_[static_cast<std::size_t>(rank_)];
    std::unique_lock lock(box.mu);
    if (!box.cv.wait_for(lock, wait, [&] { return !box.queue.empty(); })) return std::nullopt;
    TransportMessage m = std::move(box.queue.front());
    box.queue.pop_front();
    return m;
  }

 private:
  ThreadTransportHub& hub_;
  int rank_;
};

ThreadTransportHub::ThreadTransportHub(int size) {
  if (size < 1)
    throw Error("transport: a job needs at least one rank, got " + std::to_string(size));
  for (int r = 0; r < size; ++r) boxes_.push_back(std::make_unique<Box>());
}

std::unique_ptr<Transport> ThreadTransportHub::endpoint(int rank) {
  if (rank < 0 || rank >= size()) {
    throw Error("transport: rank " + std::to_string(rank) + " out of range 0.." +
                std::to_string(size() - 1));
  }
  return std::make_unique<ThreadTransport>(*this, rank);
}

}  // namespace dta
