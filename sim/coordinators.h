// The central parties of the allocators, apart from the robots: the task broadcaster (UF, RS,
// KS) and the CNP contractor (docs/model.md#contract-net-protocol-cnp, #messages). They see scenario steps (a task appears, a robot
// enters) and the messages addressed to them, and send through an Outbox.
#pragma once

#include <optional>
#include <vector>

#include "sim/message.h"

namespace dta {

class Coordinator {
 public:
  virtual ~Coordinator() = default;
  // a task appears in the world (an `appears` step)
  virtual void task_appears(const TaskInfo& task, int cycle, Outbox& out) = 0;
  // a robot enters (an `enters` step)
  virtual void robot_enters(RobotId robot, int cycle, Outbox& out) = 0;
  // a robot fails (a `fails` step); only the central planner cares
  virtual void robot_fails(RobotId, int, Outbox&) {}
  // a message addressed to it
  virtual void receive(const Message& message, int cycle, Outbox& out) = 0;
  // step 2 of docs/model.md#one-cycle. Returns true when it sent messages whose answers it needs within this
  // cycle: the caller delivers them and calls act again, until it returns false.
  virtual bool act(int cycle, Outbox& out) = 0;
  // the next cycle > cycle at which act may send messages unprompted; nullopt if none
  virtual std::optional<int> next_wakeup(int cycle) const = 0;
};

// UF, RS, KS: announces appearing tasks to every robot present, gives an entering robot every
// task it believes active, and learns of completions, generated and relayed tasks.
class Broadcaster final : public Coordinator {
 public:
  void task_appears(const TaskInfo& task, int cycle, Outbox& out) override;
  void robot_enters(RobotId robot, int cycle, Outbox& out) override;
  void receive(const Message& message, int cycle, Outbox& out) override;
  bool act(int, Outbox&) override { return false; }
  std::optional<int> next_wakeup(int) const override { return std::nullopt; }

 private:
  void add(const TaskInfo& task);
  std::vector<TaskInfo> active_;  // what it believes active, by id
};

struct ContractorOptions {
  int auction_period = 10;      // cycles an auction stays open, >= 1
  int completion_timeout = 0;   // cycles after a begin before re-auctioning; 0 = never
  int reopen_limit = -1;        // times an auction nobody took opens again; -1 = no limit
};

// CNP: one auction per task; calls for proposals to every robot present, bids during the
// period, awards at the close in task id order, re-opening when nobody takes it (at most
// reopen_limit times, then the task is given up).
class Contractor final : public Coordinator {
 public:
  explicit Contractor(const ContractorOptions& options) : options_(options) {}
  void task_appears(const TaskInfo& task, int cycle, Outbox& out) override;
  void robot_enters(RobotId robot, int cycle, Outbox& out) override;
  void receive(const Message& message, int cycle, Outbox& out) override;
  bool act(int cycle, Outbox& out) override;
  std::optional<int> next_wakeup(int cycle) const override;

  // auctions opened so far (first openings and re-openings)
  int openings() const { return openings_; }

 private:
  struct BidEntry {
    RobotId robot;
    double utility = 0.0;
  };
  struct Auction {
    TaskInfo task;
    int deadline = 0;             // the cycle it closes
    std::vector<BidEntry> bids;   // of this opening
    int reopens = 0;              // times it opened again after nobody took it
  };
  struct Held {
    TaskId task;
    RobotId robot;
    int since = 0;  // the cycle it was begun
    TaskInfo info;
  };

  void open(const TaskInfo& task, int cycle, Outbox& out);
  void reopen(Auction& auction, int cycle, Outbox& out);
  Auction* find(TaskId id);

  ContractorOptions options_;
  std::vector<Auction> auctions_;  // open, by task id
  std::vector<Held> held_;         // begun and not reported complete
  std::vector<TaskId> done_;       // reported complete, by id
  int openings_ = 0;

  // settling the auctions that close in this cycle, one award at a time
  bool settling_ = false;
  std::vector<TaskId> closing_;    // auctions closing now, by task id
  std::size_t closing_index_ = 0;
  std::vector<BidEntry> ranked_;   // bidders of the auction being settled, best first
  std::size_t ranked_index_ = 0;
  bool awaiting_ = false;          // an award is out
  std::optional<MessageType> answer_;
};

}  // namespace dta
