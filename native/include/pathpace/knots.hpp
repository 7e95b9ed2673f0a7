// Knot sequences shared by the interpolating builders.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pathpace/cubic.hpp"

namespace pathpace {

// Barry-Goldman / centripetal parametrization: t_0 = 0, t_{i+1} = t_i + |p_{i+1} - p_i|^alpha.
// alpha = 0 uniform (t_i = i), 0.5 centripetal, 1 chordal. Closed curves get one more
// interval, from the last point back to the first. With alpha > 0, repeated consecutive
// points would give a zero-length interval and are rejected, naming the pair.
std::vector<double> knots_from_alpha(const std::vector<Point>& points, double alpha, bool closed);

// Shortest knot interval accepted, absolute: curves divide by it (the rate of a half turn is
// 2 pi / h, a derivative is dP/du / h), and above 1e-300 such quotients stay finite with eight
// orders of magnitude to spare, while subnormal intervals (below 2.2e-308) have lost precision too.
inline constexpr double kMinKnotInterval = 1e-300;

// Shortest knot interval accepted relative to its knots' magnitude: within an interval of
// 1e-12 |t| the parameter u = (t - t_k) / h is resolved only to eps / 1e-12 = 2.2e-4 of the
// segment (about 4500 distinct values); below it evaluation inside the segment is rounding noise
// and keys are missed (5e-324-spaced knots put a key 90 degrees off).
inline constexpr double kMinKnotIntervalRatio = 1e-12;

// Why the interval [a, b] (a < b) is too short under the two limits above, or "" when it is not.
std::string unresolvable_interval(double a, double b);

// Times finite, strictly increasing, every interval at least kMinKnotInterval and
// kMinKnotIntervalRatio of its knots' magnitude, and the whole span finite; throws naming the
// interval (`name`[i] - `name`[i-1]) and its value.
void require_resolvable_times(const std::vector<double>& times, const char* name);

// Explicit knot times for `point_count` points: open curves need one time per point; closed
// curves one more, the time at which the curve is back at the first point. Validated by
// require_resolvable_times.
std::vector<double> checked_times(const std::vector<double>& times, std::size_t point_count, bool closed);

// Uniform knots 0, 1, ..., segments: the default parametrization of every builder without times.
std::vector<double> uniform_knots(std::size_t segments);

// alpha when neither times nor alpha are given: centripetal (no cusps or self-intersections
// within a segment, Yuksel, Schaefer & Keyser 2011).
inline constexpr double kDefaultAlpha = 0.5;

// Either of the above: explicit times when given, else the alpha parametrization (kDefaultAlpha
// when alpha is not given). alpha and times together throw: times fix the knots, so an alpha
// would be silently ignored.
std::vector<double> resolve_knots(const std::vector<Point>& points, const std::optional<std::vector<double>>& times,
                                  std::optional<double> alpha, bool closed);

// The neighbours of key i among point_count keys and their knot times, for the three-point
// tangent rules (Catmull-Rom, Kochanek-Bartels). Open curves: interior keys, i - 1 and i + 1.
// Closed curves (knots of point_count + 1 entries): the neighbour across the seam is the other
// end's key, its time shifted by the period t_n - t_0, so the rule sees one continuous curve.
struct KeyNeighbours {
  std::size_t previous, next;
  double t_previous, t_next;
};
KeyNeighbours key_neighbours(const std::vector<double>& knots, std::size_t point_count, std::size_t i, bool closed);

}  // namespace pathpace
