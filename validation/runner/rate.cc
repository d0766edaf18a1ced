#include "validation/runner/rate.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "validation/ratings/rate.h"

namespace biofid::validation {
namespace {

const ChannelResult* Find(const std::vector<ChannelResult>& channels, const std::string& name) {
  for (const auto& c : channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

// The corridor shapes each method rates (validation/ratings/rate.h); specimen sets only as time
// histories: x-y specimens need `construct:` to become a band first.
bool Rates(const std::string& method, const std::string& kind, bool time_history) {
  static const std::map<std::string, std::vector<std::string>> shapes = {
      {"iso18571", {"time_band", "specimens", "xy_band"}},
      {"cora", {"time_band", "specimens"}},
      {"biorank", {"time_band", "specimens"}},
      {"peak", {"time_band", "peak", "specimens", "xy_band"}},
      {"containment", {"time_band", "specimens", "xy_band"}},
  };
  const auto it = shapes.find(method);
  if (it == shapes.end()) return false;
  if (kind == "specimens" && !time_history) return false;
  return std::find(it->second.begin(), it->second.end(), kind) != it->second.end();
}

}  // namespace

void CheckRating(const RatingSpec& spec,
                 const std::string& kind,
                 bool time_history,
                 const std::string& origin,
                 Diagnostics* diag) {
  if (!Rates(spec.method, kind, time_history)) {
    diag->Add(
        {.file = origin,
         .key = "method",
         .value = spec.method,
         .rule = fmt::format(
             "cannot rate corridors of kind '{}'{}", kind, time_history ? "" : " (x-y)"),
         .fix = kind == "specimens"
                    ? "give the specimen corridor `construct: {method: arcgen}` to build a band"
                    : "see docs/ratings.md for the shapes each method rates"});
  }
  CheckRatingOptions(spec.method, spec.options, origin, diag);
}

RatingOutcome RateOne(const RatingSpec& spec,
                      const CorridorResult& corridor,
                      const std::vector<ChannelResult>& channels,
                      const std::string& origin) {
  RatingOutcome out{.spec = spec, .result = {}, .not_rated = {}};
  if (!corridor.corridor) {
    out.not_rated = corridor.unavailable;
    return out;
  }
  const ChannelResult* y = Find(channels, corridor.y);
  const ChannelResult* x = corridor.x == "time" ? nullptr : Find(channels, corridor.x);
  if (y == nullptr || (corridor.x != "time" && x == nullptr)) {
    throw std::logic_error(
        fmt::format("corridor '{}' names a channel the case did not record", corridor.id));
  }
  RatingInput input{.response = nullptr,
                    .response_xy = nullptr,
                    .reference = nullptr,
                    .corridor = &*corridor.corridor};
  Curve xy;
  if (x != nullptr) {
    xy = CrossPlot(x->response, y->response, x->name + " vs " + y->name);
    input.response_xy = &xy;
  } else {
    input.response = &y->response;
  }
  out.result = Rate(spec.method, input, spec.options, origin);
  return out;
}

}  // namespace biofid::validation
