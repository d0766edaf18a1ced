// A body-model file (solver/models/am50.yaml's format): declarations, then its parts compiled.
// The scratch folder links the shipped part folder, so that the shipped body model's part
// paths resolve and the fuzzer gets past them into the parts' compilation.
#include <system_error>

#include "fuzz/harness.h"
#include "solver/body_model.h"

BIOFID_FUZZ_HARNESS(body_model) {
  using namespace biofid;
  static const bool linked = [] {
    std::error_code ignored;  // already there (a rerun in this process's folder)
    std::filesystem::create_directory_symlink(
        fuzz::Source() / "solver/models/am50", fuzz::ScratchDir() / "am50", ignored);
    return true;
  }();
  (void)linked;
  solver::LoadBodyModel(fuzz::ScratchFile("body.yaml", text));
}
