// Scenario parser (docs/model.md#scenario-files): no crash, leak or hang; parse -> write -> parse is the identity.
#include <cstdint>

#include "model/error.h"
#include "model/scenario.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dta::Scenario first;
  try {
    first = dta::parse_scenario(dta::fuzz::as_text(data, size), "input");
  } catch (const dta::Error&) {
    return 0;
  }
  const std::string text = dta::write_scenario(first);
  dta::Scenario second;
  try {
    second = dta::parse_scenario(text, "rewritten");
  } catch (const dta::Error& e) {
    dta::fuzz::fail("the writer's output does not parse", std::string(e.what()) + "\n" + text);
  }
  if (!(first == second)) dta::fuzz::fail("parse(write(s)) != s", text);
  return 0;
}
