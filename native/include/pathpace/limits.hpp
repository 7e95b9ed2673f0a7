// Hard limits on inputs: each bounds a cost or keeps a result finite, and each refusal names the
// limit and the value (so nothing can freeze Blender or write inf keys).
#pragma once

#include <cmath>
#include <cstddef>

#include "pathpace/errors.hpp"

namespace pathpace {

// Tension, continuity and bias (Kochanek-Bartels, Cardinal tension of Catmull-Rom, the rotation
// splines) lie in [-kShapeParameterLimit, kShapeParameterLimit]. [-1, 1] is Kochanek & Bartels'
// (1984) domain for continuity and bias: at +-1 one side's tangent is already zero or doubled.
// Tension scales both tangents by (1 - tension): 1 gives zero tangents (the sharpest useful
// corner), -1 doubles them (the widest useful overshoot); beyond 1 the tangents point backwards
// (a loop at every key), and large values only make huge handles (1e308 made inf ones).
inline constexpr double kShapeParameterLimit = 1.0;

// Most samples one bulk call may return (uniform arc-length samples, table entries): 10^7 doubles
// are 80 MB per coordinate, more than a whole Blender scene's animation needs, while 10^12 would
// first exhaust memory (MemoryError) after minutes of work.
inline constexpr std::size_t kMaxSamples = 10'000'000;

// Most control points of a single Bezier curve (degree 1024): de Casteljau costs degree^2 / 2
// operations per point (10^5 controls took 8-15 s for one point), and beyond a few dozen controls
// the Bernstein form is ill-conditioned anyway; long curves are Bezier *paths* of cubic segments.
inline constexpr std::size_t kMaxBezierControlPoints = 1025;

// A tension / continuity / bias value, finite and inside the limit above; `index` < 0 means one
// value for all keys.
inline void require_shape_parameter(double value, const char* name, long index = -1) {
  if (std::isfinite(value) && value >= -kShapeParameterLimit && value <= kShapeParameterLimit) return;
  if (index >= 0)
    fail(name, "[", index, "] must be in [", -kShapeParameterLimit, ", ", kShapeParameterLimit, "], got ", value);
  fail(name, " must be in [", -kShapeParameterLimit, ", ", kShapeParameterLimit, "], got ", value);
}

// A sample count within kMaxSamples.
inline void require_sample_count(std::size_t count, const char* what) {
  if (count > kMaxSamples)
    fail(what, " ", count, " exceeds the limit of ", kMaxSamples, " samples (", kMaxSamples * 8 / 1'000'000,
         " MB per coordinate)");
}

}  // namespace pathpace
