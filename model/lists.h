// The text forms that several commands' flags share: comma-separated lists of names and of
// counts, and an area WIDTHxHEIGHT.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "model/geometry.h"

namespace dta {

// "a,b,,c" -> {a, b, c}: a list of names, empty items skipped
inline std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// {a, b, c} -> "a, b, c": names listed in a message
inline std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// "1,2,5,10" -> {1, 2, 5, 10}: the task, robot, item or knapsack counts of a generated set,
// each a positive integer up to 10^6; throws dta::Error naming `what` (the flag) and the item
// A finite number in strtod's forms ("1e2", "0x10" too); throws dta::Error "WHAT: 'text' is not
// a finite number", `what` naming the flag.
double parse_finite_number(const std::string& text, const std::string& what);

std::vector<int> parse_count_list(const std::string& text, const std::string& what);

// "800x600" (or "800X600") -> Area{800, 600}: finite positive numbers; throws dta::Error naming --area
Area parse_area(const std::string& text);

}  // namespace dta
