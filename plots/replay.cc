#include "plots/replay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "model/capability.h"
#include "model/error.h"
#include "model/format.h"

namespace dta {

namespace {

int caps_bits(CapabilitySet caps) {
  int b = 0;
  for (int i = 0; i < kCapabilityCount; ++i) {
    if (caps.contains(kAllCapabilities[static_cast<std::size_t>(i)])) b |= 1 << i;
  }
  return b;
}

// tenths of a distance unit, as an integer
long tenths(double v) { return std::lround(v * 10.0); }

// The two palettes of the page, disjoint so that a message is never taken for a robot or task:
// robots and tasks by their first capability (the first 7 colours of the common "tab10" set),
// messages by type. The message colours were picked one by one from a grid of sRGB colours of
// lightness 20..72 (visible as thin lines on the light canvas), each the farthest (CIE76
// colour difference) from the capability colours, the page's other colours (background, grey
// rings, black failed robots, the yellow flash, the energy ring's green and red) and the
// message colours before it: each is at least 32 from every capability colour, 30 from the
// other colours of the page and 29 from the other message colours (a difference of about 2
// is just noticeable).
constexpr std::array<std::string_view, kCapabilityCount> kCapabilityColours = {
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"};
constexpr std::array<std::string_view, kMessageTypeCount> kMessageColours = {
    "#0000ff", "#ff22ff", "#666600", "#0022aa", "#22aa88", "#660044", "#ff0088", "#ff8888", "#aa66ff",
    "#cc8844", "#2288ff", "#cc00aa", "#004400", "#880022", "#88aa66", "#aaaa00", "#aa00ff"};
static_assert(std::none_of(kMessageColours.begin(), kMessageColours.end(), [](std::string_view c) { return c.empty(); }),
              "kMessageColours needs a colour for every message type");

template <std::size_t N>
std::string json_colours(const std::array<std::string_view, N>& colours) {
  std::string s = "[";
  for (std::size_t i = 0; i < N; ++i) s += (i ? ",\"" : "\"") + std::string(colours[i]) + "\"";
  return s + "]";
}

// a JSON string (names only: escapes quotes, backslashes and control characters, and '<' so
// the text cannot close the script element)
std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '<') {
      o += "\\u003c";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      o += ' ';
    } else {
      o += c;
    }
  }
  return o + "\"";
}

// the page's script: state from the events up to a cycle, drawn on one canvas per run
constexpr const char* kScript = R"JS(
(function () {
  "use strict";
  window.addEventListener("error", function (e) { document.body.setAttribute("data-error", String(e.message)); });
  const D = JSON.parse(document.getElementById("replay-data").textContent);
  const CAP_COLOURS = D.capColours, MSG_COLOURS = D.msgColours;  // disjoint (see replay.cc)
  const K = { enters: 0, fails: 1, appears: 2, generated: 3, transmitted: 4, target: 5, cleared: 6, completed: 7, absent: 8, move: 9 };
  // messages: groups [cycle, type, from, to, count]; from/to a robot index, CENTRAL or MANY
  const CENTRAL = -1, MANY = -2, LIFE = D.msgLife, MAXDRAWN = D.msgMax;
  const nR = D.robots.length, nT = D.tasks.length;
  function firstCap(bits) { for (let i = 0; i < 7; ++i) if (bits & (1 << i)) return i; return 0; }
  const views = D.runs.map(function (run, ri) {
    const wrap = document.createElement("div");
    wrap.className = "run";
    const h = document.createElement("h2");
    h.textContent = run.name;
    const canvas = document.createElement("canvas");
    const scale = Math.min(1, 640 / D.area[0]);
    canvas.width = Math.round(D.area[0] * scale);
    canvas.height = Math.round(D.area[1] * scale);
    canvas.setAttribute("data-scale-bar", D.scaleLabel);  // what the scale bar shows, and its length on screen
    canvas.setAttribute("data-scale-bar-px", String(Math.round(D.scaleBar * scale)));
    const m = document.createElement("div");
    m.className = "metrics";
    m.id = "metrics-" + ri;
    wrap.style.width = canvas.width + "px";  // the counts wrap under their canvas, so runs sit side by side
    wrap.appendChild(h); wrap.appendChild(canvas); wrap.appendChild(m);
    document.getElementById("runs").appendChild(wrap);
    // cycle -> first event index of that cycle
    const ev = run.ev, n = ev.length / 6;
    let hub = false;
    for (let i = 0; i < run.msg.length; i += 5) if (run.msg[i + 2] === CENTRAL || run.msg[i + 3] === CENTRAL) { hub = true; break; }
    return { run: run, canvas: canvas, ctx: canvas.getContext("2d"), scale: scale, m: m, ev: ev, n: n,
             msg: run.msg, nm: run.msg.length / 5, mat: 0, msgs: 0, drawn: 0, hub: hub,
             rx: new Float64Array(nR), ry: new Float64Array(nR), present: new Uint8Array(nR), failed: new Uint8Array(nR),
             dist: new Float64Array(nR), target: new Int32Array(nR).fill(-1),
             tvis: new Uint8Array(nT), tdone: new Uint8Array(nT), at: 0, cycle: -1, completed: 0, flashes: [] };
  });
  function reset(v) {
    v.present.fill(0); v.failed.fill(0); v.dist.fill(0); v.target.fill(-1); v.tvis.fill(0); v.tdone.fill(0);
    v.at = 0; v.cycle = -1; v.completed = 0; v.flashes = []; v.mat = 0; v.msgs = 0;
  }
  // applies the events of cycles <= c
  function advance(v, c) {
    if (c < v.cycle) reset(v);
    const ev = v.ev;
    while (v.at < v.n && ev[v.at * 6] <= c) {
      const o = v.at * 6, kind = ev[o + 1], r = ev[o + 2], t = ev[o + 3], x = ev[o + 4] / 10, y = ev[o + 5] / 10;
      if (kind === K.enters) { v.present[r] = 1; v.rx[r] = x; v.ry[r] = y; }
      else if (kind === K.fails) { v.failed[r] = 1; v.target[r] = -1; }
      else if (kind === K.appears || kind === K.generated || kind === K.transmitted) { if (t >= 0) v.tvis[t] = 1; }
      else if (kind === K.target) { v.target[r] = t; }
      else if (kind === K.cleared || kind === K.absent) { v.target[r] = -1; }
      else if (kind === K.completed) { if (t >= 0 && !v.tdone[t]) { v.tdone[t] = 1; v.completed++; } if (r >= 0) v.target[r] = -1; v.flashes.push([ev[o], x, y]); }
      else if (kind === K.move) { v.dist[r] += Math.hypot(x - v.rx[r], y - v.ry[r]); v.rx[r] = x; v.ry[r] = y; }
      v.at++;
    }
    const mg = v.msg;
    while (v.mat < v.nm && mg[v.mat * 5] <= c) { v.msgs += mg[v.mat * 5 + 4]; v.mat++; }
    v.cycle = c;
  }
  function draw(v) {
    const ctx = v.ctx, s = v.scale;
    ctx.fillStyle = "#f7f7f2"; ctx.fillRect(0, 0, v.canvas.width, v.canvas.height);
    ctx.strokeStyle = "#999"; ctx.strokeRect(0.5, 0.5, v.canvas.width - 1, v.canvas.height - 1);
    let visible = 0;
    for (let t = 0; t < nT; ++t) {
      if (!v.tvis[t]) continue;
      const T = D.tasks[t], rad = (7 - T[1]) * 1.6;
      ctx.beginPath(); ctx.arc(T[3] / 10 * s, T[4] / 10 * s, rad, 0, 6.2832);
      if (v.tdone[t]) { ctx.strokeStyle = "#bbb"; ctx.stroke(); }
      else { visible++; ctx.fillStyle = CAP_COLOURS[firstCap(T[2])]; ctx.globalAlpha = 0.55; ctx.fill(); ctx.globalAlpha = 1; }
    }
    ctx.strokeStyle = "rgba(0,0,0,0.35)";
    ctx.beginPath();
    for (let r = 0; r < nR; ++r) {
      const t = v.target[r];
      if (!v.present[r] || v.failed[r] || t < 0) continue;
      ctx.moveTo(v.rx[r] * s, v.ry[r] * s); ctx.lineTo(D.tasks[t][3] / 10 * s, D.tasks[t][4] / 10 * s);
    }
    ctx.stroke();
    let alive = 0;
    for (let r = 0; r < nR; ++r) {
      if (!v.present[r]) continue;
      const x = v.rx[r] * s, y = v.ry[r] * s;
      if (v.failed[r]) { ctx.fillStyle = "#000"; ctx.fillRect(x - 3, y - 3, 6, 6); continue; }
      alive++;
      ctx.fillStyle = CAP_COLOURS[firstCap(D.robots[r][1])];
      ctx.beginPath(); ctx.moveTo(x, y - 6); ctx.lineTo(x + 5, y + 4); ctx.lineTo(x - 5, y + 4); ctx.closePath(); ctx.fill();
      const left = Math.max(0, 1 - v.dist[r] / D.endurance);
      ctx.strokeStyle = left > 0.25 ? "#2a2" : "#d22";
      ctx.beginPath(); ctx.arc(x, y, 8, -1.5708, -1.5708 + 6.2832 * left); ctx.stroke();
    }
    // the central parties' place (broadcaster, contractor, planner, oracle, user)
    const hx = v.canvas.width / 2, hy = 10;
    if (v.hub) { ctx.fillStyle = "#444"; ctx.fillRect(hx - 5, hy - 5, 10, 10); ctx.fillText("centre", hx + 8, hy + 4); }
    // messages of the last LIFE cycles, the most recent first, at most MAXDRAWN groups drawn
    // (and 4 MAXDRAWN looked at: groups whose robot is not on the canvas are skipped)
    let drawn = 0, seen = 0;
    const mg = v.msg;
    function end(i) {
      if (i === CENTRAL) return [hx, hy];
      if (i >= 0 && v.present[i]) return [v.rx[i] * s, v.ry[i] * s];
      return null;
    }
    for (let i = v.mat - 1; i >= 0 && drawn < MAXDRAWN && seen < 4 * MAXDRAWN; --i, ++seen) {
      const o = i * 5, age = v.cycle - mg[o];
      if (age >= LIFE) break;
      const from = mg[o + 2], to = mg[o + 3], k = (age + 1) / LIFE;
      ctx.strokeStyle = MSG_COLOURS[mg[o + 1]];
      ctx.fillStyle = ctx.strokeStyle;
      ctx.globalAlpha = 1 - age / LIFE;
      ctx.beginPath();
      if (to === MANY || from === MANY) {
        // a broadcast spreads from its sender; converging replies close on their recipient
        const p = end(to === MANY ? from : to);
        if (!p) continue;
        ctx.arc(p[0], p[1], 4 + 36 * (to === MANY ? k : 1 - k), 0, 6.2832);
        ctx.stroke();
      } else {
        const p = end(from), q = end(to);
        if (!p || !q) continue;
        ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]); ctx.stroke();
        ctx.beginPath(); ctx.arc(p[0] + (q[0] - p[0]) * k, p[1] + (q[1] - p[1]) * k, 2.5, 0, 6.2832); ctx.fill();
      }
      drawn++;
    }
    ctx.globalAlpha = 1;
    v.drawn = drawn;
    for (const f of v.flashes) {
      const age = v.cycle - f[0];
      if (age < 0 || age > 15) continue;
      ctx.strokeStyle = "rgba(255,200,0," + (1 - age / 15) + ")";
      ctx.beginPath(); ctx.arc(f[1] * s, f[2] * s, 6 + age, 0, 6.2832); ctx.stroke();
    }
    // the scale bar, bottom left, over a light backing: D.scaleBar distance units (a round
    // length, at most a fifth of the area's width) and its label
    const bw = D.scaleBar * s, bx = 10, by = v.canvas.height - 10;
    ctx.save();
    ctx.font = "11px sans-serif";
    const tw = ctx.measureText(D.scaleLabel).width;
    ctx.fillStyle = "rgba(247,247,242,0.85)"; ctx.fillRect(bx - 4, by - 20, Math.max(bw, tw) + 8, 26);
    ctx.strokeStyle = "#222"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(bx, by - 5); ctx.lineTo(bx, by); ctx.lineTo(bx + bw, by); ctx.lineTo(bx + bw, by - 5); ctx.stroke();
    ctx.fillStyle = "#222";
    ctx.fillText(D.scaleLabel, bx, by - 8);
    ctx.restore();
    let fleet = 0;
    for (let r = 0; r < nR; ++r) fleet += v.dist[r];
    v.m.innerHTML = "";
    const items = [["robots", alive, "robots-" ], ["active tasks", visible, "active-"], ["completed", v.completed, "completed-"],
                   ["distance so far", fleet.toFixed(1), "distance-"], ["messages so far", v.msgs + " of " + v.run.messages, "messages-"],
                   ["message groups drawn", v.drawn, "msgdrawn-"]];
    for (const it of items) {
      const sp = document.createElement("span");
      sp.id = it[2] + views.indexOf(v);
      sp.textContent = it[0] + ": " + it[1];
      v.m.appendChild(sp);
    }
  }
  const slider = document.getElementById("time"), label = document.getElementById("time-label");
  const play = document.getElementById("play"), speed = document.getElementById("speed");
  slider.max = String(D.maxCycle);
  function show(c) {
    c = Math.max(0, Math.min(D.maxCycle, Math.floor(c)));
    slider.value = String(c);
    label.textContent = "cycle " + c + " / " + D.maxCycle;
    document.body.setAttribute("data-cycle", String(c));
    for (const v of views) { advance(v, c); draw(v); }
  }
  let playing = false, last = 0, pos = 0;
  function frame(ts) {
    if (!playing) return;
    if (last) pos += (ts - last) / 1000 * 30 * Number(speed.value);
    last = ts;
    if (pos >= D.maxCycle) { pos = D.maxCycle; playing = false; play.textContent = "play"; }
    show(pos);
    if (playing) requestAnimationFrame(frame);
  }
  play.addEventListener("click", function () {
    playing = !playing; play.textContent = playing ? "pause" : "play";
    if (playing) { if (pos >= D.maxCycle) pos = 0; last = 0; requestAnimationFrame(frame); }
  });
  slider.addEventListener("input", function () { pos = Number(slider.value); show(pos); });
  const hm = /t=(\d+)/.exec(location.hash);
  pos = hm ? Number(hm[1]) : 0;
  // the legend of the message types that occur
  const legend = document.getElementById("msg-legend");
  const seen = new Set();
  for (const v of views) for (let i = 0; i < v.nm; ++i) seen.add(v.msg[i * 5 + 1]);
  for (const t of Array.from(seen).sort(function (a, b) { return a - b; })) {
    const sp = document.createElement("span"), sw = document.createElement("i");
    sw.style.background = MSG_COLOURS[t];
    sp.appendChild(sw); sp.appendChild(document.createTextNode(D.msgTypes[t]));
    legend.appendChild(sp);
  }
  document.getElementById("scenario-robots").textContent = String(nR);
  document.getElementById("scenario-tasks").textContent = String(nT);
  show(pos);
  // #bench: time 200 frames (forward steps and backward seeks) and report the mean in the DOM;
  // then 200 frames of playing at 16x (8 cycles a frame at 60 frames a second) from a quarter in
  if (/bench/.test(location.hash)) {
    const t0 = performance.now();
    for (let i = 0; i < 200; ++i) show(i % 2 ? (i * 37) % (D.maxCycle + 1) : i * D.maxCycle / 200);
    document.body.setAttribute("data-frame-ms", ((performance.now() - t0) / 200).toFixed(2));
    const from = Math.floor(D.maxCycle / 4);
    show(from);
    const t1 = performance.now();
    for (let i = 1; i <= 200; ++i) show(from + 8 * i);
    document.body.setAttribute("data-play-ms", ((performance.now() - t1) / 200).toFixed(2));
  }
})();
)JS";

constexpr const char* kStyle = R"CSS(
body { font: 14px sans-serif; margin: 12px; color: #222; }
#controls { margin: 8px 0; display: flex; gap: 12px; align-items: center; }
#time { width: 480px; }
#runs { display: flex; flex-wrap: wrap; gap: 16px; }
.run h2 { font-size: 16px; margin: 4px 0; }
.metrics span { margin-right: 12px; display: inline-block; }
canvas { border: 1px solid #ccc; }
.legend span { display: inline-block; margin-right: 10px; }
.legend i { display: inline-block; width: 10px; height: 10px; margin-right: 3px; }
)CSS";

}  // namespace

void MessageGrouper::add(const MessageEvent& m) {
  const auto end_of = [](const Address& a) { return a.party == Party::Robot ? a.robot.value : kCentralParty; };
  const std::int32_t from = end_of(m.from), to = end_of(m.to);
  ++deliveries_;
  if (!groups_.empty()) {
    MessageGroup& g = groups_.back();
    if (g.cycle == m.cycle && g.type == m.type) {
      // a ring takes in more of its direction; a single delivery becomes one with another
      // about the same task
      const bool same_task = g.task == m.task;
      // the same sender to another robot: a broadcast
      if (g.from == from && to >= 0 && (g.to == kSeveralRobots || (same_task && g.to >= 0 && g.to != to))) {
        g.to = kSeveralRobots;
        ++g.count;
        return;
      }
      // another robot to the same recipient: replies converging (bids)
      if (g.to == to && from >= 0 && (g.from == kSeveralRobots || (same_task && g.from >= 0 && g.from != from))) {
        g.from = kSeveralRobots;
        ++g.count;
        return;
      }
    }
  }
  groups_.push_back({m.cycle, m.type, from, to, 1, m.task});
}

std::vector<MessageGroup> group_messages(const std::vector<MessageEvent>& messages) {
  MessageGrouper g;
  for (const MessageEvent& m : messages) g.add(m);
  return g.groups();
}

double scale_bar_length(double width) {
  if (!(width > 0.0) || !std::isfinite(width)) throw Error("replay: the area's width must be positive");
  const double most = width / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(most)));
  for (const double m : {5.0, 2.0}) {
    if (m * decade <= most * (1.0 + 1e-12)) return m * decade;
  }
  return decade;
}

std::string replay_html(const Scenario& scenario, const std::vector<ReplayRun>& runs, double endurance) {
  if (runs.empty()) throw Error("replay: no runs");
  if (!(endurance > 0.0) || !std::isfinite(endurance)) throw Error("replay: endurance must be positive");
  const auto n_robots = static_cast<std::int32_t>(scenario.robots().size());
  const auto n_tasks = static_cast<std::int32_t>(scenario.tasks().size());
  std::string data = "{\"area\":[" + std::to_string(scenario.area().width) + "," + std::to_string(scenario.area().height) +
                     "],\"endurance\":" + std::to_string(endurance) + ",\"robots\":[";
  // robots: [file id, capability bits]; tasks: [file id, priority, capability bits, x*10, y*10]; the
  // events and messages name them by their index in these lists (RobotId and TaskId values)
  for (std::size_t i = 0; i < scenario.robots().size(); ++i) {
    const Robot& r = scenario.robots()[i];
    data += (i ? ",[" : "[") + std::to_string(r.label) + "," + std::to_string(caps_bits(r.capabilities)) + "]";
  }
  data += "],\"tasks\":[";
  for (std::size_t i = 0; i < scenario.tasks().size(); ++i) {
    const Task& t = scenario.tasks()[i];
    data += (i ? ",[" : "[") + std::to_string(t.label) + "," + std::to_string(t.priority) + "," +
            std::to_string(caps_bits(t.required)) + "," + std::to_string(tenths(t.position.x)) + "," +
            std::to_string(tenths(t.position.y)) + "]";
  }
  data += "],\"runs\":[";
  int max_cycle = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const ReplayRun& run = runs[k];
    data += (k ? ",{" : "{") + std::string("\"name\":") + json_string(run.allocator) +
            ",\"messages\":" + std::to_string(run.metrics.messages) + ",\"ev\":[";
    bool first = true;
    for (const TraceEvent& e : run.events) {
      int r = -1, t = -1;
      if (e.robot) {
        r = e.robot->value;
        if (r < 0 || r >= n_robots) throw Error("replay: the trace names robot number " + std::to_string(r) + ", not in the scenario");
      }
      if (e.task) {
        t = e.task->value;
        if (t < 0 || t >= n_tasks) throw Error("replay: the trace names task number " + std::to_string(t) + ", not in the scenario");
      }
      max_cycle = std::max(max_cycle, e.cycle);
      if (!first) data += ',';
      first = false;
      data += std::to_string(e.cycle) + "," + std::to_string(static_cast<int>(e.kind)) + "," + std::to_string(r) + "," +
              std::to_string(t) + "," + std::to_string(tenths(e.position.x)) + "," + std::to_string(tenths(e.position.y));
    }
    data += "],\"msg\":[";
    first = true;
    // robots by their index in the scenario
    const auto end_index = [&](std::int32_t end) {
      if (end >= n_robots) throw Error("replay: a message names robot number " + std::to_string(end) + ", not in the scenario");
      return end;
    };
    for (const MessageGroup& g : run.messages) {
      max_cycle = std::max(max_cycle, g.cycle);
      if (!first) data += ',';
      first = false;
      data += std::to_string(g.cycle) + "," + std::to_string(index_of(g.type)) + "," + std::to_string(end_index(g.from)) +
              "," + std::to_string(end_index(g.to)) + "," + std::to_string(g.count);
    }
    data += "]}";
  }
  data += "],\"maxCycle\":" + std::to_string(max_cycle) + ",\"msgLife\":" + std::to_string(kMessageLifeCycles) +
          ",\"msgMax\":" + std::to_string(kMaxDrawnMessages) + ",\"msgTypes\":[";
  for (int t = 0; t < kMessageTypeCount; ++t) {
    data += (t ? "," : "") + json_string(std::string(to_string(static_cast<MessageType>(t))));
  }
  data += "],\"capColours\":" + json_colours(kCapabilityColours) + ",\"msgColours\":" + json_colours(kMessageColours);
  const double bar = scale_bar_length(scenario.area().width);
  data += ",\"scaleBar\":" + shortest_number(bar) + ",\"scaleLabel\":" + json_string(shortest_number(bar) + " distance units");
  data += "}";

  std::string legend;
  for (int i = 0; i < kCapabilityCount; ++i) {
    legend += "<span><i style=\"background:" + std::string(kCapabilityColours[static_cast<std::size_t>(i)]) + "\"></i>" +
              std::string(file_name(kAllCapabilities[static_cast<std::size_t>(i)])) + "</span>";
  }
  std::string names;
  for (const ReplayRun& r : runs) names += (names.empty() ? "" : ", ") + r.allocator;
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>dta replay: ";
  html += names;
  html += "</title>\n<style>";
  html += kStyle;
  html += "</style></head>\n<body>\n<h1>dta replay</h1>\n<p>scenario: <span id=\"scenario-robots\"></span> robots, "
          "<span id=\"scenario-tasks\"></span> tasks; allocators: ";
  html += names;
  html += "</p>\n<p class=\"legend\">capability colours: " + legend +
          " &mdash; triangles: robots (ring: energy left), discs: tasks (larger: higher priority; grey ring: completed), "
          "lines: robot to its target, yellow rings: completions</p>\n"
          "<p class=\"legend\" id=\"msg-legend\">messages (a line and a dot from sender to recipient; a spreading ring: "
          "a broadcast; a closing ring: replies converging; the square: the central parties): </p>\n"
          "<div id=\"controls\"><button id=\"play\">play</button><input id=\"time\" type=\"range\" min=\"0\" max=\"0\" value=\"0\">"
          "<span id=\"time-label\"></span><label>speed <select id=\"speed\"><option value=\"0.25\">0.25x</option>"
          "<option value=\"1\" selected>1x</option><option value=\"4\">4x</option><option value=\"16\">16x</option></select></label></div>\n"
          "<div id=\"runs\"></div>\n<script type=\"application/json\" id=\"replay-data\">";
  html += data;
  html += "</script>\n<script>";
  html += kScript;
  html += "</script>\n</body></html>\n";
  return html;
}

}  // namespace dta
