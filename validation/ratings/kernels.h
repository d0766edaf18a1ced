// The two inner loops of ISO/TS 18571, vectorised for the machine at run time (AVX-512, AVX2
// or plain scalar code, chosen once) with results that are bit-identical on every one of them:
//  - StridedDot: sum a_i b_i with 8 interleaved partial sums combined in a fixed order, so the
//    rounding does not depend on the vector width;
//  - DtwDiagonalStep: one anti-diagonal of the banded DTW (see dtw_band.h); min, +, -, * are
//    exact IEEE operations and the file is compiled with -ffp-contract=off (no fused
//    multiply-add), so D and the chosen steps are the same everywhere.
#pragma once

#include <cstddef>
#include <cstdint>

namespace biofid::validation::kernels {

double StridedDot(const double* a, const double* b, size_t n);

// For k < count: d[k] = min(up, left, diag)[k] + (x - y)[k]^2, and the step to the first
// minimum in the order up, left, diag as two bit masks per group of 8 cells:
// masks[2 g] bit q = "up" for cell 8 g + q, masks[2 g + 1] bit q = "left"; neither = diagonal.
// `masks` holds 2 ceil(count / 8) bytes.
void DtwDiagonalStep(const double* up,
                     const double* left,
                     const double* diag,
                     const double* x,
                     const double* y,
                     double* d,
                     uint8_t* masks,
                     size_t count);

// The step of cell k from the masks: 0 up, 1 left, 2 diagonal.
inline int DtwStepOf(const uint8_t* masks, size_t k) {
  const size_t g = k / 8;
  const unsigned bit = 1u << (k % 8);
  if (masks[2 * g] & bit) return 0;
  if (masks[2 * g + 1] & bit) return 1;
  return 2;
}

// Which implementation runs: "avx512", "avx2" or "scalar".
const char* KernelIsa();

// For tests: run a given implementation ("scalar", "avx2", "avx512"); false when this machine
// (or build) cannot run it.
bool StridedDotWith(const char* isa, const double* a, const double* b, size_t n, double* out);
bool DtwDiagonalStepWith(const char* isa,
                         const double* up,
                         const double* left,
                         const double* diag,
                         const double* x,
                         const double* y,
                         double* d,
                         uint8_t* masks,
                         size_t count);

}  // namespace biofid::validation::kernels
