// PartExperiment: the double and Jet overloads of Experiment::Simulate for a setup kind run on a
// body-model part (part_model.h), written once for any scalar by the kind as
// `template <class T> SimulationStatus Run(const Parameters<T>&, Trace<T>*) const`.
// SimulatedPart is the kind that needs nothing after the simulation.
//
// Include only in the setup kinds' .cc files: it pulls in the Jet overloads.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "solver/model_inputs.h"
#include "solver/scalar.h"
#include "solver/scalar_math.h"  // ceres/jet.h: the Jet overloads are defined here
#include "solver/simulate.h"
#include "validation/experiments/experiment.h"
#include "validation/experiments/part_model.h"

namespace biofid::validation {

template <class Derived>
class PartExperiment : public Experiment {
 public:
  PartExperiment(std::unique_ptr<PartModel> part, solver::SimulateOptions options)
      : part_(std::move(part)), options_(options) {}
  std::vector<OutputChannel> channels() const override { return part_->Outputs(); }
  std::vector<std::string> prescribed_channels() const override { return prescribed_; }
  // The outputs the setup drives (see Experiment::prescribed_channels).
  void Prescribe(std::vector<std::string> channels) { prescribed_ = std::move(channels); }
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
  // the same with the test's time histories for the model's inputs
  template <class T>
  solver::SimulationStatus SimulatePart(const solver::Parameters<T>& body,
                                        const solver::InputValues& inputs,
                                        solver::Trace<T>* trace) const {
    return solver::Simulate(part_->model(), part_->Values(body), inputs, options_, trace);
  }

  std::unique_ptr<PartModel> part_;
  solver::SimulateOptions options_;
  std::vector<std::string> prescribed_;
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
