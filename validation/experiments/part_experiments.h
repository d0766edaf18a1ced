// The experiments that run a catalog setup on a multibody or beam part of the body model
// (validation/experiments/part_model.h). One file per setup kind:
//
//   hub_impact           on a lumped multibody part (Viano 1989)     hub_impact_part.cc
//   table_top            on a table-top thorax part (Kent 2004)                    table_top.cc
//   three_point_bending  on a beam part (Yamada 1970, Ivarsson 2009)               bending.cc
//   four_point_bending   on a symmetric half-beam part (Harden 2021)               bending.cc
//   knee_impact          on the knee part (Kajzer 1997/1999)                       knee_impact.cc
//   indentation          on the biceps part (Iwamoto 2009)                         indentation.cc
//
// Each returns null with diagnostics (test file and setup key) when the part cannot run the
// setup. All simulate through solver::Simulate<T> for double and Jet alike.
#pragma once

#include <memory>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "solver/body_model.h"
#include "solver/scalar.h"
#include "solver/scalar_math.h"  // ceres/jet.h: the Jet overloads are defined here
#include "solver/simulate.h"
#include "validation/experiments/experiment.h"
#include "validation/experiments/part_model.h"
#include "validation/loader/test_case.h"

namespace biofid::validation {

std::unique_ptr<Experiment> MakeHubImpactOnPart(const TestCase& test,
                                                const solver::BodyModel& body,
                                                Diagnostics* diag);
std::unique_ptr<Experiment> MakeTableTop(const TestCase& test,
                                         const solver::BodyModel& body,
                                         Diagnostics* diag);
std::unique_ptr<Experiment> MakeBending(const TestCase& test,
                                        const solver::BodyModel& body,
                                        Diagnostics* diag);
std::unique_ptr<Experiment> MakeKneeImpact(const TestCase& test,
                                           const solver::BodyModel& body,
                                           Diagnostics* diag);
std::unique_ptr<Experiment> MakeIndentation(const TestCase& test,
                                            const solver::BodyModel& body,
                                            Diagnostics* diag);

// The double and Jet overloads of Experiment::Simulate for an implementation that defines
// `template <class T> SimulationStatus Run(const Parameters<T>&, Trace<T>*) const`.
template <class Derived>
class PartExperiment : public Experiment {
 public:
  PartExperiment(std::unique_ptr<PartModel> part, solver::SimulateOptions options)
      : part_(std::move(part)), options_(options) {}
  std::vector<OutputChannel> channels() const override { return part_->Outputs(); }
  solver::SimulationStatus Simulate(const solver::Parameters<double>& p,
                                    solver::Trace<double>* trace) const override {
    return static_cast<const Derived*>(this)->Run(p, trace);
  }
  solver::SimulationStatus Simulate(const solver::Parameters<solver::Jet>& p,
                                    solver::Trace<solver::Jet>* trace) const override {
    return static_cast<const Derived*>(this)->Run(p, trace);
  }
  const PartModel& part() const { return *part_; }
  const solver::SimulateOptions& options() const { return options_; }

 protected:
  // the model with the body model's values and the setup, simulated with the options
  template <class T>
  solver::SimulationStatus SimulatePart(const solver::Parameters<T>& body,
                                        solver::Trace<T>* trace) const {
    return solver::Simulate(part_->model(), part_->Values(body), options_, trace);
  }

  std::unique_ptr<PartModel> part_;
  solver::SimulateOptions options_;
};

// A setup that needs nothing after the simulation: the part's outputs are the test's channels.
class SimulatedPart final : public PartExperiment<SimulatedPart> {
 public:
  using PartExperiment::PartExperiment;
  template <class T>
  solver::SimulationStatus Run(const solver::Parameters<T>& p, solver::Trace<T>* trace) const {
    return SimulatePart(p, trace);
  }
};

}  // namespace biofid::validation
