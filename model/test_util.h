// Helpers shared by the model's tests.
#pragma once

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "model/error.h"

namespace dta::testing_util {

// the message of the dta::Error that f() throws, or "" if it throws none
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// the lines of `text`, sorted: two logs appended in different orders compare equal
inline std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  return lines;
}

}  // namespace dta::testing_util
