cmake_minimum_required(VERSION 3.25)
project(biofid VERSION 0.1.0 LANGUAGES CXX)

# biofid: validation-corridor test suite and calibration framework for human body models.
# One library per top-level folder; the dependency order is
#   core <- solver <- corridors <- validation <- calibration <- reports <- cli
# (see docs/architecture.md).

option(BIOFID_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(BIOFID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BIOFID_BUILD_TESTS "Build the Catch2 tests" ON)
option(BIOFID_BUILD_BENCH "Build the benchmarks in bench/" OFF)
option(BIOFID_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz)" OFF)
option(BIOFID_WITH_ENGINES "Build the cross-checks against Simbody and MuJoCo (tests and benchmarks)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(GNUInstallDirs)
include(cmake/BiofidWarnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(simdjson REQUIRED)  # the results reader (reports/results_reader.cc)
find_package(Threads REQUIRED)

# The source tree is compiled in so that `biofid` finds its catalog and body models when run
# from anywhere, and can name the commit it was built from.
set(BIOFID_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(solver)
add_subdirectory(corridors)
add_subdirectory(validation)
add_subdirectory(calibration)
add_subdirectory(reports)
add_subdirectory(cli)

# Install (README "Install"): the biofid command; its data under share/biofid, where the
# installed command finds it (core/source_tree.h); the libraries with their headers and a CMake
# package, so that another project can `find_package(biofid)` and link biofid::biofid_reports.
install(TARGETS biofid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(BIOFID_INSTALL_DATA ${CMAKE_INSTALL_DATADIR}/biofid)
install(DIRECTORY validation/catalog DESTINATION ${BIOFID_INSTALL_DATA}/validation)
install(DIRECTORY solver/models DESTINATION ${BIOFID_INSTALL_DATA}/solver)
install(DIRECTORY corridors/data DESTINATION ${BIOFID_INSTALL_DATA}/corridors)
install(DIRECTORY calibration/problems DESTINATION ${BIOFID_INSTALL_DATA}/calibration)
install(DIRECTORY core solver corridors validation calibration reports
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/biofid
        FILES_MATCHING PATTERN "*.h"
        PATTERN "catalog" EXCLUDE PATTERN "models" EXCLUDE PATTERN "data" EXCLUDE
        PATTERN "problems" EXCLUDE)
include(CMakePackageConfigHelpers)
set(BIOFID_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/biofid)
install(EXPORT biofidTargets NAMESPACE biofid:: DESTINATION ${BIOFID_CMAKE_DIR})
configure_package_config_file(cmake/biofidConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/biofidConfig.cmake INSTALL_DESTINATION ${BIOFID_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/biofidConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/biofidConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/biofidConfigVersion.cmake
        DESTINATION ${BIOFID_CMAKE_DIR})

if(BIOFID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BIOFID_BUILD_TESTS OR BIOFID_FUZZ)
  add_subdirectory(fuzz)
endif()
if(BIOFID_BUILD_BENCH)
  add_subdirectory(bench)
endif()
