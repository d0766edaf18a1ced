#include "validation/ratings/rating.h"

#include "core/hash.h"

namespace biofid::validation {

const char* GradeOf(double score) {
  if (score > 0.94) return "excellent";
  if (score > 0.80) return "good";
  if (score > 0.58) return "fair";
  return "poor";
}

void SealParameters(RatingResult* r) { r->parameters_hash = HashHex(r->parameters); }

bool IsCountSubScore(const std::string& name) {
  for (const char* count :
       {"samples", "shift_samples", "dtw_path_length", "arc_samples", "specimens"}) {
    if (name == count) return true;
  }
  return false;
}

}  // namespace biofid::validation
