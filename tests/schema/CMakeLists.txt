# The published catalog schema, checked by an independent JSON Schema validator.
find_program(BIOFID_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(BIOFID_DEBIAN_PYTHON)
  add_test(NAME schema:catalog_against_published_schema
           COMMAND ${BIOFID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_catalog.py
                   $<TARGET_FILE:biofid> ${PROJECT_SOURCE_DIR})
  # the response set schema (validation/responses/schema.json), the same way
  add_test(NAME schema:responses_against_published_schema
           COMMAND ${BIOFID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_responses.py
                   $<TARGET_FILE:biofid> ${PROJECT_SOURCE_DIR})
endif()
