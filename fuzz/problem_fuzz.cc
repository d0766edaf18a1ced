// A calibration problem (calibration/problem.h) bound to the shipped catalog.
#include "calibration/problem.h"
#include "fuzz/harness.h"
#include "validation/loader/catalog.h"

BIOFID_FUZZ_HARNESS(problem) {
  using namespace biofid;
  static const validation::Catalog catalog =
      validation::LoadCatalog({.catalog_dir = fuzz::Source() / "validation/catalog",
                               .models_dir = fuzz::Source() / "solver/models",
                               .data_root = fuzz::Source()});
  calibration::LoadProblemFromString(std::string(text), "problem.yaml", catalog);
}
