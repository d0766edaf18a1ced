#include "validation/processing/rating_window.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/interpolate.h"
#include "core/time_grid.h"
#include "core/units.h"

namespace biofid::validation {
namespace {

// Slack for "inside the window": a sample computed as t0 + k dt lands within round-off of a
// bound written in ms.
double Slack(const std::vector<double>& t) {
  if (t.size() < 2) return 1e-12;
  return TimeGridTolerance((t.back() - t.front()) / static_cast<double>(t.size() - 1));
}

}  // namespace

std::optional<WindowBound> ParseWindowBound(const std::string& text,
                                            bool is_end,
                                            std::string* error) {
  using Kind = WindowBound::Kind;
  WindowBound b{.kind = Kind::kReference, .time = 0, .text = text};
  if (text == "reference") return b;
  if (text == "response") {
    b.kind = Kind::kResponse;
    return b;
  }
  if (text == "response_peak" || text == "response_failure") {
    if (!is_end) {
      *error = fmt::format("'{}' can only end a window", text);
      return std::nullopt;
    }
    b.kind = text == "response_peak" ? Kind::kResponsePeak : Kind::kResponseFailure;
    return b;
  }
  const Quantity q = ParseQuantity(text, Dimension::Time());
  if (!q.ok()) {
    *error = fmt::format(
        "must be {} or a time such as '12 ms' ({})",
        is_end ? "reference, response, response_peak, response_failure" : "reference, response",
        q.error);
    return std::nullopt;
  }
  b.kind = Kind::kTime;
  b.time = q.si;
  return b;
}

ResolvedWindow ResolveWindow(const WindowBound& start,
                             const WindowBound& end,
                             const WindowInputs& in,
                             const std::string& origin) {
  using Kind = WindowBound::Kind;
  const Signal& r = *in.response;
  const double r0 = r.time.front(), r1 = r.time.back();
  const double ref0 = in.reference ? in.reference->first : r0;
  const double ref1 = in.reference ? in.reference->second : r1;
  ResolvedWindow w;
  switch (start.kind) {
    case Kind::kResponse:
      w.start = r0;
      break;
    case Kind::kTime:
      w.start = start.time;
      break;
    default:
      w.start = ref0;
  }
  std::string end_note;
  switch (end.kind) {
    case Kind::kResponse:
      w.end = r1;
      break;
    case Kind::kTime:
      w.end = end.time;
      break;
    case Kind::kResponsePeak: {
      w.end = std::min(ref1, r1);
      double best = -1;
      for (size_t i = 0; i < r.size(); ++i) {
        if (r.time[i] < w.start || r.time[i] > std::min(ref1, r1)) continue;
        if (std::abs(r.value[i]) > best) {
          best = std::abs(r.value[i]);
          w.end = r.time[i];
        }
      }
      break;
    }
    case Kind::kResponseFailure: {
      if (in.failure == nullptr) {
        ThrowInputError({.file = origin,
                         .key = "window.end",
                         .value = end.text,
                         .rule = "the test records no `fractured` channel to find the failure in",
                         .fix = "add the part's `fractured` output to the test's channels, or end "
                                "the window at a time"});
      }
      w.end = ref1;
      end_note = " (never: to the reference's end)";
      for (size_t i = 0; i < in.failure->size(); ++i) {
        if (in.failure->value[i] >= 0.5) {
          w.end = std::min(in.failure->time[i], ref1);
          end_note.clear();
          break;
        }
      }
      break;
    }
    default:
      w.end = ref1;
  }
  w.rule = fmt::format("{} .. {}{}", start.text, end.text, end_note);
  if (!(w.end > w.start)) {
    ThrowInputError({.file = origin,
                     .key = "window",
                     .value = fmt::format("[{} s, {} s]", w.start, w.end),
                     .rule = fmt::format("the rating window {} is empty", w.rule),
                     .fix = "the window must end after it starts"});
  }
  return w;
}

Signal CutSignal(const Signal& s, double a, double b) {
  const double tol = Slack(s.time);
  Signal out{.name = s.name, .dimension = s.dimension, .time = {}, .value = {}};
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.time[i] >= a - tol && s.time[i] <= b + tol) {
      out.time.push_back(s.time[i]);
      out.value.push_back(s.value[i]);
    }
  }
  return out;
}

Curve CutCurve(const Curve& c, double a, double b) {
  if (c.size() == 0 || (c.x.front() >= a && c.x.back() <= b)) return c;
  const double tol = Slack(c.x);
  Curve out{.name = c.name, .x_dimension = c.x_dimension, .y_dimension = c.y_dimension};
  auto add = [&](double x, double y) {
    out.x.push_back(x);
    out.y.push_back(y);
  };
  if (c.x.front() < a - tol && c.x.back() > a) add(a, InterpolateLinear(c.x, c.y, a));
  for (size_t i = 0; i < c.size(); ++i) {
    if (c.x[i] < a - tol || c.x[i] > b + tol) continue;
    if (!out.x.empty() && std::abs(c.x[i] - out.x.back()) <= tol) continue;
    add(c.x[i], c.y[i]);
  }
  if (c.x.back() > b + tol && c.x.front() < b && (out.x.empty() || out.x.back() < b - tol))
    add(b, InterpolateLinear(c.x, c.y, b));
  return out;
}

}  // namespace biofid::validation
