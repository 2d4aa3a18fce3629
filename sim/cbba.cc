#include "sim/cbba.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/error.h"

namespace dta {

namespace {

constexpr RobotId kNobody{-1};
constexpr double kNever = -std::numeric_limits<double>::infinity();

bool nobody(RobotId r) { return r.value < 0; }

// bid y_a of robot a beats bid y_b of robot b: higher, equal bids to the lower robot id (a bid
// of nobody is 0 and loses to every positive bid)
bool beats(double ya, RobotId a, double yb, RobotId b) {
  if (ya > yb) return true;
  if (ya < yb) return false;
  if (nobody(b)) return !nobody(a) && ya > 0.0;
  return !nobody(a) && a < b;
}

}  // namespace

CbbaState::CbbaState(RobotId self, CapabilitySet capabilities, const UtilityFunction* utility, const CbbaParams& params)
    : self_(self), capabilities_(capabilities), utility_(utility), params_(params) {
  if (utility_ == nullptr) throw Error("cbba: the robot needs a utility function");
  if (params_.bundle_size < 1) throw Error("cbba: bundle_size = " + std::to_string(params_.bundle_size) + " must be at least 1");
  if (!(params_.discount > 0.0 && params_.discount <= 1.0)) {
    throw Error("cbba: discount = " + std::to_string(params_.discount) + " must be in (0, 1]");
  }
}

CbbaState::Entry* CbbaState::find(TaskId task) {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), task, [](const Entry& e, TaskId t) { return e.task.id < t; });
  return it != entries_.end() && it->task.id == task ? &*it : nullptr;
}

const CbbaState::Entry* CbbaState::find(TaskId task) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), task, [](const Entry& e, TaskId t) { return e.task.id < t; });
  return it != entries_.end() && it->task.id == task ? &*it : nullptr;
}

double CbbaState::heard(RobotId robot) const {
  const auto k = static_cast<std::size_t>(robot.value);
  return robot.value >= 0 && k < heard_.size() ? heard_[k] : kNever;
}

bool CbbaState::is_done(TaskId task) const { return std::binary_search(done_.begin(), done_.end(), task); }

bool CbbaState::learn(const TaskInfo& task) {
  if (is_done(task.id) || find(task.id) != nullptr) return false;
  const Entry e = new_entry(task);
  auto it = std::lower_bound(entries_.begin(), entries_.end(), task.id, [](const Entry& x, TaskId t) { return x.task.id < t; });
  entries_.insert(it, e);
  stale_ = true;
  return true;
}

CbbaState::Entry CbbaState::new_entry(const TaskInfo& task) const {
  Entry e;
  e.task = task;
  if (utility_->suitability(capabilities_, task.required) > 0.0) {
    e.reward = std::max(0.0, utility_->static_part(capabilities_, task.required, task.priority));
  }
  return e;
}

void CbbaState::release_from(std::size_t n) {
  for (std::size_t k = n + 1; k < bundle_.size(); ++k) {
    Entry* e = find(bundle_[k].task.id);
    if (e != nullptr && e->winner == self_) {
      e->winner = kNobody;
      e->bid = 0.0;
    }
  }
  bundle_.resize(std::min(n, bundle_.size()));
}

bool CbbaState::mark_done(TaskId task) {
  if (is_done(task)) return false;
  stale_ = true;
  done_.insert(std::lower_bound(done_.begin(), done_.end(), task), task);
  std::erase_if(entries_, [&](const Entry& e) { return e.task.id == task; });
  for (std::size_t n = 0; n < bundle_.size(); ++n) {
    if (bundle_[n].task.id != task) continue;
    const bool later = n + 1 < bundle_.size();
    release_from(n);
    return later;
  }
  return false;
}

void CbbaState::complete_first() {
  if (bundle_.empty()) return;
  const TaskId t = bundle_.front().task.id;
  bundle_.erase(bundle_.begin());
  stale_ = true;
  if (!is_done(t)) done_.insert(std::lower_bound(done_.begin(), done_.end(), t), t);
  std::erase_if(entries_, [&](const Entry& e) { return e.task.id == t; });
}

void CbbaState::PathEnd::extend(const CbbaItem& next) {
  route += travel_distance(position, next.task.position);
  position = next.task.position;
  at = next.arrival;
}

CbbaState::PathEnd CbbaState::path_through(const CbbaSelf& self, std::size_t n) const {
  PathEnd p{self.position, self.now, 0.0};
  for (std::size_t k = 0; k < n; ++k) p.extend(bundle_[k]);
  return p;
}

double CbbaState::score_next(const CbbaSelf& self, const PathEnd& from, const Entry& e, double& arrival) const {
  const double d = travel_distance(from.position, e.task.position);
  arrival = from.at + d / self.speed;
  if (from.route + d > self.energy) return 0.0;
  return e.reward * std::pow(params_.discount, arrival);
}

double CbbaState::marginal(const CbbaSelf& self, TaskId task) const {
  const Entry* e = find(task);
  if (e == nullptr || !(e->reward > 0.0)) return 0.0;
  for (const CbbaItem& b : bundle_) {
    if (b.task.id == task) return 0.0;
  }
  double arrival = 0.0;
  return score_next(self, path_through(self, bundle_.size()), *e, arrival);
}

bool CbbaState::build(const CbbaSelf& self) {
  // nothing it knows changed since the last build: moving along the bundle and time passing
  // only lower the scores of the tasks it could add (triangle inequality), so nothing to do
  if (!stale_) return false;
  stale_ = false;
  bool changed = false;
  // the bundle check: release from the first place where a task it may win now would score more
  // than the task it holds there (a claim it had yielded to was withdrawn or lowered since)
  PathEnd before = path_through(self, 0);
  for (std::size_t n = 0; n < bundle_.size(); ++n) {
    const CbbaItem& held = bundle_[n];
    bool better = false;
    for (const Entry& e : entries_) {
      if (!(e.reward > 0.0) || e.winner == self_) continue;
      double arrival = 0.0;
      const double c = score_next(self, before, e, arrival);
      if (c > held.bid && beats(c, self_, e.bid, e.winner)) {  // (held.bid > 0)
        better = true;
        break;
      }
    }
    if (better) {
      if (Entry* e = find(held.task.id); e != nullptr && e->winner == self_) {
        e->winner = kNobody;
        e->bid = 0.0;
      }
      release_from(n);
      changed = true;
      break;
    }
    before.extend(held);
  }
  // the bundle phase
  while (bundle_.size() < static_cast<std::size_t>(params_.bundle_size)) {
    const PathEnd end = path_through(self, bundle_.size());
    Entry* best = nullptr;
    double best_score = 0.0;
    double best_arrival = 0.0;
    for (Entry& e : entries_) {
      if (!(e.reward > 0.0) || e.winner == self_) continue;  // unsuitable, or in the bundle
      double arrival = 0.0;
      const double c = score_next(self, end, e, arrival);
      if (!(c > 0.0) || !beats(c, self_, e.bid, e.winner)) continue;
      if (best == nullptr || c > best_score) {
        best = &e;
        best_score = c;
        best_arrival = arrival;
      }
    }
    if (best == nullptr) break;
    best->winner = self_;
    best->bid = best_score;
    bundle_.push_back(CbbaItem{best->task, best_score, best_arrival});
    changed = true;
  }
  return changed;
}

namespace {

bool ids_ascending(std::span<const CbbaBid> bids) {
  for (std::size_t n = 1; n < bids.size(); ++n) {
    if (!(bids[n - 1].task.id < bids[n].task.id)) return false;
  }
  return true;
}

}  // namespace

void CbbaState::mark_done_sorted(std::span<const TaskId> done, bool& changed) {
  // the same done set as its own (the usual case): nothing new
  if (done.size() == done_.size() && std::equal(done.begin(), done.end(), done_.begin())) return;
  // the ones it did not know done, in ascending order (both lists are by id)
  fresh_done_.clear();
  std::size_t d = 0;
  for (TaskId t : done) {
    while (d < done_.size() && done_[d] < t) ++d;
    if (d < done_.size() && done_[d] == t) continue;
    if (!fresh_done_.empty() && !(fresh_done_.back() < t)) continue;  // a repeat
    fresh_done_.push_back(t);
  }
  if (fresh_done_.empty()) return;
  // as mark_done on each in turn: the done set and the entries in one pass each, then the
  // bundle, task by task (an entry released by an earlier one and erased by a later one ends
  // erased either way)
  stale_ = true;
  const std::size_t old = done_.size();
  done_.insert(done_.end(), fresh_done_.begin(), fresh_done_.end());
  std::inplace_merge(done_.begin(), done_.begin() + static_cast<std::ptrdiff_t>(old), done_.end());
  std::size_t f = 0;
  std::erase_if(entries_, [&](const Entry& e) {
    while (f < fresh_done_.size() && fresh_done_[f] < e.task.id) ++f;
    return f < fresh_done_.size() && fresh_done_[f] == e.task.id;
  });
  for (TaskId t : fresh_done_) {
    for (std::size_t n = 0; n < bundle_.size(); ++n) {
      if (bundle_[n].task.id != t) continue;
      const bool later = n + 1 < bundle_.size();
      release_from(n);
      changed = later || changed;
      break;
    }
  }
}

bool CbbaState::merge(RobotId k, std::span<const CbbaBid> bids, std::span<const double> heard_k,
                      std::span<const TaskId> done) {
  const RobotId i = self_;
  bool changed = false;
  if (std::is_sorted(done.begin(), done.end())) {
    mark_done_sorted(done, changed);
  } else {
    for (TaskId t : done) changed = mark_done(t) || changed;
  }
  auto sk = [&](RobotId m) {
    const auto x = static_cast<std::size_t>(m.value);
    return m.value >= 0 && x < heard_k.size() ? heard_k[x] : kNever;
  };
  auto si = [&](RobotId m) { return heard(m); };

  // one task's entry e against the sender's (Choi, Brunet and How 2009, Table 1: sender k,
  // receiver i)
  enum class Action { Leave, Update, Reset };
  auto consensus = [&](Entry& entry, const CbbaBid& b) {
    Entry* e = &entry;
    const RobotId zk = b.winner;
    const RobotId zi = e->winner;
    const double yk = b.bid;
    const double yi = e->bid;
    Action a = Action::Leave;
    if (zk == k) {
      if (zi == i) a = beats(yk, zk, yi, zi) ? Action::Update : Action::Leave;
      else if (zi == k || nobody(zi)) a = Action::Update;
      else a = (sk(zi) > si(zi) || beats(yk, zk, yi, zi)) ? Action::Update : Action::Leave;  // zi = m
    } else if (zk == i) {
      if (zi == i || nobody(zi)) a = Action::Leave;
      else if (zi == k) a = Action::Reset;
      else a = sk(zi) > si(zi) ? Action::Reset : Action::Leave;  // zi = m
    } else if (nobody(zk)) {
      if (zi == i || nobody(zi)) a = Action::Leave;
      else if (zi == k) a = Action::Update;
      else a = sk(zi) > si(zi) ? Action::Update : Action::Leave;  // zi = m
    } else {
      const RobotId m = zk;
      const bool newer_m = sk(m) > si(m);
      if (zi == i) a = newer_m && beats(yk, m, yi, i) ? Action::Update : Action::Leave;
      else if (zi == k) a = newer_m ? Action::Update : Action::Reset;
      else if (zi == m || nobody(zi)) a = newer_m ? Action::Update : Action::Leave;
      else {  // zi = n, a fourth robot
        const RobotId n = zi;
        if (newer_m && sk(n) > si(n)) a = Action::Update;
        else if (newer_m && beats(yk, m, yi, n)) a = Action::Update;
        else if (sk(n) > si(n) && si(m) > sk(m)) a = Action::Reset;
      }
    }
    if (a == Action::Update && (e->winner != zk || e->bid != yk)) {
      e->winner = zk;
      e->bid = yk;
      changed = true;
    } else if (a == Action::Reset && !(nobody(e->winner) && e->bid == 0.0)) {
      e->winner = kNobody;
      e->bid = 0.0;
      changed = true;
    }
  };
  if (ids_ascending(bids)) {
    // both lists by task id: one pass over them together. An entry that already agrees with the
    // sender's (same winner, same bid) stays as it is under every rule of the table (each rule
    // leaves it or updates it to the sender's values), whatever the timestamps say.
    // (A task it knows done has no entry, so the done set is looked at only for the others.)
    fresh_entries_.clear();
    std::size_t d = 0, x = 0;
    for (const CbbaBid& b : bids) {
      const TaskId t = b.task.id;
      while (x < entries_.size() && entries_[x].task.id < t) ++x;
      if (x < entries_.size() && entries_[x].task.id == t) {
        Entry& e = entries_[x];
        if (e.winner == b.winner && e.bid == b.bid) continue;
        consensus(e, b);
        continue;
      }
      while (d < done_.size() && done_[d] < t) ++d;
      if (d < done_.size() && done_[d] == t) continue;
      // a task it had not heard of (as learn)
      fresh_entries_.push_back(new_entry(b.task));
      consensus(fresh_entries_.back(), b);
    }
    if (!fresh_entries_.empty()) {
      stale_ = true;
      const std::size_t old = entries_.size();
      entries_.insert(entries_.end(), fresh_entries_.begin(), fresh_entries_.end());
      std::inplace_merge(entries_.begin(), entries_.begin() + static_cast<std::ptrdiff_t>(old), entries_.end(),
                         [](const Entry& a, const Entry& b) { return a.task.id < b.task.id; });
    }
  } else {
    for (const CbbaBid& b : bids) {
      if (is_done(b.task.id)) continue;
      learn(b.task);
      consensus(*find(b.task.id), b);
    }
  }
  // the timestamps: the newest of its own and the sender's (the sender's own is its send time)
  if (heard_.size() < heard_k.size()) heard_.resize(heard_k.size(), kNever);
  for (std::size_t m = 0; m < heard_k.size(); ++m) {
    if (static_cast<std::int32_t>(m) == i.value) continue;
    heard_[m] = std::max(heard_[m], heard_k[m]);
  }
  // a task it lost leaves the bundle with every task added after it
  for (std::size_t n = 0; n < bundle_.size(); ++n) {
    const Entry* e = find(bundle_[n].task.id);
    if (e != nullptr && e->winner == i) continue;
    release_from(n);
    changed = true;
    break;
  }
  if (changed) stale_ = true;
  return changed;
}

bool CbbaState::drop_robot(RobotId robot, double now) {
  bool changed = false;
  for (Entry& e : entries_) {
    if (e.winner != robot) continue;
    e.winner = kNobody;
    e.bid = 0.0;
    changed = true;
  }
  if (changed) stale_ = true;
  const auto k = static_cast<std::size_t>(robot.value);
  if (robot.value >= 0) {
    if (heard_.size() <= k) heard_.resize(k + 1, kNever);
    heard_[k] = std::max(heard_[k], now);
  }
  return changed;
}

void CbbaState::lists(double now, std::vector<CbbaBid>& bids, std::vector<double>& heard_out,
                      std::vector<TaskId>& done) const {
  bids.clear();
  for (const Entry& e : entries_) bids.push_back(CbbaBid{e.task, e.winner, e.bid});
  heard_out = heard_;
  const auto self = static_cast<std::size_t>(self_.value);
  if (heard_out.size() <= self) heard_out.resize(self + 1, kNever);
  heard_out[self] = now;
  done = done_;
}

std::optional<RobotId> CbbaState::winner(TaskId task) const {
  const Entry* e = find(task);
  if (e == nullptr || nobody(e->winner)) return std::nullopt;
  return e->winner;
}

double CbbaState::winning_bid(TaskId task) const {
  const Entry* e = find(task);
  return e == nullptr ? 0.0 : e->bid;
}

std::vector<TaskInfo> CbbaState::known() const {
  std::vector<TaskInfo> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_) out.push_back(e.task);
  return out;
}

// ---------------------------------------------------------------------------------------------
// synchronous rounds

CbbaRoundsResult run_cbba_rounds(std::vector<CbbaState>& robots, const std::vector<CbbaSelf>& selves,
                                 const std::vector<std::vector<std::size_t>>& neighbours, int max_rounds) {
  if (selves.size() != robots.size() || neighbours.size() != robots.size()) {
    throw Error("run_cbba_rounds: robots, selves and neighbours differ in size");
  }
  struct Lists {
    std::vector<CbbaBid> bids;
    std::vector<double> heard;
    std::vector<TaskId> done;
  };
  CbbaRoundsResult r;
  std::vector<Lists> out(robots.size());
  for (int round = 1; round <= max_rounds; ++round) {
    bool changed = false;
    const double now = static_cast<double>(round);
    for (std::size_t a = 0; a < robots.size(); ++a) {
      CbbaSelf s = selves[a];
      changed = robots[a].build(s) || changed;
    }
    for (std::size_t a = 0; a < robots.size(); ++a) robots[a].lists(now, out[a].bids, out[a].heard, out[a].done);
    for (std::size_t a = 0; a < robots.size(); ++a) {
      std::vector<std::size_t> from = neighbours[a];
      std::sort(from.begin(), from.end());
      for (std::size_t k : from) {
        ++r.messages;
        changed = robots[a].merge(robots[k].id(), out[k].bids, out[k].heard, out[k].done) || changed;
      }
    }
    r.rounds = round;
    if (!changed) {
      r.converged = true;
      r.rounds_to_agree = round - 1;
      return r;
    }
  }
  r.rounds_to_agree = max_rounds;
  return r;
}

// ---------------------------------------------------------------------------------------------
// the robot side of the simulator

namespace {

class CbbaAgent final : public RobotAgent {
 public:
  explicit CbbaAgent(const AgentConfig& c)
      : config_(c),
        state_(c.id, c.capabilities, &c.utility->function(), CbbaParams{c.cbba_bundle_size, c.cbba_discount}) {}

  void receive(const Message& m, Outbox& out) override {
    switch (m.type) {
      case MessageType::TaskAnnounce:
        state_.learn(m.task);
        break;
      case MessageType::TaskCompleted:
        dirty_ = state_.mark_done(m.task.id) || dirty_;
        break;
      case MessageType::TaskTransmit:
        state_.learn(m.task);
        if (!config_.keep_transmitted) out.send(make(MessageType::TaskRelay, Address::broadcaster(), m.task));
        break;
      case MessageType::CbbaBids: {
        if (m.from.party != Party::Robot) break;
        Inbound in;
        in.from = m.from.robot;
        if (m.lists_owner != nullptr) {
          // the sender's lists stay as they are while held: no copy
          in.owner = m.lists_owner;
          in.bids = m.bids;
          in.heard = m.heard;
          in.done = m.done;
        } else {
          auto copy = std::make_shared<Lists>();
          copy->bids.assign(m.bids.begin(), m.bids.end());
          copy->heard.assign(m.heard.begin(), m.heard.end());
          copy->done.assign(m.done.begin(), m.done.end());
          in.bids = copy->bids;
          in.heard = copy->heard;
          in.done = copy->done;
          in.owner = std::move(copy);
        }
        inbox_.push_back(std::move(in));
        break;
      }
      default:
        break;
    }
  }

  void complete(const RobotSelf&, Outbox& out) override {
    if (state_.bundle().empty()) return;
    const TaskInfo done = state_.bundle().front().task;
    out.send(make(MessageType::TaskCompleted, Address::broadcaster(), done));
    out.send(make(MessageType::TaskCompleted, Address::all_robots(), done));
    state_.complete_first();
  }

  void task_absent(const RobotSelf&) override {
    if (state_.bundle().empty()) return;
    dirty_ = state_.mark_done(state_.bundle().front().task.id) || dirty_;
  }

  void decide(const RobotSelf& self, Outbox& out) override {
    const double now = static_cast<double>(self.cycle);
    // consensus on what arrived since the last decision, in arrival order
    for (const Inbound& in : inbox_) dirty_ = state_.merge(in.from, in.bids, in.heard, in.done) || dirty_;
    inbox_.clear();
    // bundle
    const CbbaSelf me{self.position, self.speed > 0.0 ? self.speed : 1.0, self.energy, now};
    dirty_ = state_.build(me) || dirty_;
    // tell the neighbours when its lists changed or a robot came within range
    bool newcomer = false;
    for (RobotId r : self.neighbours) {
      if (!std::binary_search(last_neighbours_.begin(), last_neighbours_.end(), r)) newcomer = true;
    }
    last_neighbours_.assign(self.neighbours.begin(), self.neighbours.end());
    if (!dirty_ && !newcomer) return;
    dirty_ = false;
    // a fresh buffer unless nobody holds the last one any more
    if (sent_ == nullptr || sent_.use_count() > 1) sent_ = std::make_shared<Lists>();
    state_.lists(now, sent_->bids, sent_->heard, sent_->done);
    Message m;
    m.type = MessageType::CbbaBids;
    m.from = Address::of(config_.id);
    m.to = Address::all_robots();
    m.bids = sent_->bids;
    m.heard = sent_->heard;
    m.done = sent_->done;
    m.lists_owner = sent_;
    out.send(m);
  }

  void generate(const TaskInfo& task, Outbox& out) override {
    state_.learn(task);
    out.send(make(MessageType::TaskAnnounce, Address::broadcaster(), task));
    out.send(make(MessageType::TaskAnnounce, Address::all_robots(), task));
  }

  void peer_failed(RobotId peer, int cycle) override {
    dirty_ = state_.drop_robot(peer, static_cast<double>(cycle)) || dirty_;
  }

  std::optional<TaskId> target() const override {
    if (state_.bundle().empty()) return std::nullopt;
    return state_.bundle().front().task.id;
  }
  std::optional<Vec2> target_position() const override {
    if (state_.bundle().empty()) return std::nullopt;
    return state_.bundle().front().task.position;
  }
  std::vector<TaskInfo> known_tasks() const override { return state_.known(); }

 private:
  struct Lists {
    std::vector<CbbaBid> bids;
    std::vector<double> heard;
    std::vector<TaskId> done;
  };
  struct Inbound {
    RobotId from;
    std::shared_ptr<const void> owner;  // what the spans point to
    std::span<const CbbaBid> bids;
    std::span<const double> heard;
    std::span<const TaskId> done;
  };
  Message make(MessageType type, Address to, const TaskInfo& task) const {
    return make_message(type, Address::of(config_.id), to, task);
  }

  AgentConfig config_;
  CbbaState state_;
  std::vector<Inbound> inbox_;          // cbba_bids received since its last decision
  bool dirty_ = false;                  // a winner or bid changed since it last sent
  std::vector<RobotId> last_neighbours_;  // within range at its last decision, by id
  // the lists of its last cbba_bids (the message's spans point here; receivers share it)
  std::shared_ptr<Lists> sent_;
};

}  // namespace

std::unique_ptr<RobotAgent> make_cbba_agent(const AgentConfig& config) {
  if (config.utility == nullptr) throw Error("make_agent: the cbba robot needs a utility model");
  return std::make_unique<CbbaAgent>(config);
}

}  // namespace dta
