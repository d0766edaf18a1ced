// libFuzzer's entry point for a target built from one harness (scripts/fuzz): the only
// harness registered in this program.
#include <cstdint>
#include <cstdlib>

#include "fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const biofid::fuzz::Harness harness =
      biofid::fuzz::FindHarness(BIOFID_FUZZ_TARGET);
  if (harness == nullptr) std::abort();
  return harness(data, size);
}
