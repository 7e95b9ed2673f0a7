#include "pathpace/catmull_rom.hpp"

#include <cmath>

#include "pathpace/errors.hpp"
#include "pathpace/knots.hpp"
#include "pathpace/limits.hpp"

namespace pathpace {

Point natural_end_tangent(const Point& chord, double h, const Point& m_other) {
  // From c2 = 0 (start) or 2 c2 + 6 c3 = 0 (end) of the Hermite segment: 2 m_end + m_other = 3 chord / h.
  return (3.0 * chord / h - m_other) * 0.5;
}

Point barry_goldman_tangent(const Point& p_prev, const Point& p, const Point& p_next, double t_prev, double t,
                            double t_next) {
  return (p - p_prev) / (t - t_prev) - (p_next - p_prev) / (t_next - t_prev) + (p_next - p) / (t_next - t);
}

std::vector<Point> catmull_rom_tangents(const std::vector<Point>& points, const std::vector<double>& knots,
                                        bool closed) {
  const std::size_t n = points.size();
  std::vector<Point> tangents(n);
  if (!closed && n == 2) {  // a single segment with both ends natural is the straight line
    tangents[0] = tangents[1] = (points[1] - points[0]) / (knots[1] - knots[0]);
    return tangents;
  }
  // Closed: every key, the neighbours across the seam included; open: the interior keys.
  for (std::size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const KeyNeighbours k = key_neighbours(knots, n, i, closed);
    tangents[i] =
        barry_goldman_tangent(points[k.previous], points[i], points[k.next], k.t_previous, knots[i], k.t_next);
  }
  return tangents;
}

PiecewiseCubic catmull_rom(const std::vector<Point>& points, int dimension,
                           const std::optional<std::vector<double>>& times, const CatmullRomOptions& options) {
  require_dimension(dimension);
  require_point_count(points.size(), options.closed ? 3 : 2,
                      options.closed ? "a closed Catmull-Rom curve" : "a Catmull-Rom curve");
  require_finite_points(points, dimension, "points");
  require_shape_parameter(options.tension, "tension");
  const std::vector<double> knots = resolve_knots(points, times, options.alpha, options.closed);
  std::vector<Point> tangents = catmull_rom_tangents(points, knots, options.closed);
  const double scale = 1.0 - options.tension;
  const std::size_t n = points.size();
  if (options.closed) {
    for (auto& m : tangents) m *= scale;
  } else if (n > 2) {
    for (std::size_t i = 1; i + 1 < n; ++i) tangents[i] *= scale;
    tangents[0] = natural_end_tangent(points[1] - points[0], knots[1] - knots[0], tangents[1]);
    tangents[n - 1] = natural_end_tangent(points[n - 1] - points[n - 2], knots[n - 1] - knots[n - 2], tangents[n - 2]);
  }
  return PiecewiseCubic::from_hermite(knots, points, tangents, dimension, options.closed);
}

}  // namespace pathpace
