// A results file (reports/results_json.h), as `biofid report` and `biofid gate` read it.
#include "fuzz/harness.h"
#include "reports/results_json.h"

BIOFID_FUZZ_HARNESS(results) {
  using namespace biofid;
  reports::ParseResults(std::string(text), "results.json");
}
