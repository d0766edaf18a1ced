biofid_test(test_catalog
  SOURCES
    catalog_loader_test.cc
    rating_window_test.cc
    runner_test.cc
  DEPENDS biofid_validation)
