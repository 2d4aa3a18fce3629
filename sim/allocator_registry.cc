// The registry: the list of sim/allocator.h made into one AllocatorInfo per allocator, and the
// names looked up in it.
#include "sim/allocator_registry.h"

#include <algorithm>
#include <cctype>

#include "model/error.h"

namespace dta {

namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return std::string(s.substr(b, e - b));
}

const AllocatorInfo* find_name(std::string_view name) {
  for (const AllocatorInfo& a : allocators()) {
    if (a.name == name) return &a;
    for (std::string_view alias : a.aliases) {
      if (alias == name) return &a;
    }
  }
  return nullptr;
}

// edits (insert, delete, replace one character, ignoring case) from a to b
std::size_t edit_distance(std::string_view a, std::string_view b) {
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

// the known name nearest to `name` if it looks like a typo of it: at most 2 edits, and at most
// one per three characters (so "ab" does not suggest "rs"); the first in list order on a tie
std::string_view near_miss(std::string_view name) {
  std::string_view best;
  std::size_t best_distance = 3;
  auto consider = [&](std::string_view known) {
    const std::size_t d = edit_distance(name, known);
    if (d < best_distance && 3 * d <= std::max(name.size(), known.size())) {
      best = known;
      best_distance = d;
    }
  };
  for (const AllocatorInfo& a : allocators()) {
    consider(a.name);
    for (std::string_view alias : a.aliases) consider(alias);
  }
  return best;
}

}  // namespace

const std::vector<AllocatorInfo>& allocators() {
  // one entry per line of DTA_ALLOCATORS, in its order; the registry test checks each file's
  // kind matches its line
  static const std::vector<AllocatorInfo> all = {
#define DTA_ALLOCATOR_INFO(kind, info) info(),
      DTA_ALLOCATORS(DTA_ALLOCATOR_INFO)
#undef DTA_ALLOCATOR_INFO
  };
  return all;
}

const AllocatorInfo& allocator_info(AllocatorKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  if (i >= allocators().size()) throw Error("allocator_info: not a registered allocator");
  return allocators()[i];
}

const AllocatorInfo& find_allocator(std::string_view name) {
  if (const AllocatorInfo* hit = find_name(name)) return *hit;
  // a Java class name with its package ("some.package.CNPMobileRobot"), as the study's files
  // may name them
  const std::size_t dot = name.rfind('.');
  if (dot != std::string_view::npos && dot + 1 < name.size()) {
    if (const AllocatorInfo* hit = find_name(name.substr(dot + 1))) return *hit;
  }
  std::string valid;
  for (const AllocatorInfo& a : allocators()) {
    valid += (valid.empty() ? "" : ", ") + std::string(a.name);
    for (std::string_view alias : a.aliases) valid += ", " + std::string(alias);
  }
  std::string message = "unknown allocator '" + std::string(name) + "' (valid: " + valid + ")";
  if (const std::string_view guess = near_miss(name); !guess.empty()) {
    message += "; did you mean '" + std::string(guess) + "'?";
  }
  throw Error(message);
}

std::string option_error(std::string_view field, const OptionValue& value, std::string_view what) {
  std::string shown;
  if (const int* i = std::get_if<int>(&value)) shown = std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) shown = std::to_string(*d);
  if (const std::string* s = std::get_if<std::string>(&value)) shown = *s;
  return "sim option " + std::string(field) + " = " + shown + " " + std::string(what);
}

// ---------------------------------------------------------------------------------------------
// the names of sim/allocator.h

AllocatorKind parse_allocator(std::string_view name) { return find_allocator(name).kind; }

std::vector<AllocatorKind> parse_allocator_list(std::string_view list) {
  std::vector<AllocatorKind> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    std::size_t comma = list.find(',', pos);
    if (comma == std::string_view::npos) comma = list.size();
    const std::string item = trim(list.substr(pos, comma - pos));
    if (item.empty()) throw Error("empty allocator name in '" + std::string(list) + "'");
    if (item == "all") {
      for (AllocatorKind k : kAllAllocators) out.push_back(k);
    } else {
      out.push_back(parse_allocator(item));
    }
    pos = comma + 1;
  }
  return out;
}

std::string_view to_string(AllocatorKind kind) { return allocator_info(kind).name; }

}  // namespace dta
