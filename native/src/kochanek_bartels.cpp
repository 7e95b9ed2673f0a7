#include "pathpace/kochanek_bartels.hpp"

#include "pathpace/catmull_rom.hpp"
#include "pathpace/errors.hpp"
#include "pathpace/hermite.hpp"
#include "pathpace/knots.hpp"
#include "pathpace/limits.hpp"

namespace pathpace {

namespace {

// A TCB parameter given once for all keys or once per key, expanded to one value per key.
std::vector<double> per_key(const std::vector<double>& values, std::size_t point_count, const char* name) {
  if (values.size() != 1 && values.size() != point_count)
    fail(name, " must be one value or one per point (", point_count, "), got ", values.size(), " values");
  for (std::size_t i = 0; i < values.size(); ++i)
    require_shape_parameter(values[i], name, values.size() == 1 ? -1 : static_cast<long>(i));
  return values.size() == 1 ? std::vector<double>(point_count, values[0]) : values;
}

// The header's m^in and m^out at a key from its neighbours and their knot times.
void tcb_tangents(const Point& p_prev, const Point& p, const Point& p_next, double t_prev, double t, double t_next,
                  double tension, double continuity, double bias, Point& incoming, Point& outgoing) {
  const double h_in = t - t_prev, h_out = t_next - t;
  const Point weighted_in = (h_out / (h_in + h_out)) * ((p - p_prev) / h_in);   // w_in v_in
  const Point weighted_out = (h_in / (h_in + h_out)) * ((p_next - p) / h_out);  // w_out v_out
  const double scale = 1.0 - tension;
  outgoing =
      scale * ((1.0 + bias) * (1.0 + continuity) * weighted_in + (1.0 - bias) * (1.0 - continuity) * weighted_out);
  incoming =
      scale * ((1.0 + bias) * (1.0 - continuity) * weighted_in + (1.0 - bias) * (1.0 + continuity) * weighted_out);
}

}  // namespace

OneSidedTangents kochanek_bartels_tangents(const std::vector<Point>& points, const std::vector<double>& knots,
                                           const std::vector<double>& tension, const std::vector<double>& continuity,
                                           const std::vector<double>& bias, bool closed) {
  const std::size_t n = points.size();
  OneSidedTangents m{std::vector<Point>(n, Point(0.0)), std::vector<Point>(n, Point(0.0))};
  if (!closed && n == 2) {  // one segment with both ends natural: the straight line
    const Point slope = (points[1] - points[0]) / (knots[1] - knots[0]);
    m.incoming = m.outgoing = {slope, slope};
    return m;
  }
  // Closed: every key, the neighbours across the seam included; open: the interior keys.
  for (std::size_t i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const KeyNeighbours k = key_neighbours(knots, n, i, closed);
    tcb_tangents(points[k.previous], points[i], points[k.next], k.t_previous, knots[i], k.t_next, tension[i],
                 continuity[i], bias[i], m.incoming[i], m.outgoing[i]);
  }
  if (closed) return m;
  // Natural ends against the tangent that the end segment actually uses at its other key.
  m.outgoing[0] = m.incoming[0] = natural_end_tangent(points[1] - points[0], knots[1] - knots[0], m.incoming[1]);
  m.incoming[n - 1] = m.outgoing[n - 1] =
      natural_end_tangent(points[n - 1] - points[n - 2], knots[n - 1] - knots[n - 2], m.outgoing[n - 2]);
  return m;
}

PiecewiseCubic kochanek_bartels(const std::vector<Point>& points, int dimension,
                                const std::optional<std::vector<double>>& times,
                                const KochanekBartelsOptions& options) {
  require_dimension(dimension);
  require_point_count(points.size(), options.closed ? 3 : 2,
                      options.closed ? "a closed Kochanek-Bartels curve" : "a Kochanek-Bartels curve");
  require_finite_points(points, dimension, "points");
  const std::size_t n = points.size();
  const std::vector<double> tension = per_key(options.tension, n, "tension");
  const std::vector<double> continuity = per_key(options.continuity, n, "continuity");
  const std::vector<double> bias = per_key(options.bias, n, "bias");
  const std::vector<double> knots = resolve_knots(points, times, options.alpha, options.closed);
  const OneSidedTangents m = kochanek_bartels_tangents(points, knots, tension, continuity, bias, options.closed);
  return hermite_one_sided(knots, points, m.incoming, m.outgoing, dimension, options.closed);
}

}  // namespace pathpace
