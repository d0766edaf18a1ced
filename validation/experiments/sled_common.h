// What the whole-body sled setups (t1_motion, frontal_sled, lateral_sled) share: the subjects'
// state on the part's controllers, the test's axis convention, and the channels they derive from
// the part's outputs.
//
// State (literature 002): a PMHS test runs the passive model (state/active = 0: controllers and
// co-contraction off, no settling phase), a volunteer test the active one (state/active = 1,
// with the part's gravity-only settling phase for the controllers' initial outputs).
//
// Axes: the parts output the sagittal plane with z up and rotations counter-clockwise seen from
// the left (x forward): extension positive. Published data use other conventions, undocumented
// at times (the NBDL volunteers: z up, flexion positive; Shaw 2009 as SAE J211: z down), so a
// test says which its data use and the experiment turns the part's vertical outputs (point y,
// its velocity and acceleration) and its rotations (body angle, angular velocity and
// acceleration) to them:
//
//   axes: {z: down}              # SAE J211 (x forward, z down)
//   axes: {rotation: flexion}    # flexion positive (NBDL head and T1 rotation)
//
// Derived channels: the resultant in-plane head acceleration `head_acceleration` (for HIC) when
// the part outputs head_cg_ax and head_cg_az.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/field.h"
#include "solver/model.h"
#include "solver/simulate_options.h"
#include "solver/trace.h"
#include "validation/experiments/experiment.h"
#include "validation/experiments/part_model.h"

namespace biofid::validation {

struct AxesSpec {
  std::string z = "up";
  std::string rotation = "extension";
  template <class A>
  void Serialize(A* a) {
    a->Visit("z",
             &z,
             {.doc = "direction of positive z in the test's data (default up; SAE J211: down)",
              .optional = true,
              .one_of = {"up", "down"}});
    a->Visit("rotation",
             &rotation,
             {.doc = "the sagittal rotation the data count positive (default extension)",
              .optional = true,
              .one_of = {"extension", "flexion"}});
  }
  std::string Describe() const;  // e.g. "z down, extension positive"
};

// Sets state/active from the context's state and, for the passive model, drops the settling
// phase. False with a diagnostic at `key` when the part has no state/active parameter.
bool ApplyState(const ExperimentContext& context,
                const std::string& key,
                PartModel* part,
                solver::SimulateOptions* options,
                Diagnostics* diag);

// Indices of the part's outputs whose sign the axes turn.
std::vector<int> FlippedOutputs(const solver::Model& model, const AxesSpec& axes);

// The channels an experiment derives (names, dimensions) for these part outputs.
std::vector<OutputChannel> DerivedChannels(const std::vector<OutputChannel>& outputs);

// Turns the signs of `flipped` and appends the derived channels, in DerivedChannels' order.
template <class T>
void FinishSledTrace(const std::vector<int>& flipped, solver::Trace<T>* trace);

extern template void FinishSledTrace(const std::vector<int>&, solver::Trace<double>*);
extern template void FinishSledTrace(const std::vector<int>&, solver::Trace<solver::Jet>*);

}  // namespace biofid::validation
