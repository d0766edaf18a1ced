#include "core/signal.h"

#include <cmath>

#include <fmt/format.h>

namespace biofid {
namespace {

std::string CheckSeries(const std::vector<double>& a,
                        const std::vector<double>& b,
                        const char* a_name,
                        const char* b_name,
                        size_t min_samples) {
  if (a.size() != b.size()) {
    return fmt::format("{} has {} samples but {} has {}", a_name, a.size(), b_name, b.size());
  }
  if (a.size() < min_samples) {
    return fmt::format("has {} samples, at least {} are needed", a.size(), min_samples);
  }
  for (size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i])) return fmt::format("{} sample {} is {}", a_name, i, a[i]);
    if (!std::isfinite(b[i])) return fmt::format("{} sample {} is {}", b_name, i, b[i]);
  }
  return "";
}

}  // namespace

std::string CheckSignal(const Signal& s, size_t min_samples) {
  std::string why = CheckSeries(s.time, s.value, "time", "value", min_samples);
  if (!why.empty()) return why;
  for (size_t i = 1; i < s.time.size(); ++i) {
    if (!(s.time[i] > s.time[i - 1])) {
      return fmt::format(
          "time does not increase at sample {} ({} s after {} s)", i, s.time[i], s.time[i - 1]);
    }
  }
  return "";
}

std::string CheckCurve(const Curve& c, size_t min_points) {
  return CheckSeries(c.x, c.y, "x", "y", min_points);
}

Curve CrossPlot(const Signal& x, const Signal& y, const std::string& name) {
  Curve c{.name = name,
          .x_dimension = x.dimension,
          .y_dimension = y.dimension,
          .x = x.value,
          .y = y.value};
  return c;
}

Peak MaxOf(const Signal& s) {
  Peak p;
  for (size_t i = 0; i < s.value.size(); ++i) {
    if (i == 0 || s.value[i] > p.value) p = {s.value[i], s.time[i], i};
  }
  return p;
}

Peak MaxAbsOf(const Signal& s) {
  Peak p;
  for (size_t i = 0; i < s.value.size(); ++i) {
    if (i == 0 || std::abs(s.value[i]) > std::abs(p.value)) p = {s.value[i], s.time[i], i};
  }
  return p;
}

}  // namespace biofid
