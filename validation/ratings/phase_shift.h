// The ISO/TS 18571 phase search (2024 reference code): the time shift of the candidate that
// maximises the Pearson correlation with the reference.
//
// Start with rho(T, C) at shift 0; then for k = 1 .. max_shift in this order try the left shift
// (T[0:N-k], C[k:N]) and the right shift (T[k:N], C[0:N-k]); a shift is taken only when its
// correlation is strictly larger than the best so far. Ties therefore keep the smaller shift
// and, at equal shift, the left one. A correlation that is undefined (a constant window) never
// wins, and when rho at shift 0 is undefined no shift is taken at all (the reference compares
// with NaN, which is never larger). Shifts that would leave fewer than `min_length` samples are
// not tried.
//
// Correlations come from windowed sums: prefix sums of the (globally centred) values and one
// dot product per shift, O(N max_shift).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace biofid::validation {

struct PhaseShift {
  size_t shift = 0;                   // n_eps [samples], >= 0
  size_t reference_start = 0;         // first sample of the shifted reference
  size_t candidate_start = 0;         // first sample of the shifted candidate
  size_t length = 0;                  // samples in the shifted pair
  std::optional<double> correlation;  // rho at the chosen shift; empty when undefined
};

// reference and candidate have the same length N >= 2.
PhaseShift FindPhaseShift(std::span<const double> reference,
                          std::span<const double> candidate,
                          size_t max_shift,
                          size_t min_length);

}  // namespace biofid::validation
