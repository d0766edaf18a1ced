// Builds throw-away catalogs in a temporary folder: one valid hub-impact test case whose text
// a test edits to make exactly one thing wrong.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "core/source_tree.h"
#include "tests/test_dir.h"

namespace biofid::validation::testing {

inline const char* kValidCase = R"(id: hub_test
title: Hub impact test case for the loader tests
body_region: thorax
subjects:
  type: PMHS
  count: 3
  anthropometry: {reference: as tested}
citation:
  authors: [Lebarbé M., Petit P.]
  year: 2012
  title: New biofidelity targets for the thorax of a 50th percentile adult male in frontal impact
  venue: Proceedings of the IRCOBI Conference 2012
setup:
  hub_impact:
    impactor: {mass: 23.4 kg, diameter: 152 mm, face: rigid disk}
    speed: 4.3 m/s
    location: mid-sternum
    duration: 60 ms
model:
  part: thorax_frontal
  state: passive
channels:
  - {name: impactor_force, quantity: force, unit: N, description: impactor force}
  - {name: chest_deflection, quantity: length, unit: mm, description: chest deflection}
corridors:
  - id: fd
    kind: xy_band
    x: chest_deflection
    y: impactor_force
    file: DATA_FILE
    lower: low
    upper: up
    description: a band
ratings:
  - {method: containment, corridor: fd}
gate:
  threshold: 0.5
  reason: the fixture's own threshold
)";

inline const char* kValidData =
    "low;low;up;up\nX;Y;X;Y\n0;0;0;500\n40;1000;40;3000\n70;1500;90;3500\n";

inline const char* kValidProvenance =
    R"(original: test fixture written by the test itself, not experimental data
source: {by: the test, page: none (written by the test)}
licence: none (fixture)
copied_from: nowhere (fixture)
format: {delimiter: ";", header_rows: 2, layout: pairs, name_row: 1, x_unit: mm, y_unit: N}
)";

inline void Replace(std::string* text, const std::string& from, const std::string& to) {
  const size_t at = text->find(from);
  if (at == std::string::npos) throw std::logic_error("fixture text not found: " + from);
  text->replace(at, from.size(), to);
}

// A fresh folder with catalog/case.yaml and data/band.csv (+ provenance).
struct FixtureCatalog {
  std::filesystem::path root;
  std::filesystem::path catalog;
  std::filesystem::path data;
  std::string yaml = kValidCase;

  explicit FixtureCatalog(const std::string& name) {
    root = biofid::testing::FreshTestPath("biofid_fixture_" + name);
    std::filesystem::remove_all(root);
    catalog = root / "catalog";
    std::filesystem::create_directories(catalog);
    std::filesystem::create_directories(root / "data");
    data = root / "data" / "band.csv";
    WriteData(kValidData, kValidProvenance);
    Replace(&yaml, "DATA_FILE", data.string());
  }
  void WriteData(const std::string& csv, const std::string& provenance) const {
    std::ofstream(data) << csv;
    std::ofstream(data.string() + ".provenance.yaml") << provenance;
  }
  std::filesystem::path WriteCase() const {
    const auto file = catalog / "case.yaml";
    std::ofstream(file) << yaml;
    return file;
  }
  std::filesystem::path models() const { return SourceDir() / "solver/models"; }
};

}  // namespace biofid::validation::testing
