// Catmull-Rom splines (uniform, centripetal, chordal or explicit knot times), with the
// Cardinal tension as a tangent scale.
//
// The tangent at knot i is the derivative at t_i of the Barry-Goldman pyramid through
// p_{i-1}, p_i, p_{i+1} (Barry & Goldman 1988; Yuksel, Schaefer & Keyser 2011):
//
//   m_i = (p_i - p_{i-1}) / (t_i - t_{i-1}) - (p_{i+1} - p_{i-1}) / (t_{i+1} - t_{i-1})
//         + (p_{i+1} - p_i) / (t_{i+1} - t_i)
//
// With uniform knots this is (p_{i+1} - p_{i-1}) / 2, and each segment is the notes' matrix form
//   P(u) = [u^3 u^2 u 1] * 1/2 [[-1 3 -3 1] [2 -5 4 -1] [-1 0 1 0] [0 2 0 0]] * [p_{k-1} p_k p_{k+1} p_{k+2}]^T.
// Open ends use natural end tangents (second derivative zero at the end point):
//   m_0 = (3 (p_1 - p_0) / h_0 - m_1) / 2,    m_n = (3 (p_n - p_{n-1}) / h_{n-1} - m_{n-1}) / 2.
// Cardinal splines scale every interior tangent by (1 - tension).
#pragma once

#include <optional>
#include <vector>

#include "pathpace/cubic.hpp"

namespace pathpace {

struct CatmullRomOptions {
  // Knot exponent when no times are given: 0 uniform, 0.5 centripetal, 1 chordal; not given:
  // kDefaultAlpha (0.5). Given together with times it throws.
  std::optional<double> alpha;
  // Cardinal tension: tangents scaled by (1 - tension); 0 is Catmull-Rom; in [-1, 1]
  // (kShapeParameterLimit, limits.hpp).
  double tension = 0.0;
  bool closed = false;  // cyclic curve through all points and back to the first
};

// Natural end tangent at an open end: the tangent m_end that makes the second derivative zero
// at the end point of a Hermite segment of length h whose other end has tangent m_other.
// `chord` is p_last - p_first of that segment, oriented along the curve.
Point natural_end_tangent(const Point& chord, double h, const Point& m_other);

// Interior Barry-Goldman tangent at p_i from its neighbours and their knot times.
Point barry_goldman_tangent(const Point& p_prev, const Point& p, const Point& p_next, double t_prev, double t,
                            double t_next);

// Tangents (dP/dt) of a Catmull-Rom curve at its knots, before any tension scaling.
// Open: one per point, ends natural; closed: one per point, cyclic neighbours.
std::vector<Point> catmull_rom_tangents(const std::vector<Point>& points, const std::vector<double>& knots,
                                        bool closed);

PiecewiseCubic catmull_rom(const std::vector<Point>& points, int dimension,
                           const std::optional<std::vector<double>>& times, const CatmullRomOptions& options = {});

}  // namespace pathpace
