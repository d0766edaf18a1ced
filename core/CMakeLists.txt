biofid_library(biofid_core
  SOURCES
    atomic_file.cc
    check.cc
    csv.cc
    diagnostics.cc
    draft_fields.cc
    field.cc
    hash.cc
    interpolate.cc
    schema_archive.cc
    signal.cc
    source_tree.cc
    units.cc
    yaml_archive.cc
    yaml_locator.cc
  DEPENDS fmt::fmt yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(biofid_core PRIVATE BIOFID_SOURCE_DIR="${BIOFID_SOURCE_DIR}"
  BIOFID_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/biofid")
