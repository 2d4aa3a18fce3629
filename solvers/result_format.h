// The text and JSON forms of a solve result, as `dta solve kp|mkp|lap` prints them: one
// "key: value" line each (status, value, bound, the solution, nodes, time), or one JSON object.
#pragma once

#include <string>

#include "solvers/assignment.h"
#include "solvers/knapsack.h"
#include "solvers/mkp.h"

namespace dta::solvers {

// "selected: 0 3 4" lists the chosen items
std::string format_knapsack_result(const KnapsackResult& result, bool json);
// "assignment: 1 -1 0" gives each item's knapsack (-1: left out)
std::string format_mkp_result(const MkpResult& result, bool json);
// value and bound are reals in their shortest exact form, and absent (null in JSON) when
// infeasible; no node count
std::string format_assignment_result(const AssignmentResult& result, bool json);

}  // namespace dta::solvers
