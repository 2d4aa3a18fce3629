// What `dta scenario check` says of scenario files (docs/model.md#scenario-files): one summary
// line per valid file, the error of an invalid one.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "model/geometry.h"
#include "model/scenario.h"
#include "model/utility.h"

namespace dta {

// One line: robots, tasks, events by kind, time span, area, the capabilities of the robots and
// of the tasks, and the tasks no robot is suitable for (S <= 0 for every robot; the first five).
std::string scenario_summary(const Scenario& scenario, const UtilityFunction& uf);

// Reads each file (files without area<w,h> against `area`) and writes "FILE: valid: SUMMARY",
// or the error, as one line of `out`; notes what no allocator can use before `horizon`
// (scenario_notes) on `err`. Returns how many files are invalid.
std::size_t check_scenario_files(const std::vector<std::string>& files, Area area, int horizon,
                                 const UtilityFunction& uf, std::ostream& out, std::ostream& err);

}  // namespace dta
