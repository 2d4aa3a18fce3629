// The replay page of a run: one self-contained HTML file (inline script and style, no network)
// animating the event log (sim/run.h TraceEvent) of one or more allocators on one scenario.
//
//   dta::TraceCollector trace;  dta::RunResult result = dta::run(..., &trace);
//   dta::ReplayRun r{"UF", trace.events, result.metrics, trace.messages};
//   std::string html = dta::replay_html(scenario, {r}, options.endurance);
//
// The page draws each run on a canvas: the area, robots (colour of their first capability,
// ring = remaining energy, line to their current target), tasks (radius by priority, colour
// of their first required capability; hollow once completed), a flash at each completion;
// a time slider, play/pause and speed; counts so far, messages included. Each message is drawn
// for a few cycles from the cycle it is delivered in, coloured by type (see MessageGroup); at
// most kMaxDrawnMessages groups a frame, the most recent first. `#t=CYCLE` in the URL opens at
// that cycle. Events are encoded as one flat integer array per run (6 numbers an event,
// positions in tenths) and messages as another (5 numbers a group), so 200 robots x 2,000
// tasks stay a few megabytes and a seek is one pass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/scenario.h"
#include "sim/run.h"

namespace dta {

struct ReplayRun {
  std::string allocator;              // shown above its canvas
  std::vector<TraceEvent> events;     // the run's trace, in the order emitted
  Metrics metrics;                    // its final metrics (the message total is checked against them)
  std::vector<MessageEvent> messages; // every delivery, in order (TraceSink::on_message)
};

// The page; throws dta::Error when `runs` is empty or endurance is not positive.
std::string replay_html(const Scenario& scenario, const std::vector<ReplayRun>& runs, double endurance);

// Deliveries drawn as one: consecutive deliveries of a cycle with the same type and task and
// either the same sender (a broadcast, drawn as a ring spreading from the sender) or the same
// recipient (bids converging, a ring closing on the recipient); otherwise a line from sender
// to recipient. Central parties (broadcaster, contractor, planner, oracle, user) share one
// place on the canvas.
inline constexpr int kMaxDrawnMessages = 300;  // message groups drawn per frame and run at most
inline constexpr int kMessageLifeCycles = 8;   // cycles a message stays drawn (fading)
inline constexpr int kCentralParty = -1;   // from/to: a central party
inline constexpr int kSeveralRobots = -2;  // from/to: several robots (count of them)
struct MessageGroup {
  int cycle = 0;
  MessageType type = MessageType::TaskAnnounce;
  int from = kCentralParty;  // index of the robot in the scenario, or one of the two above
  int to = kCentralParty;
  int count = 0;             // deliveries in the group
  std::optional<TaskId> task;
};
// Throws dta::Error when a delivery names a robot that is not in the scenario.
std::vector<MessageGroup> group_messages(const Scenario& scenario, const std::vector<MessageEvent>& messages);

// collects a run's events and deliveries
class TraceCollector : public TraceSink {
 public:
  void on_event(const TraceEvent& event) override { events.push_back(event); }
  void on_message(const MessageEvent& message) override { messages.push_back(message); }
  std::vector<TraceEvent> events;
  std::vector<MessageEvent> messages;
};

}  // namespace dta
