# Tests of the whole-body sled setups (validation/experiments: t1_motion, frontal_sled,
# lateral_sled) on their parts, the state switch, the axis conventions, the refusals, the sorted
# reading of digitised time histories and the Miller data's time units.
biofid_test(test_sled
  SOURCES
    sled_setups_test.cc
    sled_data_test.cc
  DEPENDS biofid_validation)
