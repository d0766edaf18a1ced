# Style rule 15: the sources are formatted as .clang-format says (scripts/check-format --fix).
find_program(BIOFID_CLANG_FORMAT NAMES clang-format REQUIRED)
add_test(NAME format:sources_match_clang_format
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
