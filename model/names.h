// Name tables: every enum chosen by name at the edges (files, flags) maps its names to values
// through one table of NamedValue entries, and these helpers look names up and back.
//
// Usage:
//   const std::vector<NamedValue<Colour>>& colours();       // {{Colour::Red, {"red"}, "..."}, ...}
//   Colour c = lookup_name(colours(), "red", "colour");      // or throws dta::Error:
//                                                            // unknown colour 'x' (valid: red, blue)
//   std::string_view n = name_of(colours(), c);              // "red", the first name
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "model/error.h"

namespace dta {

// One entry of a name table: the value, its names (ours first, then the study's), what it does.
template <typename E>
struct NamedValue {
  E value;
  std::vector<std::string_view> names;
  std::string_view description;
};

// every name of the table, comma separated, in table order
template <typename E>
std::string valid_names(const std::vector<NamedValue<E>>& table) {
  std::string valid;
  for (const NamedValue<E>& entry : table) {
    for (std::string_view n : entry.names) {
      if (!valid.empty()) valid += ", ";
      valid += n;
    }
  }
  return valid;
}

// the entry with this name, or nullptr
template <typename E>
const NamedValue<E>* find_name(const std::vector<NamedValue<E>>& table, std::string_view name) {
  for (const NamedValue<E>& entry : table) {
    for (std::string_view n : entry.names) {
      if (n == name) return &entry;
    }
  }
  return nullptr;
}

// The value named `name`; throws dta::Error "unknown WHAT 'name' (valid: ...)". `also` is added
// to the list of valid names when a caller accepts more than the table (e.g. "or 'weights'").
template <typename E>
E lookup_name(const std::vector<NamedValue<E>>& table, std::string_view name, std::string_view what,
              std::string_view also = {}) {
  if (const NamedValue<E>* hit = find_name(table, name)) return hit->value;
  std::string valid = valid_names(table);
  if (!also.empty()) valid += ", " + std::string(also);
  throw Error("unknown " + std::string(what) + " '" + std::string(name) + "' (valid: " + valid + ")");
}

// As lookup_name, and a Java class name with its package ("some.package.LinearPriorityCalculator")
// is accepted too, since the study's files may name classes fully qualified.
template <typename E>
E lookup_class_name(const std::vector<NamedValue<E>>& table, std::string_view name, std::string_view what) {
  const std::size_t dot = name.rfind('.');
  if (dot != std::string_view::npos && dot + 1 < name.size() && find_name(table, name) == nullptr) {
    if (const NamedValue<E>* hit = find_name(table, name.substr(dot + 1))) return hit->value;
  }
  return lookup_name(table, name, what);
}

// the first name of a value ("?" when the table lacks it)
template <typename E>
std::string_view name_of(const std::vector<NamedValue<E>>& table, E value) {
  for (const NamedValue<E>& entry : table) {
    if (entry.value == value) return entry.names.front();
  }
  return "?";
}

}  // namespace dta
