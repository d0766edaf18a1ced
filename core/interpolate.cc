#include "core/interpolate.h"

#include <algorithm>

namespace biofid {

double InterpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  if (xq <= x.front()) return y.front();
  if (xq >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), xq);
  const size_t i = static_cast<size_t>(it - x.begin());
  const double s = (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + s * (y[i] - y[i - 1]);
}

std::vector<double> Linspace(double a, double b, size_t n) {
  std::vector<double> out(n);
  if (n == 1) {
    out[0] = a;
    return out;
  }
  for (size_t i = 0; i < n; ++i)
    out[i] = a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
  out[n - 1] = b;  // a + (b - a) can miss b by an ulp, and callers sample at b (as numpy does)
  return out;
}

}  // namespace biofid
