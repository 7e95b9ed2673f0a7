#include "pathpace/monotone.hpp"

#include <algorithm>
#include <cmath>

#include "pathpace/errors.hpp"
#include "pathpace/knots.hpp"
#include "pathpace/names.hpp"

namespace pathpace {

MonotoneMethod parse_monotone_method(const std::string& name) {
  return parse_named(name, kMonotoneMethodNames, "monotone method");
}

namespace {

double sign(double x) { return (x > 0.0) - (x < 0.0); }

// End tangent from the end interval h0 / slope s0 and the next one (h1, s1), per the header.
double steffen_end(double h0, double h1, double s0, double s1) {
  const double p = s0 * (1.0 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1);
  if (p * s0 <= 0.0) return 0.0;
  if (std::abs(p) > 2.0 * std::abs(s0)) return 2.0 * s0;
  return p;
}

double pchip_end(double h0, double h1, double s0, double s1) {
  const double d = ((2.0 * h0 + h1) * s0 - h0 * s1) / (h0 + h1);
  if (sign(d) != sign(s0)) return 0.0;
  if (sign(s0) != sign(s1) && std::abs(d) > 3.0 * std::abs(s0)) return 3.0 * s0;
  return d;
}

}  // namespace

std::vector<double> monotone_tangents(const std::vector<double>& values, const std::vector<double>& times,
                                      MonotoneMethod method) {
  const std::size_t n = values.size();
  std::vector<double> h(n - 1), s(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = times[i + 1] - times[i];
    s[i] = (values[i + 1] - values[i]) / h[i];
  }
  std::vector<double> m(n, 0.0);
  if (n == 2) {
    m[0] = m[1] = s[0];
    return m;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double s0 = s[i - 1], s1 = s[i], h0 = h[i - 1], h1 = h[i];
    if (method == MonotoneMethod::Steffen) {
      const double parabola = (s0 * h1 + s1 * h0) / (h0 + h1);
      m[i] = (sign(s0) + sign(s1)) * std::min({std::abs(s0), std::abs(s1), 0.5 * std::abs(parabola)});
    } else if (s0 * s1 > 0.0) {
      const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
      m[i] = (w1 + w2) / (w1 / s0 + w2 / s1);
    }  // else a local extremum or a flat side: m_i = 0
  }
  const auto end = method == MonotoneMethod::Steffen ? steffen_end : pchip_end;
  m[0] = end(h[0], h[1], s[0], s[1]);
  m[n - 1] = end(h[n - 2], h[n - 3], s[n - 2], s[n - 3]);  // mirrored: the same three-point formula
  return m;
}

PiecewiseCubic monotone_cubic(const std::vector<Point>& values, int dimension, const std::vector<double>& times,
                              MonotoneMethod method) {
  require_dimension(dimension);
  if (dimension != 1)
    fail("monotone cubic interpolation takes 1-D values (one channel, e.g. an F-curve), got points of dimension ",
         dimension, "; interpolate each channel separately");
  require_point_count(values.size(), 2, "a monotone cubic");
  require_finite_points(values, dimension, "values");
  const std::vector<double> knots = checked_times(times, values.size(), false);
  std::vector<double> y(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) y[i] = values[i].x;
  const std::vector<double> m = monotone_tangents(y, knots, method);
  std::vector<Point> tangents(m.size(), Point(0.0));
  for (std::size_t i = 0; i < m.size(); ++i) tangents[i].x = m[i];
  return PiecewiseCubic::from_hermite(knots, values, tangents, 1, false);
}

}  // namespace pathpace
