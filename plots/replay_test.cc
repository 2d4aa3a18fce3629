#include "plots/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/error.h"
#include "model/format.h"
#include "model/generator.h"
#include "plots/plots.h"
#include "sim/allocator.h"

namespace dta {
namespace {

namespace fs = std::filesystem;

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

// a generated scenario of the Any family (index 0, base seed 1)
Scenario any_scenario(int tasks, int robots) {
  ScenarioKey key;
  key.family.mode = CapabilityMode::Any;
  key.tasks = tasks;
  key.robots = robots;
  return generate_scenario(key, 1, data());
}

// a run's trace with every delivery kept one by one besides the page's groups
struct Recorded {
  ReplayRun run;
  std::vector<MessageEvent> deliveries;
};
class KeepDeliveries final : public TraceCollector {
 public:
  void on_message(const MessageEvent& m) override {
    TraceCollector::on_message(m);
    deliveries.push_back(m);
  }
  std::vector<MessageEvent> deliveries;
};

Recorded recorded(const Scenario& s, AllocatorKind kind) {
  KeepDeliveries trace;
  const RunResult r = run(s, data(), kind, SimOptions{}, 1, &trace);
  return {{std::string(to_string(kind)), std::move(trace.events), r.metrics, trace.messages.groups()},
          std::move(trace.deliveries)};
}

ReplayRun replay_of(const Scenario& s, AllocatorKind kind) {
  TraceCollector trace;
  const RunResult r = run(s, data(), kind, SimOptions{}, 1, &trace);
  return {std::string(to_string(kind)), std::move(trace.events), r.metrics, trace.messages.groups()};
}

// the text of the element with `id` in a dumped DOM ("" when absent)
std::string element_text(const std::string& dom, const std::string& id) {
  const std::regex re("id=\"" + id + "\"[^>]*>([^<]*)<");
  std::smatch m;
  return std::regex_search(dom, m, re) ? m[1].str() : std::string();
}

TEST(Replay, PageIsSelfContained) {
  const Scenario s = any_scenario(20, 4);
  const std::string html = replay_html(s, {replay_of(s, AllocatorKind::Utility)}, SimOptions{}.endurance);
  EXPECT_EQ(0u, html.find("<!DOCTYPE html>"));
  for (const char* bad : {"http://", "https://", "<link", " src=", "@import", "url("}) {
    EXPECT_EQ(std::string::npos, html.find(bad)) << bad;
  }
  // drawn on canvases made by the inline script, which carries the data inline
  EXPECT_NE(std::string::npos, html.find("createElement(\"canvas\")"));
  EXPECT_NE(std::string::npos, html.find("<script type=\"application/json\" id=\"replay-data\">"));
  EXPECT_THROW(replay_html(s, {}, 1500.0), Error);
  EXPECT_THROW(replay_html(s, {replay_of(s, AllocatorKind::Utility)}, 0.0), Error);
}

// the "#rrggbb" strings of the JSON array named `key` in the page's data (empty when absent)
std::vector<std::string> colours_of(const std::string& html, const std::string& key) {
  const std::size_t at = html.find("\"" + key + "\":[");
  if (at == std::string::npos) return {};
  const std::size_t end = html.find(']', at);
  const std::string list = html.substr(at, end - at);
  std::vector<std::string> out;
  const std::regex re("\"(#[0-9a-f]{6})\"");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), re); it != std::sregex_iterator(); ++it) out.push_back((*it)[1]);
  return out;
}

// CIE L*a*b* (D65) of an sRGB "#rrggbb"
std::array<double, 3> lab_of(const std::string& hex) {
  double rgb[3];
  for (int i = 0; i < 3; ++i) {
    const double c = std::stoi(hex.substr(1 + 2 * static_cast<std::size_t>(i), 2), nullptr, 16) / 255.0;
    rgb[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  const double x = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
  const double y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const double z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
  const auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

// the CIE76 colour difference (about 2 is just noticeable)
double colour_difference(const std::string& a, const std::string& b) {
  const auto p = lab_of(a), q = lab_of(b);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

TEST(Replay, MessageColoursAreDisjointFromCapabilityColours) {
  const Scenario s = any_scenario(20, 4);
  const std::string html = replay_html(s, {replay_of(s, AllocatorKind::Utility)}, SimOptions{}.endurance);
  const std::vector<std::string> caps = colours_of(html, "capColours"), msgs = colours_of(html, "msgColours");
  ASSERT_EQ(static_cast<std::size_t>(kCapabilityCount), caps.size());
  ASSERT_EQ(static_cast<std::size_t>(kMessageTypeCount), msgs.size());  // one per type, none reused
  // disjoint, and far apart: no message looks like a robot or task (the old palettes had a
  // message green 9 from the capability green)
  for (const std::string& m : msgs) {
    for (const std::string& c : caps) {
      EXPECT_NE(m, c);
      EXPECT_GE(colour_difference(m, c), 30.0) << m << " vs " << c;
    }
  }
  // and distinct within each palette
  for (const std::vector<std::string>* palette : {&caps, &msgs}) {
    for (std::size_t i = 0; i < palette->size(); ++i) {
      for (std::size_t j = i + 1; j < palette->size(); ++j) {
        EXPECT_GE(colour_difference((*palette)[i], (*palette)[j]), 25.0) << (*palette)[i] << " vs " << (*palette)[j];
      }
    }
  }
  // the script draws with these palettes (no other list of colours), and the capability
  // legend shows the capability colours in order
  EXPECT_NE(std::string::npos, html.find("CAP_COLOURS = D.capColours, MSG_COLOURS = D.msgColours"));
  EXPECT_EQ(std::string::npos, html.find("_COLOURS = [\""));
  std::size_t at = html.find("capability colours: ");
  ASSERT_NE(std::string::npos, at);
  for (const std::string& c : caps) {
    at = html.find("<i style=\"background:" + c + "\"></i>", at);
    EXPECT_NE(std::string::npos, at) << c;
  }
}

TEST(Replay, AScaleBarOfARoundLength) {
  // the largest 1, 2 or 5 x 10^k not over a fifth of the width
  EXPECT_DOUBLE_EQ(100.0, scale_bar_length(800.0));
  EXPECT_DOUBLE_EQ(200.0, scale_bar_length(1000.0));
  EXPECT_DOUBLE_EQ(100.0, scale_bar_length(999.0));
  EXPECT_DOUBLE_EQ(500.0, scale_bar_length(2500.0));
  EXPECT_DOUBLE_EQ(5.0, scale_bar_length(30.0));
  EXPECT_DOUBLE_EQ(1.0, scale_bar_length(9.0));
  EXPECT_NEAR(0.1, scale_bar_length(0.5), 1e-15);
  EXPECT_THROW(scale_bar_length(0.0), Error);
  // the page carries the length and its label and draws them on every canvas
  const Scenario s = any_scenario(20, 4);
  const std::string html = replay_html(s, {replay_of(s, AllocatorKind::Utility)}, SimOptions{}.endurance);
  const std::string length = shortest_number(scale_bar_length(s.area().width));
  EXPECT_NE(std::string::npos, html.find("\"scaleBar\":" + length + ",\"scaleLabel\":\"" + length + " distance units\""))
      << s.area().width;
  EXPECT_NE(std::string::npos, html.find("ctx.fillText(D.scaleLabel"));
  EXPECT_NE(std::string::npos, html.find("ctx.lineTo(bx + bw, by)"));
}

MessageEvent delivery(int cycle, MessageType type, Address from, Address to, int task) {
  return {cycle, type, from, to, TaskId{task}, false};
}

TEST(Replay, MessagesGroupIntoBroadcastsConvergingRepliesAndLines) {
  const Scenario s = any_scenario(5, 4);
  const auto robot = [&](std::size_t i) { return Address::of(s.robots()[i].id); };
  const std::vector<MessageEvent> m = {
      // cycle 3: the broadcaster announces task 1 to the four robots
      delivery(3, MessageType::TaskAnnounce, Address::broadcaster(), robot(0), 1),
      delivery(3, MessageType::TaskAnnounce, Address::broadcaster(), robot(1), 1),
      delivery(3, MessageType::TaskAnnounce, Address::broadcaster(), robot(2), 1),
      delivery(3, MessageType::TaskAnnounce, Address::broadcaster(), robot(3), 1),
      // robots 1 and 2 bid for task 1
      delivery(3, MessageType::Bid, robot(1), Address::contractor(), 1),
      delivery(3, MessageType::Bid, robot(2), Address::contractor(), 1),
      // one award: a line
      delivery(3, MessageType::Award, Address::contractor(), robot(2), 1),
      // another award about another task: a second line
      delivery(3, MessageType::Award, Address::contractor(), robot(1), 2),
      // the same message in the next cycle is a new group
      delivery(4, MessageType::Award, Address::contractor(), robot(2), 1),
      // robot 0 to robots 3 and 1 about two tasks: two lines
      delivery(4, MessageType::Intent, robot(0), robot(3), 2),
      delivery(4, MessageType::Intent, robot(0), robot(1), 3),
      // calls for proposals of two auctions in one cycle: the ring of the first takes in the second
      delivery(5, MessageType::CallForProposals, Address::contractor(), robot(0), 1),
      delivery(5, MessageType::CallForProposals, Address::contractor(), robot(1), 1),
      delivery(5, MessageType::CallForProposals, Address::contractor(), robot(0), 4),
      delivery(5, MessageType::CallForProposals, Address::contractor(), robot(1), 4),
  };
  const std::vector<MessageGroup> g = group_messages(m);
  ASSERT_EQ(8u, g.size());
  EXPECT_EQ(3, g[0].cycle);
  EXPECT_EQ(MessageType::TaskAnnounce, g[0].type);
  EXPECT_EQ(kCentralParty, g[0].from);
  EXPECT_EQ(kSeveralRobots, g[0].to);
  EXPECT_EQ(4, g[0].count);
  EXPECT_EQ(kSeveralRobots, g[1].from);
  EXPECT_EQ(kCentralParty, g[1].to);
  EXPECT_EQ(2, g[1].count);
  EXPECT_EQ(kCentralParty, g[2].from);
  EXPECT_EQ(s.robots()[2].id.value, g[2].to);  // robots by id
  EXPECT_EQ(1, g[2].count);
  EXPECT_EQ(s.robots()[1].id.value, g[3].to);
  EXPECT_EQ(4, g[4].cycle);
  EXPECT_EQ(1, g[4].count);
  // different tasks: one line each
  EXPECT_EQ(s.robots()[0].id.value, g[5].from);
  EXPECT_EQ(s.robots()[3].id.value, g[5].to);
  EXPECT_EQ(s.robots()[1].id.value, g[6].to);
  EXPECT_EQ(kSeveralRobots, g[7].to);
  EXPECT_EQ(4, g[7].count);
  // the grouper counts every delivery
  MessageGrouper grouper;
  for (const MessageEvent& e : m) grouper.add(e);
  EXPECT_EQ(static_cast<std::int64_t>(m.size()), grouper.deliveries());
  EXPECT_EQ(g.size(), grouper.groups().size());
  // a message naming a robot outside the scenario stops the page
  ReplayRun bad = replay_of(s, AllocatorKind::Utility);
  bad.messages = group_messages({delivery(0, MessageType::Bid, Address::of(RobotId{99}), Address::contractor(), 1)});
  EXPECT_THROW(replay_html(s, {bad}, SimOptions{}.endurance), Error);
}

TEST(Replay, EveryDeliveryIsRecordedAndGrouped) {
  const Scenario s = any_scenario(30, 6);
  for (AllocatorKind kind : {AllocatorKind::Utility, AllocatorKind::ContractNet}) {
    const Recorded rec = recorded(s, kind);
    const ReplayRun& r = rec.run;
    ASSERT_GT(r.metrics.messages, 0);
    EXPECT_EQ(static_cast<std::size_t>(r.metrics.messages), rec.deliveries.size());
    // grouped as they came, the same groups as afterwards
    EXPECT_EQ(group_messages(rec.deliveries).size(), r.messages.size());
    std::int64_t grouped = 0;
    int last_cycle = 0;
    for (const MessageGroup& g : r.messages) {
      grouped += g.count;
      EXPECT_LE(last_cycle, g.cycle);  // in cycle order, so the page counts in one pass
      last_cycle = g.cycle;
    }
    EXPECT_EQ(r.metrics.messages, grouped);
  }
}

TEST(Replay, LargeRunStaysCompact) {
  // 200 robots and 2,000 tasks: the encoding stays some megabytes
  const Scenario s = any_scenario(2000, 200);
  const ReplayRun r = replay_of(s, AllocatorKind::Utility);
  const std::string html = replay_html(s, {r}, SimOptions{}.endurance);
  EXPECT_GT(r.events.size(), 200000u);
  // at most 40 bytes an event (positions in tenths) and 30 bytes a message group
  EXPECT_LT(html.size(), 40u * r.events.size() + 30u * r.messages.size());
  // broadcasts are grouped: far fewer groups than deliveries
  EXPECT_GT(r.metrics.messages, 20 * static_cast<std::int64_t>(r.messages.size()));
}

// runs headless Chromium on `url`; returns its exit code, writes stdout to `out`, stderr to `err`
int chromium(const std::string& args, const std::string& url, const std::string& out, const std::string& err,
             const std::string& profile) {
  const std::string cmd = "timeout 90 chromium --headless --no-sandbox --disable-gpu --no-first-run "
                          "--disable-background-networking --disable-component-update --disable-sync "
                          "--enable-logging=stderr --v=0 --user-data-dir='" + profile + "' " + args + " '" + url +
                          "' > '" + out + "' 2> '" + err + "'";
  return std::system(cmd.c_str());
}

TEST(Replay, ChromiumRendersAndTheSliderMovesTheState) {
  if (find_program("chromium").empty()) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  const Scenario s = any_scenario(30, 6);
  const Recorded uf_rec = recorded(s, AllocatorKind::Utility), cnp_rec = recorded(s, AllocatorKind::ContractNet);
  const ReplayRun& uf = uf_rec.run;
  const ReplayRun& cnp = cnp_rec.run;
  ASSERT_GT(uf.metrics.tasks_completed, 0);
  const fs::path dir = fs::temp_directory_path() / ("dta_replay_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string page = (dir / "run.html").string();
  write_file_atomically(page, replay_html(s, {uf, cnp}, SimOptions{}.endurance), false);

  int last = 0;
  for (const TraceEvent& e : uf.events) last = std::max(last, e.cycle);
  for (const TraceEvent& e : cnp.events) last = std::max(last, e.cycle);
  // a cycle in which UF delivers messages: that of its middle delivery
  ASSERT_FALSE(uf_rec.deliveries.empty());
  const int busy = uf_rec.deliveries[uf_rec.deliveries.size() / 2].cycle;
  // deliveries of the run up to a cycle, counted one by one
  const auto sent_by = [](const Recorded& r, int cycle) {
    std::size_t n = 0;
    for (const MessageEvent& m : r.deliveries) n += m.cycle <= cycle ? 1 : 0;
    return n;
  };
  const std::string url = "file://" + page;
  struct Shot { int cycle; std::string dom; };
  std::vector<Shot> shots;
  for (int c : {0, busy, last}) {
    const std::string tag = std::to_string(c);
    const std::string out = (dir / ("dom" + tag + ".html")).string(), err = (dir / ("err" + tag)).string();
    ASSERT_EQ(0, chromium("--dump-dom", url + "#t=" + tag, out, err, (dir / ("profile" + tag)).string())) << read_file_text(err);
    const std::string log = read_file_text(err);
    EXPECT_EQ(std::string::npos, log.find("Uncaught")) << log;
    EXPECT_EQ(std::string::npos, log.find("CONSOLE")) << log;
    shots.push_back({c, read_file_text(out)});
  }
  for (const Shot& sh : shots) {
    EXPECT_EQ(std::string::npos, sh.dom.find("data-error=\"")) << sh.dom.substr(0, 400);
    EXPECT_NE(std::string::npos, sh.dom.find("data-cycle=\"" + std::to_string(sh.cycle) + "\""));
    // the counts of the scenario on the page
    EXPECT_EQ(std::to_string(s.robots().size()), element_text(sh.dom, "scenario-robots"));
    EXPECT_EQ(std::to_string(s.tasks().size()), element_text(sh.dom, "scenario-tasks"));
  }
  // at cycle 0 nothing is completed; at the end each run shows its completed count
  EXPECT_EQ("completed: 0", element_text(shots[0].dom, "completed-0"));
  EXPECT_EQ("completed: " + std::to_string(uf.metrics.tasks_completed), element_text(shots[2].dom, "completed-0"));
  EXPECT_EQ("completed: " + std::to_string(cnp.metrics.tasks_completed), element_text(shots[2].dom, "completed-1"));
  // the page's message count at each time is the run's count up to that cycle
  for (const Shot& sh : shots) {
    EXPECT_EQ("messages so far: " + std::to_string(sent_by(uf_rec, sh.cycle)) + " of " + std::to_string(uf.metrics.messages),
              element_text(sh.dom, "messages-0")) << "cycle " << sh.cycle;
    EXPECT_EQ("messages so far: " + std::to_string(sent_by(cnp_rec, sh.cycle)) + " of " + std::to_string(cnp.metrics.messages),
              element_text(sh.dom, "messages-1")) << "cycle " << sh.cycle;
  }
  EXPECT_EQ(static_cast<std::size_t>(uf.metrics.messages), sent_by(uf_rec, last));
  // in a cycle with deliveries, messages are drawn (groups of that cycle at least)
  const std::string drawn = element_text(shots[1].dom, "msgdrawn-0");
  ASSERT_EQ(0u, drawn.find("message groups drawn: ")) << drawn;
  EXPECT_GT(std::stoi(drawn.substr(std::string("message groups drawn: ").size())), 0) << drawn;
  // the legend names the message types of the runs (UF announces tasks)
  EXPECT_NE(std::string::npos, shots[0].dom.find("task_announce"));
  // each canvas has the scale bar: its label, and its length on screen in pixels
  const double scale = std::min(1.0, 640.0 / s.area().width);
  const double bar = scale_bar_length(s.area().width);
  const std::string scale_attrs = "data-scale-bar=\"" + shortest_number(bar) + " distance units\" data-scale-bar-px=\"" +
                                  std::to_string(std::lround(bar * scale)) + "\"";
  for (std::size_t at = 0, canvases = 0; canvases < 2; ++canvases) {
    at = shots[0].dom.find("<canvas", at);
    ASSERT_NE(std::string::npos, at);
    EXPECT_NE(std::string::npos, shots[0].dom.substr(at, shots[0].dom.find('>', at) - at).find(scale_attrs))
        << shots[0].dom.substr(at, 200);
    ++at;
  }

  // screenshots at two times differ and are real images
  std::vector<std::string> pngs;
  for (int c : {last / 10, last}) {
    const std::string tag = std::to_string(c);
    const std::string png = (dir / ("shot" + tag + ".png")).string();
    ASSERT_EQ(0, chromium("--window-size=1400,900 --screenshot='" + png + "'", url + "#t=" + tag,
                          (dir / "out").string(), (dir / "err").string(), (dir / ("sprofile" + tag)).string()));
    pngs.push_back(read_file_text(png));
    EXPECT_GT(pngs.back().size(), 10000u);
  }
  EXPECT_NE(pngs[0], pngs[1]);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dta
