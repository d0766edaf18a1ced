# biofid_ratings: ISO/TS 18571, band and x-y ratings, CORA, BioRank, peak, containment, and the
# one list of rating methods (rating_methods.cc) the dispatcher, lint and schema read.
biofid_library(biofid_ratings
  SOURCES
    band_iso18571.cc
    band_reference.cc
    biorank.cc
    biorank_method.cc
    containment.cc
    containment_method.cc
    cora.cc
    cora_method.cc
    dtw_band.cc
    iso18571.cc
    iso18571_band_method.cc
    iso18571_method.cc
    kernels.cc
    options.cc
    peak.cc
    peak_method.cc
    phase_shift.cc
    rate.cc
    rating.cc
    rating_methods.cc
    reference_curve.cc
    xy_path.cc
  DEPENDS biofid_processing biofid_corridors biofid_core)
# No fused multiply-add in the vectorised kernels: DTW ties must not depend on the machine.
# (-Wno-maybe-uninitialized: GCC 12 false positive inside avx512fintrin.h, _mm512_undefined_pd.)
set_source_files_properties(kernels.cc PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-Wno-maybe-uninitialized")
