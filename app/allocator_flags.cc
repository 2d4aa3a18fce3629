#include "app/allocator_flags.h"

#include <cstdio>
#include <string>

#include "model/error.h"

namespace dta::app {

namespace {

// a default as --help shows it
std::string shown(const OptionValue& value) {
  if (const int* i = std::get_if<int>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", *d);
    return buf;
  }
  return std::get<std::string>(value);
}

}  // namespace

void add_allocator_flags(CLI::App* cmd, AllocatorFlags& f) {
  cmd->add_option("--comm-range", f.comm_range,
                  "robot-to-robot messages reach only robots within this distance (default inf = unlimited)");
  cmd->add_option("--central-range", f.central_range,
                  "messages between a robot and the broadcaster, contractor, oracle or planner (at the area's centre) "
                  "need the robot within this distance of the centre (default inf = unlimited)");
  // the slots first: CLI11 keeps their addresses, so the vector must not grow afterwards
  f.options.clear();
  for (const AllocatorInfo& a : allocators()) {
    for (const AllocatorOption& o : a.options) f.options.push_back(AllocatorOptionFlag{&o, a.name, {}, {}, {}});
  }
  const SimOptions defaults;
  for (AllocatorOptionFlag& slot : f.options) {
    const AllocatorOption& o = *slot.option;
    const std::string flag = "--" + std::string(o.flag);
    const std::string help =
        std::string(slot.allocator) + ": " + std::string(o.help) + " (default " + shown(o.get(defaults)) + ")";
    switch (o.type) {
      case OptionType::Integer:
        cmd->add_option(flag, slot.integer, help);
        break;
      case OptionType::Real:
        cmd->add_option(flag, slot.real, help);
        break;
      case OptionType::Name:
        cmd->add_option(flag, slot.name, help);
        break;
    }
  }
}

void apply_allocator_flags(const AllocatorFlags& f, SimOptions& o) {
  if (f.comm_range) o.comm_range = *f.comm_range;
  if (f.central_range) o.central_range = *f.central_range;
  for (const AllocatorOptionFlag& slot : f.options) {
    std::optional<OptionValue> value;
    if (slot.integer) value = *slot.integer;
    if (slot.real) value = *slot.real;
    if (slot.name) value = *slot.name;
    if (!value) continue;
    // a name's parser says the value and the valid names; say which flag it came from
    try {
      slot.option->set(o, *value);
    } catch (const Error& e) {
      throw Error("--" + std::string(slot.option->flag) + ": " + e.what());
    }
  }
}

std::string allocators_help() {
  std::string text;
  for (const AllocatorInfo& a : allocators()) {
    text += "\n  " + std::string(a.name);
    std::string aliases;
    for (std::string_view alias : a.aliases) aliases += (aliases.empty() ? "" : ", ") + std::string(alias);
    if (!aliases.empty()) text += " (" + aliases + ")";
    text += ": " + std::string(a.description);
  }
  return text;
}

}  // namespace dta::app
