#include "validation/runner/rate.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/check.h"
#include "core/diagnostics.h"
#include "validation/processing/rating_window.h"
#include "validation/ratings/rate.h"
#include "validation/ratings/xy_path.h"

namespace biofid::validation {
namespace {

const ChannelResult* Find(const std::vector<ChannelResult>& channels, const std::string& name) {
  for (const auto& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool Has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The span of a time-history reference: a band's, the specimens' common one, a signal's.
std::optional<std::pair<double, double>> ReferenceSpan(const corridors::Corridor& c) {
  auto common = [](std::initializer_list<const Curve*> curves) {
    double a = -HUGE_VAL, b = HUGE_VAL;
    for (const Curve* k : curves) {
      if (k == nullptr || k->size() == 0) continue;
      a = std::max(a, k->x.front());
      b = std::min(b, k->x.back());
    }
    return std::pair{a, b};
  };
  if (const auto* band = std::get_if<corridors::TimeBand>(&c.shape)) {
    return common({&band->lower, &band->upper, band->mean ? &*band->mean : nullptr});
  }
  if (const auto* set = std::get_if<corridors::SpecimenSet>(&c.shape)) {
    // from the first specimen's start to the last one's end: each specimen keeps its whole
    // record (its peak may come after another specimen's record ends); the mean curve is formed
    // where all of them cover (reference_curve.h)
    if (!set->time_history || set->curves.empty()) return std::nullopt;
    double a = HUGE_VAL, b = -HUGE_VAL;
    for (const Curve& k : set->curves) {
      a = std::min(a, k.x.front());
      b = std::max(b, k.x.back());
    }
    return std::pair{a, b};
  }
  return std::nullopt;
}

Curve CutOrFail(const Curve& c, double a, double b, const std::string& corridor) {
  Curve out = CutCurve(c, a, b);
  if (out.size() < 2) {
    ThrowInputError(
        {.file = c.name,
         .key = "window",
         .value = fmt::format("[{} s, {} s]", a, b),
         .rule = fmt::format(
             "leaves fewer than 2 points of corridor '{}' curve '{}'", corridor, c.name),
         .fix = "choose a window inside the corridor's span"});
  }
  return out;
}

// The corridor's time histories cut to [a, b] (x-y bands and peak targets are not in time).
corridors::Corridor CutCorridor(const corridors::Corridor& c, double a, double b) {
  corridors::Corridor out = c;
  if (auto* band = std::get_if<corridors::TimeBand>(&out.shape)) {
    band->lower = CutOrFail(band->lower, a, b, c.id);
    band->upper = CutOrFail(band->upper, a, b, c.id);
    if (band->mean) band->mean = CutOrFail(*band->mean, a, b, c.id);
  } else if (auto* set = std::get_if<corridors::SpecimenSet>(&out.shape)) {
    if (set->time_history) {
      for (Curve& k : set->curves) k = CutOrFail(k, a, b, c.id);
    }
  }
  return out;
}

WindowBound Bound(const std::optional<std::string>& text, bool is_end, const std::string& origin) {
  std::string error;
  const auto b = ParseWindowBound(text.value_or("reference"), is_end, &error);
  if (!b) {
    ThrowInputError({.file = origin,
                     .key = is_end ? "window.end" : "window.start",
                     .value = text.value_or(""),
                     .rule = error});
  }
  return *b;
}

}  // namespace

std::optional<RatingWindowSpec> WindowOf(const RatingSpec& spec, const Processing& processing) {
  if (spec.window) return spec.window;
  return processing.window;
}

RatingOutcome RateOne(const RatingSpec& spec,
                      const RatingTarget& target,
                      const std::vector<ChannelResult>& channels,
                      const RatingContext& context) {
  RatingOutcome out{.spec = spec, .result = {}, .not_rated = {}};
  const CorridorResult* corridor = target.corridor;
  if (corridor != nullptr && !corridor->corridor) {
    out.not_rated = corridor->unavailable;
    return out;
  }
  const std::string y_name = corridor ? corridor->y : target.y;
  const std::string x_name = corridor ? corridor->x : "time";
  const ChannelResult* y = Find(channels, y_name);
  const ChannelResult* x = x_name == "time" ? nullptr : Find(channels, x_name);
  BIOFID_CHECK(y != nullptr && (x_name == "time" || x != nullptr))
      << "a rating names a channel the case did not record (" << y_name << ", " << x_name << ")";
  if (x == nullptr && Has(context.prescribed, y_name)) {
    ThrowInputError({.file = context.origin,
                     .key = spec.method,
                     .value = y_name,
                     .rule = "the setup prescribes this channel: a rating of it scores the input, "
                             "not the model",
                     .fix = "rate a response of the model (e.g. the force) instead"});
  }

  // the window, on the model's response and the experiment alike
  std::optional<std::pair<double, double>> span;
  if (corridor) {
    span = ReferenceSpan(*corridor->corridor);
  } else {
    span = std::pair{target.reference->time.front(), target.reference->time.back()};
  }
  const ChannelResult* failure = Find(channels, "fractured");
  const std::optional<RatingWindowSpec>& declared = context.window;
  const WindowBound start = Bound(declared ? declared->start : std::nullopt, false, context.origin);
  const WindowBound end = Bound(declared ? declared->end : std::nullopt, true, context.origin);
  const ResolvedWindow w = ResolveWindow(start,
                                         end,
                                         {.reference = span,
                                          .response = &y->response,
                                          .failure = failure ? &failure->response : nullptr},
                                         context.origin);
  const Signal y_cut = CutSignal(y->response, w.start, w.end);
  Signal x_cut;
  if (x != nullptr) x_cut = CutSignal(x->response, w.start, w.end);
  std::optional<corridors::Corridor> cut_corridor;
  std::optional<corridors::SpecimenSet> cut_specimens;
  std::optional<Signal> cut_reference;
  if (corridor) {
    cut_corridor = CutCorridor(*corridor->corridor, w.start, w.end);
    if (corridor->specimens) {
      cut_specimens = *corridor->specimens;
      if (cut_specimens->time_history) {
        for (Curve& k : cut_specimens->curves) k = CutOrFail(k, w.start, w.end, corridor->id);
      }
    }
  } else {
    cut_reference = CutSignal(*target.reference, w.start, w.end);
  }

  RatingInput input{.response = nullptr,
                    .response_xy = nullptr,
                    .reference = cut_reference ? &*cut_reference : nullptr,
                    .corridor = cut_corridor ? &*cut_corridor : nullptr,
                    .specimens = cut_specimens ? &*cut_specimens : nullptr,
                    .x_prescribed = x != nullptr && Has(context.prescribed, x_name)};
  Curve xy;
  if (x != nullptr) {
    xy = CrossPlot(x_cut, y_cut, x->name + " vs " + y->name);
    input.response_xy = &xy;
  } else {
    input.response = &y_cut;
  }
  RatingResult r = Rate(spec.method, input, spec.options, context.origin);
  if (const auto* band = input.corridor && input.response_xy && !input.x_prescribed
                             ? std::get_if<corridors::XyBand>(&input.corridor->shape)
                             : nullptr) {
    // a response set's run that stopped early is refused before (responses/rating_window.h);
    // a prescribed x ends where the setup ends it (a deflection-controlled test at its peak)
    const std::string why = CutOffRatedPart(xy.x, xy.y, *band);
    if (!why.empty()) r.warnings.push_back(why);
  }
  r.parameters += fmt::format("window={} .. {}\n", start.text, end.text);
  SealParameters(&r);
  // the span that was rated: the window's samples, or the x-y rating's points
  RatedSpan rated{.start = w.start, .end = w.end, .rule = w.rule};
  if (x != nullptr && r.rated_points && r.rated_points->second < y_cut.size()) {
    rated.start = y_cut.time[r.rated_points->first];
    rated.end = y_cut.time[r.rated_points->second];
  } else if (x == nullptr && y_cut.size() > 0) {
    rated.start = std::max(w.start, y_cut.time.front());
    rated.end = std::min(w.end, y_cut.time.back());
  }
  out.rated = rated;
  out.result = std::move(r);
  return out;
}

}  // namespace biofid::validation
