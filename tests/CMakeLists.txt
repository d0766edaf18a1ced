# Catch2 v2 tests, one executable per library folder; ctest lists every TEST_CASE.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(biofid_catch_main OBJECT catch_main.cc)
target_link_libraries(biofid_catch_main PUBLIC Catch2::Catch2)

# biofid_test(<name> SOURCES ... DEPENDS ...)
function(biofid_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} $<TARGET_OBJECTS:biofid_catch_main>)
  target_link_libraries(${name} PRIVATE biofid_options Catch2::Catch2 ${ARG_DEPENDS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    BIOFID_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    BIOFID_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(solver)
add_subdirectory(corridors)
add_subdirectory(validation)
add_subdirectory(calibration)
add_subdirectory(cli)
add_subdirectory(reports)
add_subdirectory(schema)
add_subdirectory(format)
