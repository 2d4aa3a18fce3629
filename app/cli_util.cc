#include "app/cli_util.h"


#include "model/error.h"

namespace dta::app {

std::string data_dir(const GlobalOptions& global) {
  return global.data_dir.empty() ? default_data_dir() : global.data_dir;
}

CapabilityData load_data(const GlobalOptions& global) { return CapabilityData::load(data_dir(global)); }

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

}  // namespace dta::app
