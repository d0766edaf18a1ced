// The scalar types biofid's physics is instantiated for.
//
// Every physics template is compiled for `double` (runs, reports) and for `Jet` (calibration:
// Ceres' forward-mode automatic differentiation through a whole simulation). `Jet` has
// kJetSize derivative slots, the stride of ceres::DynamicAutoDiffCostFunction, which evaluates
// problems with more parameters in chunks of that size.
//
// Templates are declared in a header and instantiated explicitly in exactly one .cc for both
// scalars — `template X<double>(...); template X<Jet>(...);` for one template, or, for a file
// instantiating several, a local macro of one scalar handed to BIOFID_INSTANTIATE_ON_SCALARS:
//   #define INSTANTIATE(T) template void CalcLoads<T>(const Model&, ...);
//   BIOFID_INSTANTIATE_ON_SCALARS(INSTANTIATE)
//   #undef INSTANTIATE
// This header does not include Ceres; only the .cc files that instantiate do.
#pragma once

namespace ceres {
template <typename T, int N>
struct Jet;
}  // namespace ceres

namespace biofid::solver {

inline constexpr int kJetSize = 4;
using Jet = ceres::Jet<double, kJetSize>;

}  // namespace biofid::solver

// Expands INSTANTIATE(double) and INSTANTIATE(Jet): the scalars every physics template has.
#define BIOFID_INSTANTIATE_ON_SCALARS(INSTANTIATE) \
  INSTANTIATE(double)                              \
  INSTANTIATE(::biofid::solver::Jet)
