# Tests of response sets (validation/responses), `biofid rate` on them and `biofid import`
# (validation/importer): end to end through the command, on folders the tests write.
biofid_test(test_responses
  SOURCES import_test.cc rate_test.cc
  DEPENDS biofid_reports biofid_validation
  RUNS_BIOFID)
