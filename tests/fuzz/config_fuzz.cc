// Configuration parser (docs/model.md#configuration-files): no crash, leak or hang; parse -> write -> parse is the identity.
#include <cstdint>

#include "model/config.h"
#include "model/error.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

bool same(const dta::StudyConfig& a, const dta::StudyConfig& b) {
  if (a.allocators.size() != b.allocators.size()) return false;
  for (std::size_t i = 0; i < a.allocators.size(); ++i) {
    if (a.allocators[i].value != b.allocators[i].value) return false;
  }
  return a.utility == b.utility && a.default_speed == b.default_speed && a.endurance == b.endurance &&
         a.max_cycles == b.max_cycles && a.area == b.area && a.scenario_files == b.scenario_files &&
         a.ignored_keys == b.ignored_keys && a.plot_methods == b.plot_methods;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dta::StudyConfig first;
  try {
    first = dta::parse_config(dta::fuzz::as_text(data, size), "input");
  } catch (const dta::Error&) {
    return 0;
  }
  const std::string text = dta::write_config(first);
  dta::StudyConfig second;
  try {
    second = dta::parse_config(text, "rewritten");
  } catch (const dta::Error& e) {
    dta::fuzz::fail("the writer's output does not parse", std::string(e.what()) + "\n" + text);
  }
  if (!same(first, second)) dta::fuzz::fail("parse(write(c)) != c", text);
  return 0;
}
