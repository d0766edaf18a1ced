# biofid_processing: SAE J211 CFC filter, resampling, evaluation interval, alignment, the
# processing log.
biofid_library(biofid_processing
  SOURCES
    align.cc
    cfc_filter.cc
    interval.cc
    processing_log.cc
    rating_window.cc
    resample.cc
    signal_checks.cc
    time_origin.cc
  DEPENDS biofid_core)
