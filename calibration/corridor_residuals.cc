#include "calibration/corridor_residuals.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/interpolate.h"
#include "solver/scalar_math.h"

namespace biofid::calibration {
namespace {

using solver::ToDouble;

// Half-widths below this (in the band's scaled units) are raised to it: a band that pinches to
// a point would otherwise weigh one sample without limit.
constexpr double kMinScaledHalfWidth = 0.01;
// A peak target's half-range is at least this fraction of the target.
constexpr double kMinPeakHalfFraction = 0.05;

corridors::Polyline PolylineOf(const Curve& c) {
  corridors::Polyline p(c.size());
  for (size_t i = 0; i < c.size(); ++i) p[i] = {c.x[i], c.y[i]};
  return p;
}

double MaxY(const Curve& c) { return *std::max_element(c.y.begin(), c.y.end()); }
double MaxX(const Curve& c) { return *std::max_element(c.x.begin(), c.x.end()); }

void PeakTargetOf(double a, double b, double* target, double* half) {
  *target = 0.5 * (a + b);
  *half = std::max(0.5 * std::abs(a - b), kMinPeakHalfFraction * std::abs(*target));
  if (!(*half > 0)) throw std::invalid_argument("the corridor's peak target is zero");
}

// r / |r| * max(|r| - b, 0), for a scalar
template <class T>
T DeadZone(const T& r, double b) {
  if (b <= 0) return r;
  const double v = ToDouble(r);
  if (v > b) return r - b;
  if (v < -b) return r + b;
  return T(0.0);
}

// The same radially for a 2-vector.
template <class T>
void DeadZone2(T* rx, T* ry, double b) {
  if (b <= 0) return;
  const double n = std::hypot(ToDouble(*rx), ToDouble(*ry));
  if (n <= b) {
    *rx = T(0.0);
    *ry = T(0.0);
    return;
  }
  using std::sqrt;
  const T norm = sqrt(*rx * *rx + *ry * *ry);
  const T f = T(1.0) - b / norm;
  *rx = *rx * f;
  *ry = *ry * f;
}

// Index of the largest value (first occurrence), decided on the doubles.
template <class T>
size_t ArgMax(const std::vector<T>& v) {
  size_t k = 0;
  for (size_t i = 1; i < v.size(); ++i) {
    if (ToDouble(v[i]) > ToDouble(v[k])) k = i;
  }
  return k;
}

template <class T>
size_t ArgMaxAbs(const std::vector<T>& v) {
  size_t k = 0;
  for (size_t i = 1; i < v.size(); ++i) {
    if (std::abs(ToDouble(v[i])) > std::abs(ToDouble(v[k]))) k = i;
  }
  return k;
}

}  // namespace

CorridorTerm::CorridorTerm(const corridors::Corridor& corridor,
                           std::string x_channel,
                           std::string y_channel,
                           const TermOptions& options)
    : options_(options), x_channel_(std::move(x_channel)), y_channel_(std::move(y_channel)) {
  if (options_.points < 2) throw std::invalid_argument("points must be at least 2");
  if (const auto* xy = std::get_if<corridors::XyBand>(&corridor.shape)) {
    if (x_channel_ == "time") throw std::invalid_argument("an xy_band needs an x channel");
    MakeXy(*xy);
  } else if (const auto* tb = std::get_if<corridors::TimeBand>(&corridor.shape)) {
    MakeTime(*tb);
  } else if (const auto* pk = std::get_if<corridors::PeakTarget>(&corridor.shape)) {
    if (!(pk->sd > 0)) {
      throw std::invalid_argument("a peak target with SD 0 cannot normalise a residual");
    }
    shape_ = Shape::kPeakTarget;
    peak_y_ = pk->mean;
    peak_y_half_ = pk->sd;
    num_residuals_ = 1;
    description_ =
        fmt::format("peak of {} against {:.4g} +- {:.4g} (SI)", y_channel_, pk->mean, pk->sd);
  } else if (options_.kind == TermKind::kPeak) {
    MakeSpecimenPeaks(std::get<corridors::SpecimenSet>(corridor.shape));
  } else {
    throw std::invalid_argument(
        "a specimen set has no band to take residuals from: compare its peaks (residuals: "
        "peak), build a corridor from the specimens (corridors/construction) or calibrate on a "
        "score (objective.kind: score)");
  }
}

void CorridorTerm::MakeSpecimenPeaks(const corridors::SpecimenSet& set) {
  if (!set.time_history || set.curves.size() < 2) {
    throw std::invalid_argument("peaks of specimens need at least 2 specimen time histories");
  }
  // the specimens' largest y: their mean, and their sample SD as the half-width (as the peak
  // rating's range mean -+ 1 SD, validation/ratings/peak.h)
  std::vector<double> peaks;
  for (const Curve& c : set.curves) {
    if (c.y.empty()) throw std::invalid_argument("specimen '" + c.name + "' has no samples");
    peaks.push_back(MaxY(c));
  }
  const double n = static_cast<double>(peaks.size());
  double mean = 0, ss = 0;
  for (double v : peaks) mean += v / n;
  for (double v : peaks) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / (n - 1));
  PeakTargetOf(mean - sd, mean + sd, &peak_y_, &peak_y_half_);
  shape_ = Shape::kSpecimenPeaks;
  num_residuals_ = 1;
  description_ = fmt::format("peak {} against the {} specimens' peaks, {:.4g} +- {:.4g} (SI)",
                             y_channel_,
                             set.curves.size(),
                             peak_y_,
                             peak_y_half_);
}

void CorridorTerm::MakeXy(const corridors::XyBand& band) {
  shape_ = Shape::kXyBand;
  const corridors::Extent e = corridors::ExtentOf(band);
  scale_ = {.x = e.x_max - e.x_min, .y = e.y_max - e.y_min};
  if (!(scale_.x > 0) || !(scale_.y > 0)) throw std::invalid_argument("the band has no extent");
  const corridors::Polyline upper = PolylineOf(band.upper), lower = PolylineOf(band.lower);
  const size_t n = static_cast<size_t>(options_.points);
  if (options_.kind == TermKind::kPeak) {
    PeakTargetOf(MaxY(band.lower), MaxY(band.upper), &peak_y_, &peak_y_half_);
    PeakTargetOf(MaxX(band.lower), MaxX(band.upper), &peak_x_, &peak_x_half_);
    num_residuals_ = 2;
    description_ =
        fmt::format("peak {} and peak {} against the band's peak ranges", y_channel_, x_channel_);
    return;
  }
  corridors::Polyline mean;
  if (band.mean) {
    mean = PolylineOf(*band.mean);
  } else {
    const auto u = corridors::ResampleByArcLength(upper, scale_, n);
    const auto l = corridors::ResampleByArcLength(lower, scale_, n);
    for (size_t j = 0; j < n; ++j)
      mean.push_back({0.5 * (u[j].x + l[j].x), 0.5 * (u[j].y + l[j].y)});
  }
  if (mean.size() < 2) throw std::invalid_argument("the band's mean has fewer than 2 points");
  clip_ = ClipRuleOf(mean);
  mean_points_ = corridors::ResampleByArcLength(mean, scale_, n);
  half_width_.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const auto& m = mean_points_[j];
    const double h = 0.5 * (corridors::DistanceToPolyline(upper, m.x, m.y, scale_) +
                            corridors::DistanceToPolyline(lower, m.x, m.y, scale_));
    half_width_[j] = std::max(h, kMinScaledHalfWidth);
  }
  num_residuals_ = static_cast<int>(2 * n);
  description_ =
      fmt::format("{} over {} registered on the band's {} by arc length at {} points (ends on {})",
                  y_channel_,
                  x_channel_,
                  band.mean ? "mean" : "midline",
                  n,
                  clip_.end_on_unloading ? "unloading" : "loading");
}

void CorridorTerm::MakeTime(const corridors::TimeBand& band) {
  shape_ = Shape::kTimeBand;
  time_band_ = band;
  if (options_.kind == TermKind::kPeak) {
    PeakTargetOf(MaxY(band.lower), MaxY(band.upper), &peak_y_, &peak_y_half_);
    num_residuals_ = 1;
    description_ = fmt::format("peak {} against the band's peak range", y_channel_);
  } else {
    description_ = fmt::format(
        "{} over time against the band's {}", y_channel_, band.mean ? "mean" : "midline");
  }
}

void CorridorTerm::Prepare(const std::vector<double>& grid) {
  if (shape_ != Shape::kTimeBand || options_.kind == TermKind::kPeak) return;
  const auto& b = time_band_;
  const double t0 = std::max(b.lower.x.front(), b.upper.x.front());
  const double t1 = std::min(b.lower.x.back(), b.upper.x.back());
  grid_ = grid;
  samples_.clear();
  mean_.clear();
  half_.clear();
  for (size_t i = 0; i < grid.size(); ++i) {
    const double t = grid[i];
    if (t < t0 || t > t1) continue;
    const double lo = InterpolateLinear(b.lower.x, b.lower.y, t);
    const double hi = InterpolateLinear(b.upper.x, b.upper.y, t);
    if (!(hi >= lo)) {
      throw std::invalid_argument(
          fmt::format("the band is inverted at t = {:.4g} ms (upper below lower)", t * 1e3));
    }
    const double m = b.mean ? InterpolateLinear(b.mean->x, b.mean->y, t) : 0.5 * (lo + hi);
    samples_.push_back(i);
    mean_.push_back(m);
    half_.push_back(0.5 * (hi - lo));
  }
  if (samples_.empty()) {
    throw std::invalid_argument(
        fmt::format("no processed sample lies inside the band's time span [{:.4g}, {:.4g}] ms",
                    t0 * 1e3,
                    t1 * 1e3));
  }
  // a zero-width stretch borrows the smallest positive half-width, else 1 % of the band's range
  double floor = HUGE_VAL;
  for (double h : half_) {
    if (h > 0) floor = std::min(floor, h);
  }
  if (!std::isfinite(floor)) {
    const auto e = corridors::ExtentOf(b);
    floor = 0.01 * std::max(std::abs(e.y_max), std::abs(e.y_min));
  }
  for (double& h : half_) h = std::max(h, floor);
  num_residuals_ = static_cast<int>(samples_.size());
}

template <class T>
bool CorridorTerm::CalcResiduals(const ProcessedSignal<T>* x,
                                 const ProcessedSignal<T>& y,
                                 T* r,
                                 std::string* why) const {
  const double b = options_.inner_band;
  if (y.size() < 2 || (x && x->size() != y.size())) {
    *why = "the processed response has fewer than 2 samples or mismatched channels";
    return false;
  }
  if (shape_ == Shape::kPeakTarget) {
    const size_t k = ArgMaxAbs(y.value);
    r[0] = DeadZone(T((y.value[k] - peak_y_) / peak_y_half_), b);
    return true;
  }
  if (options_.kind == TermKind::kPeak) {
    const double norm = 1.0 / std::sqrt(static_cast<double>(num_residuals_));
    const size_t k = ArgMax(y.value);
    r[0] = DeadZone(T((y.value[k] - peak_y_) / peak_y_half_), b) * norm;
    if (shape_ == Shape::kXyBand) {
      const size_t kx = ArgMax(x->value);
      r[1] = DeadZone(T((x->value[kx] - peak_x_) / peak_x_half_), b) * norm;
    }
    return true;
  }
  if (shape_ == Shape::kTimeBand) {
    if (y.time.size() != grid_.size() || (!grid_.empty() && y.time.back() != grid_.back())) {
      *why = fmt::format(
          "the processed response has {} samples, {} were prepared", y.size(), grid_.size());
      return false;
    }
    const double norm = 1.0 / std::sqrt(static_cast<double>(samples_.size()));
    for (size_t k = 0; k < samples_.size(); ++k) {
      r[k] = DeadZone(T((y.value[samples_[k]] - mean_[k]) / half_[k]), b) * norm;
    }
    return true;
  }
  // x-y band
  const std::vector<PointT<T>> part = ClipResponse(x->value, y.value, clip_);
  const size_t n = mean_points_.size();
  const std::vector<PointT<T>> reg = ResampleByArcLengthT(part, scale_, n);
  const double norm = 1.0 / std::sqrt(static_cast<double>(n));
  for (size_t j = 0; j < n; ++j) {
    T rx = (reg[j].x - mean_points_[j].x) / (scale_.x * half_width_[j]);
    T ry = (reg[j].y - mean_points_[j].y) / (scale_.y * half_width_[j]);
    DeadZone2(&rx, &ry, b);
    r[2 * j] = rx * norm;
    r[2 * j + 1] = ry * norm;
  }
  return true;
}

template bool CorridorTerm::CalcResiduals<double>(const ProcessedSignal<double>*,
                                                  const ProcessedSignal<double>&,
                                                  double*,
                                                  std::string*) const;
template bool CorridorTerm::CalcResiduals<solver::Jet>(const ProcessedSignal<solver::Jet>*,
                                                       const ProcessedSignal<solver::Jet>&,
                                                       solver::Jet*,
                                                       std::string*) const;

}  // namespace biofid::calibration
