// Text files of 0-1 knapsack and 0-1 multiple knapsack instances (assignment files are in
// solvers/assignment_io.h).
//
// Format (whitespace separated integers, one record per line):
//   n m                 items, knapsacks (m = 1 for a single knapsack)
//   p w                 n lines: profit and weight of items 0..n-1 (integers >= 0)
//   c_0 ... c_{m-1}     one line: the m capacities (integers >= 0)
//   allow i: j1 j2 ...  optional, MKP only: item i (0-based) may go only into the knapsacks
//                       listed (0-based, any order, no repeats; an empty list: it fits nowhere).
//                       Items without an `allow` line may go anywhere; at most one line per item.
// Blank lines and lines whose first non-blank character is `#` are ignored anywhere.
// Readers reject anything else with dta::Error "file:line: what is wrong": missing or extra
// numbers, signs, numbers beyond 64 bits, truncation, totals that overflow, n above 10^8,
// m above 10^6, restriction tables above 10^9 entries.
//
// Usage:
//   dta::solvers::KnapsackInstance kp = dta::solvers::read_knapsack_file("a.kp");
//   dta::solvers::write_mkp_file("b.mkp", mkp);
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "solvers/problems.h"

namespace dta::solvers {

// the largest instances the readers take (and the generator makes)
inline constexpr std::int64_t kMaxFileItems = 100'000'000;          // n
inline constexpr std::int64_t kMaxFileKnapsacks = 1'000'000;        // m
inline constexpr std::int64_t kMaxFileAllowEntries = 1'000'000'000;  // knapsacks listed on `allow` lines

// `name` is the file name used in error messages
MkpInstance parse_mkp(std::istream& in, const std::string& name);
// as parse_mkp, and the file must have m = 1 and no restriction lines
KnapsackInstance parse_knapsack(std::istream& in, const std::string& name);

// `-` reads standard input; a NUL byte or more than 1 GiB is an error (model/file_io.h)
MkpInstance read_mkp_file(const std::string& path);
KnapsackInstance read_knapsack_file(const std::string& path);

void write_mkp(std::ostream& out, const MkpInstance& instance);
void write_knapsack(std::ostream& out, const KnapsackInstance& instance);
// throw dta::Error when the file cannot be written
void write_mkp_file(const std::string& path, const MkpInstance& instance);
void write_knapsack_file(const std::string& path, const KnapsackInstance& instance);

}  // namespace dta::solvers
