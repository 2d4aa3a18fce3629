// Text files of linear assignment instances.
//
// Format (whitespace separated, one record per line):
//   rows cols           the matrix size (integers >= 0)
//   c_0 c_1 ... c_{cols-1}   rows lines: one row of the cost matrix each; a cost is a decimal
//                       number (integer or real, e.g. 12, 0.25, 1e-3) or `x` for a forbidden pair
//                       (a matrix of 0 columns has no such lines)
// Blank lines and lines whose first non-blank character is `#` are ignored anywhere. Whether
// to minimise or maximise is not part of the file (the solve command has a flag).
// Readers reject anything else with dta::Error "file:line: what is wrong": a missing or extra
// cost, something that is neither a number nor `x`, a number that is not finite or beyond
// 1e100 in magnitude, missing or extra rows, sizes above 10^6 or 10^8 cells in all.
// The writer prints each cost in the shortest form that reads back to the same double.
//
// Usage:
//   dta::solvers::AssignmentInstance lap = dta::solvers::read_assignment_file("costs.lap");
//   dta::solvers::write_assignment_file("copy.lap", lap);
#pragma once

#include <iosfwd>
#include <string>

#include "solvers/problems.h"

namespace dta::solvers {

// the largest matrices the reader takes (and the generator makes)
inline constexpr long long kMaxFileSide = 1'000'000;    // rows, and columns
inline constexpr long long kMaxFileCells = 100'000'000;  // rows x columns

// `name` is the file name used in error messages
AssignmentInstance parse_assignment(std::istream& in, const std::string& name);
// `-` reads standard input; a NUL byte or more than 1 GiB is an error (model/file_io.h)
AssignmentInstance read_assignment_file(const std::string& path);

void write_assignment(std::ostream& out, const AssignmentInstance& instance);
// throws dta::Error when the file cannot be written
void write_assignment_file(const std::string& path, const AssignmentInstance& instance);

}  // namespace dta::solvers
