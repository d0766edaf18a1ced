// Alignment of two signals with different sampling rates and lengths onto one time grid, as
// rating methods that compare sample by sample (ISO/TS 18571, CORA) need.
//
// Both policies first cut to the common interval [max(t0), min(t1)] (InputError when the
// signals do not overlap):
//  - "reference_grid": the reference keeps its samples inside the common interval and the
//    candidate is linearly interpolated onto them (the policy of the ISO/TS 18571 reference
//    vectors 12 and 13);
//  - "common_grid": both are linearly interpolated onto t0 + k dt.
// The dimensions must agree ("mismatched units" otherwise).
//
//   AlignedPair p = AlignToReference(reference, candidate, &log);
//   // p.reference.time == p.candidate.time
#pragma once

#include "core/signal.h"
#include "validation/processing/processing_log.h"

namespace biofid::validation {

struct AlignedPair {
  Signal reference;
  Signal candidate;
};

AlignedPair AlignToReference(const Signal& reference, const Signal& candidate, ProcessingLog* log);

AlignedPair AlignOnGrid(const Signal& reference,
                        const Signal& candidate,
                        double dt,
                        ProcessingLog* log);

// True when both have the same number of samples at the same times (within 1e-9 of the
// sampling interval), so that no alignment is needed.
bool SameTimeGrid(const Signal& a, const Signal& b);

}  // namespace biofid::validation
