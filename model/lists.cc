#include "model/lists.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "model/error.h"

namespace dta {

double parse_finite_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw Error(what + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<int> parse_count_list(const std::string& text, const std::string& what) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    long v = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || v < 1 || v > 1000000) {
      throw Error(what + ": '" + item + "' in '" + text + "' is not a positive integer");
    }
    out.push_back(static_cast<int>(v));
  }
  if (out.empty()) throw Error(what + ": the list '" + text + "' is empty");
  return out;
}

Area parse_area(const std::string& text) {
  const std::size_t x = text.find_first_of("xX");
  auto number = [](std::string_view s, double& v) {
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(v) && v > 0.0;
  };
  Area a;
  if (x == std::string::npos || !number(std::string_view(text).substr(0, x), a.width) ||
      !number(std::string_view(text).substr(x + 1), a.height)) {
    throw Error("--area: expected WIDTHxHEIGHT with positive numbers, such as 800x600, found '" + text + "'");
  }
  return a;
}

}  // namespace dta
