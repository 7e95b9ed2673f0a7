#include "pathpace/knots.hpp"

#include <cmath>
#include <glm/geometric.hpp>

#include "pathpace/errors.hpp"
#include "pathpace/norms.hpp"

namespace pathpace {

std::vector<double> knots_from_alpha(const std::vector<Point>& points, double alpha, bool closed) {
  if (!std::isfinite(alpha) || alpha < 0.0 || alpha > 1.0) fail("alpha must be in [0, 1], got ", alpha);
  const std::size_t n = points.size();
  const std::size_t intervals = closed ? n : n - 1;
  std::vector<double> knots(intervals + 1, 0.0);
  for (std::size_t i = 0; i < intervals; ++i) {
    const std::size_t j = (i + 1) % n;
    const double chord = scaled_length(points[j] - points[i]);  // no underflow at 1e-160, no overflow at 1e160
    if (alpha > 0.0 && !std::isfinite(chord))
      fail("points[", i, "] and points[", j, "] are too far apart for double precision (their difference overflows)");
    if (alpha > 0.0 && chord == 0.0)
      fail("points[", i, "] and points[", j, "] are equal; with alpha = ", alpha,
           " repeated consecutive points give a zero-length knot interval (remove the repeat or use alpha = 0)");
    knots[i + 1] = knots[i] + (alpha == 0.0 ? 1.0 : std::pow(chord, alpha));
  }
  return knots;
}

std::vector<double> checked_times(const std::vector<double>& times, std::size_t point_count, bool closed) {
  const std::size_t expected = closed ? point_count + 1 : point_count;
  if (times.size() != expected)
    fail("times must have ", expected, " entries for ", point_count, " points",
         closed ? " on a closed curve (one more: the time back at the first point)" : "", ", got ", times.size());
  require_strictly_increasing(times, "times");
  return times;
}

std::vector<double> uniform_knots(std::size_t segments) {
  std::vector<double> knots(segments + 1);
  for (std::size_t i = 0; i <= segments; ++i) knots[i] = static_cast<double>(i);
  return knots;
}

KeyNeighbours key_neighbours(const std::vector<double>& knots, std::size_t point_count, std::size_t i, bool closed) {
  if (!closed) return {i - 1, i + 1, knots[i - 1], knots[i + 1]};
  const std::size_t n = point_count;
  const double period = knots[n] - knots[0];
  return {(i + n - 1) % n, (i + 1) % n, i == 0 ? knots[n - 1] - period : knots[i - 1], knots[i + 1]};
}

std::vector<double> resolve_knots(const std::vector<Point>& points, const std::optional<std::vector<double>>& times,
                                  std::optional<double> alpha, bool closed) {
  if (times && alpha)
    fail("alpha sets the knots only when no times are given; got alpha = ", *alpha,
         " together with times (pass one or the other)");
  return times ? checked_times(*times, points.size(), closed)
               : knots_from_alpha(points, alpha.value_or(kDefaultAlpha), closed);
}

}  // namespace pathpace
