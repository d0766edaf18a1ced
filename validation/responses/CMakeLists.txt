# biofid_responses: response sets — another model's outputs for the catalog's tests, read through
# the readers and rated by the runner as one more ResponseSource (`biofid rate`), and the writer
# that exports the built-in solver's responses as a set (`biofid run --export-responses`).
biofid_library(biofid_responses
  SOURCES
    isomme_writer.cc
    rating_window.cc
    response_builder.cc
    response_set.cc
    response_set_file.cc
    response_set_source.cc
    response_set_writer.cc
  DEPENDS biofid_runner biofid_loader biofid_readers biofid_core)
