// Capability data of docs/model.md#capabilities: the UAV survey (rarity derived from its counts) and the
// suitability matrix, both loaded from data files (defaults under data/).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "model/capability.h"

namespace dta {

struct SurveyVehicle {
  std::string name;
  CapabilitySet capabilities;
  int count = 0;  // number in use
};

class CapabilityData {
 public:
  // survey: the vehicles (n_total = sum of counts); suitability[robot cap][task cap] in [-1, 1].
  // Throws dta::Error on an empty survey or values out of range.
  CapabilityData(std::vector<SurveyVehicle> survey,
                 std::array<std::array<double, kCapabilityCount>, kCapabilityCount> suitability);

  // data/uav_survey.csv and data/suitability.csv of the given data folder.
  static CapabilityData load(const std::string& data_dir);
  // From explicit files (users may pass their own).
  static CapabilityData load_files(const std::string& survey_path, const std::string& suitability_path);

  const std::vector<SurveyVehicle>& survey() const { return survey_; }
  // n_c: vehicles carrying c; n_total: all vehicles
  int count(Capability c) const { return counts_[static_cast<std::size_t>(index_of(c))]; }
  int total() const { return total_; }
  // r_c = 1 - n_c / n_total
  double rarity(Capability c) const { return rarity_[static_cast<std::size_t>(index_of(c))]; }
  // S[robot][task]
  double suitability(Capability robot, Capability task) const {
    return suitability_[static_cast<std::size_t>(index_of(robot))][static_cast<std::size_t>(index_of(task))];
  }

 private:
  std::vector<SurveyVehicle> survey_;
  std::array<std::array<double, kCapabilityCount>, kCapabilityCount> suitability_{};
  std::array<int, kCapabilityCount> counts_{};
  int total_ = 0;
  std::array<double, kCapabilityCount> rarity_{};
};

// The data folder compiled in (the source tree's data/), overridable by the environment
// variable DTA_DATA_DIR and by the program's --data-dir flag.
std::string default_data_dir();

}  // namespace dta
