#include "validation/experiments/t1_motion.h"

#include <algorithm>

#include "validation/experiments/part_experiment.h"

namespace biofid::validation {
namespace {

class T1Motion final : public PartExperiment<T1Motion> {
 public:
  T1Motion(std::unique_ptr<PartModel> part,
           solver::SimulateOptions options,
           solver::InputValues inputs,
           std::optional<SampledHistory> x_displacement,
           std::vector<int> flipped)
      : PartExperiment(std::move(part), options),
        inputs_(std::move(inputs)),
        x_displacement_(std::move(x_displacement)),
        flipped_(std::move(flipped)) {}

  std::vector<OutputChannel> channels() const override {
    std::vector<OutputChannel> out = part_->Outputs();
    for (auto& c : DerivedChannels(out)) out.push_back(std::move(c));
    return out;
  }

  template <class T>
  solver::SimulationStatus Run(const solver::Parameters<T>& p, solver::Trace<T>* trace) const {
    const solver::SimulationStatus s = SimulatePart(p, inputs_, trace);
    if (!s.ok) return s;
    if (x_displacement_) {
      // from T1's frame to the sled's: add T1's measured x displacement relative to the sled
      for (const char* name : {"head_cg_x", "t1_x"}) {
        const int c = trace->Find(name);
        if (c < 0) continue;
        auto& v = trace->channels[static_cast<size_t>(c)].value;
        for (size_t k = 0; k < v.size(); ++k) v[k] += T(x_displacement_->At(trace->time[k]));
      }
    }
    FinishSledTrace(flipped_, trace);
    return s;
  }

 private:
  solver::InputValues inputs_;
  std::optional<SampledHistory> x_displacement_;
  std::vector<int> flipped_;
};

bool HasInput(const solver::Model& m, const std::string& name) {
  return std::any_of(m.inputs.begin(), m.inputs.end(), [&](const solver::ModelInput& i) {
    return i.name == name;
  });
}

}  // namespace

std::string T1MotionSetup::Describe() const {
  return fmt::format(
      "Head and neck on the measured T1 motion: {}. T1 x acceleration {}, vertical displacement "
      "{}, rotation {}{}; axes {}; {:.0f} ms simulated.",
      description,
      x_acceleration.Describe(),
      z_displacement.Describe(),
      rotation.Describe(),
      x_displacement
          ? "; x outputs in the sled frame with T1's x displacement " + x_displacement->Describe()
          : "; x outputs relative to T1",
      axes.Describe(),
      duration * 1e3);
}

std::unique_ptr<Experiment> MakeT1Motion(const T1MotionSetup& s,
                                         const ExperimentContext& context,
                                         Diagnostics* diag) {
  auto part = PartModel::Load(context);
  const solver::Model& m = part->model();
  for (const char* input : {"sled_pulse", "t1_z", "t1_rotation"}) {
    if (!HasInput(m, input)) {
      diag->Add(SetupDiagnostic(
          context,
          "setup.t1_motion",
          input,
          fmt::format("the part '{}' has no input '{}': it is not driven by a T1 motion",
                      part->part(),
                      input),
          "use the head_neck part"));
      return nullptr;
    }
  }
  const std::string key = "setup.t1_motion";
  const auto ax = ReadTimeHistory(
      s.x_acceleration, Dimension::Acceleration(), context, key + ".x_acceleration", diag);
  const auto z = ReadTimeHistory(
      s.z_displacement, Dimension::Length(), context, key + ".z_displacement", diag);
  const auto rot =
      ReadTimeHistory(s.rotation, Dimension::Angle(), context, key + ".rotation", diag);
  std::optional<SampledHistory> x;
  bool ok = ax && z && rot;
  if (s.x_displacement) {
    x = ReadTimeHistory(
        *s.x_displacement, Dimension::Length(), context, key + ".x_displacement", diag);
    ok = ok && x.has_value();
  }
  solver::SimulateOptions options = m.simulation;
  options.duration = s.duration;
  ok = ApplyState(context, "model.state", part.get(), &options, diag) && ok;
  ok = ok && part->CheckSetupComplete({}, key, diag);
  if (!ok) return nullptr;
  // the model's convention: z up, extension positive
  const double z_sign = s.axes.z == "down" ? -1.0 : 1.0;
  const double rotation_sign = s.axes.rotation == "flexion" ? -1.0 : 1.0;
  auto scaled = [](SampledHistory h, double f) {
    for (double& v : h.value) v *= f;
    return h;
  };
  solver::InputValues inputs(m);
  try {
    inputs.Set("sled_pulse", ax->time, ax->value);
    const SampledHistory zs = scaled(*z, z_sign), rs = scaled(*rot, rotation_sign);
    inputs.Set("t1_z", zs.time, zs.value);
    inputs.Set("t1_rotation", rs.time, rs.value);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) diag->Add(SetupDiagnostic(context, key, d.value, d.rule));
    return nullptr;
  }
  return std::make_unique<T1Motion>(
      std::move(part), options, std::move(inputs), std::move(x), FlippedOutputs(m, s.axes));
}

}  // namespace biofid::validation
