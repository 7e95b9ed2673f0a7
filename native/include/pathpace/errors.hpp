// Input validation shared by every builder: one place that turns bad input into a
// std::invalid_argument whose message quotes the offending value. pybind11 maps
// std::invalid_argument to Python's ValueError without a custom translator.
#pragma once

#include <cmath>
#include <glm/vec4.hpp>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pathpace {

// Formats doubles with full round-trip precision so a message shows exactly what was passed.
inline std::string format_number(double value) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
  return out.str();
}

template <typename... Parts>
[[noreturn]] void fail(const Parts&... parts) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  (out << ... << parts);
  throw std::invalid_argument(out.str());
}

inline void require_finite(double value, const char* name) {
  if (!std::isfinite(value)) fail(name, " must be finite, got ", value);
}

// Every coordinate of every point must be finite: NaN and Inf poison a whole spline.
inline void require_finite_points(const std::vector<glm::dvec4>& points, int dimension, const char* name) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int d = 0; d < dimension; ++d)
      if (!std::isfinite(points[i][d])) fail(name, "[", i, "][", d, "] must be finite, got ", points[i][d]);
}

inline void require_dimension(int dimension) {
  if (dimension < 1 || dimension > 4) fail("point dimension must be 1 to 4, got ", dimension);
}

inline void require_point_count(std::size_t count, std::size_t minimum, const char* what) {
  if (count < minimum) fail(what, " needs at least ", minimum, " points, got ", count);
}

// Knot times must be finite and increase strictly (a zero-length interval has no cubic).
inline void require_strictly_increasing(const std::vector<double>& times, const char* name) {
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i])) fail(name, "[", i, "] must be finite, got ", times[i]);
    if (i > 0 && !(times[i] > times[i - 1]))
      fail(name, " must increase strictly: ", name, "[", i, "] = ", times[i], " after ", name, "[", i - 1,
           "] = ", times[i - 1]);
  }
}

}  // namespace pathpace
