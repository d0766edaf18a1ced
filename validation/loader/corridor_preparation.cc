#include "validation/loader/corridor_preparation.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "validation/processing/time_origin.h"

namespace biofid::validation {
namespace {

std::optional<double> Onset(const Curve& c, double threshold) {
  return OnsetTime(c.x, c.y, threshold);
}

void Shift(double by, Curve* c) { ShiftTime(by, &c->x); }

std::string Range(const std::vector<double>& onsets) {
  const auto [lo, hi] = std::minmax_element(onsets.begin(), onsets.end());
  if (*hi - *lo < 1e-12) return fmt::format("{:.4g} ms", *lo * 1e3);
  return fmt::format("{:.4g} to {:.4g} ms", *lo * 1e3, *hi * 1e3);
}

}  // namespace

void ShiftCorridorsToOrigin(const TimeOriginRule& rule,
                            const std::vector<CorridorOnChannel>& corridors,
                            Diagnostics* diag) {
  // the onset of every specimen recorded on the rule's channel, by name
  std::map<std::string, double> onset_of;
  auto fail = [&](const LoadedCorridor& c, const std::string& rule_text, const std::string& fix) {
    diag->Add({.file = c.data_file,
               .key = fmt::format("corridor {}", c.id),
               .rule = rule_text,
               .fix = fix});
  };
  for (const auto& [y, c] : corridors) {
    if (y != rule.channel || !c->corridor || !c->corridor->IsTimeHistory()) continue;
    if (auto* set = std::get_if<corridors::SpecimenSet>(&c->corridor->shape)) {
      for (const Curve& k : set->curves) {
        const auto t0 = Onset(k, rule.threshold);
        if (t0) onset_of[k.name] = *t0;
      }
    }
  }
  for (const auto& [y, c] : corridors) {
    if (!c->corridor || !c->corridor->IsTimeHistory()) continue;
    auto& shape = c->corridor->shape;
    if (auto* set = std::get_if<corridors::SpecimenSet>(&shape)) {
      std::vector<double> onsets;
      for (Curve& k : set->curves) {
        const auto it = onset_of.find(k.name);
        if (it == onset_of.end()) {
          fail(*c,
               y == rule.channel
                   ? fmt::format("specimen '{}' never reaches the time origin's threshold ({})",
                                 k.name,
                                 rule.text)
                   : fmt::format("specimen '{}' has no record on '{}' to find its onset in ({})",
                                 k.name,
                                 rule.channel,
                                 rule.text),
               "time_origin needs every specimen's onset; rate the corridor without it, or give "
               "the onset channel's record of this specimen");
          continue;
        }
        Shift(-it->second, &k);
        onsets.push_back(it->second);
      }
      if (!onsets.empty()) {
        c->transformations.push_back(
            fmt::format("{}: each specimen moved to its own onset (at {} of its record{})",
                        rule.text,
                        Range(onsets),
                        y == rule.channel ? "" : fmt::format(", found on '{}'", rule.channel)));
      }
    } else if (auto* band = std::get_if<corridors::TimeBand>(&shape)) {
      const auto t0 =
          band->mean && y == rule.channel ? Onset(*band->mean, rule.threshold) : std::nullopt;
      if (!t0) {
        fail(*c,
             band->mean && y == rule.channel
                 ? fmt::format("the band's mean never reaches the time origin's threshold ({})",
                               rule.text)
                 : fmt::format("a time band has no onset of its own ({}): it needs a mean curve "
                               "on '{}'",
                               rule.text,
                               rule.channel),
             "rate the band's own time axis (no time_origin), or its specimens");
        continue;
      }
      Shift(-*t0, &band->lower);
      Shift(-*t0, &band->upper);
      Shift(-*t0, &*band->mean);
      c->transformations.push_back(fmt::format(
          "{}: the band moved by the onset of its mean (at {:.4g} ms)", rule.text, *t0 * 1e3));
    }
  }
}

void ConstructBand(const corridors::ConstructionOptions& options, LoadedCorridor* out) {
  auto set = std::get<corridors::SpecimenSet>(out->corridor->shape);
  const corridors::ConstructedBand built = corridors::BuildCorridor(set, options);
  std::visit([&](const auto& band) { out->corridor->shape = band; }, built.band);
  out->kind = std::holds_alternative<corridors::XyBand>(built.band) ? "xy_band" : "time_band";
  out->construction = built.record.Describe();
  out->specimens = std::move(set);
}

void SetXyPart(const std::string& part, LoadedCorridor* c) {
  if (!c->corridor || part.empty()) return;
  if (auto* band = std::get_if<corridors::XyBand>(&c->corridor->shape)) {
    band->rated_part =
        part == "loading" ? corridors::XyPart::kLoading : corridors::XyPart::kLoadingAndUnloading;
  }
}

}  // namespace biofid::validation
