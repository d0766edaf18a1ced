#include "validation/ratings/biorank.h"

#include <cmath>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "validation/ratings/options.h"

namespace biofid::validation {

double BioRankScore(double b, const BioRankOptions& o) {
  const double x[] = {0.0, o.rank_excellent, o.rank_good, o.rank_fair, o.rank_zero};
  const double y[] = {1.0, 0.94, 0.80, 0.58, 0.0};
  if (b >= x[4]) return 0.0;
  for (int k = 1; k < 5; ++k) {
    if (b <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (b - x[k - 1]) / (x[k] - x[k - 1]);
  }
  return 0.0;
}

RatingResult RateBioRank(const SampledBand& band, const BioRankOptions& o) {
  if (!(0 < o.rank_excellent && o.rank_excellent < o.rank_good && o.rank_good < o.rank_fair &&
        o.rank_fair < o.rank_zero)) {
    ThrowInputError(
        {.key = "biorank.rank_*",
         .value =
             fmt::format("{}, {}, {}, {}", o.rank_excellent, o.rank_good, o.rank_fair, o.rank_zero),
         .rule = "must increase: 0 < rank_excellent < rank_good < rank_fair < rank_zero"});
  }
  const size_t n = band.size();
  double dcv = 0, ccv = 0;
  for (size_t i = 0; i < n; ++i) {
    dcv += (band.response[i] - band.mean[i]) * (band.response[i] - band.mean[i]);
    ccv += band.sd[i] * band.sd[i];
  }
  dcv /= static_cast<double>(n);
  ccv /= static_cast<double>(n);
  if (!(ccv > 0)) {
    ThrowInputError({.key = "corridor",
                     .rule = "the corridor has zero width (SD 0) everywhere: "
                             "BioRank divides by the specimens' variance",
                     .fix = "use a band with a width or another rating method"});
  }
  const double b = std::sqrt(dcv / ccv);
  RatingResult r;
  r.method = "biorank";
  r.score = BioRankScore(b, o);
  r.subscores = {
      {"B_rank", b}, {"DCV_si2", dcv}, {"CCV_si2", ccv}, {"samples", static_cast<double>(n)}};
  r.parameters = "method=biorank\nform=sqrt(DCV/CCV) (Rhule 2013)\nscore=piecewise_linear\n" +
                 CanonicalOptions(o) + band.reference_text;
  SealParameters(&r);
  r.warnings = band.warnings;
  r.summary = fmt::format(
      "BioRank B = {:.3f} (response RMS distance from the mean in SDs) "
      "against the {}; score {:.3f} ({})",
      b,
      band.description,
      r.score,
      GradeOf(r.score));
  return r;
}

}  // namespace biofid::validation
