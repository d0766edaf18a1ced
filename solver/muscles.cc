// Hill-type muscles: Thelen 2003 curves (solver/thelen_muscle.h) on a path of via points.
#include <cmath>

#include "solver/dynamics_internal.h"
#include "solver/input_tables.h"
#include "solver/scalar_math.h"
#include "solver/table.h"
#include "solver/thelen_muscle.h"

namespace biofid::solver {

using std::exp;

template <class T>
T ThelenCurves::ActiveForceLength(const T& l, const T& gamma) {
  const T d = l - 1.0;
  return exp(-d * d / gamma);
}

template <class T>
T ThelenCurves::PassiveForceLength(const T& l, const T& kpe, const T& eps0) {
  if (!(l > T(1.0))) return T(0.0);
  return (exp(kpe * (l - 1.0) / eps0) - 1.0) / (exp(kpe) - 1.0);
}

template <class T>
T ThelenCurves::ForceVelocity(const T& v, const T& af, const T& flen, const T& threshold) {
  if (!(v > T(-1.0))) return T(0.0);
  if (!(v > T(0.0))) return (1.0 + v) / (1.0 - v / af);
  const T c = (flen - 1.0) / (2.0 + 2.0 / af);
  const T v_thr = c * (threshold * flen - 1.0) / (flen * (1.0 - threshold));
  if (v < v_thr) return (c + v * flen) / (c + v);
  const T slope = c * (flen - 1.0) / ((c + v_thr) * (c + v_thr));
  return threshold * flen + slope * (v - v_thr);
}

template <class T>
T ThelenCurves::TendonForce(const T& strain, const T& eps0) {
  // OpenSim Thelen2003Muscle::calcfse: exact e_toe and k_lin for k_toe = 3, F_toe = 0.33
  const double e3 = std::exp(3.0);
  const T e_toe = (99.0 * e3 / (166.0 * e3 - 67.0)) * eps0;
  const T k_lin = 0.67 / (eps0 - e_toe);
  constexpr double kToe = 3.0, kFtoe = 0.33;
  if (strain > e_toe) return k_lin * (strain - e_toe) + kFtoe;
  if (strain > T(0.0)) return (kFtoe / (e3 - 1.0)) * (exp(kToe * strain / e_toe) - 1.0);
  return T(0.0);
}

template <class T>
T ThelenCurves::FiberVelocity(
    const T& fce, const T& afl, const T& af, const T& flen, const T& threshold) {
  auto b_of = [&](const T& f, T* db) {
    if (!(f > afl)) {  // shortening
      *db = T(1.0) / af;
      return T(afl + f / af);
    }
    *db = -(2.0 + 2.0 / af) / (flen - 1.0);
    return T((2.0 + 2.0 / af) * (afl * flen - f) / (flen - 1.0));
  };
  const T asymptote = threshold * afl * flen;
  T db;
  if (fce > T(0.0) && fce < asymptote) return (fce - afl) / b_of(fce, &db);
  // OpenSim's linear extrapolation beyond the asymptotes
  const T f0 = fce > T(0.0) ? asymptote : T(0.0);
  const T b0 = b_of(f0, &db);
  const T v0 = (f0 - afl) / b0;
  const T dv = 1.0 / b0 - (f0 - afl) * db / (b0 * b0);
  return v0 + dv * (fce - f0);
}

template <class T>
T ThelenCurves::ActivationRate(const T& u, const T& a, const T& tau_act, const T& tau_deact) {
  const T tau = u > a ? T(tau_act * (0.5 + 1.5 * a)) : T(tau_deact / (0.5 + 1.5 * a));
  return (u - a) / tau;
}

namespace internal {

template <class T>
void CalcMuscles(const Model& m, const P<T>& p, double t, const T* x, T* xdot, Workspace<T>* ws) {
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    const Muscle& mu = m.muscles[i];
    for (size_t k = 0; k < mu.path.size(); ++k) {
      PointState(m, p, *ws, mu.path[k], &ws->px[k], &ws->py[k], &ws->pvx[k], &ws->pvy[k]);
    }
    T length, rate;
    PathGeometry(static_cast<int>(mu.path.size()), *ws, &length, &rate);
    // excitation: controllers (already in ws->excitation) plus any given input
    T u = ws->excitation[i];
    if (mu.excitation.constant >= 0) u += p[mu.excitation.constant];
    if (!mu.excitation.table.empty() || mu.excitation.table.input >= 0)
      u += EvalHistory(mu.excitation.table, p, *ws, t);
    const T& a_min = p[mu.min_activation];
    if (u < a_min) u = a_min;
    if (u > T(1.0)) u = T(1.0);
    ws->excitation[i] = u;
    const size_t as = static_cast<size_t>(mu.activation_state);
    const T a = x[as];
    xdot[as] = ThelenCurves::ActivationRate(u, a, p[mu.activation_time], p[mu.deactivation_time]);

    const T f_max = p[mu.pcsa] * p[mu.max_stress];
    const T& l_opt = p[mu.optimal_fiber_length];
    const T v_scale = (0.25 + 0.75 * a) * p[mu.max_contraction_velocity] * l_opt;
    T force;
    if (!mu.elastic_tendon) {
      const T l = (length - p[mu.tendon_slack_length]) / l_opt;
      const T v = rate / v_scale;
      const T active = a * ThelenCurves::ActiveForceLength(l, p[mu.kshape_active]) *
                       ThelenCurves::ForceVelocity(v, p[mu.af], p[mu.flen], p[mu.fv_threshold]);
      const T passive =
          ThelenCurves::PassiveForceLength(l, p[mu.kshape_passive], p[mu.fmax_muscle_strain]);
      force = f_max * (active + passive + p[mu.damping] * v);
    } else {
      const size_t fs = static_cast<size_t>(mu.fiber_state);
      const T& fiber = x[fs];
      const T strain = (length - fiber) / p[mu.tendon_slack_length] - 1.0;
      const T tendon = ThelenCurves::TendonForce(strain, p[mu.fmax_tendon_strain]);
      const T l = fiber / l_opt;
      const T passive =
          ThelenCurves::PassiveForceLength(l, p[mu.kshape_passive], p[mu.fmax_muscle_strain]);
      const T afl = a * ThelenCurves::ActiveForceLength(l, p[mu.kshape_active]);
      // equilibrium of fiber and tendon (no pennation): the contractile element carries the rest
      const T v = ThelenCurves::FiberVelocity(
          T(tendon - passive), afl, p[mu.af], p[mu.flen], p[mu.fv_threshold]);
      xdot[fs] = v * v_scale;
      force = f_max * tendon;
    }
    ApplyPathTension(m, mu.path, force, ws);
    ws->power_nc -= force * rate;
    ws->muscle_force[i] = force;
    ws->muscle_length[i] = length;
  }
}

}  // namespace internal

#define BIOFID_INSTANTIATE(T)                                                                  \
  template T ThelenCurves::ActiveForceLength<T>(const T&, const T&);                           \
  template T ThelenCurves::PassiveForceLength<T>(const T&, const T&, const T&);                \
  template T ThelenCurves::ForceVelocity<T>(const T&, const T&, const T&, const T&);           \
  template T ThelenCurves::TendonForce<T>(const T&, const T&);                                 \
  template T ThelenCurves::FiberVelocity<T>(const T&, const T&, const T&, const T&, const T&); \
  template T ThelenCurves::ActivationRate<T>(const T&, const T&, const T&, const T&);          \
  template void internal::CalcMuscles<T>(                                                      \
      const Model&, const internal::P<T>&, double, const T*, T*, Workspace<T>*);
BIOFID_INSTANTIATE_ON_SCALARS(BIOFID_INSTANTIATE)
#undef BIOFID_INSTANTIATE

}  // namespace biofid::solver
