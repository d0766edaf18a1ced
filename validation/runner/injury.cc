#include "validation/runner/injury.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "validation/injury/head.h"
#include "validation/injury/lower_extremity.h"
#include "validation/injury/neck.h"
#include "validation/injury/thorax.h"

namespace biofid::validation {
namespace {

const std::map<std::string, std::vector<Dimension>>& Signatures() {
  using D = Dimension;
  static const std::map<std::string, std::vector<Dimension>> s = {
      {"hic15", {D::Acceleration()}},
      {"hic36", {D::Acceleration()}},
      {"clip3ms", {D::Acceleration()}},
      {"bric", {D::AngularVelocity(), D::AngularVelocity(), D::AngularVelocity()}},
      {"chest_deflection", {D::Length()}},
      {"vc", {D::Length()}},
      {"nij", {D::Force(), D::Moment()}},
      {"neck_elongation", {D::Length()}},
      {"rti", {D::Force(), D::Moment(), D::Moment()}},
      {"tibia_index", {D::Force(), D::Moment(), D::Moment()}},
      {"femur_force", {D::Force()}},
      {"knee", {D::Length(), D::Angle()}},
  };
  return s;
}

// The options each criterion takes, with their dimensions.
const std::map<std::string, std::map<std::string, Dimension>>& OptionDimensions() {
  static const std::map<std::string, std::map<std::string, Dimension>> o = {
      {"vc", {{"depth", Dimension::Length()}, {"scale", Dimension::None()}}},
  };
  return o;
}

double Option(const InjurySpec& spec, const std::string& name, double fallback) {
  const auto it = spec.options.find(name);
  if (it == spec.options.end()) return fallback;
  return ParseQuantity(it->second, OptionDimensions().at(spec.criterion).at(name)).si;
}

InjuryCriterionResult Flatten(const injury::CriterionResult& c) {
  InjuryCriterionResult r{.name = c.criterion,
                          .value = c.value,
                          .unit = c.unit == "1" ? "" : c.unit,
                          .limit = {},
                          .risk = {},
                          .risk_of = {},
                          .source = c.source};
  if (!c.limits.empty()) {
    r.limit = c.limits.front().value;
    r.source += fmt::format("; limit: {} ({})", c.limits.front().name, c.limits.front().source);
  }
  if (!c.risks.empty()) {
    r.risk = c.risks.front().probability;
    r.risk_of = c.risks.front().level;
    r.source += fmt::format("; risk: {}", c.risks.front().source);
  }
  return r;
}

}  // namespace

void CheckInjuryCriterion(const InjurySpec& spec,
                          const std::vector<Dimension>& dims,
                          Diagnostics* diag) {
  const auto sig = Signatures().find(spec.criterion);
  if (sig == Signatures().end()) return;  // the schema's enum reports it
  const auto& want = sig->second;
  if (dims.size() != want.size()) {
    diag->Add({.key = "channels",
               .value = fmt::format("{} channels", dims.size()),
               .rule = fmt::format("{} takes {} channel(s)", spec.criterion, want.size())});
    return;
  }
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(dims[i] == want[i])) {
      diag->Add({.key = fmt::format("channels[{}]", i),
                 .value = spec.channels[i],
                 .rule = fmt::format("{} needs a {} here, the channel is a {}",
                                     spec.criterion,
                                     want[i].Name(),
                                     dims[i].Name())});
    }
  }
  const auto options = OptionDimensions().find(spec.criterion);
  for (const auto& [name, value] : spec.options) {
    if (options == OptionDimensions().end() || !options->second.count(name)) {
      diag->Add({.key = "options." + name,
                 .value = value,
                 .rule = fmt::format("{} has no option '{}'", spec.criterion, name)});
      continue;
    }
    const Quantity q = ParseQuantity(value, options->second.at(name));
    if (!q.ok() || !(q.si > 0)) {
      diag->Add(
          {.key = "options." + name, .value = value, .rule = q.ok() ? "must be > 0" : q.error});
    }
  }
}

std::vector<InjuryCriterionResult> ComputeInjuryCriterion(
    const InjurySpec& spec, const std::vector<ChannelResult>& channels) {
  std::vector<const Signal*> s;
  for (const auto& name : spec.channels) {
    const auto it = std::find_if(
        channels.begin(), channels.end(), [&](const ChannelResult& c) { return c.name == name; });
    if (it == channels.end()) {
      throw std::logic_error(
          fmt::format("injury criterion '{}' names channel '{}' the case did not record",
                      spec.criterion,
                      name));
    }
    s.push_back(&it->response);
  }
  const std::string& c = spec.criterion;
  if (c == "hic15") return {Flatten(injury::CalcHic(*s[0], 0.015))};
  if (c == "hic36") return {Flatten(injury::CalcHic(*s[0], 0.036))};
  if (c == "clip3ms") return {Flatten(injury::CalcClip(*s[0]))};
  if (c == "bric") return {Flatten(injury::CalcBric(*s[0], *s[1], *s[2]))};
  if (c == "chest_deflection") return {Flatten(injury::CalcChestDeflection(*s[0]))};
  if (c == "vc") {
    const injury::VcOptions defaults;
    return {
        Flatten(injury::CalcViscousCriterion(*s[0],
                                             {.scale = Option(spec, "scale", defaults.scale),
                                              .depth = Option(spec, "depth", defaults.depth)}))};
  }
  if (c == "nij") return {Flatten(injury::CalcNij(*s[0], *s[1]))};
  if (c == "neck_elongation") return {Flatten(injury::CalcNeckElongation(*s[0]))};
  if (c == "rti") return {Flatten(injury::CalcRevisedTibiaIndex(*s[0], *s[1], *s[2]))};
  if (c == "tibia_index") return {Flatten(injury::CalcTibiaIndex(*s[0], *s[1], *s[2]))};
  if (c == "femur_force") return {Flatten(injury::CalcFemurForce(*s[0]))};
  if (c == "knee") {
    const injury::KneeResult k = injury::CalcKnee(*s[0], *s[1]);
    return {Flatten(k.shear), Flatten(k.bending)};
  }
  throw std::logic_error("unknown injury criterion " + c);
}

}  // namespace biofid::validation
