// Kochanek-Bartels (TCB) splines: Catmull-Rom with tension T, continuity C and bias B per key
// (Kochanek & Bartels, "Interpolating Splines with Local Tension, Continuity, and Bias Control",
// SIGGRAPH 1984).
//
// At an interior key i with one-sided chord slopes (units per unit of t)
//   v_in = (p_i - p_{i-1}) / h_{i-1},   v_out = (p_{i+1} - p_i) / h_i,   h_j = t_{j+1} - t_j,
// and the Barry-Goldman weights w_in = h_i / (h_{i-1} + h_i), w_out = h_{i-1} / (h_{i-1} + h_i),
// the tangent leaving p_i (start of segment i) and the one arriving at p_i (end of segment i-1) are
//
//   m_i^out = (1 - T)[(1 + B)(1 + C) w_in v_in + (1 - B)(1 - C) w_out v_out]
//   m_i^in  = (1 - T)[(1 + B)(1 - C) w_in v_in + (1 - B)(1 + C) w_out v_out]
//
// With uniform knots (w = 1/2) these are the paper's tangents (eqs. 8 and 9, as splines-py and
// TCB tools use them): arriving (1-T)(1-C)(1+B)/2 (p_i - p_{i-1}) + (1-T)(1+C)(1-B)/2 (p_{i+1} - p_i),
// leaving (1-T)(1+C)(1+B)/2 (p_i - p_{i-1}) + (1-T)(1-C)(1-B)/2 (p_{i+1} - p_i). C = -1 makes each
// side of a key follow its own chord, so every segment is straight ("box corners"); the rotation
// splines (rotation.hpp) use the same signs. For uneven knots the paper rescales TS_i, TD_i by 2 h_i / (h_{i-1} + h_i)
// and 2 h_{i-1} / (h_{i-1} + h_i) (its eq. 12), which at T = C = B = 0 gives the chord average (p_{i+1} - p_{i-1}) /
// (t_{i+1} - t_{i-1}). PathPace keeps the paper's TCB factors but weights the one-sided slopes like Barry-Goldman, so
// that T = C = B = 0 is exactly this project's Catmull-Rom tangent (barry_goldman_tangent = w_in v_in + w_out v_out,
// the derivative at t_i of the parabola through the three keys) for every knot sequence.
//
// T = C = 0 with any B keeps m^in = m^out (C1); C != 0 breaks the tangent (C0 corner); T = 1 gives
// zero tangents. Usual ranges are [-1, 1]; any finite value is accepted.
// Open ends are natural (zero second derivative, as Catmull-Rom), so the parameters of the first
// and last key of an open curve are unused; closed curves use cyclic neighbours.
#pragma once

#include <optional>
#include <vector>

#include "pathpace/cubic.hpp"

namespace pathpace {

struct KochanekBartelsOptions {
  // One value for every key, or one per point (N values); each in [-1, 1] (kShapeParameterLimit,
  // limits.hpp: Kochanek & Bartels' domain; tension 1 gives zero tangents, beyond it they reverse).
  std::vector<double> tension{0.0};
  std::vector<double> continuity{0.0};
  std::vector<double> bias{0.0};
  // Knot exponent when no times are given (0 uniform, 0.5 centripetal, 1 chordal); not given:
  // kDefaultAlpha (0.5). Given together with times it throws.
  std::optional<double> alpha;
  bool closed = false;  // cyclic curve through all points and back to the first
};

// Both one-sided tangents (dP/dt) at every key, one entry per point.
struct OneSidedTangents {
  std::vector<Point> incoming;  // derivative arriving at the key (end of the segment before it)
  std::vector<Point> outgoing;  // derivative leaving the key (start of the segment after it)
};

// The tangents of the formulas above for validated knots (open: N, closed: N + 1) and
// per-point parameter vectors of N values each; open ends natural.
OneSidedTangents kochanek_bartels_tangents(const std::vector<Point>& points, const std::vector<double>& knots,
                                           const std::vector<double>& tension, const std::vector<double>& continuity,
                                           const std::vector<double>& bias, bool closed);

// Knots: times (N, or N + 1 when closed), else from alpha like catmull_rom. At least 2 points
// (closed: 3).
PiecewiseCubic kochanek_bartels(const std::vector<Point>& points, int dimension,
                                const std::optional<std::vector<double>>& times,
                                const KochanekBartelsOptions& options = {});

}  // namespace pathpace
