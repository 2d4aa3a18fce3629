// Name tables: every enum chosen by name at the edges (files, flags) maps its names to values
// through one table of NamedValue entries, and these helpers look names up and back.
//
// Usage:
//   const std::vector<NamedValue<Colour>>& colours();       // {{Colour::Red, {"red"}, "..."}, ...}
//   Colour c = lookup_name(colours(), "red", "colour");      // or throws dta::Error:
//                                                            // unknown colour 'x' (valid: red, blue)
//   std::string_view n = name_of(colours(), c);              // "red", the first name
#pragma once

#include <algorithm>
#include <cctype>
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

// edits (insert, delete, replace one character, ignoring case) from a to b
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({above + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// the name of the table nearest to `name` if it looks like a typo of it: at most 2 edits, and at
// most one per three characters (so "ab" does not suggest "rs"); the first in table order on a
// tie; empty when none is that near
template <typename E>
std::string_view near_miss(const std::vector<NamedValue<E>>& table, std::string_view name) {
  std::string_view best;
  std::size_t best_distance = 3;
  for (const NamedValue<E>& entry : table) {
    for (std::string_view known : entry.names) {
      const std::size_t d = edit_distance(name, known);
      if (d < best_distance && 3 * d <= std::max(name.size(), known.size())) {
        best = known;
        best_distance = d;
      }
    }
  }
  return best;
}

// How a failed lookup is reported beyond the list of valid names.
struct LookupHints {
  std::string_view also;  // added to the valid names when a caller accepts more (e.g. "weights")
  bool suggest = false;   // add "; did you mean 'x'?" for a near miss (see near_miss)
};

// The value named `name`; throws dta::Error "unknown WHAT 'name' (valid: ...)".
template <typename E>
E lookup_name(const std::vector<NamedValue<E>>& table, std::string_view name, std::string_view what,
              const LookupHints& hints = {}) {
  if (const NamedValue<E>* hit = find_name(table, name)) return hit->value;
  std::string valid = valid_names(table);
  if (!hints.also.empty()) valid += ", " + std::string(hints.also);
  std::string message = "unknown " + std::string(what) + " '" + std::string(name) + "' (valid: " + valid + ")";
  if (hints.suggest) {
    if (const std::string_view guess = near_miss(table, name); !guess.empty()) {
      message += "; did you mean '" + std::string(guess) + "'?";
    }
  }
  throw Error(message);
}

// As lookup_name, and a Java class name with its package ("some.package.LinearPriorityCalculator")
// is accepted too, since the study's files may name classes fully qualified.
template <typename E>
E lookup_class_name(const std::vector<NamedValue<E>>& table, std::string_view name, std::string_view what,
                    const LookupHints& hints = {}) {
  const std::size_t dot = name.rfind('.');
  if (dot != std::string_view::npos && dot + 1 < name.size() && find_name(table, name) == nullptr) {
    if (const NamedValue<E>* hit = find_name(table, name.substr(dot + 1))) return hit->value;
  }
  return lookup_name(table, name, what, hints);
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
