// Sequential single-item auctions (`ssi`) for time-extended allocation (docs/model.md#allocators-beyond-the-study).
//
// A central auctioneer auctions every task once it knows of it, one auction at a time in the
// order it learnt of them (task id order within a cycle): it calls for proposals to every robot
// present (cycle c), each working robot that suits the task bids in its decision of cycle c the
// marginal cost of inserting the task into its bundle (its route of awarded tasks, from where it
// stands, at the cheapest place: the increase of the route's length), provided the longer route
// stays within its energy; at the auctioneer's step of cycle c + 1 the lowest bid wins (ties:
// the lower robot id), the winner inserts the task at that cheapest place, and the next auction
// opens. A robot executes its bundle in order (its target is the first task; no pre-emption).
// A task nobody bid on is auctioned again when a robot enters; the tasks of a robot that fails
// are auctioned again (the auctioneer learns of the failure, as the planner of sim/planner.h).
// D_max does not apply (bids are route costs, not utilities).
//
// Messages (each delivery to one recipient counts 1):
//   call_for_proposals  auctioneer -> every robot present (failed ones too; they do not bid)
//   bid                 robot -> auctioneer, the marginal cost in Message::utility (distance)
//   award               auctioneer -> the winner
//   completion_report   robot -> auctioneer
//   task_announce       robot -> auctioneer (a generated task); task_relay likewise (transmitted)
// Parameters: none beyond SimOptions (endurance, speeds). The auctioneer's address is
// Party::Planner.
// Reference: S. Koenig, C. Tovey, M. Lagoudakis et al., "The power of sequential single-item
// auctions for agent coordination", AAAI 2006; M. G. Lagoudakis et al., "Auction-based
// multi-robot routing", RSS 2005.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "sim/coordinators.h"
#include "sim/robot_api.h"

namespace dta {

class Auctioneer final : public Coordinator {
 public:
  void task_appears(const TaskInfo& task, int cycle, Outbox& out) override;
  void robot_enters(RobotId robot, int cycle, Outbox& out) override;
  void robot_fails(RobotId robot, int cycle, Outbox& out) override;
  void receive(const Message& message, int cycle, Outbox& out) override;
  bool act(int cycle, Outbox& out) override;
  std::optional<int> next_wakeup(int cycle) const override;

 private:
  struct Held {
    TaskInfo task;
    RobotId robot;
  };
  struct BidEntry {
    RobotId robot;
    double cost = 0.0;
  };
  void enqueue(const TaskInfo& task);
  bool known(TaskId id) const;

  std::deque<TaskInfo> queue_;          // waiting for their auction, in arrival order
  std::optional<TaskInfo> open_;        // the auction open now
  std::vector<BidEntry> bids_;          // its bids
  std::vector<TaskInfo> unsold_;        // nobody bid: auctioned again when a robot enters
  std::vector<Held> held_;              // awarded, not reported complete
  std::vector<TaskId> done_;            // reported complete, by id
};

// the robot side: bids marginal insertion costs, keeps its bundle, executes it in order
std::unique_ptr<RobotAgent> make_ssi_agent(const AgentConfig& config);

// the cheapest insertion of `task` into the route start -> bundle[0] -> bundle[1] ...: the place
// (0 = first) and the increase of the route's length
struct Insertion {
  std::size_t place = 0;
  double cost = 0.0;
};
Insertion cheapest_insertion(Vec2 start, const std::vector<TaskInfo>& bundle, Vec2 task);
// the length of start -> bundle[0] -> ...
double route_length(Vec2 start, const std::vector<TaskInfo>& bundle);

}  // namespace dta
