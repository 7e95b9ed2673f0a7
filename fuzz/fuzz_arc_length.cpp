// Arc-length construction and inversion over a fuzzed curve: ArcLength (adaptive, any tolerance)
// and ArcLengthTable (any sample count); distance, parameter, the bulk forms, parameters_uniform
// and sample_uniform.
//
// Promised when the construction does not throw: a finite positive length; distance(t) in
// [0, length], non-decreasing in t, 0 at t_begin and the length at t_end; parameter(s) in the
// domain, non-decreasing in s, and distance(parameter(s)) = s to the stated tolerance; the bulk
// forms agree with the single ones; parameters_uniform runs from t_begin to t_end without going
// back, and sample_uniform returns that many finite points.
#include <algorithm>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "pathpace/arc_length.hpp"
#include "pathpace/bezier.hpp"
#include "pathpace/catmull_rom.hpp"

using namespace pathpace;
using namespace pathpace::fuzz;

namespace {

template <class Measure>
void check_measure(const Measure& measure, FuzzInput& in, double tolerance) {
  const PiecewiseCubic& curve = measure.curve();
  const double length = measure.length();
  check(std::isfinite(length) && length > 0.0, "finite positive length", length);
  const double t0 = curve.t_begin(), t1 = curve.t_end();
  const double slack = tolerance * length * 4.0 + 4e-16 * length;
  check(measure.distance(t0) == 0.0, "distance(t_begin) = 0", measure.distance(t0));
  check(std::fabs(measure.distance(t1) - length) <= 1e-15 * length, "distance(t_end) = length", measure.distance(t1),
        length);

  // Parameters in the domain (and a few outside), sorted: distance must not decrease.
  std::vector<double> t;
  for (std::size_t i = 0, n = in.size(0, 32); i < n; ++i) t.push_back(t0 + (t1 - t0) * (in.byte() / 240.0 - 0.02));
  std::sort(t.begin(), t.end());
  std::vector<double> many(t.size());
  measure.distance_many(t.data(), t.size(), many.data());
  double previous = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = measure.distance(t[i]);
    check(s >= 0.0 && s <= length, "distance in [0, length]", s, length);
    check(s >= previous, "distance non-decreasing", previous, s);
    check(many[i] == s, "distance_many agrees with distance", many[i], s);
    previous = s;
  }

  // Distances (some outside [0, length]): parameter in the domain, non-decreasing, and the inverse.
  std::vector<double> s;
  for (std::size_t i = 0, n = in.size(0, 32); i < n; ++i) s.push_back(length * (in.byte() / 240.0 - 0.02));
  std::sort(s.begin(), s.end());
  std::vector<double> parameters(s.size());
  measure.parameter_many(s.data(), s.size(), parameters.data());
  double previous_t = t0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double p = measure.parameter(s[i]);
    check(p >= t0 && p <= t1, "parameter in the domain", p, s[i]);
    check(p >= previous_t, "parameter non-decreasing", previous_t, p);
    check(parameters[i] == p || std::fabs(parameters[i] - p) <= 1e-12 * (t1 - t0), "parameter_many agrees",
          parameters[i], p);
    const double target = std::clamp(s[i], 0.0, length);
    check(std::fabs(measure.distance(p) - target) <= slack, "distance(parameter(s)) = s", measure.distance(p), target);
    previous_t = p;
  }
  bool threw = false;
  try {
    measure.parameter(std::numeric_limits<double>::quiet_NaN());
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  check(threw, "parameter(NaN) throws");

  const std::size_t count = in.size(0, kMaxSamples);
  try {
    const std::vector<double> uniform = measure.parameters_uniform(count);
    check(uniform.size() == count, "parameters_uniform returns count parameters");
    check(uniform.front() == t0 && uniform.back() == t1, "parameters_uniform from t_begin to t_end", uniform.front(),
          uniform.back());
    for (std::size_t i = 1; i < count; ++i) check(uniform[i] >= uniform[i - 1], "parameters_uniform non-decreasing");
    const std::vector<Point> points = measure.sample_uniform(count);
    check(points.size() == count, "sample_uniform returns count points");
    for (const Point& point : points) check(finite(point), "sample_uniform finite");
  } catch (const std::invalid_argument&) {
    check(count < 2, "parameters_uniform refuses only counts below 2", static_cast<double>(count));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const int dimension = 1 + static_cast<int>(in.index(4));
  const std::size_t n = in.size(0, kMaxPoints / 2);
  const bool closed = in.flag();
  const bool bezier = in.flag();
  const std::vector<Point> points = in.points(bezier ? 3 * n + 1 : n, dimension);
  const bool table = in.flag();
  const double tolerance = in.flag() ? in.number() : kDefaultArcLengthTolerance;
  const std::size_t samples = in.size(0, kMaxSamples);
  trace(bezier ? "bezier_path controls" : "catmull_rom points", points, dimension);
  trace("closed (catmull_rom only)", closed);
  trace(table ? "ArcLengthTable samples" : "ArcLength tolerance", table ? samples : tolerance);
  // Arc length integrates |P'|: at ordinary points it is finite; beyond, only the refusals and the
  // sanitizers are checked (by the library's own limits tests).
  if (!ordinary_points(points)) return 0;
  try {
    PiecewiseCubic curve = bezier ? bezier_path(points, dimension)
                                  : catmull_rom(points, dimension, std::nullopt, {std::nullopt, 0.0, closed});
    if (table) {
      const ArcLengthTable measure(std::move(curve), samples);
      check(measure.samples() == samples, "the table has the requested samples");
      check_measure(measure, in, 1e-13);  // linear interpolation both ways: rounding only
      // The chord polygon is never longer than the curve: its distances never decrease either.
      for (std::size_t i = 1; i < measure.distances().size(); ++i)
        check(measure.distances()[i] >= measure.distances()[i - 1], "table distances non-decreasing");
    } else {
      const ArcLength measure(std::move(curve), tolerance);
      check(tolerance >= kMinimumArcLengthTolerance && tolerance <= kMaximumArcLengthTolerance,
            "only tolerances in range are accepted", tolerance);
      check_measure(measure, in, tolerance);
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
