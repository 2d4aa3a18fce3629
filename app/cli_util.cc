#include "app/cli_util.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string_view>

#include "model/error.h"

namespace dta::app {

std::string data_dir(const GlobalOptions& global) {
  return global.data_dir.empty() ? default_data_dir() : global.data_dir;
}

CapabilityData load_data(const GlobalOptions& global) { return CapabilityData::load(data_dir(global)); }

std::vector<int> parse_counts(const std::string& text, const std::string& what) {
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

void add_value_checks(CLI::App& app) {
  // (an empty name keeps the help text as it was)
  const CLI::Validator non_empty(
      [](std::string& value) -> std::string {
        return value.find_first_not_of(" \t") == std::string::npos ? "must not be empty" : std::string();
      },
      "", "");
  const CLI::Validator non_negative(
      [](std::string& value) -> std::string {
        const std::size_t first = value.find_first_not_of(" \t");
        if (first != std::string::npos && value[first] == '-') {
          return "must be a non-negative integer, got '" + value + "'";
        }
        return {};
      },
      "", "");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0) continue;  // a flag: no value to check
    // first of the option's validators, so an empty value is named as such rather than as out
    // of range or not a number: Option::check appends, Option::transform(Validator) inserts at the
    // front and keeps the validator as given (here non-modifying: it sees a copy of the value)
    option->transform(CLI::Validator(non_empty).non_modifying());
    if (option->get_type_name().rfind("UINT", 0) == 0) option->check(non_negative);
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_value_checks(*sub);
}

void make_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
}

}  // namespace dta::app
