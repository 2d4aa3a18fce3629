#include "sim/verification.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "model/error.h"

namespace dta {

namespace {

// reads `<digits>` after `prefix` at pos, an id of at most kMaxScenarioId; advances pos
bool read_id(std::string_view s, std::size_t& pos, std::string_view prefix, std::int64_t& out) {
  while (pos < s.size() && s[pos] == ' ') ++pos;
  if (s.substr(pos, prefix.size()) != prefix) return false;
  pos += prefix.size();
  std::size_t start = pos;
  std::int64_t v = 0;
  while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) {
    v = v * 10 + (s[pos] - '0');
    if (v > kMaxScenarioId) return false;
    ++pos;
  }
  if (pos == start || pos >= s.size() || s[pos] != '>') return false;
  ++pos;
  out = v;
  return true;
}

}  // namespace

std::vector<Expectation> parse_expectations(std::string_view text, const std::string& source) {
  std::vector<Expectation> out;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_no;
    pos = end + 1;
    constexpr std::string_view kTag = "# expect:";
    if (line.substr(0, kTag.size()) != kTag) continue;
    const std::string where = source + ":" + std::to_string(line_no) + ": ";
    std::string_view rest = line.substr(kTag.size());
    std::size_t p = 0;
    Expectation e;
    e.line = std::string(rest.substr(std::min(rest.find_first_not_of(' '), rest.size())));
    if (!read_id(rest, p, "UAV<", e.robot)) throw Error(where + "expected `# expect: UAV<n> completes ...`");
    while (p < rest.size() && rest[p] == ' ') ++p;
    constexpr std::string_view kCompletes = "completes";
    if (rest.substr(p, kCompletes.size()) != kCompletes) throw Error(where + "expected `completes` after the robot");
    p += kCompletes.size();
    while (p < rest.size() && rest[p] == ' ') ++p;
    if (rest.substr(p) == "nothing") {
      out.push_back(std::move(e));
      continue;
    }
    for (;;) {
      std::int64_t task = 0;
      if (!read_id(rest, p, "T<", task)) throw Error(where + "expected a task `T<n>` or `nothing`");
      e.completes.push_back(task);
      while (p < rest.size() && rest[p] == ' ') ++p;
      if (p >= rest.size()) break;
      if (rest[p] != ',') throw Error(where + "expected `,` between tasks");
      ++p;
    }
    out.push_back(std::move(e));
  }
  if (out.empty()) throw Error(source + ": no `# expect:` line");
  return out;
}

VerificationResult check_verification(const Scenario& scenario, const std::vector<Expectation>& expectations,
                                      const CapabilityData& data, const SimOptions& options) {
  VerificationResult v;
  v.run = run(scenario, data, AllocatorKind::Utility, options, 1);
  for (const Expectation& e : expectations) {
    const std::optional<RobotId> robot = scenario.find_robot(e.robot);
    if (!robot) {
      v.failures.push_back(e.line + ": the scenario has no such robot");
      continue;
    }
    const auto missing = std::find_if(e.completes.begin(), e.completes.end(),
                                      [&](std::int64_t t) { return !scenario.find_task(t); });
    if (missing != e.completes.end()) {
      v.failures.push_back(e.line + ": the scenario has no task T<" + std::to_string(*missing) + ">");
      continue;
    }
    // what the robot completed, in order of completion (same cycle: by id)
    std::vector<const TaskRecord*> done;
    for (const TaskRecord& t : v.run.tasks) {
      if (t.completed_by && *t.completed_by == *robot) done.push_back(&t);
    }
    std::sort(done.begin(), done.end(), [](const TaskRecord* a, const TaskRecord* b) {
      return *a->completion_cycle != *b->completion_cycle ? *a->completion_cycle < *b->completion_cycle : a->id < b->id;
    });
    std::vector<std::int64_t> got;
    std::string got_text;
    for (const TaskRecord* t : done) {
      const Task& task = scenario.task(t->id);
      got.push_back(task.label);
      if (!got_text.empty()) got_text += ", ";
      got_text += task_name(task) + " at cycle " + std::to_string(*t->completion_cycle);
    }
    if (got != e.completes) {
      v.failures.push_back(e.line + ": got " + (got_text.empty() ? std::string("nothing") : got_text));
    }
  }
  v.pass = v.failures.empty();
  return v;
}

const std::vector<std::string>& verification_names() {
  static const std::vector<std::string> names = {"basic",    "temporal", "capability",     "priority",
                                                 "proximity", "rarity",   "duplicate_work", "two_robot_capability"};
  return names;
}

void verify_folder(const std::string& dir, const CapabilityData& data, const SimOptions& options, Area area,
                   std::ostream& out) {
  int failed = 0;
  for (const std::string& name : verification_names()) {
    const std::string path = dir + "/" + name + ".txt";
    try {
      std::ifstream in(path, std::ios::binary);
      if (!in) throw Error(path + ": cannot read the file");
      std::ostringstream buffer;
      buffer << in.rdbuf();
      const std::string text = buffer.str();
      const Scenario scenario = parse_scenario(text, path, area);
      const VerificationResult v = check_verification(scenario, parse_expectations(text, path), data, options);
      if (v.pass) {
        out << "PASS " << name << "\n";
      } else {
        ++failed;
        out << "FAIL " << name;
        for (const std::string& why : v.failures) out << ": " << why;
        out << "\n";
      }
    } catch (const Error& e) {
      ++failed;
      out << "FAIL " << name << ": " << e.what() << "\n";
    }
  }
  // the lines first, then the error main() prints
  out.flush();
  if (failed > 0) {
    throw Error(std::to_string(failed) + " of " + std::to_string(verification_names().size()) +
                " verification scenarios failed");
  }
}

}  // namespace dta
