#include "solver/beam.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "solver/scalar_math.h"

namespace biofid::solver {
namespace {

using std::sqrt;

constexpr int kGauss = 3;
constexpr double kGaussX[kGauss] = {0.1127016653792583, 0.5, 0.8872983346207417};  // on [0, 1]
constexpr double kGaussW[kGauss] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
constexpr int kSubSamples = 16;  // per layer, for the layer's area and centroid
// Newton: residual below this fraction of the largest internal force is equilibrium (the
// forces are ~1e3 N; 1e-10 relative is far below anything measured)
constexpr double kNewtonTolerance = 1e-10;
constexpr int kNewtonIterations = 60;
// a residual stalled below this fraction of the force scale is rounding (stiff axial terms
// ~1e8 N/m on mm displacements and Newmark terms ~1e13 N/m on um increments)
constexpr double kRoundingFloor = 1e-8;
// a section keeping less than this fraction of its second moment carries about that fraction
// of the load: it counts as fractured (the run ends the bone's load-carrying there)
constexpr double kIntactStiffness = 0.01;

template <class T>
struct Layers {
  std::vector<T> y, area;  // centroid height and area of each layer
};

template <class T>
T Width(const BeamModel& b, const Parameters<T>& p, const T& y) {
  if (b.shape == SectionShape::kRectangle) return p[b.width];
  const T& a = p[b.depth];
  const T& w = p[b.width];
  const T& t = p[b.thickness];
  auto chord = [&](const T& semi_depth, const T& semi_width) {
    const T r = 1.0 - (y * y) / (semi_depth * semi_depth);
    return r > T(0.0) ? T(2.0 * semi_width * sqrt(r)) : T(0.0);
  };
  return chord(a, w) - chord(T(a - t), T(w - t));
}

template <class T>
Layers<T> MakeLayers(const BeamModel& b, const Parameters<T>& p) {
  const T half = b.shape == SectionShape::kRectangle ? T(0.5 * p[b.depth]) : p[b.depth];
  Layers<T> out;
  const T dy = 2.0 * half / static_cast<double>(b.layers);
  for (int i = 0; i < b.layers; ++i) {
    T area(0.0), moment(0.0);
    for (int s = 0; s < kSubSamples; ++s) {
      const T y = -half + dy * (i + (s + 0.5) / kSubSamples);
      const T da = Width(b, p, y) * dy / static_cast<double>(kSubSamples);
      area += da;
      moment += y * da;
    }
    out.area.push_back(area);
    out.y.push_back(area > T(0.0) ? T(moment / area) : T(0.0));
  }
  return out;
}

// history of one layer at one Gauss point
template <class T>
struct Fiber {
  T plastic = T(0.0);  // plastic strain
  T alpha = T(0.0);    // accumulated plastic strain (hardening)
  bool broken = false;
};

template <class T>
class BeamSolver {
 public:
  BeamSolver(const BeamModel& b, const Parameters<T>& p) : b_(b), p_(p), layers_(MakeLayers(b, p)) {
    impactor_ = b.impactor;
    n_ = 3 * (b.elements + 1) + (impactor_ ? 1 : 0);
    le_ = p[b.length] / static_cast<double>(b.elements);
    const size_t nf = static_cast<size_t>(b.elements * kGauss * b.layers);
    committed_.assign(nf, Fiber<T>{});
    trial_ = committed_;
    d_.assign(static_cast<size_t>(n_), T(0.0));
    v_ = a_ = f_ = d_;
    k_.assign(static_cast<size_t>(n_ * n_), T(0.0));
    fixed_.assign(static_cast<size_t>(n_), 0);
    for (const auto& s : b.supports) {
      if (s.fix_u) fixed_[static_cast<size_t>(3 * s.node)] = 1;
      if (s.fix_v) fixed_[static_cast<size_t>(3 * s.node + 1)] = 1;
      if (s.fix_theta) fixed_[static_cast<size_t>(3 * s.node + 2)] = 1;
    }
    load_dof_ = 3 * b.load_node + 1;
    if (!impactor_) fixed_[static_cast<size_t>(load_dof_)] = 1;
    // the impactor's dof (last) is ordered right after the load dof it couples to: the
    // stiffness stays banded
    const int beam_dofs = 3 * (b.elements + 1);
    for (int i = 0; i < beam_dofs; ++i) {
      if (!fixed_[static_cast<size_t>(i)]) free_.push_back(i);
      if (impactor_ && i == load_dof_) free_.push_back(n_ - 1);
    }
    A_.assign(free_.size() * free_.size(), T(0.0));
    r_.assign(free_.size(), T(0.0));
    // lumped mass: half an element's translational mass and rotary inertia at each node
    mass_.assign(static_cast<size_t>(n_), T(0.0));
    if (b.dynamic) {
      T area(0.0), inertia(0.0);
      for (size_t i = 0; i < layers_.area.size(); ++i) {
        area += layers_.area[i];
        inertia += layers_.area[i] * layers_.y[i] * layers_.y[i];
      }
      for (int e = 0; e < b.elements; ++e) {
        for (int node : {e, e + 1}) {
          mass_[static_cast<size_t>(3 * node)] += 0.5 * p[b.density] * area * le_;
          mass_[static_cast<size_t>(3 * node + 1)] += 0.5 * p[b.density] * area * le_;
          mass_[static_cast<size_t>(3 * node + 2)] += 0.5 * p[b.density] * inertia * le_;
        }
      }
    }
    if (impactor_) {
      const size_t w = static_cast<size_t>(n_ - 1);
      mass_[w] = p[b.impactor_mass];
      v_[w] = p[b.impactor_velocity];  // w grows downwards: towards the beam
    } else if (b.dynamic) {
      // the driven node moves at the rate from the first instant (the impactor's speed)
      v_[static_cast<size_t>(load_dof_)] = -p[b.rate];
    }
  }

  // equilibrium at load-node deflection `delta` after time step h (h = 0: quasi-static)
  bool Solve(const T& delta, double h);
  // one Newton solve from the state saved in d_old_, v_old_, a_old_
  bool SolveOnce(const T& delta, double h);
  void Commit() { committed_ = trial_; }  // same size: element-wise copy, no allocation
  T force() const {
    if (impactor_) return contact_force_;
    return -(f_[static_cast<size_t>(load_dof_)] +
             mass_[static_cast<size_t>(load_dof_)] * a_[static_cast<size_t>(load_dof_)]);
  }
  // deflection of the load node (downwards positive)
  T deflection() const { return -d_[static_cast<size_t>(load_dof_)]; }
  // sum of the supports' transverse reactions, same sign as force(): what load cells under
  // the supports measure (it lags the load point's force while the beam accelerates)
  T support_reaction() const {
    T sum(0.0);
    for (const auto& s : b_.supports) {
      if (s.fix_v) sum += f_[static_cast<size_t>(3 * s.node + 1)];
    }
    return sum;
  }
  T moment() const { return max_moment_; }
  T max_strain() const { return max_strain_; }
  // some section has lost its outer layers up to less than kIntactStiffness of its bending
  // stiffness: the bone is broken through (the layers at the neutral axis never reach the
  // failure strain in bending, so "every layer" would never happen)
  bool BrokenThrough(bool trial) const {
    const std::vector<Fiber<T>>& fibers = trial ? trial_ : committed_;
    double full = 0.0;
    for (int l = 0; l < b_.layers; ++l) {
      full += ToDouble(layers_.area[static_cast<size_t>(l)] * layers_.y[static_cast<size_t>(l)] *
                       layers_.y[static_cast<size_t>(l)]);
    }
    for (int eg = 0; eg < b_.elements * kGauss; ++eg) {
      double intact = 0.0;
      for (int l = 0; l < b_.layers; ++l) {
        if (fibers[static_cast<size_t>(eg * b_.layers + l)].broken) continue;
        intact += ToDouble(layers_.area[static_cast<size_t>(l)] *
                           layers_.y[static_cast<size_t>(l)] * layers_.y[static_cast<size_t>(l)]);
      }
      if (intact < kIntactStiffness * full) return true;
    }
    return false;
  }

  // internal forces and, with `tangent`, the stiffness; `elastic` uses E for every intact
  // layer (the initial-stiffness predictor and the fallback when the tangent is singular)
  void Assemble(bool tangent, bool elastic = false);
  bool Factor(std::vector<T>* A, std::vector<T>* r, size_t nf) const;

  const BeamModel& b_;
  const Parameters<T>& p_;
  Layers<T> layers_;
  int n_ = 0, load_dof_ = 0;
  T le_;
  std::vector<Fiber<T>> committed_, trial_;
  std::vector<T> d_, v_, a_, f_, k_, mass_;
  std::vector<char> fixed_;
  std::vector<int> free_;                         // unconstrained dofs, ascending
  std::vector<T> d_old_, v_old_, a_old_, A_, r_;  // per-solve scratch, sized once
  T max_moment_ = T(0.0), max_strain_ = T(0.0), contact_force_ = T(0.0);
  bool impactor_ = false;
  // the impactor contact's state during a Newton solve: free (by the gap), or held closed or
  // open when the free iteration cycles between the two
  enum class Lock { kFree, kClosed, kOpen } lock_ = Lock::kFree;
  T gap_ = T(0.0);
};

template <class T>
void BeamSolver<T>::Assemble(bool tangent, bool elastic) {
  for (auto& x : f_) x = T(0.0);
  if (tangent) {
    for (auto& x : k_) x = T(0.0);
  }
  max_moment_ = T(0.0);
  max_strain_ = T(0.0);
  const T& E = p_[b_.youngs_modulus];
  const T& sy = p_[b_.yield_stress];
  const T& H = p_[b_.hardening_modulus];
  const T& fail = p_[b_.failure_plastic_strain];
  const T L = le_;
  for (int e = 0; e < b_.elements; ++e) {
    const size_t o = static_cast<size_t>(3 * e);
    const T u1 = d_[o], v1 = d_[o + 1], t1 = d_[o + 2], u2 = d_[o + 3], v2 = d_[o + 4],
            t2 = d_[o + 5];
    T fe[6] = {T(0.0), T(0.0), T(0.0), T(0.0), T(0.0), T(0.0)};
    T ke[6][6];
    for (auto& row : ke) {
      for (auto& x : row) x = T(0.0);
    }
    for (int g = 0; g < kGauss; ++g) {
      const double xi = kGaussX[g];
      // B: axial (u1, u2) and curvature (v1, t1, v2, t2) of the Hermite cubic
      const T bu[2] = {T(-1.0 / L), T(1.0 / L)};
      const T bk[4] = {T((-6.0 + 12.0 * xi) / (L * L)),
                       T((-4.0 + 6.0 * xi) / L),
                       T((6.0 - 12.0 * xi) / (L * L)),
                       T((-2.0 + 6.0 * xi) / L)};
      const T eps0 = bu[0] * u1 + bu[1] * u2;
      const T kappa = bk[0] * v1 + bk[1] * t1 + bk[2] * v2 + bk[3] * t2;
      T N(0.0), M(0.0), D00(0.0), D01(0.0), D11(0.0);
      for (int l = 0; l < b_.layers; ++l) {
        const size_t fi = static_cast<size_t>((e * kGauss + g) * b_.layers + l);
        const Fiber<T>& c = committed_[fi];
        Fiber<T>& f = trial_[fi];
        f = c;
        const T& y = layers_.y[static_cast<size_t>(l)];
        const T& A = layers_.area[static_cast<size_t>(l)];
        const T eps = eps0 - y * kappa;
        const T abs_eps = eps < T(0.0) ? T(-eps) : eps;
        if (abs_eps > max_strain_) max_strain_ = abs_eps;
        T sigma(0.0), et(0.0);
        if (!f.broken) {
          // return mapping, linear isotropic hardening
          const T trial = E * (eps - c.plastic);
          const T mag = trial < T(0.0) ? T(-trial) : trial;
          const T over = mag - (sy + H * c.alpha);
          if (over > T(0.0)) {
            const T dg = over / (E + H);
            const double sign = ToDouble(trial) < 0 ? -1.0 : 1.0;
            f.plastic = c.plastic + sign * dg;
            f.alpha = c.alpha + dg;
            sigma = trial - sign * E * dg;
            et = E * H / (E + H);
            if (f.alpha > fail) {
              f.broken = true;  // takes effect in this and later iterations
              sigma = T(0.0);
              et = T(0.0);
            }
          } else {
            sigma = trial;
            et = E;
          }
        }
        if (elastic && !f.broken) et = E;
        N += sigma * A;
        M -= sigma * y * A;
        D00 += et * A;
        D01 -= et * y * A;
        D11 += et * y * y * A;
      }
      const T w = kGaussW[g] * L;
      // f = integral of B^T [N; M]
      const int iu[2] = {0, 3};
      const int ik[4] = {1, 2, 4, 5};
      for (int a = 0; a < 2; ++a) fe[iu[a]] += w * bu[a] * N;
      for (int a = 0; a < 4; ++a) fe[ik[a]] += w * bk[a] * M;
      if (tangent) {
        for (int a = 0; a < 2; ++a) {
          for (int c = 0; c < 2; ++c) ke[iu[a]][iu[c]] += w * bu[a] * D00 * bu[c];
          for (int c = 0; c < 4; ++c) {
            ke[iu[a]][ik[c]] += w * bu[a] * D01 * bk[c];
            ke[ik[c]][iu[a]] += w * bk[c] * D01 * bu[a];
          }
        }
        for (int a = 0; a < 4; ++a) {
          for (int c = 0; c < 4; ++c) ke[ik[a]][ik[c]] += w * bk[a] * D11 * bk[c];
        }
      }
    }
    // the element's nodal moments are its end section moments (no load between nodes)
    for (const int a : {2, 5}) {
      const T m = fe[a] < T(0.0) ? T(-fe[a]) : fe[a];
      if (m > max_moment_) max_moment_ = m;
    }
    for (int a = 0; a < 6; ++a) {
      f_[o + static_cast<size_t>(a)] += fe[a];
      if (!tangent) continue;
      for (int c = 0; c < 6; ++c)
        k_[(o + static_cast<size_t>(a)) * static_cast<size_t>(n_) + o + static_cast<size_t>(c)] +=
            ke[a][c];
    }
  }
  if (impactor_) {
    // compression-only contact between the impactor (w, down) and the load node (v, up)
    const size_t w = static_cast<size_t>(n_ - 1), v = static_cast<size_t>(load_dof_);
    const size_t n = static_cast<size_t>(n_);
    const T& kc = p_[b_.contact_stiffness];
    const T gap = d_[w] + d_[v];  // penetration
    gap_ = gap;
    const bool closed = lock_ == Lock::kFree ? gap > T(0.0) : lock_ == Lock::kClosed;
    contact_force_ = closed ? T(kc * gap) : T(0.0);
    f_[w] += contact_force_;
    f_[v] += contact_force_;
    if (tangent && closed) {
      k_[w * n + w] += kc;
      k_[w * n + v] += kc;
      k_[v * n + w] += kc;
      k_[v * n + v] += kc;
    }
  }
}

// Solves A x = r in place (r becomes x) for the symmetric banded A (half bandwidth kBand: dofs
// of neighbouring nodes) by LDL^T without pivoting; false if a pivot vanishes relative to the
// largest diagonal entry (a plastic mechanism, or an unsupported beam).
constexpr size_t kBand = 7;  // 6, plus one for an impactor dof between two nodes' dofs
template <class T>
bool BeamSolver<T>::Factor(std::vector<T>* Ap, std::vector<T>* rp, size_t nf) const {
  std::vector<T>& A = *Ap;
  std::vector<T>& r = *rp;
  double largest = 0.0;
  for (size_t i = 0; i < nf; ++i) largest = std::max(largest, std::abs(ToDouble(A[i * nf + i])));
  for (size_t c = 0; c < nf; ++c) {
    const T pivot = A[c * nf + c];
    if (!(ToDouble(pivot) > 1e-13 * largest)) return false;
    const size_t end = std::min(nf, c + kBand + 1);
    for (size_t a = c + 1; a < end; ++a) {
      const T m = A[a * nf + c] / pivot;
      if (m == T(0.0)) continue;
      for (size_t k = c + 1; k < end; ++k) A[a * nf + k] -= m * A[c * nf + k];
      r[a] -= m * r[c];
    }
  }
  for (size_t c = nf; c-- > 0;) {
    T s = r[c];
    const size_t end = std::min(nf, c + kBand + 1);
    for (size_t k = c + 1; k < end; ++k) s -= A[c * nf + k] * r[k];
    r[c] = s / A[c * nf + c];
  }
  return true;
}

template <class T>
bool BeamSolver<T>::Solve(const T& delta, double h) {
  d_old_ = d_, v_old_ = v_, a_old_ = a_;  // same sizes: no allocation
  lock_ = Lock::kFree;
  if (SolveOnce(delta, h)) return true;
  if (!impactor_) return false;
  // the contact chatters between closed and open: solve with it held closed, then open, and
  // keep the consistent solution (closed needs a penetration, open a gap)
  for (const Lock lock : {Lock::kClosed, Lock::kOpen}) {
    d_ = d_old_, v_ = v_old_, a_ = a_old_;
    lock_ = lock;
    const bool ok = SolveOnce(delta, h);
    const bool consistent = lock == Lock::kClosed ? !(gap_ < T(0.0)) : !(gap_ > T(0.0));
    lock_ = Lock::kFree;
    if (ok && consistent) return true;
  }
  return false;
}

template <class T>
bool BeamSolver<T>::SolveOnce(const T& delta, double h) {
  const size_t n = static_cast<size_t>(n_);
  const std::vector<T>& d_old = d_old_;
  const std::vector<T>& v_old = v_old_;
  const std::vector<T>& a_old = a_old_;
  if (!impactor_) d_[static_cast<size_t>(load_dof_)] = -delta;
  auto update_kinematics = [&] {
    if (h <= 0) return;
    for (size_t i = 0; i < n; ++i) {
      a_[i] = (4.0 / (h * h)) * (d_[i] - d_old[i]) - (4.0 / h) * v_old[i] - a_old[i];
      v_[i] = v_old[i] + 0.5 * h * (a_old[i] + a_[i]);
    }
    // the driven node's motion is prescribed, not integrated: a constant-rate ramp has the rate
    // as its velocity and no acceleration. Newmark's update would invent an undamped
    // alternating acceleration there (from any velocity mismatch) that the reported force
    // (internal force + m a) would carry.
    if (!impactor_) {
      const size_t ld = static_cast<size_t>(load_dof_);
      v_[ld] = v_old[ld];
      a_[ld] = T(0.0);
    }
  };
  const std::vector<int>& free = free_;
  const size_t nf = free.size();
  std::vector<T>& A = A_;
  std::vector<T>& r = r_;
  // predictor: the prescribed increment through the tangent at the last equilibrium
  // (imposing it alone would bend the loaded elements' layers far into the plastic range)
  {
    const size_t ld = static_cast<size_t>(load_dof_);
    const T increment = impactor_ ? T(0.0) : T(-delta - d_old[ld]);
    d_[ld] = d_old[ld];
    for (int attempt = 0; attempt < 2; ++attempt) {
      update_kinematics();
      Assemble(true, attempt == 1);
      for (size_t a = 0; a < nf; ++a) {
        const size_t i = static_cast<size_t>(free[a]);
        r[a] = -(f_[i] + mass_[i] * a_[i]) - k_[i * n + ld] * increment;
        for (size_t c = 0; c < nf; ++c) A[a * nf + c] = k_[i * n + static_cast<size_t>(free[c])];
        if (h > 0) A[a * nf + a] += (4.0 / (h * h)) * mass_[i];
      }
      if (Factor(&A, &r, nf)) break;
      if (attempt == 1) return false;
    }
    for (size_t a = 0; a < nf; ++a) d_[static_cast<size_t>(free[a])] += r[a];
    if (!impactor_) d_[ld] = -delta;
  }
  bool converged = false;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < kNewtonIterations; ++it) {
    // consistent tangent; the elastic one where the tangent is singular (a plastic mechanism)
    for (int attempt = 0; attempt < 2; ++attempt) {
      const bool elastic = attempt == 1;
      update_kinematics();
      Assemble(true, elastic);
      double rnorm = 0.0, scale = 1.0;
      for (size_t a = 0; a < nf; ++a) {
        const size_t i = static_cast<size_t>(free[a]);
        r[a] = -(f_[i] + mass_[i] * a_[i]);
        rnorm = std::max(rnorm, std::abs(ToDouble(r[a])));
      }
      // forces and the Newmark inertia terms set the scale: M a is a difference of terms
      // ~ 4 M (d - d_old) / h^2 that are far larger than the net force in an impact step
      for (size_t i = 0; i < n; ++i) {
        const double newmark =
            h > 0 ? 4.0 / (h * h) * std::abs(ToDouble(mass_[i] * (d_[i] - d_old[i]))) : 0.0;
        scale = std::max({scale, std::abs(ToDouble(f_[i])), newmark});
      }
      // one more iteration after the values converge carries the derivatives along
      if (converged) break;
      // converged: below the tolerance, or stalled at rounding level (Newton converges
      // quadratically; a residual that stops falling below kRoundingFloor is rounding)
      if (rnorm <= kNewtonTolerance * scale ||
          (rnorm <= kRoundingFloor * scale && rnorm >= 0.5 * previous)) {
        converged = true;
      }
      previous = rnorm;
      for (size_t a = 0; a < nf; ++a) {
        const size_t i = static_cast<size_t>(free[a]);
        for (size_t c = 0; c < nf; ++c) A[a * nf + c] = k_[i * n + static_cast<size_t>(free[c])];
        if (h > 0) A[a * nf + a] += (4.0 / (h * h)) * mass_[i];
      }
      if (Factor(&A, &r, nf)) break;
      if (attempt == 1) return false;
    }
    if (converged) break;
    for (size_t a = 0; a < nf; ++a) d_[static_cast<size_t>(free[a])] += r[a];
  }
  if (!converged) return false;
  update_kinematics();
  return true;
}

}  // namespace

template <class T>
void CalcSectionProperties(
    const BeamModel& beam, const Parameters<T>& p, T* area, T* inertia, T* plastic_modulus) {
  const Layers<T> layers = MakeLayers(beam, p);
  *area = *inertia = *plastic_modulus = T(0.0);
  for (size_t i = 0; i < layers.area.size(); ++i) {
    *area += layers.area[i];
    // a layer's own second moment (dy^2 / 12 per unit width) is left out: the layered section's
    // bending stiffness is what the solver uses
    *inertia += layers.area[i] * layers.y[i] * layers.y[i];
    *plastic_modulus += layers.area[i] * (layers.y[i] < T(0.0) ? T(-layers.y[i]) : layers.y[i]);
  }
}

template <class T>
SimulationStatus SimulateBeam(const BeamModel& beam,
                              const Parameters<T>& p,
                              const SimulateOptions& o,
                              Trace<T>* trace) {
  *trace = Trace<T>{};
  const int force = trace->AddChannel("force", Dimension::Force());
  const int deflection = trace->AddChannel("deflection", Dimension::Length());
  const int moment = trace->AddChannel("moment", Dimension::Moment());
  const int strain = trace->AddChannel("max_strain", Dimension::None());
  const int fractured = trace->AddChannel("fractured", Dimension::None());
  const int reaction = trace->AddChannel("support_reaction", Dimension::Force());
  const long per_sample = std::lround(o.output_interval / o.step);
  if (per_sample < 1 || std::abs(per_sample * o.step - o.output_interval) > 1e-6 * o.step) {
    return SimulationStatus::Failed(
        0,
        "integrator",
        fmt::format(
            "step {} s does not divide the output interval {} s", o.step, o.output_interval));
  }
  BeamSolver<T> solver(beam, p);
  const long samples = std::lround(o.duration / o.output_interval);
  bool broken = false;  // broken through: no load is carried after
  auto record = [&](double t) {
    trace->time.push_back(t);
    trace->channels[static_cast<size_t>(force)].value.push_back(broken ? T(0.0) : solver.force());
    trace->channels[static_cast<size_t>(deflection)].value.push_back(
        beam.impactor ? solver.deflection() : T(p[beam.rate] * t));
    trace->channels[static_cast<size_t>(moment)].value.push_back(broken ? T(0.0) : solver.moment());
    trace->channels[static_cast<size_t>(strain)].value.push_back(solver.max_strain());
    trace->channels[static_cast<size_t>(fractured)].value.push_back(T(broken ? 1.0 : 0.0));
    trace->channels[static_cast<size_t>(reaction)].value.push_back(
        broken ? T(0.0) : solver.support_reaction());
  };
  record(0.0);
  for (long k = 1; k <= samples; ++k) {
    for (long j = 0; j < per_sample && !broken; ++j) {
      const double t = static_cast<double>((k - 1) * per_sample + j + 1) * o.step;
      const T delta = beam.impactor ? T(0.0) : T(p[beam.rate] * t);
      if (!solver.Solve(delta, beam.dynamic ? o.step : 0.0)) {
        // a section that lost every layer leaves a mechanism: the bone is broken through
        if (solver.BrokenThrough(false) || solver.BrokenThrough(true)) {
          broken = true;
          break;
        }
        return SimulationStatus::Failed(t, "beam", "Newton iteration did not converge");
      }
      solver.Commit();
      if (solver.BrokenThrough(false)) broken = true;
      if (!IsFiniteScalar(solver.force()))
        return SimulationStatus::Failed(t, "beam", "force is not finite");
    }
    record(static_cast<double>(k) * o.output_interval);
  }
  return SimulationStatus::Success();
}

template SimulationStatus SimulateBeam<double>(const BeamModel&,
                                               const Parameters<double>&,
                                               const SimulateOptions&,
                                               Trace<double>*);
template SimulationStatus SimulateBeam<Jet>(const BeamModel&,
                                            const Parameters<Jet>&,
                                            const SimulateOptions&,
                                            Trace<Jet>*);
template void CalcSectionProperties<double>(
    const BeamModel&, const Parameters<double>&, double*, double*, double*);
template void CalcSectionProperties<Jet>(
    const BeamModel&, const Parameters<Jet>&, Jet*, Jet*, Jet*);

}  // namespace biofid::solver
