# Tests of response sets (validation/responses), `biofid rate` on them, several models in one
# history and one report (reports/history, model_comparison), and `biofid import`
# (validation/importer): end to end through the command, on folders the tests write.
biofid_test(test_responses
  SOURCES import_test.cc models_test.cc rate_test.cc
  DEPENDS biofid_reports biofid_validation SQLite::SQLite3
  RUNS_BIOFID)
