# biofid_corridors: corridor representations, loading of published data with provenance,
# construction from specimen curves, scaling. Subfolders list their sources in sources.cmake.
set(BIOFID_CORRIDORS_SOURCES)
file(GLOB biofid_corridors_parts ${CMAKE_CURRENT_SOURCE_DIR}/*/sources.cmake)
foreach(part ${biofid_corridors_parts})
  include(${part})
endforeach()
list(APPEND BIOFID_CORRIDORS_SOURCES corridor.cc data_file.cc data_file_loader.cc
     data_file_writer.cc polygon_branches.cc specimen_inputs.cc)
biofid_library(biofid_corridors
  SOURCES ${BIOFID_CORRIDORS_SOURCES}
  DEPENDS biofid_solver biofid_core
  PRIVATE_DEPENDS NLopt::nlopt)
