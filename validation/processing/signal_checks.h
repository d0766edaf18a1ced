// Input checks shared by processing steps and ratings: each throws InputError naming the signal,
// the offending sample and the rule, so that bad input never turns into a NaN score.
#pragma once

#include <cstddef>
#include <string>

#include "core/signal.h"

namespace biofid::validation {

// Relative tolerance on the sampling interval for "uniformly sampled": digitised or exported
// time columns carry round-off of ~1e-12 relative; 1e-6 still rejects real jitter.
inline constexpr double kUniformStepTol = 1e-6;

// Finite samples, strictly increasing time, at least `min_samples`. `role` names the signal in
// the message ("reference", "candidate", ...).
void RequireValidSignal(const Signal& s, const std::string& role, size_t min_samples);

// The sampling interval of a uniformly sampled signal (s.size() >= 2 checked by the caller);
// throws when an interval differs from the mean one by more than kUniformStepTol.
double RequireUniformStep(const Signal& s, const std::string& role);

// Throws when the two dimensions differ ("mismatched units").
void RequireSameDimension(const Signal& a, const Signal& b);

// Throws when `s` is not of dimension `d` ("mismatched units"); `what` names its role.
void RequireDimension(const Signal& s, Dimension d, const char* what);

}  // namespace biofid::validation
