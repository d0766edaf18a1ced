// Joint springs and dampers, point-to-point Kelvin-Voigt and Maxwell elements, belts.
#include <cmath>

#include "solver/dynamics_internal.h"
#include "solver/input_tables.h"
#include "solver/scalar_math.h"
#include "solver/table.h"

namespace biofid::solver::internal {

using std::cos;
using std::sin;
using std::sqrt;

template <class T>
T ElasticForce(const Characteristic& law, const P<T>& p, const T& d, const T* history) {
  if (law.stiffness >= 0) return p[law.stiffness] * d;
  if (law.loading.empty()) return T(0.0);
  const T loading = EvalTable(law.loading, p, d);
  if (law.unloading.empty() || history == nullptr) return loading;
  const T& d_max = history[0];
  const T& d_min = history[1];
  // below the largest deflection so far: the unloading curve, shifted to pass through the
  // point of largest deflection on the loading curve; never above loading, never pulling
  if (d > T(0.0) && d < d_max) {
    const T shift = d_max - InvertTable(law.unloading, p, EvalTable(law.loading, p, d_max));
    T f = EvalTable(law.unloading, p, T(d - shift));
    if (f > loading) f = loading;
    if (f < T(0.0)) f = T(0.0);
    return f;
  }
  if (d < T(0.0) && d > d_min) {
    const T shift = d_min - InvertTable(law.unloading, p, EvalTable(law.loading, p, d_min));
    T f = EvalTable(law.unloading, p, T(d - shift));
    if (f < loading) f = loading;
    if (f > T(0.0)) f = T(0.0);
    return f;
  }
  return loading;
}

template <class T>
T ElasticPotential(const Characteristic& law, const P<T>& p, const T& d) {
  if (law.stiffness >= 0) return 0.5 * p[law.stiffness] * d * d;
  if (law.loading.empty()) return T(0.0);
  return IntegrateTable(law.loading, p, T(0.0), d);
}

namespace {
// an element stores energy only if it is elastic and cannot break
bool HasPotential(const Characteristic& law) { return law.unloading.empty() && law.failure < 0; }
}  // namespace

template <class T>
void CalcJointElements(const Model& m, const P<T>& p, const State<T>& s, Workspace<T>* ws) {
  for (size_t i = 0; i < m.joint_elements.size(); ++i) {
    const JointElement& e = m.joint_elements[i];
    const size_t k = static_cast<size_t>(e.dof);
    const T& q = ws->q[k];
    const T& u = ws->u[k];
    const T d = q - p[e.reference];
    ws->element_deflection[i] = d;
    if (e.broken >= 0 && s.broken[static_cast<size_t>(e.broken)]) {
      ws->element_force[i] = T(0.0);
      continue;
    }
    const T* history = e.history >= 0 ? &s.history[static_cast<size_t>(e.history)] : nullptr;
    const T elastic = ElasticForce(e.law, p, d, history);
    const T damping = e.law.damping >= 0 ? p[e.law.damping] * u : T(0.0);
    T f = elastic + damping;
    if (HasPotential(e.law)) {
      ws->potential += ElasticPotential(e.law, p, d);
      ws->power_nc -= damping * u;
    } else {
      ws->power_nc -= f * u;
    }
    if (e.stop_lower >= 0) {
      const T& lower = p[e.stop_lower];
      const T& upper = p[e.stop_upper];
      T over(0.0);
      if (q > upper) over = q - upper;
      if (q < lower) over = q - lower;
      if (over != T(0.0)) {
        const T stop_elastic = p[e.stop_stiffness] * over;
        const T stop_damping = p[e.stop_damping] * u;
        f += stop_elastic + stop_damping;
        ws->potential += 0.5 * p[e.stop_stiffness] * over * over;
        ws->power_nc -= stop_damping * u;
      }
    }
    ws->force[k] -= f;
    ws->element_force[i] = f;
  }
}

template <class T>
void CalcPointElements(
    const Model& m, const P<T>& p, const State<T>& s, const T* x, T* xdot, Workspace<T>* ws) {
  const size_t offset = m.joint_elements.size();
  for (size_t i = 0; i < m.point_elements.size(); ++i) {
    const PointElement& e = m.point_elements[i];
    T ax, ay, avx, avy, bx, by, bvx, bvy;
    PointState(m, p, *ws, e.a, &ax, &ay, &avx, &avy);
    PointState(m, p, *ws, e.b, &bx, &by, &bvx, &bvy);
    const T dx = bx - ax, dy = by - ay;
    const T length = sqrt(dx * dx + dy * dy);
    const T nx = dx / length, ny = dy / length;
    const T rate = nx * (bvx - avx) + ny * (bvy - avy);
    const T d = length - s.rest_length[i];
    ws->element_deflection[offset + i] = d;
    T f(0.0);  // tension positive
    if (e.broken >= 0 && s.broken[static_cast<size_t>(e.broken)]) {
      ws->element_force[offset + i] = f;
      continue;
    }
    if (e.kind == PointElementKind::kMaxwell) {
      const size_t st = static_cast<size_t>(e.state);
      const T& k = p[e.law.stiffness];
      f = k * x[st];
      // the damper carries the spring force: c (rate - s') = k s
      xdot[st] = rate - f / p[e.law.damping];
      ws->power_nc -= f * rate;
    } else {
      const bool active = e.mode == ForceMode::kBoth ||
                          (e.mode == ForceMode::kTension && d > T(0.0)) ||
                          (e.mode == ForceMode::kCompression && d < T(0.0));
      if (active) {
        const T* history = e.history >= 0 ? &s.history[static_cast<size_t>(e.history)] : nullptr;
        const T elastic = ElasticForce(e.law, p, d, history);
        const T damping = e.law.damping >= 0 ? p[e.law.damping] * rate : T(0.0);
        f = elastic + damping;
        if (e.mode == ForceMode::kTension && f < T(0.0)) f = T(0.0);
        if (e.mode == ForceMode::kCompression && f > T(0.0)) f = T(0.0);
        if (HasPotential(e.law)) {
          ws->potential += ElasticPotential(e.law, p, d);
          ws->power_nc -= (f - elastic) * rate;
        } else {
          ws->power_nc -= f * rate;
        }
      }
    }
    ApplyForce(m, e.a.body, ax, ay, T(f * nx), T(f * ny), ws);
    ApplyForce(m, e.b.body, bx, by, T(-f * nx), T(-f * ny), ws);
    ws->element_force[offset + i] = f;
  }
}

template <class T>
void CalcBelts(
    const Model& m, const P<T>& p, const State<T>& s, const T* x, T* xdot, Workspace<T>* ws) {
  for (size_t i = 0; i < m.belts.size(); ++i) {
    const Belt& b = m.belts[i];
    for (size_t k = 0; k < b.path.size(); ++k) {
      PointState(m, p, *ws, b.path[k], &ws->px[k], &ws->py[k], &ws->pvx[k], &ws->pvy[k]);
    }
    T length, rate;
    PathGeometry(static_cast<int>(b.path.size()), *ws, &length, &rate);
    const T payout = b.payout_state >= 0 ? x[b.payout_state] : T(0.0);
    const T strain = (length - payout) / s.belt_slack[i] - 1.0;
    // webbing carries tension only; slip rings are frictionless, so tension is uniform
    const T tension = p[b.axial_stiffness] * PositivePart(strain);
    if (b.payout_state >= 0) {
      // load limiter: the spool pays out belt while the tension exceeds the limit
      xdot[b.payout_state] = PositivePart(T(tension - p[b.load_limit])) / p[b.payout_damping];
    }
    ApplyPathTension(m, b.path, tension, ws);
    ws->power_nc -= tension * rate;
    ws->belt_force[i] = tension;
  }
}

template <class T>
void CalcLoads(const Model& m, const P<T>& p, double t, Workspace<T>* ws) {
  for (const PointLoad& l : m.loads) {
    T x, y, vx, vy;
    PointState(m, p, *ws, l.point, &x, &y, &vx, &vy);
    const T f = l.force >= 0 ? p[l.force] : EvalHistory(l.table, p, *ws, t);
    T dx(l.direction_x), dy(l.direction_y);
    if (l.body_frame && l.point.body >= 0) {
      const T& th = ws->th[static_cast<size_t>(l.point.body)];
      const T c = cos(th), s = sin(th);
      dx = c * l.direction_x - s * l.direction_y;
      dy = s * l.direction_x + c * l.direction_y;
    }
    ApplyForce(m, l.point.body, x, y, T(f * dx), T(f * dy), ws);
    ws->power_nc += f * (dx * vx + dy * vy);
  }
}

#define BIOFID_INSTANTIATE(T)                                                                    \
  template T ElasticForce<T>(const Characteristic&, const P<T>&, const T&, const T*);            \
  template T ElasticPotential<T>(const Characteristic&, const P<T>&, const T&);                  \
  template void CalcJointElements<T>(const Model&, const P<T>&, const State<T>&, Workspace<T>*); \
  template void CalcPointElements<T>(                                                            \
      const Model&, const P<T>&, const State<T>&, const T*, T*, Workspace<T>*);                  \
  template void CalcBelts<T>(                                                                    \
      const Model&, const P<T>&, const State<T>&, const T*, T*, Workspace<T>*);                  \
  template void CalcLoads<T>(const Model&, const P<T>&, double, Workspace<T>*);
BIOFID_INSTANTIATE_ON_SCALARS(BIOFID_INSTANTIATE)
#undef BIOFID_INSTANTIATE

}  // namespace biofid::solver::internal
