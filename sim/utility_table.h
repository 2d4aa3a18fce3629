// `dta utility`: one robot's view of the utility function at one cycle of a run (the terms of
// docs/model.md#utility-function for every active task it knows of, its eligibility, the target).
#pragma once

#include <cstdint>
#include <ostream>

#include "model/capability_data.h"
#include "model/scenario.h"
#include "sim/allocator.h"
#include "sim/run.h"

namespace dta {

// Replays the run of `kind` up to the decision in cycle `time` of the robot whose file id is
// `robot` (UAV<robot>) and writes its state line, the weights and one row per active known task
// ('*' marks the target) to `out`, every robot and task by its file id. Throws dta::Error if there
// is no such robot or it has not entered by then.
void write_utility_table(const Scenario& scenario, const CapabilityData& data, AllocatorKind kind,
                         const SimOptions& options, std::uint64_t seed, std::int64_t robot, int time, std::ostream& out);

}  // namespace dta
