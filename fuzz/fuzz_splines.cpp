// Every spline builder (Catmull-Rom, natural, Hermite, Kochanek-Bartels, Bezier path, uniform
// B-spline, monotone) on arbitrary points, times and options, then the one evaluator: evaluate
// and evaluate_many with every extrapolation mode and derivative, and to_bezier.
//
// Promised when the builder does not throw: knots finite and strictly increasing; at ordinary
// inputs (fuzz_input.hpp) finite coefficients and finite values; the interpolating types pass
// through their points at their knots; Bezier segments and B-spline segments stay in the bounding
// box of their control points, monotone segments between their two keys; clamp holds the end
// point with zero derivatives; evaluate_many agrees with evaluate; to_bezier's end control
// points are the curve at the knots.
#include <algorithm>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "pathpace/bezier.hpp"
#include "pathpace/bspline.hpp"
#include "pathpace/catmull_rom.hpp"
#include "pathpace/hermite.hpp"
#include "pathpace/kochanek_bartels.hpp"
#include "pathpace/monotone.hpp"
#include "pathpace/natural.hpp"

using namespace pathpace;
using namespace pathpace::fuzz;

namespace {

enum Builder { kCatmullRom, kNatural, kHermite, kKochanekBartels, kBezierPath, kBSpline, kMonotone, kBuilderCount };

struct Built {
  PiecewiseCubic curve;
  bool inputs_ordinary;
  // Interpolated points: interpolated[i] at knots[i] (empty for the B-spline).
  std::vector<Point> interpolated;
  // Per segment, the points whose bounding box holds it (empty when the type promises none).
  std::vector<std::vector<Point>> hulls;
};

// The points an interpolating type passes through at its knots: closed curves return to the first.
std::vector<Point> through(const std::vector<Point>& points, bool closed) {
  std::vector<Point> out = points;
  if (closed && !out.empty()) out.push_back(out.front());
  return out;
}

std::optional<std::vector<double>> maybe_times(FuzzInput& in, std::size_t count) {
  if (!in.flag()) return std::nullopt;
  return in.times(count);
}

Built build(FuzzInput& in) {
  const auto builder = static_cast<Builder>(in.index(kBuilderCount));
  const int dimension = builder == kMonotone ? 1 : 1 + static_cast<int>(in.index(4));
  const std::size_t n = in.size(0, kMaxPoints);
  const bool closed = in.flag();
  const std::vector<Point> points = in.points(n, dimension);
  trace("builder (0 catmull_rom, 1 natural, 2 hermite, 3 kochanek_bartels, 4 bezier_path, 5 bspline, 6 monotone)",
        builder);
  trace("dimension", dimension);
  trace("closed", closed);
  trace("points", points, dimension);
  bool ordinary = ordinary_points(points);
  auto note = [&](const std::optional<std::vector<double>>& values) {
    if (values) ordinary = ordinary && ordinary_values(*values);
  };
  const std::size_t knot_count = closed ? n + 1 : n;
  switch (builder) {
    case kCatmullRom: {
      CatmullRomOptions options;
      if (in.flag()) options.alpha = in.number();
      options.tension = in.byte() % 4 == 0 ? in.number() : 0.0;
      options.closed = closed;
      const auto times = maybe_times(in, knot_count);
      note(times);
      note(std::vector<double>{options.alpha.value_or(0.5), options.tension});
      trace("alpha", options.alpha.value_or(NAN));
      trace("tension", options.tension);
      trace("times", times);
      auto curve = catmull_rom(points, dimension, times, options);
      return {std::move(curve), ordinary, through(points, closed), {}};
    }
    case kNatural: {
      NaturalCubicOptions options;
      options.end = static_cast<EndCondition>(in.index(3));
      if (in.flag()) options.start_tangent = in.point(dimension);
      if (in.flag()) options.end_tangent = in.point(dimension);
      options.closed = closed;
      const auto times = maybe_times(in, knot_count);
      note(times);
      trace("end condition", static_cast<int>(options.end));
      trace("times", times);
      if (options.start_tangent) trace("start_tangent", {*options.start_tangent}, dimension);
      if (options.end_tangent) trace("end_tangent", {*options.end_tangent}, dimension);
      if (options.start_tangent) ordinary = ordinary && ordinary_points({*options.start_tangent});
      if (options.end_tangent) ordinary = ordinary && ordinary_points({*options.end_tangent});
      auto curve = natural_cubic(points, dimension, times, options);
      return {std::move(curve), ordinary, through(points, closed), {}};
    }
    case kHermite: {
      const std::vector<Point> tangents = in.points(in.flag() ? n : in.size(0, kMaxPoints), dimension);
      const auto times = maybe_times(in, knot_count);
      note(times);
      ordinary = ordinary && ordinary_points(tangents);
      trace("tangents", tangents, dimension);
      trace("times", times);
      auto curve = hermite(points, tangents, dimension, times, closed);
      return {std::move(curve), ordinary, through(points, closed), {}};
    }
    case kKochanekBartels: {
      KochanekBartelsOptions options;
      auto parameters = [&]() { return in.numbers(in.flag() ? n : 1 + in.index(2)); };
      options.tension = parameters();
      options.continuity = parameters();
      options.bias = parameters();
      if (in.flag()) options.alpha = in.number();
      options.closed = closed;
      const auto times = maybe_times(in, knot_count);
      note(times);
      note(options.tension);
      note(options.continuity);
      note(options.bias);
      // The tangents multiply three (1 +- parameter) factors: keep their product ordinary too.
      for (const auto* values : {&options.tension, &options.continuity, &options.bias})
        for (double v : *values) ordinary = ordinary && std::fabs(v) <= 1e20;
      if (options.alpha) note(std::vector<double>{*options.alpha});
      trace("tension", options.tension);
      trace("continuity", options.continuity);
      trace("bias", options.bias);
      trace("alpha", options.alpha.value_or(NAN));
      trace("times", times);
      auto curve = kochanek_bartels(points, dimension, times, options);
      return {std::move(curve), ordinary, through(points, closed), {}};
    }
    case kBezierPath: {
      const std::size_t segments = n / 3;
      const std::size_t anchors = closed ? segments : segments + 1;
      const auto times = maybe_times(in, segments + 1);
      note(times);
      // Sometimes a control count that is not 3k + 1 / 3k, to reach the refusal.
      std::vector<Point> controls = points;
      if (!in.flag()) controls.resize(closed ? 3 * segments : (n == 0 ? 0 : 3 * segments + 1));
      trace("controls", controls, dimension);
      trace("times", times);
      auto curve = bezier_path(controls, dimension, times, closed);
      std::vector<Point> interpolated;
      std::vector<std::vector<Point>> hulls;
      for (std::size_t j = 0; j < anchors; ++j) interpolated.push_back(controls[3 * j]);
      if (closed && !interpolated.empty()) interpolated.push_back(controls[0]);
      for (std::size_t j = 0; j < curve.segment_count(); ++j)
        hulls.push_back(
            {controls[3 * j], controls[3 * j + 1], controls[3 * j + 2], controls[(3 * j + 3) % controls.size()]});
      return {std::move(curve), ordinary && ordinary_points(controls), interpolated, hulls};
    }
    case kBSpline: {
      auto curve = uniform_bspline(points, dimension, closed);
      std::vector<std::vector<Point>> hulls;
      for (std::size_t k = 0; k < curve.segment_count(); ++k) {
        std::vector<Point> window;
        for (std::size_t j = 0; j < 4; ++j) window.push_back(points[closed ? (k + n - 1 + j) % n : k + j]);
        hulls.push_back(window);
      }
      return {std::move(curve), ordinary, {}, hulls};
    }
    case kMonotone:
    default: {
      const std::vector<double> times = in.times(n);
      note(times);
      const auto method = static_cast<MonotoneMethod>(in.index(2));
      trace("times", times);
      trace("method", static_cast<int>(method));
      auto curve = monotone_cubic(points, dimension, times, method);
      std::vector<std::vector<Point>> hulls;
      for (std::size_t k = 0; k + 1 < n; ++k) hulls.push_back({points[k], points[k + 1]});
      return {std::move(curve), ordinary, points, hulls};
    }
  }
}

// Largest |coefficient| of the curve: the scale of its rounding errors.
double coefficient_scale(const PiecewiseCubic& curve) {
  double m = 0.0;
  for (const CubicSegment& s : curve.segments()) m = std::fmax(m, extent({s.c0, s.c1, s.c2, s.c3}));
  return m;
}

bool inside_box(const Point& p, const std::vector<Point>& hull, double slack) {
  for (int d = 0; d < 4; ++d) {
    double lo = hull[0][d], hi = hull[0][d];
    for (const Point& q : hull) lo = std::fmin(lo, q[d]), hi = std::fmax(hi, q[d]);
    if (p[d] < lo - slack || p[d] > hi + slack) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  std::optional<Built> built;
  try {
    built.emplace(build(in));
  } catch (const std::invalid_argument&) {
    return 0;
  }
  PiecewiseCubic& curve = built->curve;
  const auto& knots = curve.knots();
  check(knots.size() == curve.segment_count() + 1 && !knots.empty(), "one more knot than segments");
  for (std::size_t i = 0; i < knots.size(); ++i) {
    check(std::isfinite(knots[i]), "knots finite", knots[i]);
    if (i > 0) check(knots[i] > knots[i - 1], "knots strictly increasing", knots[i - 1], knots[i]);
  }
  // Past kOrdinaryMagnitude values may overflow: the calls below still run (for the sanitizers),
  // but only the promises on values are checked, and only at ordinary inputs.
  const bool ordinary = built->inputs_ordinary;
  const double scale = coefficient_scale(curve);
  if (ordinary) check(std::isfinite(scale), "finite coefficients at ordinary input", scale);
  const double slack = 1e-9 * scale + 1e-300;
  auto promise = [&](bool condition, const char* what, double a = NAN, double b = NAN) {
    if (ordinary) check(condition, what, a, b);
  };

  // Interpolation at the knots, and finite values and derivatives there.
  if (!built->interpolated.empty()) {
    check(built->interpolated.size() == knots.size(), "one interpolated point per knot");
    for (std::size_t i = 0; i < knots.size(); ++i) {
      const Point p = curve.evaluate(knots[i]);
      promise(max_abs_difference(p, built->interpolated[i]) <= slack, "passes through its points",
              max_abs_difference(p, built->interpolated[i]), slack);
    }
  }
  for (std::size_t i = 0; i < knots.size(); ++i)
    for (int derivative = 0; derivative <= 2; ++derivative)
      promise(finite(curve.evaluate(knots[i], derivative)), "finite at the knots", knots[i]);

  // Hulls: sampled points of each segment inside its control points' (keys') bounding box.
  for (std::size_t k = 0; k < built->hulls.size(); ++k)
    for (double u : {0.0, 0.125, 0.25, 0.5, 0.75, 0.875, 1.0}) {
      const Point p = curve.evaluate_segment(k, u);
      promise(inside_box(p, built->hulls[k], slack), "segment inside its control points' box", k, u);
    }

  // to_bezier: one set of control points per segment, its ends on the curve at the knots.
  const auto bezier = curve.to_bezier();
  check(bezier.size() == curve.segment_count(), "one Bezier segment per segment");
  for (std::size_t k = 0; k < bezier.size(); ++k) {
    promise(max_abs_difference(bezier[k][0], curve.evaluate_segment(k, 0.0)) <= slack, "b0 is the segment start",
            max_abs_difference(bezier[k][0], curve.evaluate_segment(k, 0.0)), slack);
    promise(max_abs_difference(bezier[k][3], curve.evaluate_segment(k, 1.0)) <= slack, "b3 is the segment end",
            max_abs_difference(bezier[k][3], curve.evaluate_segment(k, 1.0)), slack);
    for (const Point& b : bezier[k]) promise(finite(b), "finite Bezier control points");
  }

  // Extrapolation and evaluate_many on arbitrary parameters (NaN among them throws).
  curve.set_extrapolation(static_cast<Extrapolation>(in.index(3)));
  const int derivative = static_cast<int>(in.index(4)) - (in.byte() % 8 == 0 ? 1 : 0);  // -1 .. 3
  std::vector<double> t = in.numbers(in.size(0, 16));
  for (double& value : t)
    if (in.flag()) value = curve.t_begin() + (curve.t_end() - curve.t_begin()) * (value / 512.0);  // nearby
  if (in.flag()) std::sort(t.begin(), t.end());
  const int dim = curve.dimension();
  std::vector<double> many(t.size() * dim);
  bool many_threw = false;
  try {
    curve.evaluate_many(t.data(), t.size(), derivative, many.data());
  } catch (const std::invalid_argument&) {
    many_threw = true;
  }
  bool single_threw = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    Point p;
    try {
      p = curve.evaluate(t[i], derivative);
    } catch (const std::invalid_argument&) {
      single_threw = true;
      continue;
    }
    const bool in_domain = t[i] >= curve.t_begin() && t[i] <= curve.t_end();
    if (ordinary && (in_domain || (ordinary_values({t[i]}) && curve.extrapolation() != Extrapolation::Linear)))
      promise(finite(p), "finite value at an ordinary parameter", t[i], static_cast<double>(derivative));
    if (curve.extrapolation() == Extrapolation::Clamp && !in_domain && std::isfinite(t[i])) {
      const Point end = curve.evaluate(t[i] < curve.t_begin() ? curve.t_begin() : curve.t_end());
      promise(derivative == 0 ? max_abs_difference(p, end) == 0.0 : max_abs_difference(p, Point(0.0)) == 0.0,
              "clamp holds the end point, derivatives zero", t[i], static_cast<double>(derivative));
    }
    if (!many_threw)
      for (int d = 0; d < dim; ++d) {
        const double a = many[i * dim + d], b = p[d];
        promise((std::isnan(a) && std::isnan(b)) || a == b || std::fabs(a - b) <= 1e-9 * (std::fabs(b) + scale),
                "evaluate_many agrees with evaluate", a, b);
      }
  }
  if (!t.empty() && !single_threw) check(!many_threw, "evaluate_many throws only where evaluate does");
  return 0;
}
