#include "sim/utility_table.h"

#include <cstdio>
#include <optional>
#include <string>

#include "model/error.h"
#include "model/format.h"
#include "sim/simulation.h"

namespace dta {

void write_utility_table(const Scenario& scenario, const CapabilityData& data, AllocatorKind kind,
                         const SimOptions& options, std::uint64_t seed, std::int64_t robot, int time, std::ostream& out) {
  const std::optional<RobotId> found = scenario.find_robot(robot);
  if (!found) {
    std::string ids;
    for (std::size_t i = 0; i < scenario.robots().size() && i < 10; ++i) ids += (i ? ", " : "") + robot_name(scenario.robots()[i]);
    if (scenario.robots().size() > 10) ids += ", ...";
    throw Error("--robot " + std::to_string(robot) + ": the scenario has no UAV<" + std::to_string(robot) + "> (its robots: " +
                (ids.empty() ? std::string("none") : ids) + ")");
  }
  const RobotId id = *found;
  const std::string name = robot_name(scenario.robot(id));
  Simulation sim(scenario, data, kind, options, seed);
  sim.run_to_decision(time, id);
  if (!sim.present(id)) {
    throw Error(name + " has not entered by cycle " + std::to_string(time));
  }
  const RobotSelf self = sim.self(id, time);
  const RobotAgent& agent = sim.agent(id);
  const CapabilitySet caps = scenario.robot(id).capabilities;
  const std::optional<TaskId> target = agent.target();

  out << name << " (" << to_file_list(caps) << "), " << to_string(kind) << ", at cycle " << time
      << " after its decision: position (" << number_12g(self.position.x) << ", " << number_12g(self.position.y) << "), energy "
      << number_12g(self.energy) << (sim.failed(id) ? ", FAILED" : "") << ", target "
      << (target ? task_name(scenario.task(*target)) : std::string("none")) << "\n";
  const UtilityFunction& u = sim.utility_model().function();
  const UtilityWeights& w = u.params().weights;
  out << "U = " << number_12g(w.proximity) << " D + " << number_12g(w.priority) << " P + " << number_12g(w.suitability) << " S + "
      << number_12g(w.rarity) << " R (0 if not eligible)\n";
  char row[2048];  // a row is far shorter: the capability list is at most a few hundred characters
  std::snprintf(row, sizeof row, "%-2s %-8s %-4s %-22s %10s %9s %9s %9s %9s %10s  %s\n", "", "task", "p", "requires",
                "distance", "D", "P", "S", "R", "U", "eligibility");
  out << row;
  int shown = 0;
  for (const TaskInfo& t : agent.known_tasks()) {
    if (!sim.task_active(t.id)) continue;
    const double d = travel_distance(self.position, t.position);
    const UtilityTerms terms = u.evaluate(caps, t.required, t.priority, d, self.energy);
    const bool is_target = target && *target == t.id;
    const std::string task = task_name(scenario.task(t.id));
    std::snprintf(row, sizeof row, "%-2s %-8s %-4d %-22s %10.4f %9.6f %9.6f %9.6f %9.6f %10.6f  %s\n",
                  is_target ? "*" : "", task.c_str(), t.priority, to_file_list(t.required).c_str(), d, terms.proximity,
                  terms.priority, terms.suitability, terms.rarity, terms.total,
                  std::string(to_string(terms.eligibility)).c_str());
    out << row;
    ++shown;
  }
  if (shown == 0) out << "(it knows of no task active at cycle " << time << ")\n";
}

}  // namespace dta
