// lateral_sled: the seated whole body struck on the near side by a rigid segmented wall moving
// at the test's speed (Miller et al. 2013, 3 and 8 m/s), on the occupant_lateral part
// (solver/models/am50/occupant_lateral.yaml: load plates at the thorax, the offset abdomen, the
// pelvis and the mid-thigh). The run starts when the first plate touches the subject, as
// Miller's time zero (the wall's contact).
//
//   setup:
//     lateral_sled: {wall_speed: 3 m/s, duration: 100 ms,
//                    description: "rigid padded segmented wall, abdomen plate offset"}
//
// The part declares setup/wall_speed; state/active comes from the test's model.state (PMHS:
// passive). Channels: the part's outputs (plate forces, wall force, deflections, lateral
// accelerations).
#pragma once

#include <memory>
#include <string>

#include "core/field.h"
#include "core/units.h"
#include "validation/experiments/experiment.h"

namespace biofid::validation {

struct LateralSledSetup {
  double wall_speed = 0;  // m/s
  double duration = 0;    // s
  std::string description;
  template <class A>
  void Serialize(A* a) {
    a->Visit("wall_speed",
             &wall_speed,
             {.doc = "speed of the wall at contact", .unit = Dimension::Velocity(), .gt = 0.0});
    a->Visit("duration",
             &duration,
             {.doc = "simulated time from first contact", .unit = Dimension::Time(), .gt = 0.0});
    a->Visit("description", &description, {.doc = "the test in words", .non_empty = true});
  }
  std::string Describe() const;
};

std::unique_ptr<Experiment> MakeLateralSled(const LateralSledSetup& setup,
                                            const ExperimentContext& context,
                                            Diagnostics* diag);

}  // namespace biofid::validation
