#include "pathpace/bspline.hpp"

#include "pathpace/errors.hpp"
#include "pathpace/knots.hpp"

namespace pathpace {

PiecewiseCubic uniform_bspline(const std::vector<Point>& controls, int dimension, bool closed) {
  require_dimension(dimension);
  const std::size_t n = controls.size();
  require_point_count(n, closed ? 3 : 4, closed ? "a closed uniform cubic B-spline" : "an open uniform cubic B-spline");
  require_finite_points(controls, dimension, "control_points");
  const std::size_t segment_count = closed ? n : n - 3;
  std::vector<CubicSegment> segments(segment_count);
  for (std::size_t k = 0; k < segment_count; ++k) {
    // Window w_0..w_3; closed windows start one point earlier so that t = k sits near p_k.
    const std::size_t first = closed ? k + n - 1 : k;
    const Point& w0 = controls[first % n];
    const Point& w1 = controls[(first + 1) % n];
    const Point& w2 = controls[(first + 2) % n];
    const Point& w3 = controls[(first + 3) % n];
    // Rows of the basis matrix in the header, from the u^3 row (c3) down to the constant row (c0).
    CubicSegment& s = segments[k];
    s.c3 = (-w0 + 3.0 * w1 - 3.0 * w2 + w3) / 6.0;
    s.c2 = (3.0 * w0 - 6.0 * w1 + 3.0 * w2) / 6.0;
    s.c1 = (-3.0 * w0 + 3.0 * w2) / 6.0;
    s.c0 = (w0 + 4.0 * w1 + w2) / 6.0;
  }
  return PiecewiseCubic(uniform_knots(segment_count), std::move(segments), dimension, closed);
}

}  // namespace pathpace
