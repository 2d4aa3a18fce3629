// Numbers as text, in the forms the outputs use, and text read back as a number; one definition
// each, so two writers (or readers) of the same column cannot drift apart.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>
#include <system_error>

namespace dta {

// v printed by snprintf with a format of one double conversion (the forms below)
inline std::string printf_number(const char* format, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// the shortest text that reads back to exactly v (std::to_chars): files, canonical forms
inline std::string shortest_number(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// 17 significant digits ("%.17g"): reads back exactly by strtod, in C's spelling (logs,
// fingerprints, error messages that quote a value)
inline std::string number_17g(double v) { return printf_number("%.17g", v); }

// 12 significant digits ("%.12g"): the run CSV rows, traces and tables people read
inline std::string number_12g(double v) { return printf_number("%.12g", v); }

// 6 significant digits ("%.6g"): a value quoted in a message, such as weights that do not sum
// to 1 (0.50+0.15+0.16+0.16 prints 0.97)
inline std::string number_6g(double v) { return printf_number("%.6g", v); }

// C's default ("%g"): a limit or a setting as people write it (1e+15, 0.001, 166.67)
inline std::string number_g(double v) { return printf_number("%g", v); }

// a fixed number of decimals ("%.*f"): the columns of a report table (71.84, 0.718)
inline std::string number_fixed(double v, int decimals) {
  char buf[352];  // room for the largest double in full
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// the whole of `s` read as a number (std::from_chars: no sign other than '-', no spaces, no
// trailing text, so "1.5x" and "" are refused)
template <typename T>
bool parse_number(std::string_view s, T& out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace dta
