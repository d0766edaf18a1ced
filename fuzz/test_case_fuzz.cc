// A catalog test case: the strict YAML reader of validation/loader/test_case.h and the
// experiment its setup makes on the shipped body model.
#include "core/yaml_archive.h"
#include "fuzz/harness.h"
#include "solver/body_model.h"
#include "validation/loader/test_case.h"

BIOFID_FUZZ_HARNESS(test_case) {
  using namespace biofid;
  static const solver::BodyModel am50 =
      solver::LoadBodyModel(fuzz::Source() / "solver/models/am50.yaml");
  Diagnostics diag;
  const YAML::Node root = LoadYamlString(std::string(text), "case.yaml", &diag);
  validation::TestCase t = ReadYaml<validation::TestCase>(root, "case.yaml", &diag);
  diag.ThrowIfAny();
  t.file = "case.yaml";
  if (am50.FindPart(t.model.part) == nullptr || t.setup.kinds_given().size() != 1) return;
  Diagnostics experiment;
  validation::MakeExperiment(t, am50, &experiment);
}
