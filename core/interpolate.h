// Piecewise-linear interpolation on a sorted grid.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace biofid {

// y(xq) on the polyline (x, y); x strictly increasing, at least one point. Outside [x0, xn]
// the end value is held: callers that must not extrapolate cut their grids first.
double InterpolateLinear(const std::vector<double>& x, const std::vector<double>& y, double xq);

// y on every point of `xq` (sorted); O(n + m). Values of any scalar type (double, ceres::Jet):
// the weights depend only on the double grids, so the result is linear in y and differentiable.
template <class T>
std::vector<T> InterpolateLinearOnGrid(const std::vector<double>& x,
                                       const std::vector<T>& y,
                                       const std::vector<double>& xq) {
  std::vector<T> out(xq.size());
  std::size_t i = 1;
  for (std::size_t k = 0; k < xq.size(); ++k) {
    const double q = xq[k];
    if (q <= x.front()) {
      out[k] = y.front();
      continue;
    }
    if (q >= x.back()) {
      out[k] = y.back();
      continue;
    }
    while (i < x.size() - 1 && x[i] < q) ++i;
    if (x[i - 1] > q)
      i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin());
    const double s = (q - x[i - 1]) / (x[i] - x[i - 1]);
    out[k] = y[i - 1] + s * (y[i] - y[i - 1]);
  }
  return out;
}

inline std::vector<double> InterpolateLinear(const std::vector<double>& x,
                                             const std::vector<double>& y,
                                             const std::vector<double>& xq) {
  return InterpolateLinearOnGrid(x, y, xq);
}

// n points evenly spaced from a to b inclusive; the last is b exactly.
std::vector<double> Linspace(double a, double b, std::size_t n);

}  // namespace biofid
