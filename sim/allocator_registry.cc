// The registry: the list of sim/allocator.h made into one AllocatorInfo per allocator, and the
// names looked up in it.
#include "sim/allocator_registry.h"


#include "model/error.h"
#include "model/names.h"

namespace dta {

namespace {

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return std::string(s.substr(b, e - b));
}

// the registry as a name table: each allocator's name, then its aliases, in list order
const std::vector<NamedValue<AllocatorKind>>& allocator_names() {
  static const std::vector<NamedValue<AllocatorKind>> table = [] {
    std::vector<NamedValue<AllocatorKind>> t;
    for (const AllocatorInfo& a : allocators()) {
      NamedValue<AllocatorKind> entry{a.kind, {a.name}, a.description};
      entry.names.insert(entry.names.end(), a.aliases.begin(), a.aliases.end());
      t.push_back(std::move(entry));
    }
    return t;
  }();
  return table;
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
  // a Java class name with its package too, as the study's files may name them; a near miss gets
  // "did you mean"
  return allocator_info(lookup_class_name(allocator_names(), name, "allocator", LookupHints{.also = {}, .suggest = true}));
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

AllocatorKind parse_allocator(std::string_view name) {
  // the label of the result files ("UF") names it too, so a column can be passed back; the
  // lists of valid names stay the names and aliases
  for (const AllocatorInfo& a : allocators()) {
    if (a.label == name) return a.kind;
  }
  return find_allocator(name).kind;
}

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
