// Natural cubic splines: C2 interpolation through every point, one global tridiagonal solve.
//
// Unknowns are the tangents m_i = P'(t_i); each segment is then the Hermite cubic of its
// end points and tangents. Continuity of P'' at interior knot i (h_i = t_{i+1} - t_i,
// d_i = (p_{i+1} - p_i) / h_i) gives the tridiagonal rows
//
//   m_{i-1} / h_{i-1} + 2 (1/h_{i-1} + 1/h_i) m_i + m_{i+1} / h_i = 3 (d_{i-1} / h_{i-1} + d_i / h_i)
//
// End conditions:
//   natural  P''(t_0) = P''(t_n) = 0 (the notes):  2 m_0 + m_1 = 3 d_0,  m_{n-1} + 2 m_n = 3 d_{n-1}
//   clamped  m_0 and m_n given
//   closed   the rows wrap around (cyclic tridiagonal), the curve is periodic in P, P', P''
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pathpace/cubic.hpp"
#include "pathpace/names.hpp"

namespace pathpace {

enum class EndCondition {
  Natural,   // zero second derivative at both ends
  Clamped,   // given first derivatives at both ends
  NotAKnot,  // third derivative continuous at the second and second-to-last knots
};

// The option names, in this order everywhere (exported to Python as option_names["end_condition"]).
inline constexpr Named<EndCondition> kEndConditionNames[] = {
    {EndCondition::Natural, "natural"}, {EndCondition::Clamped, "clamped"}, {EndCondition::NotAKnot, "not_a_knot"}};

// Parses "natural" / "clamped" / "not_a_knot"; throws naming the unknown value.
EndCondition parse_end_condition(const std::string& name);

struct NaturalCubicOptions {
  EndCondition end = EndCondition::Natural;
  std::optional<Point> start_tangent;  // required for Clamped (dP/dt at the first knot); else it throws
  std::optional<Point> end_tangent;    // required for Clamped (dP/dt at the last knot); else it throws
  bool closed = false;                 // periodic; with Clamped it throws (a closed spline has no ends)
};

// Knots: explicit times, or uniform 0, 1, ..., n (closed: one more) when none are given.
PiecewiseCubic natural_cubic(const std::vector<Point>& points, int dimension,
                             const std::optional<std::vector<double>>& times, const NaturalCubicOptions& options = {});

}  // namespace pathpace
