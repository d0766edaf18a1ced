// A response set's responses.yaml (validation/responses/response_set.h) against the shipped
// catalog, then every channel it names built from its files (none exist in the scratch folder:
// each must come back as a diagnostic, never a crash).
#include "fuzz/harness.h"
#include "validation/loader/catalog.h"
#include "validation/responses/response_set.h"

BIOFID_FUZZ_HARNESS(responses) {
  using namespace biofid;
  static const validation::Catalog catalog =
      validation::LoadCatalog({.catalog_dir = fuzz::Source() / "validation/catalog",
                               .models_dir = fuzz::Source() / "solver/models",
                               .data_root = fuzz::Source()});
  const auto path = fuzz::ScratchFile("responses.yaml", text);
  const validation::ResponseSet set = validation::LoadResponseSet(path, catalog);
  validation::CheckResponseFiles(set, catalog);
}
