#include "sim/utility_table.h"

#include <cstdio>
#include <optional>
#include <string>

#include "model/error.h"
#include "model/format.h"
#include "sim/simulation.h"

namespace dta {

void write_utility_table(const Scenario& scenario, const CapabilityData& data, AllocatorKind kind,
                         const SimOptions& options, std::uint64_t seed, int robot, int time, std::ostream& out) {
  if (robot < 0 || static_cast<std::size_t>(robot) >= scenario.robots().size()) {
    throw Error("--robot " + std::to_string(robot) + ": the scenario has robots 0.." +
                std::to_string(static_cast<int>(scenario.robots().size()) - 1));
  }
  const RobotId id{robot};
  Simulation sim(scenario, data, kind, options, seed);
  sim.run_to_decision(time, id);
  if (!sim.present(id)) {
    throw Error("UAV<" + std::to_string(robot) + "> has not entered by cycle " + std::to_string(time));
  }
  const RobotSelf self = sim.self(id, time);
  const RobotAgent& agent = sim.agent(id);
  const CapabilitySet caps = scenario.robot(id).capabilities;
  const std::optional<TaskId> target = agent.target();

  out << "UAV<" << robot << "> (" << to_file_list(caps) << "), " << to_string(kind) << ", at cycle " << time
      << " after its decision: position (" << number_12g(self.position.x) << ", " << number_12g(self.position.y) << "), energy "
      << number_12g(self.energy) << (sim.failed(id) ? ", FAILED" : "") << ", target "
      << (target ? "T<" + std::to_string(target->value) + ">" : std::string("none")) << "\n";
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
    const std::string name = "T<" + std::to_string(t.id.value) + ">";
    std::snprintf(row, sizeof row, "%-2s %-8s %-4d %-22s %10.4f %9.6f %9.6f %9.6f %9.6f %10.6f  %s\n",
                  is_target ? "*" : "", name.c_str(), t.priority, to_file_list(t.required).c_str(), d, terms.proximity,
                  terms.priority, terms.suitability, terms.rarity, terms.total,
                  std::string(to_string(terms.eligibility)).c_str());
    out << row;
    ++shown;
  }
  if (shown == 0) out << "(it knows of no task active at cycle " << time << ")\n";
}

}  // namespace dta
