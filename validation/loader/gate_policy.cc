#include "validation/loader/gate_policy.h"

#include <cctype>

#include <fmt/format.h>

#include "core/schema_archive.h"
#include "core/yaml_archive.h"
#include "core/yaml_locator.h"

namespace biofid::validation {

template <class A>
void KnownFailure::Serialize(A* a) {
  a->Visit("test", &test, {.doc = "id of a test of the catalog", .non_empty = true});
  a->Visit("reason",
           &reason,
           {.doc = "why the model is known to fail it (the model's limitation, not its score)",
            .non_empty = true});
}

template <class A>
void GatePolicy::Serialize(A* a) {
  a->Visit("threshold",
           &threshold,
           {.doc = "score every test must reach (default 0.58, ISO/TS 18571 \"fair\")",
            .optional = true,
            .ge = 0.0,
            .le = 1.0});
  a->Visit("reason",
           &reason,
           {.doc = "why this threshold (required with it)", .optional = true, .non_empty = true});
  a->Visit("known_failures",
           &known_failures,
           {.doc = "tests the model is known to fail, each with the reason", .optional = true});
}

template <class A>
void GateSpec::Serialize(A* a) {
  a->Visit("threshold", &threshold, {.doc = "this test's own threshold", .ge = 0.0, .le = 1.0});
  a->Visit("reason",
           &reason,
           {.doc = "why it departs from the catalog's policy (validation/catalog/gate.yaml)",
            .non_empty = true});
}

const KnownFailure* GatePolicy::FindKnownFailure(const std::string& test) const {
  for (const KnownFailure& k : known_failures) {
    if (k.test == test) return &k;
  }
  return nullptr;
}

std::filesystem::path GatePolicyPath(const std::filesystem::path& catalog_dir) {
  return catalog_dir / "gate.yaml";
}

GatePolicy LoadGatePolicy(const std::filesystem::path& file, Diagnostics* diag) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return GatePolicy{};
  Diagnostics d;
  const YAML::Node root = LoadYamlFile(file, &d);
  GatePolicy p;
  if (d.empty()) p = ReadYaml<GatePolicy>(root, file.string(), &d);
  p.file = file.string();
  // a folded YAML scalar (`reason: >`) ends in a newline
  auto trim = [](std::string* text) {
    while (!text->empty() && std::isspace(static_cast<unsigned char>(text->back())))
      text->pop_back();
  };
  trim(&p.reason);
  for (KnownFailure& k : p.known_failures) trim(&k.reason);
  if (d.empty() && root["threshold"] && !root["reason"]) {
    d.Add(DiagnosticAt(file.string(),
                       root["threshold"].Mark(),
                       "threshold",
                       fmt::format("{}", p.threshold),
                       "a threshold needs the reason for it",
                       "add `reason:`, e.g. the ISO/TS 18571 grade boundary it is"));
  }
  diag->Merge(d);
  return p;
}

Gate ResolveGate(const GatePolicy& policy,
                 const std::string& test_id,
                 const std::optional<GateSpec>& own) {
  Gate g;
  if (own) {
    g.threshold = own->threshold;
    g.threshold_reason = "the test's own threshold: " + own->reason;
  } else {
    g.threshold = policy.threshold;
    g.threshold_reason = fmt::format(
        "the catalog's policy{}: {}", policy.file.empty() ? "" : " (gate.yaml)", policy.reason);
  }
  if (const KnownFailure* k = policy.FindKnownFailure(test_id)) {
    g.enabled = false;
    g.known_failure = k->reason;
  }
  return g;
}

template void GatePolicy::Serialize(YamlReadArchive*);
template void GatePolicy::Serialize(JsonSchemaArchive*);
template void GateSpec::Serialize(YamlReadArchive*);
template void GateSpec::Serialize(JsonSchemaArchive*);

}  // namespace biofid::validation
