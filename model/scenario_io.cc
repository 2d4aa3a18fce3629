// Scenario files of docs/model.md#scenario-files: a hand-written single-pass parser and the canonical writer.
//
// Grammar (between any two tokens: spaces, tabs, newlines and whole `#` comment lines):
//   file     := [area] command*                       (at least one command)
//   area     := 'area' '<' w ',' h '>' '.'            (first command only; w, h > 0)
//   command  := time ':' (enters | appears | generates | fails | transmitted) '.'
//   enters   := 'UAV' '<' n '>' 'enters' 'at' point 'heading' '<' h '>'
//               [('with' | 'and')] ['speed' '<' v '>' 'and'] caps 'and' 'rank' '<' r '>'
//   appears  := 'T' '<' n '>' 'appears' 'at' point 'with' priority 'requiring' caps
//   generates:= 'UAV' '<' n '>' 'generates' 'T' '<' m '>' 'at' point 'with' priority 'requiring'
//   caps fails    := 'UAV' '<' n '>' 'fails' transmitted := 'T' '<' n '>' 'transmitted' 'to' 'UAV'
//   '<' m '>' 'from' 'user' point
//                  'with' priority 'requiring' caps
//   point    := 'pt' '<' x ',' y '>';  priority := 'priority' '<' p '>'
//   caps     := 'capability' '<' name (',' name)* '>'
// Choices where docs/model.md#scenario-files is silent:
//   - `with speed<v>` may be omitted (the configured default speed then applies); the robot's
//     capabilities then follow `heading<h>` as `with capability<...>` or `and capability<...>`.
//   - the `.` that ends a command must follow its last `>` (or `fails`) on the same line, with
//     at most spaces between; after it only spaces or a `#` comment may follow on that line
//     (one command a line; a command may wrap, but not share a line with the next one).
//   - `#` starts a comment only as the first non-blank character of a line (also between the
//     lines of a wrapped command).
//   - keywords and capability names are case-sensitive; capabilities may be file names
//     (BOMB) or short names (B), each at most once in a list.
//   - a file with no timed command (empty, or only comments) is an error.
//   - a number token longer than 400 characters is rejected before conversion.
//   - columns count bytes from 1 (a tab is one column); a UTF-8 byte-order mark is skipped.
//   - a robot that has failed may not generate tasks; a task may be transmitted to a failed
//     robot (the user does not know it failed).
//   - ids come in any order and with gaps (UAV<1> may enter before UAV<0>, the first task may be
//     T<7>); a robot id is used once, a task id once; a robot id and a task id may be equal.
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "model/error.h"
#include "model/file_io.h"
#include "model/format.h"
#include "model/scenario.h"

namespace dta {

namespace {

constexpr std::size_t kMaxNumberLength = 400;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}
bool is_word_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
}
bool is_number_char(char c) { return is_word_char(c) || c == '.' || c == '+' || c == '-'; }

// shortest text that reads back to exactly v (std::to_chars), with ".0" added to integers
std::string format_number(double v) {
  std::string s = shortest_number(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// the range an area's width and height must lie in
std::string area_range() { return "[" + shortest_number(kMinAreaSide) + ", " + shortest_number(kMaxAreaSide) + "]"; }

struct Pos {
  std::size_t line = 1;
  std::size_t column = 1;
};

struct Token {
  std::string_view text;
  Pos pos;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& source, Area default_area)
      : text_(text), source_(source), area_(default_area) {}

  Scenario parse() {
    // a UTF-8 byte-order mark is not part of the text
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    skip_blanks();
    if (!at_end() && word_at_cursor_is("area")) parse_area();
    while (true) {
      skip_blanks();
      if (at_end()) break;
      parse_command();
    }
    if (events_.empty()) {
      fail(Pos{},
           "empty scenario: the file has no commands (expected lines like `1.0: UAV<0> enters at "
           "...`)");
    }
    try {
      // robots and tasks in file order, re-indexed by ascending id
      return Scenario::from_any_order(area_, std::move(robots_), std::move(tasks_), std::move(events_));
    } catch (const Error& e) {
      // the checks above should have caught everything; name the file if not
      throw Error(source_ + ": " + e.what());
    }
  }

 private:
  // ---- the cursor: one byte at a time, keeping line and column ----
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }
  Pos here() const { return {line_, column_}; }

  void advance() {
    const char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
      line_blank_ = true;
    } else {
      ++column_;
      if (!is_space(c)) line_blank_ = false;
    }
  }

  // spaces, line breaks, and lines whose first non-blank character is '#'
  void skip_blanks() {
    while (!at_end()) {
      const char c = peek();
      if (is_space(c)) {
        advance();
      } else if (c == '#' && line_blank_) {
        while (!at_end() && peek() != '\n') advance();
      } else {
        break;
      }
    }
  }

  // spaces and tabs only (stays on the line)
  void skip_inline_spaces() {
    while (!at_end() && (peek() == ' ' || peek() == '\t')) advance();
  }

  // ---- errors ----
  [[noreturn]] void fail(Pos p, const std::string& message) const {
    throw Error(source_ + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": " +
                message);
  }

  // what stands at the cursor, for "found ..." (never longer than a few dozen characters)
  std::string found() const {
    if (at_end()) return "the end of the file";
    const char c = peek();
    if (c == '\n' || c == '\r') return "the end of the line";
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x21 || u > 0x7e) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "byte 0x%02x", u);
      return buf;
    }
    if (!is_number_char(c)) return std::string("'") + c + "'";
    std::size_t n = 0;
    while (pos_ + n < text_.size() && is_number_char(text_[pos_ + n]) && n < 25) ++n;
    std::string s(text_.substr(pos_, std::min<std::size_t>(n, 24)));
    if (n > 24) s += "...";
    return "'" + s + "'";
  }

  [[noreturn]] void fail_expected(const std::string& what) const {
    if (at_end()) {
      fail(here(), "unexpected end of file in the command that starts at line " +
                       std::to_string(command_start_.line) + " (truncated?): expected " + what);
    }
    fail(here(), "expected " + what + ", found " + found());
  }

  // ---- tokens ----
  bool word_at_cursor_is(std::string_view w) const {
    if (text_.substr(pos_, w.size()) != w) return false;
    return pos_ + w.size() >= text_.size() || !is_word_char(text_[pos_ + w.size()]);
  }

  void expect_char(char c, const std::string& what) {
    skip_blanks();
    if (at_end() || peek() != c) fail_expected(what);
    advance();
  }

  void expect_word(std::string_view w, const std::string& what) {
    skip_blanks();
    if (at_end() || !word_at_cursor_is(w)) fail_expected(what);
    for (std::size_t i = 0; i < w.size(); ++i) advance();
  }

  // a run of letters, digits and '_' (may be empty)
  Token read_word() {
    skip_blanks();
    Token t{{}, here()};
    const std::size_t start = pos_;
    while (!at_end() && is_word_char(peek())) advance();
    t.text = text_.substr(start, pos_ - start);
    return t;
  }

  // a run of characters that can make up a number (letters included, so `nan`, `1x` and
  // `1.0.0` are read whole and rejected with their text)
  Token read_number_token(const std::string& what) {
    skip_blanks();
    Token t{{}, here()};
    const std::size_t start = pos_;
    while (!at_end() && is_number_char(peek())) advance();
    t.text = text_.substr(start, pos_ - start);
    if (t.text.empty()) fail_expected(what);
    if (t.text.size() > kMaxNumberLength) {
      fail(t.pos, what + " is too long (" + std::to_string(t.text.size()) +
                      " characters; at most " + std::to_string(kMaxNumberLength) + ")");
    }
    return t;
  }

  static std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

  // a word just read, for messages: at most 24 characters, and the byte after it when that
  // byte is neither a blank nor printable ASCII (e.g. a UTF-8 letter inside a keyword)
  std::string shown(const Token& w) const {
    std::string s = quoted(w.text.substr(0, 24));
    if (w.text.size() > 24) s.insert(s.size() - 1, "...");
    if (!at_end()) {
      const auto u = static_cast<unsigned char>(peek());
      if (u >= 0x80 || (u < 0x20 && !is_space(peek())) || u == 0x7f) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " followed by byte 0x%02x", u);
        s += buf;
      }
    }
    return s;
  }

  // an unknown word where a command word belongs; at the end of the file, a truncated one
  [[noreturn]] void fail_unknown_word(const Token& w, const std::string& expected,
                                      const std::string& message) const {
    if (w.text.empty()) fail_expected(expected);
    if (at_end()) {
      fail(w.pos, "unexpected end of file in the command that starts at line " +
                      std::to_string(command_start_.line) + " (truncated?): " + shown(w) +
                      " is not " + expected);
    }
    fail(w.pos, message + ", found " + shown(w));
  }

  // a finite real number
  std::pair<double, Token> read_real(const std::string& what) {
    Token t = read_number_token(what);
    std::string_view s = t.text;
    if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range && ptr == s.data() + s.size()) {
      fail(t.pos, what + " " + quoted(t.text) + " is out of the range of a floating-point number");
    }
    if (ec != std::errc() || ptr != s.data() + s.size())
      fail(t.pos, what + " " + quoted(t.text) + " is not a number");
    if (!std::isfinite(v)) fail(t.pos, what + " " + quoted(t.text) + " is not a finite number");
    return {v, t};
  }

  // a decimal integer (sign allowed, so a negative value gets a precise message)
  std::pair<std::int64_t, Token> read_integer(const std::string& what) {
    Token t = read_number_token(what);
    std::string_view s = t.text;
    if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range)
      fail(t.pos, what + " " + quoted(t.text) + " is too large");
    if (ec != std::errc() || ptr != s.data() + s.size()) {
      double d = 0.0;
      auto [dptr, dec] = std::from_chars(s.data(), s.data() + s.size(), d);
      if (dec == std::errc() && dptr == s.data() + s.size()) {
        fail(t.pos, what + " " + quoted(t.text) + " is not an integer");
      }
      fail(t.pos, what + " " + quoted(t.text) + " is not a number");
    }
    return {v, t};
  }

  // `<n>` after UAV or T: an integer id in [0, kMaxScenarioId]
  std::pair<std::int64_t, Token> read_id(const std::string& prefix) {
    expect_char('<', "'<' after '" + prefix + "'");
    auto [id, tok] = read_integer(prefix + " id");
    if (id < 0)
      fail(tok.pos, prefix + " id " + quoted(tok.text) + " is negative (ids count from 0)");
    if (id > kMaxScenarioId) {
      fail(tok.pos, prefix + " id " + quoted(tok.text) + " is too large (ids are at most " +
                        std::to_string(kMaxScenarioId) + ")");
    }
    expect_char('>', "'>' after the " + prefix + " id");
    return {id, tok};
  }

  // ---- fields ----
  Vec2 read_point(const std::string& before) {
    expect_word("pt", "'pt' after '" + before + "'");
    expect_char('<', "'<' after 'pt'");
    auto [x, xt] = read_real("x coordinate");
    if (x < 0.0 || x > area_.width) {
      fail(xt.pos, "x coordinate " + quoted(xt.text) + " is outside the area: x must be in [0, " +
                       shortest_number(area_.width) + "]" + area_hint());
    }
    expect_char(',', "',' between the x and y coordinates");
    auto [y, yt] = read_real("y coordinate");
    if (y < 0.0 || y > area_.height) {
      fail(yt.pos, "y coordinate " + quoted(yt.text) + " is outside the area: y must be in [0, " +
                       shortest_number(area_.height) + "]" + area_hint());
    }
    expect_char('>', "'>' after the y coordinate");
    return {x, y};
  }

  std::string area_hint() const {
    return has_area_command_
               ? " (set by this file's area<w,h>)"
               : " (the configured area; a file may set its own with a first command area<w,h>.)";
  }

  CapabilitySet read_capabilities() {
    expect_char('<', "'<' after 'capability'");
    CapabilitySet caps;
    while (true) {
      skip_blanks();
      if (at_end() || !is_word_char(peek())) {
        fail_expected(
            "a capability name (ELECTRO_OPTICAL, INFRA_RED, SAR_RADAR, CHEMICAL, RADIATION, BOMB, "
            "MISSILE)");
      }
      Token name = read_word();
      std::optional<Capability> cap = parse_capability(name.text);
      if (!cap) {
        fail(name.pos, "unknown capability " + shown(name) +
                           " (expected ELECTRO_OPTICAL, INFRA_RED, SAR_RADAR, CHEMICAL, RADIATION, "
                           "BOMB or MISSILE, "
                           "or EO, IR, SAR, C, N, B, M)");
      }
      if (caps.contains(*cap))
        fail(name.pos, "capability " + quoted(name.text) + " is listed twice");
      caps.insert(*cap);
      skip_blanks();
      if (!at_end() && peek() == ',') {
        advance();
        continue;
      }
      if (!at_end() && peek() == '>') {
        advance();
        return caps;
      }
      fail_expected("',' or '>' in the capability list");
    }
  }

  int read_priority() {
    expect_word("priority", "'priority'");
    expect_char('<', "'<' after 'priority'");
    auto [p, tok] = read_integer("priority");
    if (p < 1 || p > 5)
      fail(tok.pos, "priority " + quoted(tok.text) + " is outside 1..5 (1 is the most important)");
    expect_char('>', "'>' after the priority");
    return static_cast<int>(p);
  }

  // `at pt<x,y> with priority<p> requiring capability<...>`-style tail of a task command
  Task read_task_tail(TaskId id, std::int64_t label, double time, const std::string& point_word) {
    Task t;
    t.id = id;
    t.label = label;
    t.appear_time = time;
    t.position = read_point(point_word);
    expect_word("with", "'with' before 'priority'");
    t.priority = read_priority();
    expect_word("requiring", "'requiring' after priority<...>");
    expect_word("capability", "'capability' after 'requiring'");
    t.required = read_capabilities();
    return t;
  }

  // the `.` right after the last `>` (or `fails`), then nothing but a comment on the line
  void end_command() {
    skip_inline_spaces();
    if (at_end() || peek() != '.') {
      fail(here(), "unterminated command (it starts at line " +
                       std::to_string(command_start_.line) +
                       "): expected '.' right after its last '>', found " + found());
    }
    advance();
    skip_inline_spaces();
    if (!at_end() && peek() == '\r') advance();
    if (!at_end() && peek() == '#') {
      while (!at_end() && peek() != '\n') advance();
    }
    if (!at_end() && peek() != '\n') {
      fail(here(),
           "unexpected " + found() + " after the '.' that ends the command (one command a line)");
    }
  }

  // ---- ids ----
  // Robots and tasks are kept in file order; until the end a RobotId or TaskId is a position in
  // robots_ or tasks_, and robot_at_ and task_at_ map each file id to it.
  TaskId new_task_id(std::int64_t id, const Token& tok) {
    const auto [it, added] = task_at_.try_emplace(id, tasks_.size());
    if (!added) {
      fail(tok.pos, "duplicate task id T<" + std::to_string(id) + ">: it was introduced at line " +
                        std::to_string(task_line_[it->second]));
    }
    return TaskId{static_cast<std::int32_t>(it->second)};
  }

  // the position of a robot that has entered, or an error saying what is wrong
  std::size_t known_robot(std::int64_t id, const Token& tok, const std::string& does) {
    const auto it = robot_at_.find(id);
    if (it == robot_at_.end()) fail(tok.pos, "UAV<" + std::to_string(id) + "> " + does + " before it enters");
    return it->second;
  }

  // `nan`, `inf` or `infinity` at the cursor (any case): a time that is not finite
  bool word_is_non_finite() const {
    std::size_t n = 0;
    while (pos_ + n < text_.size() && is_word_char(text_[pos_ + n]) && n < 9) ++n;
    std::string w;
    for (std::size_t i = 0; i < n; ++i)
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(text_[pos_ + i])));
    return w == "nan" || w == "inf" || w == "infinity";
  }

  // ---- commands ----
  void parse_area() {
    command_start_ = here();
    expect_word("area", "'area'");
    expect_char('<', "'<' after 'area'");
    auto [w, wt] = read_real("area width");
    if (!(w >= kMinAreaSide && w <= kMaxAreaSide)) fail(wt.pos, "area width " + quoted(wt.text) + " is outside " + area_range());
    expect_char(',', "',' between the area width and height");
    auto [h, ht] = read_real("area height");
    if (!(h >= kMinAreaSide && h <= kMaxAreaSide)) fail(ht.pos, "area height " + quoted(ht.text) + " is outside " + area_range());
    expect_char('>', "'>' after the area height");
    end_command();
    area_ = Area{w, h};
    has_area_command_ = true;
  }

  void parse_command() {
    command_start_ = here();
    const char c = peek();
    if (is_word_char(c) && !(c >= '0' && c <= '9') && !word_is_non_finite()) {
      Token w = read_word();
      if (w.text == "area") fail(w.pos, "area<w,h> may only be the first command of a file");
      fail(w.pos,
           "expected a command starting with its time (e.g. `1.0: UAV<0> enters ...`), found " +
               shown(w));
    }
    if (!is_number_char(c)) {
      fail_expected("a command starting with its time (e.g. `1.0: UAV<0> enters ...`)");
    }
    auto [time, tt] = read_real("time");
    if (time < 0.0) fail(tt.pos, "time " + quoted(tt.text) + " is negative");
    if (time > kMaxScenarioTime) {
      fail(tt.pos, "time " + quoted(tt.text) + " is past the largest time a scenario may hold (" + shortest_number(kMaxScenarioTime) +
                       " cycles)");
    }
    if (time < last_time_) {
      fail(tt.pos, "time " + quoted(tt.text) + " is earlier than the previous command's time " +
                       shortest_number(last_time_) + " (times must not decrease)");
    }
    last_time_ = time;
    expect_char(':', "':' after the time");

    Token subject = read_word();
    if (subject.text == "UAV") {
      auto [id, idt] = read_id("UAV");
      Token verb = read_word();
      if (verb.text == "enters") {
        parse_enters(id, idt, time);
      } else if (verb.text == "generates") {
        parse_generates(id, idt, time);
      } else if (verb.text == "fails") {
        parse_fails(id, idt, time);
      } else {
        fail_unknown_word(verb, "'enters', 'generates' or 'fails' after UAV<n>",
                          "unknown command: expected enters, generates or fails after UAV<n>");
      }
    } else if (subject.text == "T") {
      auto [id, idt] = read_id("T");
      Token verb = read_word();
      if (verb.text == "appears") {
        parse_appears(id, idt, time);
      } else if (verb.text == "transmitted") {
        parse_transmitted(id, idt, time);
      } else {
        fail_unknown_word(verb, "'appears' or 'transmitted' after T<n>",
                          "unknown command: expected appears or transmitted after T<n>");
      }
    } else {
      fail_unknown_word(subject, "UAV<n> or T<n> after the time",
                        "unknown command: expected UAV<n> or T<n> after the time");
    }
    end_command();
  }

  void parse_enters(std::int64_t id, const Token& idt, double time) {
    const auto [at, added] = robot_at_.try_emplace(id, robots_.size());
    if (!added) {
      fail(idt.pos, "duplicate robot id UAV<" + std::to_string(id) + ">: it entered at line " +
                        std::to_string(robot_line_[at->second]));
    }
    Robot r;
    r.id = RobotId{static_cast<std::int32_t>(at->second)};
    r.label = id;
    r.enter_time = time;
    expect_word("at", "'at' after 'enters'");
    r.position = read_point("at");
    expect_word("heading", "'heading' after the position");
    expect_char('<', "'<' after 'heading'");
    auto [h, ht] = read_real("heading");
    if (h < 0.0 || h >= 360.0)
      fail(ht.pos, "heading " + quoted(ht.text) + " is outside [0, 360) degrees");
    r.heading = h;
    expect_char('>', "'>' after the heading");
    // [with|and] [speed<v> and] capability<...>
    Token w = read_word();
    if (w.text == "with" || w.text == "and") w = read_word();
    if (w.text == "speed") {
      expect_char('<', "'<' after 'speed'");
      auto [v, vt] = read_real("speed");
      if (!(v >= kMinSpeed && v <= kMaxSpeed)) {
        fail(vt.pos, "speed " + quoted(vt.text) + " is outside [" + shortest_number(kMinSpeed) + ", " + shortest_number(kMaxSpeed) + "]");
      }
      r.speed = v;
      expect_char('>', "'>' after the speed");
      expect_word("and", "'and' after speed<...>");
      w = read_word();
    }
    if (w.text != "capability") {
      fail_unknown_word(
          w, "'with speed<v> and capability<...>' or 'with capability<...>' after heading<...>",
          "expected 'with speed<v> and capability<...>' or 'with capability<...>' after "
          "heading<...>");
    }
    r.capabilities = read_capabilities();
    expect_word("and", "'and' before 'rank'");
    expect_word("rank", "'rank' after 'and'");
    expect_char('<', "'<' after 'rank'");
    auto [rank, rt] = read_integer("rank");
    if (rank < 0) fail(rt.pos, "rank " + quoted(rt.text) + " is negative");
    if (rank > INT32_MAX) fail(rt.pos, "rank " + quoted(rt.text) + " is too large");
    r.rank = static_cast<int>(rank);
    expect_char('>', "'>' after the rank");
    robots_.push_back(r);
    robot_line_.push_back(command_start_.line);
    robot_failed_line_.push_back(0);
    events_.push_back(Event{time, RobotEnters{r.id}});
  }

  void parse_appears(std::int64_t id, const Token& idt, double time) {
    TaskId tid = new_task_id(id, idt);
    expect_word("at", "'at' after 'appears'");
    add_task(read_task_tail(tid, id, time, "at"));
    events_.push_back(Event{time, TaskAppears{tid}});
  }

  void parse_generates(std::int64_t id, const Token& idt, double time) {
    std::size_t r = known_robot(id, idt, "generates a task");
    if (robot_failed_line_[r] != 0) {
      fail(idt.pos, "UAV<" + std::to_string(id) + "> generates a task after it failed (line " +
                        std::to_string(robot_failed_line_[r]) + ")");
    }
    expect_word("T", "'T<m>' after 'generates'");
    auto [tid_raw, tidt] = read_id("T");
    TaskId tid = new_task_id(tid_raw, tidt);
    expect_word("at", "'at' after T<m>");
    add_task(read_task_tail(tid, tid_raw, time, "at"));
    events_.push_back(Event{time, TaskGenerated{RobotId{static_cast<std::int32_t>(r)}, tid}});
  }

  void parse_fails(std::int64_t id, const Token& idt, double time) {
    std::size_t r = known_robot(id, idt, "fails");
    if (robot_failed_line_[r] != 0) {
      fail(idt.pos, "UAV<" + std::to_string(id) + "> fails twice (it failed at line " +
                        std::to_string(robot_failed_line_[r]) + ")");
    }
    robot_failed_line_[r] = command_start_.line;
    events_.push_back(Event{time, RobotFails{RobotId{static_cast<std::int32_t>(r)}}});
  }

  void parse_transmitted(std::int64_t id, const Token& idt, double time) {
    TaskId tid = new_task_id(id, idt);
    expect_word("to", "'to' after 'transmitted'");
    expect_word("UAV", "'UAV<m>' after 'transmitted to'");
    auto [rid, ridt] = read_id("UAV");
    std::size_t r = known_robot(rid, ridt, "is sent a task");
    expect_word("from", "'from' after UAV<m>");
    expect_word("user", "'user' after 'from'");
    add_task(read_task_tail(tid, id, time, "user"));
    events_.push_back(Event{time, TaskTransmitted{tid, RobotId{static_cast<std::int32_t>(r)}}});
  }

  void add_task(const Task& t) {
    tasks_.push_back(t);
    task_line_.push_back(command_start_.line);
  }

  std::string_view text_;
  const std::string& source_;
  Area area_;
  bool has_area_command_ = false;

  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t column_ = 1;
  bool line_blank_ = true;  // only blanks so far on this line
  Pos command_start_;

  double last_time_ = 0.0;
  std::vector<Robot> robots_;                   // in the order they enter
  std::unordered_map<std::int64_t, std::size_t> robot_at_;  // file id -> position in robots_
  std::vector<std::size_t> robot_line_;         // line each robot entered at
  std::vector<std::size_t> robot_failed_line_;  // line it failed at, 0 if it has not
  std::vector<Task> tasks_;                     // in the order they are introduced
  std::unordered_map<std::int64_t, std::size_t> task_at_;   // file id -> position in tasks_
  std::vector<std::size_t> task_line_;  // line each task was introduced at
  std::vector<Event> events_;           // naming robots and tasks by position
};

void write_point(std::string& out, Vec2 p) {
  out += "pt<" + format_number(p.x) + ", " + format_number(p.y) + ">";
}

void write_task_tail(std::string& out, const Task& t) {
  write_point(out, t.position);
  out += " with priority<" + std::to_string(t.priority) + "> requiring capability<" +
         to_file_list(t.required) + ">";
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source, Area default_area) {
  return Parser(text, source, default_area).parse();
}

Scenario read_scenario_file(const std::string& path, Area default_area) {
  return parse_scenario(read_input_text(path), input_name(path), default_area);
}

std::string write_scenario(const Scenario& scenario, Area default_area) {
  std::string out;
  if (!(scenario.area() == default_area)) {
    out += "area<" + format_number(scenario.area().width) + ", " +
           format_number(scenario.area().height) + ">.\n";
  }
  for (const Event& ev : scenario.events()) {
    out += format_number(ev.time) + ": ";
    if (const auto* enters = std::get_if<RobotEnters>(&ev.body)) {
      const Robot& r = scenario.robot(enters->robot);
      out += robot_name(r) + " enters at ";
      write_point(out, r.position);
      out += " heading<" + format_number(r.heading) + ">";
      if (r.speed)
        out += " with speed<" + format_number(*r.speed) + "> and";
      else
        out += " with";
      out += " capability<" + to_file_list(r.capabilities) + "> and rank<" +
             std::to_string(r.rank) + ">.";
    } else if (const auto* appears = std::get_if<TaskAppears>(&ev.body)) {
      const Task& t = scenario.task(appears->task);
      out += task_name(t) + " appears at ";
      write_task_tail(out, t);
      out += ".";
    } else if (const auto* gen = std::get_if<TaskGenerated>(&ev.body)) {
      const Task& t = scenario.task(gen->task);
      out += robot_name(scenario.robot(gen->by)) + " generates " + task_name(t) + " at ";
      write_task_tail(out, t);
      out += ".";
    } else if (const auto* fails = std::get_if<RobotFails>(&ev.body)) {
      out += robot_name(scenario.robot(fails->robot)) + " fails.";
    } else if (const auto* sent = std::get_if<TaskTransmitted>(&ev.body)) {
      const Task& t = scenario.task(sent->task);
      out += task_name(t) + " transmitted to " + robot_name(scenario.robot(sent->to)) + " from user ";
      write_task_tail(out, t);
      out += ".";
    }
    out += "\n";
  }
  return out;
}

}  // namespace dta
