// Shared by every libFuzzer target: decodes the fuzzer's bytes into the inputs PathPace takes
// (doubles, sizes, option indices, points, times), and the checks a target makes on the result.
//
// Numbers: one selector byte picks a hostile value (NaN, +-inf, +-0, the largest and smallest
// doubles, 1e+-300, the scales of the known hangs 1e155 and 1e-158), a raw 8-byte bit pattern,
// the previous number again (coincident points, repeated times), or, most often, an ordinary
// value k / 64 with k a signed 16-bit integer (|x| < 512 in steps of 1/64), so the ordinary code
// paths get exercised as much as the hostile ones. An exhausted input reads as zeros.
//
// A target either gets a std::invalid_argument (a refusal, always fine) or must see the promised
// properties; a broken promise prints what was broken and aborts, which libFuzzer reports as a
// crash with the input that caused it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "pathpace/cubic.hpp"

namespace pathpace::fuzz {

// Largest point count a decoder builds: the targets test correctness, not the size limits (those
// are separate, named limits of the library with their own tests).
inline constexpr std::size_t kMaxPoints = 64;

// Largest sample count for bulk queries (sample_uniform, evaluate_many, tables).
inline constexpr std::size_t kMaxSamples = 512;

// Magnitude up to which a finite input must give finite results: squares of coordinates (lengths,
// dot products) stay far from overflow, and tiny values far above the subnormals. Inputs past it
// may be refused or give non-finite results; whether they are refused is tested elsewhere.
inline constexpr double kOrdinaryMagnitude = 1e100;

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool exhausted() const { return offset_ >= size_; }

  std::uint8_t byte() { return offset_ < size_ ? data_[offset_++] : 0; }

  bool flag() { return byte() & 1u; }

  // An index in [0, count) (count >= 1).
  std::size_t index(std::size_t count) { return byte() % count; }

  // A size in [minimum, maximum].
  std::size_t size(std::size_t minimum, std::size_t maximum) {
    const std::size_t raw = (static_cast<std::size_t>(byte()) << 8) | byte();
    return minimum + raw % (maximum - minimum + 1);
  }

  double number() {
    const std::uint8_t selector = byte() % 32;
    double value;
    switch (selector) {
      case 0:
        value = std::numeric_limits<double>::quiet_NaN();
        break;
      case 1:
        value = std::numeric_limits<double>::infinity();
        break;
      case 2:
        value = -std::numeric_limits<double>::infinity();
        break;
      case 3:
        value = 0.0;
        break;
      case 4:
        value = -0.0;
        break;
      case 5:
        value = std::numeric_limits<double>::max();
        break;
      case 6:
        value = -std::numeric_limits<double>::max();
        break;
      case 7:
        value = std::numeric_limits<double>::denorm_min();
        break;
      case 8:
        value = 1e-300;
        break;
      case 9:
        value = 1e300;
        break;
      case 10:
        value = 1e155;
        break;
      case 11:
        value = 1e-158;
        break;
      case 12: {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
        std::memcpy(&value, &bits, sizeof value);
        break;
      }
      case 13:
        value = previous_;
        break;
      default: {
        const auto raw = static_cast<std::int16_t>((static_cast<std::uint16_t>(byte()) << 8) | byte());
        value = static_cast<double>(raw) / 64.0;
      }
    }
    previous_ = value;
    return value;
  }

  // A point of `dimension` coordinates (the rest zero); now and then the previous point again.
  Point point(int dimension) {
    if (has_point_ && byte() % 8 == 0) return previous_point_;
    Point p(0.0);
    for (int d = 0; d < dimension; ++d) p[d] = number();
    previous_point_ = p;
    has_point_ = true;
    return p;
  }

  std::vector<Point> points(std::size_t count, int dimension) {
    std::vector<Point> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(point(dimension));
    return out;
  }

  // `count` times: mostly increasing (a start and positive gaps), sometimes arbitrary numbers,
  // so both the accepted and the refused orders are reached.
  std::vector<double> times(std::size_t count) {
    std::vector<double> out;
    const bool arbitrary = byte() % 4 == 0;
    double t = number();
    for (std::size_t i = 0; i < count; ++i) {
      out.push_back(t);
      t = arbitrary ? number() : t + std::fabs(number());
    }
    return out;
  }

  std::vector<double> numbers(std::size_t count) {
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(number());
    return out;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t offset_ = 0;
  double previous_ = 0.0;
  Point previous_point_{0.0};
  bool has_point_ = false;
};

// PATHPACE_FUZZ_TRACE=1 makes a target print the call it makes (run it on one input to get the
// reproduction of a finding in values).
inline bool tracing() {
  static const bool on = std::getenv("PATHPACE_FUZZ_TRACE") != nullptr;
  return on;
}

inline void trace(const char* label, double value) {
  if (tracing()) std::fprintf(stderr, "  %s = %.17g\n", label, value);
}

inline void trace(const char* label, const std::vector<double>& values) {
  if (!tracing()) return;
  std::fprintf(stderr, "  %s = [", label);
  for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(stderr, "%s%.17g", i ? ", " : "", values[i]);
  std::fprintf(stderr, "]\n");
}

inline void trace(const char* label, const std::optional<std::vector<double>>& values) {
  if (values)
    trace(label, *values);
  else if (tracing())
    std::fprintf(stderr, "  %s = none\n", label);
}

inline void trace(const char* label, const std::vector<Point>& points, int dimension) {
  if (!tracing()) return;
  std::fprintf(stderr, "  %s = [", label);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::fprintf(stderr, "%s[", i ? ", " : "");
    for (int d = 0; d < dimension; ++d) std::fprintf(stderr, "%s%.17g", d ? ", " : "", points[i][d]);
    std::fprintf(stderr, "]");
  }
  std::fprintf(stderr, "]\n");
}

// A broken promise: print it and abort (libFuzzer saves the input as crash-<sha1>).
[[noreturn]] inline void broken(const char* what, double a = NAN, double b = NAN) {
  std::fprintf(stderr, "PROMISE BROKEN: %s (%.17g, %.17g)\n", what, a, b);
  std::abort();
}

inline void check(bool condition, const char* what, double a = NAN, double b = NAN) {
  if (!condition) broken(what, a, b);
}

// Equal, or both NaN (the bulk forms must agree with the single ones bit for bit, NaN included).
inline bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

inline bool ordinary(double x) { return std::isfinite(x) && std::fabs(x) <= kOrdinaryMagnitude; }

inline bool finite(const Point& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
}

// Every value finite and, when non-zero, inside [1 / kOrdinaryMagnitude, kOrdinaryMagnitude].
inline bool ordinary_values(const std::vector<double>& values) {
  for (double v : values)
    if (!ordinary(v) || (v != 0.0 && std::fabs(v) < 1.0 / kOrdinaryMagnitude)) return false;
  return true;
}

inline bool ordinary_points(const std::vector<Point>& points) {
  for (const Point& p : points)
    if (!ordinary_values({p.x, p.y, p.z, p.w})) return false;
  return true;
}

// Largest |coordinate| over the points (0 for none): the scale comparisons are made against.
inline double extent(const std::vector<Point>& points) {
  double m = 0.0;
  for (const Point& p : points)
    for (int d = 0; d < 4; ++d) m = std::fmax(m, std::fabs(p[d]));
  return m;
}

inline double max_abs_difference(const Point& a, const Point& b) {
  double m = 0.0;
  for (int d = 0; d < 4; ++d) m = std::fmax(m, std::fabs(a[d] - b[d]));
  return m;
}

}  // namespace pathpace::fuzz
