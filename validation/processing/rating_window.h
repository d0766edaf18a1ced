// The rating window: the span of time a rating rates, in the model's response and in the
// experiment alike (docs/catalog-format.md, "Rating window and time origin").
//
// Each bound is a keyword or a time:
//   start  reference (default)  where the reference starts (a time band's span; a specimen
//                               set's from its first start to its last end, so that every
//                               specimen keeps its whole record; a reference signal's span; for
//                               x-y bands and peak targets, which have no time, the response's)
//          response             the response's first sample
//          <time>               e.g. "5 ms"
//   end    reference (default)  where the reference ends (as above)
//          response             the response's last sample
//          response_peak        the response's largest magnitude, before the reference's end
//          response_failure     the test's `fractured` channel reaching 1; the reference's end
//                               when it never does
//          <time>
// Both the response's channels and the corridor's time histories are cut to the window
// (corridor curves get interpolated end points), so that a peak after fracture or past the
// corridor is not taken, and a record's pre-contact time is not rated.
//
//   std::string error;
//   auto b = ParseWindowBound("response_peak", /*is_end=*/true, &error);
#pragma once

#include <optional>
#include <string>

#include "core/signal.h"

namespace biofid::validation {

struct WindowBound {
  enum class Kind { kReference, kResponse, kResponsePeak, kResponseFailure, kTime };
  Kind kind = Kind::kReference;
  double time = 0;   // s, for kTime
  std::string text;  // as written
};

// The bound `text` means, or nullopt with `error` (unknown keyword, not a time, a keyword that
// only ends a window).
std::optional<WindowBound> ParseWindowBound(const std::string& text,
                                            bool is_end,
                                            std::string* error);

// What a window resolves to for one rating.
struct ResolvedWindow {
  double start = 0, end = 0;  // s
  std::string rule;           // e.g. "reference .. response_peak"
};

struct WindowInputs {
  std::optional<std::pair<double, double>> reference;  // the reference's span, when it has one
  const Signal* response = nullptr;                    // the rated channel (y)
  const Signal* failure = nullptr;                     // the test's `fractured` channel, or null
};

// InputError when a bound cannot be resolved (response_failure without a `fractured` channel)
// or the window is empty.
ResolvedWindow ResolveWindow(const WindowBound& start,
                             const WindowBound& end,
                             const WindowInputs& in,
                             const std::string& origin);

// The samples of `s` inside [a, b] (1e-9 of the sampling interval of slack).
Signal CutSignal(const Signal& s, double a, double b);
// The points of a time curve inside [a, b], with interpolated end points at a and b where the
// curve extends past them.
Curve CutCurve(const Curve& c, double a, double b);

}  // namespace biofid::validation
