#include "pathpace/hermite.hpp"

#include "pathpace/errors.hpp"
#include "pathpace/knots.hpp"

namespace pathpace {

PiecewiseCubic hermite(const std::vector<Point>& points, const std::vector<Point>& tangents, int dimension,
                       const std::optional<std::vector<double>>& times, bool closed) {
  require_dimension(dimension);
  require_point_count(points.size(), 2, closed ? "a closed Hermite curve" : "a Hermite curve");
  if (tangents.size() != points.size())
    fail("a Hermite curve needs one tangent per point: ", points.size(), " points, got ", tangents.size(), " tangents");
  require_finite_points(points, dimension, "points");
  require_finite_points(tangents, dimension, "tangents");
  const std::size_t n = points.size();
  const std::vector<double> knots = times ? checked_times(*times, n, closed) : uniform_knots(closed ? n : n - 1);
  return PiecewiseCubic::from_hermite(knots, points, tangents, dimension, closed);
}

PiecewiseCubic hermite_one_sided(const std::vector<double>& knots, const std::vector<Point>& points,
                                 const std::vector<Point>& incoming, const std::vector<Point>& outgoing, int dimension,
                                 bool closed) {
  const std::size_t segment_count = knots.size() - 1;
  const std::size_t expected = closed ? segment_count : segment_count + 1;
  if (knots.size() < 2 || points.size() != expected || incoming.size() != expected || outgoing.size() != expected)
    fail("one-sided Hermite data mismatch: ", knots.size(), " knots, ", points.size(), " points, ", incoming.size(),
         " incoming and ", outgoing.size(), " outgoing tangents (", closed ? "closed" : "open", ")");
  std::vector<CubicSegment> segments(segment_count);
  for (std::size_t k = 0; k < segment_count; ++k) {
    const std::size_t next = (k + 1) % points.size();
    segments[k] = hermite_segment(points[k], outgoing[k], points[next], incoming[next], knots[k + 1] - knots[k]);
  }
  return PiecewiseCubic(knots, std::move(segments), dimension, closed);
}

}  // namespace pathpace
