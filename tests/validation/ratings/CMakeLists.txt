# Tests of signal processing, ratings and injury criteria (validation/processing, ratings, injury).
biofid_test(test_ratings
  SOURCES
    band_ratings_test.cc
    injury_test.cc
    iso18571_unit_test.cc
    iso18571_vectors_test.cc
    processing_test.cc
    robustness_test.cc
  DEPENDS biofid_validation)

# `biofid score` end to end: runs the built command.
biofid_test(test_score_cli
  SOURCES score_cli_test.cc
  DEPENDS nlohmann_json::nlohmann_json fmt::fmt
  RUNS_BIOFID)
