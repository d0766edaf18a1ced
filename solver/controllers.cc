// Active controllers: the MADYMO active human model's control loop (literature 002, Fig. 2).
//
//   sensor, target -> error -> reaction time (new-event detection) -> PID -> neural delay
//   (first-order lag, 002 Eq. 1) -> + initial output from settling -> joint torque, or muscle
//   excitation (positive output to one group, negative to the other, co-contraction to both)
//
// New events (002): "a new event is defined as any external load causing a control error that
// is larger than the maximum error occurred in the simulation up to the current time step. If
// the error remains below the maximum, the signal is transferred directly, but if the error is
// above the maximum, it is limited to the maximum during the reaction time before it increases
// further." Here the limit at time t is the largest |error| seen up to t - reaction_time (or
// the initial_error parameter, if larger); the memory holds that running maximum sampled every
// reaction_time / 256 (the limit lags by at most that much).
//
// The reaction time enters through a comparison of times: its derivative is not carried.
#include <cmath>

#include "solver/controllers.h"
#include "solver/dynamics_internal.h"
#include "solver/input_tables.h"
#include "solver/scalar_math.h"
#include "solver/table.h"

namespace biofid::solver {
namespace {

constexpr int kSamplesPerReactionTime = 256;

// Latest sample at or before `time`; -1 if none.
template <class T>
int LatestAtOrBefore(const ControllerMemory<T>& mem, double time) {
  const int cap = static_cast<int>(mem.time.size());
  int lo = 0, hi = mem.count - 1, found = -1;
  while (lo <= hi) {
    const int mid = (lo + hi) / 2;
    const int phys = ((mem.head - mem.count + mid) % cap + cap) % cap;
    if (mem.time[static_cast<size_t>(phys)] <= time) {
      found = phys;
      lo = mid + 1;
    } else {
      hi = mid - 1;
    }
  }
  return found;
}

}  // namespace

template <class T>
void UpdateControllerMemory(
    const Model& model, const Parameters<T>& p, double t, const Workspace<T>& ws, State<T>* state) {
  for (size_t i = 0; i < model.controllers.size(); ++i) {
    ControllerMemory<T>& mem = state->memory[i];
    const T e = ws.controller_error[i];
    const T magnitude = e < T(0.0) ? T(-e) : e;
    if (magnitude > mem.running_max) mem.running_max = magnitude;
    const double interval =
        ToDouble(p[model.controllers[i].reaction_time]) / kSamplesPerReactionTime;
    if (t - mem.last_push < interval) continue;
    const size_t cap = mem.time.size();
    mem.time[static_cast<size_t>(mem.head)] = t;
    mem.max[static_cast<size_t>(mem.head)] = mem.running_max;
    mem.head = static_cast<int>((static_cast<size_t>(mem.head) + 1) % cap);
    if (mem.count < static_cast<int>(cap)) ++mem.count;
    mem.last_push = t;
  }
}

namespace internal {

template <class T>
void CalcControllers(const Model& m,
                     const P<T>& p,
                     const State<T>& s,
                     double t,
                     const T* x,
                     T* xdot,
                     Workspace<T>* ws) {
  for (auto& e : ws->excitation) e = T(0.0);
  for (size_t i = 0; i < m.controllers.size(); ++i) {
    const Controller& c = m.controllers[i];
    T sensor, sensor_rate;
    if (c.sensor == SensorKind::kJointAngle) {
      sensor = ws->q[static_cast<size_t>(c.sensor_dof)];
      sensor_rate = ws->u[static_cast<size_t>(c.sensor_dof)];
    } else {
      sensor = ws->th[static_cast<size_t>(c.sensor_body)];
      sensor_rate = ws->w[static_cast<size_t>(c.sensor_body)];
    }
    T target(0.0), target_rate(0.0);
    if (!c.target_table.empty() || c.target_table.input >= 0) {
      target = EvalHistory(c.target_table, p, *ws, t);
      target_rate = SlopeOfHistory(c.target_table, p, *ws, t);
    } else {
      target = p[c.target];
    }
    const T error = target - sensor;
    ws->controller_error[i] = error;
    T held = error, held_rate = target_rate - sensor_rate;
    const double reaction = ToDouble(p[c.reaction_time]);
    if (reaction > 0.0) {
      T limit = p[c.initial_error];
      const ControllerMemory<T>& mem = s.memory[i];
      const int k = LatestAtOrBefore(mem, t - reaction);
      if (k >= 0 && mem.max[static_cast<size_t>(k)] > limit)
        limit = mem.max[static_cast<size_t>(k)];
      // at the limit itself the error is held too (with limit 0 before the first reaction
      // time, every error is new: the held value and its derivative are the limit's)
      if (!(error < limit)) {
        held = limit;
        held_rate = T(0.0);
      } else if (!(error > -limit)) {
        held = -limit;
        held_rate = T(0.0);
      }
    }
    const size_t is = static_cast<size_t>(c.integral_state), ls = static_cast<size_t>(c.lag_state);
    xdot[is] = held;
    const T command = p[c.enabled] * (p[c.kp] * held + p[c.ki] * x[is] + p[c.kd] * held_rate);
    xdot[ls] = (command - x[ls]) / p[c.neural_delay];
    const T out = x[ls] + s.controller_offset[i];
    ws->controller_output[i] = out;
    if (c.recruit == RecruitKind::kJointTorque) {
      const size_t k = static_cast<size_t>(c.torque_dof);
      ws->force[k] += out;
      ws->power_nc += out * ws->u[k];
    } else {
      // co-contraction is active behaviour too: the switch turns it off (a PMHS has none)
      const T co = p[c.enabled] * p[c.cocontraction];
      for (const int mu : c.positive_muscles)
        ws->excitation[static_cast<size_t>(mu)] += co + PositivePart(out);
      for (const int mu : c.negative_muscles)
        ws->excitation[static_cast<size_t>(mu)] += co + PositivePart(T(-out));
    }
  }
}

}  // namespace internal

#define BIOFID_INSTANTIATE(T)                                                      \
  template void UpdateControllerMemory<T>(                                         \
      const Model&, const Parameters<T>&, double, const Workspace<T>&, State<T>*); \
  template void internal::CalcControllers<T>(                                      \
      const Model&, const internal::P<T>&, const State<T>&, double, const T*, T*, Workspace<T>*);
BIOFID_INSTANTIATE_ON_SCALARS(BIOFID_INSTANTIATE)
#undef BIOFID_INSTANTIATE

}  // namespace biofid::solver
