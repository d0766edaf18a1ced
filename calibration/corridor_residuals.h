// Corridor residuals: how far a processed response lies from a corridor, as a vector whose
// squared norm a least-squares optimiser (Ceres) minimises. Smooth in the parameters wherever
// the response is, and computed for T = double and T = Jet from the same template.
//
// Every residual is (response - corridor mean) / corridor half-width, so that 1 means "on the
// corridor's edge", and a term's residuals are divided by sqrt(their count): a term's sum of
// squares is the mean squared normalised deviation, whatever its sampling, and one corridor
// weighs as one observation whose SD is the half-width. Per corridor shape:
//  - time_band (force over time, ...): at every processed sample inside the band's time span,
//    (y(t) - mean(t)) / h(t), h = (upper - lower) / 2; mean = the published mean, else the
//    midline.
//  - xy_band (force over deflection): response and mean curve registered by normalised arc
//    length (calibration/arc_length_registration.h) at `points` points; per point the 2-vector
//    (response - mean) in coordinates scaled by the band's extent, over h_j = the mean of the
//    distances from mean point j to the upper and to the lower boundary. Without a published
//    mean, the midline of the two boundaries registered by arc length.
//  - peak (kind: peak, or a peak corridor): the peak of the response (largest y; for a
//    peak_target corridor the sample of largest |y|) against the target: for a band, the
//    middle of [max lower, max upper] with half of that range as h (at least 5 % of the
//    target); for an xy_band the peak x as well; for a peak_target, mean and SD; for a
//    specimen set (time histories), the mean of the specimens' peaks with their sample SD as h
//    (at least 5 % of the mean).
// With `inner_band` = b > 0, a residual whose normalised size ρ is at most b counts zero and
// larger ones count ρ - b (radially for the x-y 2-vectors): a response inside the inner band
// is a perfect fit. The squared norm stays continuously differentiable.
//
// Specimen sets have no band: outside peak terms they are refused here (build a corridor from
// them, corridors/construction, or calibrate on a score).
//
//   CorridorTerm term(corridor, "chest_deflection", "impactor_force", {.points = 100});
//   term.Prepare(grid);                          // the processed time grid (time bands)
//   std::vector<Jet> r(term.num_residuals());
//   bool ok = term.CalcResiduals(&deflection, force, r.data(), &why);
#pragma once

#include <string>
#include <vector>

#include "calibration/arc_length_registration.h"
#include "calibration/differentiable_processing.h"
#include "corridors/corridor.h"
#include "solver/scalar.h"

namespace biofid::calibration {

enum class TermKind { kCorridor, kPeak };

struct TermOptions {
  TermKind kind = TermKind::kCorridor;
  int points = 100;         // x-y registration points
  double inner_band = 0.0;  // fraction of the half-width inside which a residual is zero
};

class CorridorTerm {
 public:
  // Throws std::invalid_argument with the reason when the corridor cannot be used so.
  CorridorTerm(const corridors::Corridor& corridor,
               std::string x_channel,
               std::string y_channel,
               const TermOptions& options);

  // Time bands: the processed time grid decides which samples are compared. Throws
  // std::invalid_argument when no sample lies inside the band or the band is inverted.
  void Prepare(const std::vector<double>& grid);

  const std::string& x_channel() const { return x_channel_; }  // "time" for time histories
  const std::string& y_channel() const { return y_channel_; }
  bool uses_x() const { return x_channel_ != "time"; }
  int num_residuals() const { return num_residuals_; }
  // One line on what is compared, for logs and reports.
  const std::string& description() const { return description_; }

  // `x` is null for time histories. Returns false with a reason when the response cannot be
  // compared (e.g. another number of samples than prepared).
  template <class T>
  bool CalcResiduals(const ProcessedSignal<T>* x,
                     const ProcessedSignal<T>& y,
                     T* r,
                     std::string* why) const;

 private:
  enum class Shape { kTimeBand, kXyBand, kPeakTarget, kSpecimenPeaks };
  void MakeXy(const corridors::XyBand& band);
  void MakeSpecimenPeaks(const corridors::SpecimenSet& set);
  void MakeTime(const corridors::TimeBand& band);

  Shape shape_ = Shape::kTimeBand;
  TermOptions options_;
  std::string x_channel_, y_channel_, description_;
  int num_residuals_ = 0;
  // x-y band
  corridors::Scale scale_;
  ClipRule clip_;
  std::vector<corridors::Point> mean_points_;
  std::vector<double> half_width_;  // per registration point, scaled units
  // time band
  corridors::TimeBand time_band_;
  std::vector<double> grid_;         // prepared grid
  std::vector<size_t> samples_;      // indices of the grid inside the band
  std::vector<double> mean_, half_;  // at those samples
  // peaks
  double peak_y_ = 0, peak_y_half_ = 1, peak_x_ = 0, peak_x_half_ = 1;
};

extern template bool CorridorTerm::CalcResiduals<double>(const ProcessedSignal<double>*,
                                                         const ProcessedSignal<double>&,
                                                         double*,
                                                         std::string*) const;
extern template bool CorridorTerm::CalcResiduals<solver::Jet>(const ProcessedSignal<solver::Jet>*,
                                                              const ProcessedSignal<solver::Jet>&,
                                                              solver::Jet*,
                                                              std::string*) const;

}  // namespace biofid::calibration
