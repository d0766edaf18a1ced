#include "validation/processing/time_origin.h"

#include <cmath>

#include <fmt/format.h>

namespace biofid::validation {

std::optional<double> OnsetTime(const std::vector<double>& time,
                                const std::vector<double>& value,
                                double threshold) {
  for (size_t i = 0; i < value.size() && i < time.size(); ++i) {
    if (std::abs(value[i]) < threshold) continue;
    if (i == 0) return time[0];
    const double a = std::abs(value[i - 1]), b = std::abs(value[i]);
    const double s = b > a ? (threshold - a) / (b - a) : 1.0;
    return time[i - 1] + s * (time[i] - time[i - 1]);
  }
  return std::nullopt;
}

void ShiftTime(double by, std::vector<double>* time) {
  for (double& t : *time) t += by;
}

std::string DescribeOrigin(const std::string& channel, const std::string& threshold) {
  return fmt::format("t = 0 where |{}| first reaches {}", channel, threshold);
}

}  // namespace biofid::validation
