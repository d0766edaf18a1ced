# Tests of corridor construction, scaling and the published data files (corridors/).
biofid_test(test_corridors
  SOURCES
    arcgen_reference_test.cc
    construction_properties_test.cc
    data_file_format_test.cc
    data_file_provenance_test.cc
    data_file_writer_test.cc
    data_files_test.cc
    mass_scaling_test.cc
  DEPENDS biofid_corridors)
target_compile_definitions(test_corridors PRIVATE BIOFID_CORRIDOR_DATA_DIR="${PROJECT_SOURCE_DIR}/corridors/data")

# `biofid corridor build` end to end (a separate executable: it needs the whole biofid command).
biofid_test(test_corridor_cli
  SOURCES corridor_cli_test.cc
  DEPENDS biofid_corridors
  RUNS_BIOFID)
target_compile_definitions(test_corridor_cli PRIVATE BIOFID_CORRIDOR_DATA_DIR="${PROJECT_SOURCE_DIR}/corridors/data")
