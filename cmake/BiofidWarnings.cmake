# Warning and sanitizer flags shared by every biofid target.
add_library(biofid_options INTERFACE)
target_compile_options(biofid_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wimplicit-fallthrough -Wvla
  # designated initializers with in-class defaults are the idiom for option structs
  -Wno-missing-field-initializers
  # GCC 12 false positive on std::string operator+ at -O2 (GCC bug 105329)
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(BIOFID_WERROR)
  target_compile_options(biofid_options INTERFACE -Werror)
endif()
if(BIOFID_SANITIZE)
  target_compile_options(biofid_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    # GCC 12's flow analysis under ASan instrumentation reports libstdc++'s std::regex and
    # std::function as maybe uninitialized (false positives; the Release build keeps the warning)
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(biofid_options INTERFACE -fsanitize=address,undefined)
endif()
if(BIOFID_FUZZ)
  # coverage for libFuzzer in every library; the fuzz targets link libFuzzer (fuzz/)
  target_compile_options(biofid_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

# biofid_library(<name> SOURCES ... DEPENDS ...): one static library per folder, installed with
# the package (find_package(biofid): biofid::<name>, headers under include/biofid). The warning
# flags stay inside the build: a project linking biofid does not inherit them.
function(biofid_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/biofid>)
  target_link_libraries(${name} PUBLIC $<BUILD_INTERFACE:biofid_options> ${ARG_DEPENDS}
                        PRIVATE ${ARG_PRIVATE_DEPENDS})
  if(BIOFID_SANITIZE)
    # an instrumented archive needs the sanitizers' runtimes wherever it is linked, installed too
    target_link_options(${name} INTERFACE -fsanitize=address,undefined)
  endif()
  install(TARGETS ${name} EXPORT biofidTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
