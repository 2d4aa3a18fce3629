#include "model/scenario_summary.h"

#include "model/error.h"
#include "model/format.h"

namespace dta {

namespace {

// "1 robot", "2 robots"
std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

std::string scenario_summary(const Scenario& s, const UtilityFunction& uf) {
  std::size_t kinds[5] = {0, 0, 0, 0, 0};
  for (const Event& e : s.events()) ++kinds[e.body.index()];
  CapabilitySet robot_caps, task_caps;
  for (const Robot& r : s.robots()) robot_caps = CapabilitySet::from_bits(robot_caps.bits() | r.capabilities.bits());
  for (const Task& t : s.tasks()) task_caps = CapabilitySet::from_bits(task_caps.bits() | t.required.bits());
  std::vector<TaskId> orphans;
  for (const Task& t : s.tasks()) {
    bool anyone = false;
    for (const Robot& r : s.robots()) anyone = anyone || uf.suitability(r.capabilities, t.required) > 0.0;
    if (!anyone) orphans.push_back(t.id);
  }
  std::string line =
      count(s.robots().size(), "robot", "robots") + ", " + count(s.tasks().size(), "task", "tasks") + ", " +
      count(s.events().size(), "event", "events") + " (" + std::to_string(kinds[0]) + " enters, " +
      std::to_string(kinds[1]) + " appears, " + std::to_string(kinds[2]) + " generates, " +
      std::to_string(kinds[3]) + " fails, " + std::to_string(kinds[4]) + " transmitted), time " +
      shortest_number(s.events().front().time) + " to " + shortest_number(s.events().back().time) + ", area " +
      shortest_number(s.area().width) + "x" + shortest_number(s.area().height) + ", capabilities: robots " +
      (robot_caps.empty() ? "none" : to_file_list(robot_caps)) + "; tasks " +
      (task_caps.empty() ? "none" : to_file_list(task_caps));
  if (!orphans.empty()) {
    line += "; " + count(orphans.size(), "task", "tasks") + " no robot can do (";
    for (std::size_t i = 0; i < orphans.size() && i < 5; ++i) {
      line += (i ? ", " : "") + task_name(s.task(orphans[i]));
    }
    line += orphans.size() > 5 ? ", ...)" : ")";
  }
  return line;
}

std::size_t check_scenario_files(const std::vector<std::string>& files, Area area, int horizon,
                                 const UtilityFunction& uf, std::ostream& out, std::ostream& err) {
  std::size_t invalid = 0;
  for (const std::string& file : files) {
    try {
      const Scenario s = read_scenario_file(file, area);
      out << file << ": valid: " << scenario_summary(s, uf) << "\n";
      // what no allocator can use: commands past the horizon, tasks sent to failed robots
      for (const std::string& note : scenario_notes(s, horizon)) err << "dta: note: " << file << ": " << note << "\n";
    } catch (const Error& e) {
      ++invalid;
      out << e.what() << "\n";
    }
  }
  return invalid;
}

}  // namespace dta
