// Hermite interpolation with given slopes (the notes: "Hermite Interpolation ... Segments are
// local. First order continuity. Slopes at control points are required").
//
// Segment k joins (p_k, m_k) at t_k to (p_{k+1}, m_{k+1}) at t_{k+1}; with h_k = t_{k+1} - t_k,
// u = (t - t_k) / h_k and tangents m in units per unit of t (dP/dt):
//
//   P(u) = (2u^3 - 3u^2 + 1) p_k + (u^3 - 2u^2 + u) h_k m_k + (-2u^3 + 3u^2) p_{k+1} + (u^3 - u^2) h_k m_{k+1}
//
// (the cubic Hermite basis; Foley, van Dam et al., Computer Graphics 2nd ed., section 11.2.1).
// Tangents scale by h_k because dP/du = h_k dP/dt.
#pragma once

#include <optional>
#include <vector>

#include "pathpace/cubic.hpp"

namespace pathpace {

// C1 curve through points[i] at knot i with derivative tangents[i] there. Knots: times (N, or
// N + 1 when closed: the last is when the curve is back at points[0]), else uniform 0, 1, ...
// Needs at least 2 points (closed: 2, the loop out along one segment and back along the other).
PiecewiseCubic hermite(const std::vector<Point>& points, const std::vector<Point>& tangents, int dimension,
                       const std::optional<std::vector<double>>& times = std::nullopt, bool closed = false);

// Hermite data with one-sided tangents: segment k leaves points[k] with outgoing[k] and arrives
// at points[k+1] with incoming[k+1], so the curve is C0 where incoming[i] != outgoing[i]
// (Kochanek-Bartels continuity). Same sizes as PiecewiseCubic::from_hermite (open: one entry per
// knot; closed: one per point, segment S-1 ends at points[0]); incoming[0] and outgoing[N-1]
// of an open curve are unused. Internal sizes are checked; the values are the caller's to validate.
PiecewiseCubic hermite_one_sided(const std::vector<double>& knots, const std::vector<Point>& points,
                                 const std::vector<Point>& incoming, const std::vector<Point>& outgoing, int dimension,
                                 bool closed);

}  // namespace pathpace
