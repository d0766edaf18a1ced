// The catalog's injury criteria (`injury_criteria:` in a test case) computed from a case's
// processed channels with the functions of validation/injury/, each result carrying its unit,
// limit, risk and source for the report.
//
// Criteria and the channels they take, in order (SI dimensions):
//   hic15, hic36, clip3ms   resultant acceleration
//   bric                    angular velocity x, y, z
//   chest_deflection        deflection (length)
//   vc                      deflection; options depth (length, default 229 mm), scale (default 1.3)
//   nij                     axial force, moment
//   neck_elongation         neck length
//   rti, tibia_index        axial force, moment x, moment y
//   femur_force             axial force
//   knee                    shear displacement (length), bending angle (angle)
#pragma once

#include <vector>

#include "core/diagnostics.h"
#include "core/units.h"
#include "validation/loader/test_case.h"
#include "validation/runner/case_result.h"

namespace biofid::validation {

// Lint: channel count and dimensions, options. Keys in diagnostics are relative to the entry.
void CheckInjuryCriterion(const InjurySpec& spec,
                          const std::vector<Dimension>& channel_dimensions,
                          Diagnostics* diag);

// One or more results (knee gives shear and bending).
std::vector<InjuryCriterionResult> ComputeInjuryCriterion(
    const InjurySpec& spec, const std::vector<ChannelResult>& channels);

}  // namespace biofid::validation
