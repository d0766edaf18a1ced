// t1_motion: the head and neck driven by a measured T1 motion, as the NBDL volunteer sleds are
// analysed (Ewing & Thomas 1972; literature 002 Table 2 test 3; Thunnissen et al. 1995), on the
// head_neck part (solver/models/am50/head_neck.yaml).
//
// The part's T1 rides on a frame that the run's input `sled_pulse` accelerates along x, with
// prescribed translations t1_x, t1_z in that frame and a prescribed rotation. The test gives
//   x_acceleration  T1's x acceleration in space: the frame's (T1 keeps x = 0 in it);
//   z_displacement  T1's vertical displacement relative to the sled (the frame moves along x
//                   only, so this is T1's z in the frame);
//   rotation        T1's rotation;
//   x_displacement  optional: T1's x displacement relative to the sled. With it, the x
//                   displacements the experiment outputs (head_cg_x, t1_x) are in the sled's
//                   frame: the part's (relative to T1's x) plus this history. Without it they are
//                   relative to T1's x motion.
// all in the test's `axes` (sled_common.h): the NBDL data count z up and rotations flexion
// positive, so their rotation enters negated and the head's rotation comes out flexion positive.
//
//   setup:
//     t1_motion:
//       x_acceleration: {file: corridors/data/.../T1_XAccel.csv, curve: pointwise_mean}
//       x_displacement: {file: corridors/data/.../T1_XDisp.csv, curve: pointwise_mean}
//       z_displacement: {file: corridors/data/.../T1_ZDisp.csv, curve: pointwise_mean}
//       rotation: {file: corridors/data/.../T1_YrotDisp.csv, curve: pointwise_mean}
//       axes: {z: up, rotation: flexion}
//       duration: 300 ms
//       description: 15 g frontal deceleration, upright seat, restrained torso (NBDL)
//
// Channels: the part's outputs (with the axes applied) and `head_acceleration` (resultant).
// The part declares no setup/* parameter; state/active comes from the test's model.state.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/field.h"
#include "core/units.h"
#include "validation/experiments/experiment.h"
#include "validation/experiments/sled_common.h"
#include "validation/experiments/time_history.h"

namespace biofid::validation {

struct T1MotionSetup {
  TimeHistorySpec x_acceleration;
  std::optional<TimeHistorySpec> x_displacement;
  TimeHistorySpec z_displacement;
  TimeHistorySpec rotation;
  AxesSpec axes;
  double duration = 0;  // s
  std::string description;
  template <class A>
  void Serialize(A* a) {
    a->Visit("x_acceleration",
             &x_acceleration,
             {.doc = "T1 x acceleration in space (the frame T1 rides on)"});
    a->Visit("x_displacement",
             &x_displacement,
             {.doc = "T1 x displacement relative to the sled: x outputs in the sled frame"});
    a->Visit("z_displacement",
             &z_displacement,
             {.doc = "T1 vertical displacement relative to the sled"});
    a->Visit("rotation", &rotation, {.doc = "T1 rotation in the sagittal plane"});
    a->Visit("axes", &axes, {.doc = "the data's axis convention", .optional = true});
    a->Visit(
        "duration", &duration, {.doc = "simulated time", .unit = Dimension::Time(), .gt = 0.0});
    a->Visit("description", &description, {.doc = "the test in words", .non_empty = true});
  }
  std::string Describe() const;
};

std::unique_ptr<Experiment> MakeT1Motion(const T1MotionSetup& setup,
                                         const ExperimentContext& context,
                                         Diagnostics* diag);

}  // namespace biofid::validation
