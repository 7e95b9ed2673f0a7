#include "pathpace/bezier.hpp"

#include "pathpace/errors.hpp"
#include "pathpace/knots.hpp"
#include "pathpace/limits.hpp"

namespace pathpace {

PiecewiseCubic bezier_path(const std::vector<Point>& controls, int dimension,
                           const std::optional<std::vector<double>>& times, bool closed) {
  require_dimension(dimension);
  const std::size_t n = controls.size();
  if (closed) {
    if (n < 3 || n % 3 != 0)
      fail(
          "a closed Bezier path needs 3k control points (anchor, right handle, left handle, ...; the last is the "
          "first anchor's left handle), k >= 1, got ",
          n);
  } else if (n < 4 || n % 3 != 1) {
    fail(
        "an open Bezier path needs 3k + 1 control points (anchor, right handle, left handle, anchor, ...), "
        "k >= 1, got ",
        n);
  }
  require_finite_points(controls, dimension, "control_points");
  const std::size_t segment_count = closed ? n / 3 : (n - 1) / 3;
  if (times) {
    if (times->size() != segment_count + 1)
      fail("times must have ", segment_count + 1, " entries (one per anchor",
           closed ? ", plus the time back at the first" : "", ") for ", segment_count, " Bezier segments, got ",
           times->size());
    require_resolvable_times(*times, "times");
  }
  std::vector<double> knots = times ? *times : uniform_knots(segment_count);
  std::vector<CubicSegment> segments(segment_count);
  for (std::size_t j = 0; j < segment_count; ++j) {
    const std::size_t a = 3 * j;
    // The segment's end anchor; on a closed path the last segment returns to controls[0].
    const Point& end = controls[(a + 3) % n];
    segments[j] = bezier_segment(controls[a], controls[a + 1], controls[a + 2], end);
  }
  return PiecewiseCubic(std::move(knots), std::move(segments), dimension, closed);
}

namespace {

void require_bezier_arguments(const std::vector<Point>& controls, int derivative) {
  if (controls.empty()) fail("a Bezier curve needs at least 1 control point, got 0");
  if (controls.size() > kMaxBezierControlPoints)
    fail("a single Bezier curve takes at most ", kMaxBezierControlPoints, " control points (degree ",
         kMaxBezierControlPoints - 1, ": de Casteljau costs degree^2 / 2 per point), got ", controls.size(),
         "; use a Bezier path of cubic segments for long curves");
  if (derivative < 0) fail("derivative must be >= 0, got ", derivative);
}

// Controls of the derivative-th hodograph, scaled by n (n-1) ... (n-derivative+1); a single
// zero point when derivative exceeds the degree.
std::vector<Point> hodograph(std::vector<Point> controls, int derivative) {
  for (int d = 0; d < derivative; ++d) {
    const std::size_t degree = controls.size() - 1;
    if (degree == 0) return {Point(0.0)};
    for (std::size_t i = 0; i < degree; ++i)
      controls[i] = static_cast<double>(degree) * (controls[i + 1] - controls[i]);
    controls.pop_back();
  }
  return controls;
}

// de Casteljau: repeated linear interpolation b_i <- (1 - u) b_i + u b_{i+1}, in place.
Point de_casteljau(std::vector<Point>& work, const std::vector<Point>& controls, double u) {
  if (!std::isfinite(u)) fail("Bezier parameter u must be finite, got ", u);
  work = controls;
  for (std::size_t level = work.size() - 1; level > 0; --level)
    for (std::size_t i = 0; i < level; ++i) work[i] = (1.0 - u) * work[i] + u * work[i + 1];
  return work[0];
}

}  // namespace

Point bezier_point(const std::vector<Point>& controls, double u, int derivative) {
  require_bezier_arguments(controls, derivative);
  // All four components: unused ones are zero, and a NaN anywhere would poison every point.
  require_finite_points(controls, 4, "control_points");
  std::vector<Point> work;
  return de_casteljau(work, hodograph(controls, derivative), u);
}

void bezier_points(const std::vector<Point>& controls, int dimension, const double* u, std::size_t count,
                   int derivative, double* out) {
  require_dimension(dimension);
  require_bezier_arguments(controls, derivative);
  require_finite_points(controls, dimension, "control_points");
  const std::vector<Point> scaled = hodograph(controls, derivative);
  std::vector<Point> work;
  for (std::size_t i = 0; i < count; ++i) {
    const Point p = de_casteljau(work, scaled, u[i]);
    for (int d = 0; d < dimension; ++d) out[i * dimension + d] = p[d];
  }
}

}  // namespace pathpace
