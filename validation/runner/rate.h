// A catalog rating (method + corridor) on a case's processed channels, through the rating
// dispatcher (validation/ratings/rate.h). Time-history corridors rate the y channel over time;
// x-y corridors rate the cross-plot of the x and y channels.
#pragma once

#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "validation/runner/case_result.h"

namespace biofid::validation {

// Rates; an InputError from the method (e.g. a response too short for it) propagates.
RatingOutcome RateOne(const RatingSpec& spec,
                      const CorridorResult& corridor,
                      const std::vector<ChannelResult>& channels,
                      const std::string& origin);

// Lint: whether `method` can rate a corridor of `kind` ("time_band", "xy_band", "specimens",
// "peak"; `time_history` says whether its x is time), and whether its options are valid.
void CheckRating(const RatingSpec& spec,
                 const std::string& kind,
                 bool time_history,
                 const std::string& origin,
                 Diagnostics* diag);

}  // namespace biofid::validation
