// The replay page of a run: one self-contained HTML file (inline script and style, no network)
// animating the event log (sim/run.h TraceEvent) of one or more allocators on one scenario.
//
//   dta::TraceCollector trace;  dta::RunResult result = dta::run(..., &trace);
//   dta::ReplayRun r{"UF", trace.events, result.metrics, trace.messages.groups()};
//   std::string html = dta::replay_html(scenario, {r}, options.endurance);
//
// The page draws each run on a canvas: the area, robots (colour of their first capability,
// ring = remaining energy, line to their current target), tasks (radius by priority, colour
// of their first required capability; hollow once completed), a flash at each completion, a
// scale bar in the bottom left corner (scale_bar_length distance units, labelled);
// a time slider, play/pause and speed; counts so far, messages included. Each message is drawn
// for a few cycles from the cycle it is delivered in, coloured by type (see MessageGroup) from
// a palette disjoint from the capability colours (both are in the page's data, capColours and
// msgColours); at most kMaxDrawnMessages groups a frame, the most recent first. `#t=CYCLE` in the URL opens at
// that cycle. Events are encoded as one flat integer array per run (6 numbers an event,
// positions in tenths) and messages grouped as another (5 numbers a group), so 200 robots x
// 2,000 tasks stay some megabytes a run (UF about 10, CNP's 98 million deliveries about 12) and
// a seek is one pass.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/scenario.h"
#include "sim/run.h"

namespace dta {


// Deliveries drawn as one: consecutive deliveries of a cycle and type with the same sender to
// robots (a broadcast, drawn as a ring spreading from the sender) or from robots to the same
// recipient (replies converging, a ring closing on the recipient). A single delivery turns
// into a ring only with one about the same task; a ring then takes in every further delivery
// of its direction in that cycle and type, whatever the task (CNP's calls and bids for several
// auctions in one cycle make one ring each). Otherwise a line from sender to recipient.
// Central parties (broadcaster, contractor, planner, oracle, user) share one place on the canvas.
inline constexpr int kMaxDrawnMessages = 300;  // message groups drawn per frame and run at most
inline constexpr int kMessageLifeCycles = 8;   // cycles a message stays drawn (fading)
inline constexpr int kCentralParty = -1;   // from/to: a central party
inline constexpr int kSeveralRobots = -2;  // from/to: several robots (count of them)
struct MessageGroup {
  int cycle = 0;
  MessageType type = MessageType::TaskAnnounce;
  std::int32_t from = kCentralParty;  // a robot's id, or one of the two above
  std::int32_t to = kCentralParty;
  std::int64_t count = 0;             // deliveries in the group
  std::optional<TaskId> task;         // the task of its first delivery
};

// groups deliveries as they come (a run's 98 million CNP deliveries are a few hundred
// thousand groups, so nothing per delivery is kept)
class MessageGrouper {
 public:
  void add(const MessageEvent& message);
  const std::vector<MessageGroup>& groups() const { return groups_; }
  std::int64_t deliveries() const { return deliveries_; }

 private:
  std::vector<MessageGroup> groups_;
  std::int64_t deliveries_ = 0;
};
std::vector<MessageGroup> group_messages(const std::vector<MessageEvent>& messages);

struct ReplayRun {
  std::string allocator;              // shown above its canvas
  std::vector<TraceEvent> events;     // the run's trace, in the order emitted
  Metrics metrics;                    // its final metrics (the message total is checked against them)
  std::vector<MessageGroup> messages; // every delivery, grouped (MessageGrouper), in order
};

// The length of the page's scale bar in distance units: the largest 1, 2 or 5 x 10^k not over
// a fifth of the area's width (800 -> 100, 1000 -> 200, 30 -> 5); throws dta::Error when the
// width is not positive.
double scale_bar_length(double width);

// The page; throws dta::Error when `runs` is empty, endurance is not positive, or the trace or
// a message names a robot or task that is not in the scenario.
std::string replay_html(const Scenario& scenario, const std::vector<ReplayRun>& runs, double endurance);


// collects a run's events and its deliveries, grouped
class TraceCollector : public TraceSink {
 public:
  void on_event(const TraceEvent& event) override { events.push_back(event); }
  void on_message(const MessageEvent& message) override { messages.add(message); }
  std::vector<TraceEvent> events;
  MessageGrouper messages;
};

}  // namespace dta
