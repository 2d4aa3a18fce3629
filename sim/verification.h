// The verification scenarios of docs/model.md#verification-scenarios: each file states in its comment header what must
// happen, one line per robot:
//   # expect: UAV<0> completes T<0>, T<1>     (exactly these, in this order of completion)
//   # expect: UAV<1> completes nothing
// check_verification runs the scenario with UF and checks every expectation.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/scenario.h"
#include "sim/run.h"

namespace dta {

// robots and tasks by the ids written in the file (n of UAV<n>, m of T<m>)
struct Expectation {
  std::int64_t robot = 0;
  std::vector<std::int64_t> completes;  // in order of completion; empty: completes nothing
  std::string line;                     // the text, for reports
};

// the `# expect:` lines of a scenario file; throws dta::Error "source:line: ..." on a
// malformed one, and if there is none
std::vector<Expectation> parse_expectations(std::string_view text, const std::string& source);

struct VerificationResult {
  bool pass = false;
  std::vector<std::string> failures;  // one line per unmet expectation
  RunResult run;
};

VerificationResult check_verification(const Scenario& scenario, const std::vector<Expectation>& expectations,
                                      const CapabilityData& data, const SimOptions& options);

// the eight scenarios of docs/model.md#verification-scenarios, in the order it lists them (file stems)
const std::vector<std::string>& verification_names();

// `dta verify`: checks DIR/<name>.txt for every name of verification_names(), in order, and
// writes "PASS name" or "FAIL name: why..." per scenario to `out` (an unreadable or invalid file
// fails with its error). Throws dta::Error "K of 8 verification scenarios failed" if any fails.
void verify_folder(const std::string& dir, const CapabilityData& data, const SimOptions& options, Area area,
                   std::ostream& out);

}  // namespace dta
