// The writer of configuration files (docs/model.md#configuration-files), the inverse of parse_config.
#include <string>

#include "model/config.h"
#include "model/format.h"

namespace dta {

namespace {

void line(std::string& out, std::string_view key, std::string_view value) {
  out.append(key).append(" = ").append(value).append("\n");
}

void list(std::string& out, std::string_view name, const std::vector<std::string>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    line(out, std::string(name) + "." + std::to_string(i), values[i]);
  }
}

}  // namespace

std::string write_config(const StudyConfig& c) {
  std::string out = "# dta configuration (docs/model.md#configuration-files), canonical form\n";
  std::vector<std::string> allocators;
  for (const Located& a : c.allocators) allocators.push_back(a.value);
  list(out, "MobileRobotType", allocators);

  // the utility function
  const UtilityParams& u = c.utility;
  line(out, "MobileRobot.ProximityWeight", shortest_number(u.weights.proximity));
  line(out, "MobileRobot.PriorityWeight", shortest_number(u.weights.priority));
  line(out, "MobileRobot.SuitabilityWeight", shortest_number(u.weights.suitability));
  line(out, "MobileRobot.RarityWeight", shortest_number(u.weights.rarity));
  line(out, "MobileRobot.ProximityCalculatorClassName", to_string(u.proximity));
  line(out, "MobileRobot.PriorityCalculatorClassName", to_string(u.priority));
  line(out, "MobileRobot.SuitabilityCalculatorClassName", to_string(u.suitability));
  line(out, "MobileRobot.RarityCalculatorClassName", to_string(u.rarity));
  line(out, "MobileRobot.SigmoidProximityMValue", shortest_number(u.sigmoid_m));
  line(out, "MobileRobot.SigmoidProximitySValue", shortest_number(u.sigmoid_s));
  line(out, "MobileRobot.MaxTaskRange", shortest_number(u.d_max));

  // the fleet and the world
  line(out, "MobileRobot.Speed", shortest_number(c.default_speed));
  line(out, "MobileRobot.Endurance", shortest_number(c.endurance));
  line(out, "AppMaxCycles", std::to_string(c.max_cycles));
  line(out, "ContractNet.AuctionPeriod", std::to_string(c.cnp_auction_period));
  line(out, "World.Width", shortest_number(c.area.width));
  line(out, "World.Height", shortest_number(c.area.height));

  list(out, "ScenarioFileName", c.scenario_files);
  list(out, "PlotMethodNames", c.plot_methods);
  for (const std::string& key : c.ignored_keys) {
    if (key.rfind("PlotMethodNames", 0) == 0) continue;  // written as the list above
    line(out, key, "");
  }
  return out;
}

}  // namespace dta
