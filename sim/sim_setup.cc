#include "sim/sim_setup.h"

#include <filesystem>

#include "model/config.h"
#include "model/error.h"
#include "model/lists.h"
#include "sim/allocator.h"
#include "sim/setting.h"

namespace dta {

void apply_config(const StudyConfig& config, SimOptions& options) {
  options.utility = config.utility;
  options.default_speed = config.default_speed;
  options.endurance = config.endurance;
  options.max_cycles = config.max_cycles;
  options.cnp_auction_period = config.cnp_auction_period;
}

void apply_sets(const std::vector<std::string>& sets, bool normalize_weights, SimOptions& options) {
  for (const std::string& text : sets) apply_set(options, text);
  if (normalize_weights) options.utility.weights = options.utility.weights.normalized();
}

SimSetup read_sim_setup(const SimSetupFlags& f, std::ostream& err) {
  SimSetup s;
  if (!f.config.empty()) {
    const StudyConfig cfg = read_config_file(f.config, ConfigOptions{f.normalize_weights});
    apply_config(cfg, s.options);
    s.area = cfg.area;
    for (const Located& a : cfg.allocators) {
      try {
        parse_allocator(a.value);
      } catch (const Error& e) {
        throw Error(a.where + ": " + e.what());
      }
      s.allocators_from_config.push_back(a.value);
    }
    const std::filesystem::path base = std::filesystem::path(f.config).parent_path();
    for (const std::string& file : cfg.scenario_files) s.scenarios_from_config.push_back((base / file).string());
    if (!cfg.ignored_keys.empty()) {
      err << "dta: note: " << f.config << ": ignored keys with no meaning here: " << join_names(cfg.ignored_keys) << "\n";
    }
  }
  apply_sets(f.sets, f.normalize_weights, s.options);
  apply_run_flags(f, s.options);
  return s;
}

void apply_run_flags(const SimSetupFlags& f, SimOptions& options) {
  if (f.max_cycles) options.max_cycles = *f.max_cycles;
  if (f.endurance) options.endurance = *f.endurance;
  if (f.message_loss) options.message_loss = *f.message_loss;
  if (f.private_transmissions) options.transmitted_private = true;
  if (f.no_early_stop) options.early_stop = false;
  if (f.reactivity_from) {
    try {
      options.reactivity_from = parse_reactivity_origin(*f.reactivity_from);
    } catch (const Error& e) {
      throw Error(std::string("--reactivity-from: ") + e.what());
    }
  }
}

}  // namespace dta
