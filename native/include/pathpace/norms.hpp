// Scale-safe Euclidean norms: |v| for vectors whose squared entries would overflow (|v_i| above
// ~1e154) or underflow (below ~1e-154) in double precision.
//
// The vector is multiplied by 2^-e, e the binary exponent of its largest entry, which is exact in
// floating point (only the exponent changes); the norm of the scaled vector, whose largest entry
// lies in [0.5, 1), is computed as usual and multiplied back by 2^e. So |c v| = c |v| holds to a
// rounding unit for every representable scale c, and a curve at 1e-150 or 1e150 is measured with
// the same relative accuracy as at 1.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace pathpace {

// max_i |v_i| (NaN entries are skipped; an inf entry gives inf).
template <class Vector>
double largest_magnitude(const Vector& v) {
  double largest = 0.0;
  for (int i = 0; i < static_cast<int>(v.length()); ++i) largest = std::max(largest, std::abs(v[i]));
  return largest;
}

// The binary exponent e with largest in [2^(e-1), 2^e); 0 for zero or a non-finite value, so
// scaling by 2^-e is then the identity.
inline int binary_exponent(double largest) {
  if (!(largest > 0.0) || !std::isfinite(largest)) return 0;
  int exponent = 0;
  std::frexp(largest, &exponent);
  return exponent;
}

// The binary exponent of v's largest entry (see binary_exponent).
template <class Vector>
int scale_exponent(const Vector& v) {
  return binary_exponent(largest_magnitude(v));
}

// v * 2^exponent, exactly (each entry's exponent is shifted; entries that would become subnormal
// lose only bits far below the largest entry's rounding unit).
template <class Vector>
Vector scaled_by_power_of_two(Vector v, int exponent) {
  for (int i = 0; i < static_cast<int>(v.length()); ++i) v[i] = std::ldexp(v[i], exponent);
  return v;
}

// |v| without overflow or underflow in the squares (see above). Non-finite entries give inf / NaN.
template <class Vector>
double scaled_length(const Vector& v) {
  const int e = scale_exponent(v);
  if (e == 0) return glm::length(v);
  return std::ldexp(glm::length(scaled_by_power_of_two(v, -e)), e);
}

}  // namespace pathpace
