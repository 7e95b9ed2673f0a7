// Monotone cubic interpolation of 1-D keys (an F-curve channel): C1, through every key, and
// never overshooting: on each segment the curve stays between the two key values, so it is
// monotone wherever the data are and has its local extrema only at keys.
//
// Each segment is the Hermite cubic of its keys with tangents m_i limited against the chord
// slopes s_i = (y_{i+1} - y_i) / h_i, h_i = t_{i+1} - t_i. A Hermite segment with slope s != 0 is
// monotone when alpha = m_k / s and beta = m_{k+1} / s lie in [0, 3] (Fritsch & Carlson,
// SIAM J. Numer. Anal. 17, 1980, the square sufficient region); both methods stay inside it.
//
// steffen (Steffen, Astron. Astrophys. 239, 443-450, 1990, eqs. 11, 26, 27):
//   p_i = (s_{i-1} h_i + s_i h_{i-1}) / (h_{i-1} + h_i)        (the parabola's slope at t_i)
//   m_i = (sign s_{i-1} + sign s_i) min(|s_{i-1}|, |s_i|, |p_i| / 2)      -> alpha, beta in [0, 2]
//   ends: p_0 = s_0 (1 + h_0 / (h_0 + h_1)) - s_1 h_0 / (h_0 + h_1);
//         m_0 = 0 if p_0 s_0 <= 0, 2 s_0 if |p_0| > 2 |s_0|, else p_0 (mirrored at the last key).
// pchip (Fritsch & Butland, SIAM J. Sci. Stat. Comput. 5, 1984; as MATLAB pchip and
// scipy.interpolate.PchipInterpolator):
//   m_i = 0 if s_{i-1} s_i <= 0, else the weighted harmonic mean
//   (w_1 + w_2) / m_i = w_1 / s_{i-1} + w_2 / s_i,   w_1 = 2 h_i + h_{i-1},  w_2 = h_i + 2 h_{i-1};
//   ends: d = ((2 h_0 + h_1) s_0 - h_0 s_1) / (h_0 + h_1); m_0 = 0 if sign d != sign s_0,
//         3 s_0 if sign s_0 != sign s_1 and |d| > 3 |s_0|, else d (Moler, Numerical Computing
//         with MATLAB, section 3.6).
// Two keys give the straight line with either method.
#pragma once

#include <string>
#include <vector>

#include "pathpace/cubic.hpp"
#include "pathpace/names.hpp"

namespace pathpace {

enum class MonotoneMethod {
  Steffen,  // tangents at most twice the smaller adjacent slope: tighter, a little flatter at keys
  Pchip,    // Fritsch-Butland harmonic mean: identical to scipy's PchipInterpolator
};

// The option names, in this order everywhere (exported to Python as option_names["monotone_method"]).
inline constexpr Named<MonotoneMethod> kMonotoneMethodNames[] = {{MonotoneMethod::Steffen, "steffen"},
                                                                 {MonotoneMethod::Pchip, "pchip"}};

// Parses "steffen" / "pchip"; throws naming the unknown value.
MonotoneMethod parse_monotone_method(const std::string& name);

// Tangents dy/dt at the keys for validated times (strictly increasing, one per value).
std::vector<double> monotone_tangents(const std::vector<double>& values, const std::vector<double>& times,
                                      MonotoneMethod method);

// values: N >= 2 points of dimension 1 (a single channel; other dimensions are rejected),
// times: N strictly increasing key times (required: monotonicity is a statement in t).
PiecewiseCubic monotone_cubic(const std::vector<Point>& values, int dimension, const std::vector<double>& times,
                              MonotoneMethod method = MonotoneMethod::Steffen);

}  // namespace pathpace
