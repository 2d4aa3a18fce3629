// The consensus-based bundle algorithm (`cbba`, docs/model.md#allocators-beyond-the-study): decentralised task allocation by
// greedy bundles and consensus on winning bids.
//
// Each robot i keeps, for every task j it knows, the winner z_ij it believes in and the winning
// bid y_ij, a bundle b_i (the tasks it won, in the order it added them, at most L of them) and
// timestamps s_ik (the latest cycle of information from each robot k, direct or relayed).
//   1. bundle phase: while |b_i| < L, append the task of highest marginal score c_ij among those
//      it could win (c_ij > y_ij, equal bids going to the lower robot id); ties: lower task id.
//      Before it, a bundle check (our addition): the bundle is released from the first place n
//      where a task it may win now scores more after b_i1..b_i(n-1) than the task it holds at n.
//      This happens when a claim it had yielded to was withdrawn or lowered after it built: a
//      robot that lost a task releases the tasks it added after it, but the others still believe
//      those (higher) bids until its next message. Without the check such a phantom bid can leave
//      the final assignment unlike sequential greedy's (seen in 1 of 400 generated cases with a
//      binding L); with it every case of the tests agrees.
//   2. consensus phase: on the lists (z_k, y_k, s_k) of a neighbour k, the update / reset /
//      leave rules of Choi et al., Table 1, task by task; a task it lost is released from its
//      bundle together with every task added after it (their claims reset).
// Score: a time-discounted reward along the bundle's path. Appending task j after the bundle's
// last task (reached at cycle tau_b, the route so far of length l_b) scores
//   c_ij = R_ij * lambda^(tau_b + d(last, j) / v_i)        (0 if l_b + d(last, j) > energy)
// with R_ij = w_p P + w_s S + w_r R (the utility of docs/model.md#utility-function without its proximity term; 0 if the robot
// does not suit the task) and lambda = CbbaParams::discount per cycle; tau is absolute (cycles),
// so bids made at different times compare. Appending (no insertion) makes the marginal gains
// diminish: a longer bundle ends later at a point from which j is no nearer than the triangle
// inequality allows, so c_ij[b] >= c_ij[b + more]; hence (Choi et al., Theorem 1) with every
// robot connected CBBA ends in the assignment of centralised sequential greedy on this score,
// within N_min * D rounds (N_min = min(tasks, L * robots), D the network's diameter).
//
// In the simulator (make_cbba_agent) one consensus round is one cycle: in its decision a robot
// takes in the lists received since its last decision, rebuilds its bundle, and sends its lists
// to its neighbours (every robot within SimOptions::comm_range) when a winner or bid of its
// lists changed or a robot came within range since it last sent. It executes its bundle in order
// (its target is the first task; losing it pre-empts). Tasks are learnt as for UF (the
// broadcaster's announcements, generated and transmitted tasks) and from the neighbours' lists;
// completions as for UF (task_completed) and from the lists' done sets. A failure is noticed by
// the robots within range of the failed robot (they void its claims and time-stamp the news, so
// the reset spreads by the rules); the others learn it through them. Re-planning on events is
// the same two phases: a new task is bid for at the next decision, a completion frees a bundle
// slot, an entering robot is a new neighbour.
//
// Messages (each delivery to one recipient counts 1):
//   cbba_bids        robot -> every other robot present within comm range: its winning-bid list
//                    (task, winner, bid), its timestamps and its done set
//   task_announce    robot -> broadcaster and every other robot (a generated task), and the
//                    broadcaster -> every robot present (an appearing task), as UF
//   task_completed   robot -> broadcaster and every other robot, as UF
//   task_relay       robot -> broadcaster (a transmitted task), as UF
// Parameters: SimOptions::cbba_bundle_size (L, default 5), SimOptions::cbba_discount (lambda,
// default 0.99 per cycle).
// Reference: H.-L. Choi, L. Brunet, J. P. How, "Consensus-based decentralized auctions for
// robust task allocation", IEEE Transactions on Robotics 25(4), 2009.
//
//   dta::CbbaState a(RobotId{0}, caps, &utility, dta::CbbaParams{});
//   a.learn(task);
//   a.build(dta::CbbaSelf{position, speed, energy, now});           // phase 1
//   a.merge(RobotId{1}, bids, heard, done);                          // phase 2, per neighbour
//   const std::vector<dta::CbbaItem>& b = a.bundle();
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "model/capability.h"
#include "model/geometry.h"
#include "model/ids.h"
#include "model/utility.h"
#include "sim/message.h"
#include "sim/robot_api.h"

namespace dta {

struct CbbaParams {
  int bundle_size = 5;     // L: tasks a bundle holds at most, >= 1
  double discount = 0.99;  // lambda: per-cycle discount of a task's reward, in (0, 1]
};

// a robot as it bids
struct CbbaSelf {
  Vec2 position;
  double speed = 1.0;   // distance per cycle, > 0
  double energy = 0.0;  // distance it may still travel
  double now = 0.0;     // the current cycle
};

// one task of a bundle
struct CbbaItem {
  TaskInfo task;
  double bid = 0.0;      // its marginal score when added
  double arrival = 0.0;  // the cycle the robot expects to reach it (along the bundle's path)
};

// one robot's CBBA state: its lists, bundle and timestamps
class CbbaState {
 public:
  // utility must outlive the state
  CbbaState(RobotId self, CapabilitySet capabilities, const UtilityFunction* utility, const CbbaParams& params);

  RobotId id() const { return self_; }

  // a task heard of; false if it is known already or known done
  bool learn(const TaskInfo& task);
  // the task is completed (or found gone): forgotten. If another robot did it while it was in
  // this bundle, it and the tasks after it are released. True if a claim of others' changed.
  bool mark_done(TaskId task);
  // the first task of the bundle is completed by this robot: it leaves the bundle
  void complete_first();

  // phase 1, preceded by the bundle check (see the file comment); true if the bundle changed
  bool build(const CbbaSelf& self);
  // the score of appending task to the bundle now (0: it may not)
  double marginal(const CbbaSelf& self, TaskId task) const;

  // phase 2: the lists of robot `sender`; true if a winner or a bid changed
  bool merge(RobotId sender, std::span<const CbbaBid> bids, std::span<const double> heard,
             std::span<const TaskId> done);
  // robot `robot` failed, noticed at cycle `now`: its claims are void; true if any changed
  bool drop_robot(RobotId robot, double now);

  // the lists to send at cycle now (its own timestamp set to now)
  void lists(double now, std::vector<CbbaBid>& bids, std::vector<double>& heard, std::vector<TaskId>& done) const;

  const std::vector<CbbaItem>& bundle() const { return bundle_; }
  // who it believes wins the task (nullopt: nobody or unknown), and the winning bid (0 if none)
  std::optional<RobotId> winner(TaskId task) const;
  double winning_bid(TaskId task) const;
  // the tasks it knows and believes active, by id
  std::vector<TaskInfo> known() const;

 private:
  struct Entry {
    TaskInfo task;
    RobotId winner{-1};
    double bid = 0.0;
    double reward = 0.0;  // R_ij; 0 if it does not suit
  };
  Entry* find(TaskId task);
  const Entry* find(TaskId task) const;
  double heard(RobotId robot) const;
  bool is_done(TaskId task) const;
  // a task just heard of: no winner, its reward R_ij
  Entry new_entry(const TaskInfo& task) const;
  // mark_done on each of a list by id, in order; changed is set if a claim of others' changed
  void mark_done_sorted(std::span<const TaskId> done, bool& changed);
  // releases bundle_[n..] ; the ones after n reset to no winner
  void release_from(std::size_t n);
  // the end of a path along the bundle: where it is, the cycle it gets there, the distance
  // travelled from where the robot stands
  struct PathEnd {
    Vec2 position;
    double at = 0.0;
    double route = 0.0;
    void extend(const CbbaItem& next);  // the path goes on to next
  };
  // the path from the robot through its first n bundle tasks (whole bundle: n = size)
  PathEnd path_through(const CbbaSelf& self, std::size_t n) const;
  // the score of going to e's task next from `from` (0 if the energy left does not reach it),
  // and the cycle it would arrive
  double score_next(const CbbaSelf& self, const PathEnd& from, const Entry& e, double& arrival) const;

  RobotId self_;
  CapabilitySet capabilities_;
  const UtilityFunction* utility_;
  CbbaParams params_;
  std::vector<Entry> entries_;   // known and believed active, by task id
  std::vector<CbbaItem> bundle_;
  std::vector<double> heard_;    // by robot id; -infinity: never
  std::vector<TaskId> done_;     // by id
  bool stale_ = true;            // something it knows changed since the last build
  // scratch of merge
  std::vector<TaskId> fresh_done_;
  std::vector<Entry> fresh_entries_;
};

// Synchronous CBBA over a fixed graph, for tests and studies: each round every robot runs phase
// 1, then sends its lists to each neighbour (one message each), then every robot merges what it
// received (in sender id order). Stops after the first round in which no winner, bid or bundle
// changed anywhere (that round included), or after max_rounds.
struct CbbaRoundsResult {
  int rounds = 0;              // rounds run, the final quiet one included
  int rounds_to_agree = 0;     // the first round after which nothing changed any more
  std::int64_t messages = 0;   // deliveries
  bool converged = false;
};
CbbaRoundsResult run_cbba_rounds(std::vector<CbbaState>& robots, const std::vector<CbbaSelf>& selves,
                                 const std::vector<std::vector<std::size_t>>& neighbours, int max_rounds);

// the robot side of the simulator's cbba (see above); throws dta::Error without a utility model
std::unique_ptr<RobotAgent> make_cbba_agent(const AgentConfig& config);

}  // namespace dta
