// A catalog rating (method + corridor) on a case's processed channels, through the rating
// dispatcher (validation/ratings/rate.h): the one path that `Runner::Score` and `biofid score`
// both take. Time-history corridors rate the y channel over time; x-y corridors rate the
// cross-plot of the x and y channels; a reference signal (`biofid score REF CAND`) rates the y
// channel against it. The rating window (rating_window.h) cuts the response and the
// corridor's time histories alike before the method sees them; the outcome records the span
// that was rated.
//
//   RatingOutcome o = RateOne(spec, {.corridor = &corridor}, channels,
//                             {.origin = test.file, .window = spec.window});
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/signal.h"
#include "validation/runner/case_result.h"

namespace biofid::validation {

// What a rating rates against: a corridor, or one reference signal of the channel `y`.
struct RatingTarget {
  const CorridorResult* corridor = nullptr;
  const Signal* reference = nullptr;
  std::string y;  // with a reference signal: the rated channel
};

struct RatingContext {
  std::string origin;                      // the test's file (or "biofid score"), for messages
  std::optional<RatingWindowSpec> window;  // the rating's, else the test's; absent: the reference's
  std::vector<std::string> prescribed;     // channels the setup prescribes (not scored)
};

// Rates; an InputError from the method (e.g. a response too short for it) propagates. @pre the
// catalog loader checked that the corridor's channels are the case's.
RatingOutcome RateOne(const RatingSpec& spec,
                      const RatingTarget& target,
                      const std::vector<ChannelResult>& channels,
                      const RatingContext& context);

// The window a rating uses: its own, else the test's `processing.window`.
std::optional<RatingWindowSpec> WindowOf(const RatingSpec& spec, const Processing& processing);

}  // namespace biofid::validation
