#include "validation/ratings/kernels.h"

#include <cstring>
#include <string>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define BIOFID_X86 1
#else
#define BIOFID_X86 0
#endif

namespace biofid::validation::kernels {
namespace {

enum class Isa { kScalar, kAvx2, kAvx512 };

Isa Detect() {
#if BIOFID_X86
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return Isa::kAvx512;
  if (__builtin_cpu_supports("avx2")) return Isa::kAvx2;
#endif
  return Isa::kScalar;
}

const Isa kIsa = Detect();

double Combine(const double lane[8]) {
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

double DotScalar(const double* a, const double* b, size_t n) {
  double lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    for (size_t q = 0; q < 8; ++q) lane[q] += a[i + q] * b[i + q];
  }
  for (size_t q = 0; i + q < n; ++q) lane[q] += a[i + q] * b[i + q];
  return Combine(lane);
}

// One cell, the reference for every vector version.
inline void Cell(double u, double l, double g, double e, double* d, bool* up, bool* left) {
  *up = u <= l && u <= g;
  *left = !*up && l <= g;
  *d = (*up ? u : (*left ? l : g)) + e * e;
}

void TailCells(const double* up,
               const double* left,
               const double* diag,
               const double* x,
               const double* y,
               double* d,
               uint8_t* masks,
               size_t k,
               size_t count) {
  for (; k < count; ++k) {
    bool u = false, l = false;
    Cell(up[k], left[k], diag[k], x[k] - y[k], d + k, &u, &l);
    const uint8_t bit = static_cast<uint8_t>(1u << (k % 8));
    if (k % 8 == 0) masks[2 * (k / 8)] = masks[2 * (k / 8) + 1] = 0;
    if (u) masks[2 * (k / 8)] |= bit;
    if (l) masks[2 * (k / 8) + 1] |= bit;
  }
}

#if BIOFID_X86
__attribute__((target("avx2"))) double DotAvx2(const double* a, const double* b, size_t n) {
  __m256d lo = _mm256_setzero_pd(), hi = _mm256_setzero_pd();
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    lo = _mm256_add_pd(lo, _mm256_mul_pd(_mm256_loadu_pd(a + i), _mm256_loadu_pd(b + i)));
    hi = _mm256_add_pd(hi, _mm256_mul_pd(_mm256_loadu_pd(a + i + 4), _mm256_loadu_pd(b + i + 4)));
  }
  double lane[8];
  _mm256_storeu_pd(lane, lo);
  _mm256_storeu_pd(lane + 4, hi);
  for (size_t q = 0; i + q < n; ++q) lane[q] += a[i + q] * b[i + q];
  return Combine(lane);
}

__attribute__((target("avx512f"))) double DotAvx512(const double* a, const double* b, size_t n) {
  __m512d acc = _mm512_setzero_pd();
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    acc = _mm512_add_pd(acc, _mm512_mul_pd(_mm512_loadu_pd(a + i), _mm512_loadu_pd(b + i)));
  }
  double lane[8];
  _mm512_storeu_pd(lane, acc);
  for (size_t q = 0; i + q < n; ++q) lane[q] += a[i + q] * b[i + q];
  return Combine(lane);
}

__attribute__((target("avx2"))) inline void Avx2Four(const double* up,
                                                     const double* left,
                                                     const double* diag,
                                                     const double* x,
                                                     const double* y,
                                                     double* d,
                                                     int* mu,
                                                     int* ml) {
  const __m256d u = _mm256_loadu_pd(up), l = _mm256_loadu_pd(left), g = _mm256_loadu_pd(diag);
  const __m256d take_up =
      _mm256_and_pd(_mm256_cmp_pd(u, l, _CMP_LE_OQ), _mm256_cmp_pd(u, g, _CMP_LE_OQ));
  const __m256d take_left = _mm256_andnot_pd(take_up, _mm256_cmp_pd(l, g, _CMP_LE_OQ));
  const __m256d best = _mm256_min_pd(_mm256_min_pd(u, l), g);  // the minimum, whoever holds it
  const __m256d e = _mm256_sub_pd(_mm256_loadu_pd(x), _mm256_loadu_pd(y));
  _mm256_storeu_pd(d, _mm256_add_pd(best, _mm256_mul_pd(e, e)));
  *mu = _mm256_movemask_pd(take_up);
  *ml = _mm256_movemask_pd(take_left);
}

__attribute__((target("avx2"))) void DtwAvx2(const double* up,
                                             const double* left,
                                             const double* diag,
                                             const double* x,
                                             const double* y,
                                             double* d,
                                             uint8_t* masks,
                                             size_t count) {
  size_t k = 0;
  for (; k + 8 <= count; k += 8) {
    int u0, l0, u1, l1;
    Avx2Four(up + k, left + k, diag + k, x + k, y + k, d + k, &u0, &l0);
    Avx2Four(up + k + 4, left + k + 4, diag + k + 4, x + k + 4, y + k + 4, d + k + 4, &u1, &l1);
    masks[k / 4] = static_cast<uint8_t>(u0 | (u1 << 4));
    masks[k / 4 + 1] = static_cast<uint8_t>(l0 | (l1 << 4));
  }
  TailCells(up, left, diag, x, y, d, masks, k, count);
}

__attribute__((target("avx512f"))) void DtwAvx512(const double* up,
                                                  const double* left,
                                                  const double* diag,
                                                  const double* x,
                                                  const double* y,
                                                  double* d,
                                                  uint8_t* masks,
                                                  size_t count) {
  size_t k = 0;
  for (; k + 8 <= count; k += 8) {
    const __m512d u = _mm512_loadu_pd(up + k), l = _mm512_loadu_pd(left + k),
                  g = _mm512_loadu_pd(diag + k);
    const __mmask8 take_up =
        _mm512_cmp_pd_mask(u, l, _CMP_LE_OQ) & _mm512_cmp_pd_mask(u, g, _CMP_LE_OQ);
    const __mmask8 take_left =
        static_cast<__mmask8>(~take_up) & _mm512_cmp_pd_mask(l, g, _CMP_LE_OQ);
    const __m512d best = _mm512_min_pd(_mm512_min_pd(u, l), g);
    const __m512d e = _mm512_sub_pd(_mm512_loadu_pd(x + k), _mm512_loadu_pd(y + k));
    _mm512_storeu_pd(d + k, _mm512_add_pd(best, _mm512_mul_pd(e, e)));
    masks[k / 4] = take_up;
    masks[k / 4 + 1] = take_left;
  }
  TailCells(up, left, diag, x, y, d, masks, k, count);
}
#endif

}  // namespace

double StridedDot(const double* a, const double* b, size_t n) {
#if BIOFID_X86
  if (kIsa == Isa::kAvx512) return DotAvx512(a, b, n);
  if (kIsa == Isa::kAvx2) return DotAvx2(a, b, n);
#endif
  return DotScalar(a, b, n);
}

void DtwDiagonalStep(const double* up,
                     const double* left,
                     const double* diag,
                     const double* x,
                     const double* y,
                     double* d,
                     uint8_t* masks,
                     size_t count) {
#if BIOFID_X86
  if (kIsa == Isa::kAvx512) return DtwAvx512(up, left, diag, x, y, d, masks, count);
  if (kIsa == Isa::kAvx2) return DtwAvx2(up, left, diag, x, y, d, masks, count);
#endif
  TailCells(up, left, diag, x, y, d, masks, 0, count);
}

namespace {

bool Pick(const char* name, Isa* isa) {
  const std::string n = name;
  if (n == "scalar")
    *isa = Isa::kScalar;
  else if (n == "avx2")
    *isa = Isa::kAvx2;
  else if (n == "avx512")
    *isa = Isa::kAvx512;
  else
    return false;
  // the machine must support it (kIsa is the best it has)
  return static_cast<int>(*isa) <= static_cast<int>(kIsa);
}

}  // namespace

bool StridedDotWith(const char* name, const double* a, const double* b, size_t n, double* out) {
  Isa isa;
  if (!Pick(name, &isa)) return false;
#if BIOFID_X86
  if (isa == Isa::kAvx512) return *out = DotAvx512(a, b, n), true;
  if (isa == Isa::kAvx2) return *out = DotAvx2(a, b, n), true;
#endif
  *out = DotScalar(a, b, n);
  return true;
}

bool DtwDiagonalStepWith(const char* name,
                         const double* up,
                         const double* left,
                         const double* diag,
                         const double* x,
                         const double* y,
                         double* d,
                         uint8_t* masks,
                         size_t count) {
  Isa isa;
  if (!Pick(name, &isa)) return false;
#if BIOFID_X86
  if (isa == Isa::kAvx512) return DtwAvx512(up, left, diag, x, y, d, masks, count), true;
  if (isa == Isa::kAvx2) return DtwAvx2(up, left, diag, x, y, d, masks, count), true;
#endif
  TailCells(up, left, diag, x, y, d, masks, 0, count);
  return true;
}

const char* KernelIsa() {
  switch (kIsa) {
    case Isa::kAvx512:
      return "avx512";
    case Isa::kAvx2:
      return "avx2";
    default:
      return "scalar";
  }
}

}  // namespace biofid::validation::kernels
