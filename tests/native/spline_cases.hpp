// The spline types under property test: each case builds a curve from points/times and
// states which properties its type promises. Add a type here and every property test
// (tests/native/test_spline_properties.cpp) runs on it.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pathpace/bezier.hpp"
#include "pathpace/bspline.hpp"
#include "pathpace/catmull_rom.hpp"
#include "pathpace/hermite.hpp"
#include "pathpace/kochanek_bartels.hpp"
#include "pathpace/monotone.hpp"
#include "pathpace/natural.hpp"

namespace pathpace::testing {

using OptionalTimes = std::optional<std::vector<double>>;

struct SplineCase {
  std::string name;
  // Builds the curve through (or guided by) points at explicit times, or with default knots when
  // times is nullopt; closed makes it cyclic (times then has N + 1 entries).
  std::function<PiecewiseCubic(const std::vector<Point>&, int, const OptionalTimes&, bool)> build;
  bool interpolates = true;  // passes through every point at its knot
  int continuity = 1;        // C^k at interior joints
  bool supports_closed = true;
  bool natural_ends = false;  // open curves have zero second derivative at both ends
  int max_dimension = 4;      // highest point dimension the type accepts
  bool uses_times = true;     // false: knots are fixed by the type, `times` is ignored
  // Control points whose convex hull holds segment k (for types with the convex hull property);
  // empty when the type promises none. Arguments as for build, then k.
  std::function<std::vector<Point>(const std::vector<Point>&, const OptionalTimes&, bool, std::size_t)> hull;
};

// Tangents for the Hermite case: smooth, deterministic, unrelated to the points, zero past dim.
inline std::vector<Point> test_tangents(std::size_t count, int dim) {
  std::vector<Point> m(count, Point(0.0));
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < dim; ++d) m[i][d] = 2.0 * std::cos(1.7 * static_cast<double>(i) + 0.9 * d);
  return m;
}

// Blender-ordered Bezier controls (a_0 r_0 l_1 a_1 ...) with the points as anchors.
// smooth: the handles are the Hermite handles a_j +- h m_j / 3 of test_tangents, so the path is
// C1 in t. Otherwise free handles (a corner at every anchor).
inline std::vector<Point> bezier_controls(const std::vector<Point>& anchors, const OptionalTimes& times, bool closed,
                                          bool smooth) {
  const std::size_t n = anchors.size(), segments = closed ? n : n - 1;
  const std::vector<Point> m = test_tangents(n, 4);
  auto h = [&](std::size_t j) { return times ? (*times)[j + 1] - (*times)[j] : 1.0; };
  std::vector<Point> controls;
  for (std::size_t j = 0; j < segments; ++j) {
    const Point& a = anchors[j];
    const Point& b = anchors[(j + 1) % n];
    controls.push_back(a);
    if (smooth) {
      controls.push_back(a + h(j) * m[j] / 3.0);
      controls.push_back(b - h(j) * m[(j + 1) % n] / 3.0);
    } else {
      controls.push_back(a + 0.3 * (b - a) + 0.2 * m[j]);
      controls.push_back(b - 0.4 * (b - a) + 0.3 * m[(j + 1) % n]);
    }
  }
  if (!closed) controls.push_back(anchors.back());
  // Only the first `dim` components are meaningful; the builder zeroes the rest.
  return controls;
}

inline std::vector<double> uniform_times(std::size_t count) {
  std::vector<double> t(count);
  for (std::size_t i = 0; i < count; ++i) t[i] = static_cast<double>(i);
  return t;
}

inline std::vector<SplineCase> spline_cases() {
  std::vector<SplineCase> cases;
  for (double alpha : {0.0, 0.5, 1.0}) {
    cases.push_back(
        {"catmull_rom_alpha_" + std::to_string(alpha).substr(0, 3),
         [alpha](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
           // alpha sets the knots only without times (with times it would throw).
           return catmull_rom(p, d, t, CatmullRomOptions{t ? std::nullopt : std::optional(alpha), 0.0, closed});
         },
         true, 1, true, true});
  }
  cases.push_back({"cardinal_tension_0.3",
                   [](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                     return catmull_rom(p, d, t, CatmullRomOptions{std::nullopt, 0.3, closed});
                   },
                   true, 1, true, true});
  cases.push_back({"natural_cubic",
                   [](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                     NaturalCubicOptions o;
                     o.closed = closed;
                     return natural_cubic(p, d, t, o);
                   },
                   true, 2, true, true});
  cases.push_back({"natural_cubic_not_a_knot",
                   [](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                     NaturalCubicOptions o;
                     o.closed = closed;
                     o.end = EndCondition::NotAKnot;
                     return natural_cubic(p, d, t, o);
                   },
                   true, 2, true, false});
  cases.push_back({"hermite",
                   [](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                     return hermite(p, test_tangents(p.size(), d), d, t, closed);
                   },
                   true, 1, true, false});
  // T and B without C keep the tangent continuous (C1); the ends stay natural.
  cases.push_back({"kochanek_bartels_tension_bias",
                   [](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                     KochanekBartelsOptions o;
                     o.tension = {0.2};
                     o.bias = {-0.3};
                     o.closed = closed;
                     return kochanek_bartels(p, d, t, o);
                   },
                   true, 1, true, true});
  // Per-key values with continuity != 0: a corner at every key (C0).
  cases.push_back({"kochanek_bartels_per_key_continuity",
                   [](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                     KochanekBartelsOptions o;
                     o.tension.resize(p.size());
                     o.continuity.resize(p.size());
                     o.bias.resize(p.size());
                     for (std::size_t i = 0; i < p.size(); ++i) {
                       o.tension[i] = 0.1 * std::sin(1.0 + i);
                       o.continuity[i] = 0.3 + 0.2 * std::cos(2.0 * i);
                       o.bias[i] = 0.4 * std::sin(3.0 * i);
                     }
                     if (!t) o.alpha = 1.0;
                     o.closed = closed;
                     return kochanek_bartels(p, d, t, o);
                   },
                   true, 0, true, true});
  auto bezier_case = [](bool smooth) {
    SplineCase c{smooth ? "bezier_path_smooth_handles" : "bezier_path_free_handles",
                 [smooth](const std::vector<Point>& p, int d, const OptionalTimes& t, bool closed) {
                   return bezier_path(bezier_controls(p, t, closed, smooth), d, t, closed);
                 },
                 true,
                 smooth ? 1 : 0,
                 true,
                 false};
    c.hull = [smooth](const std::vector<Point>& p, const OptionalTimes& t, bool closed, std::size_t k) {
      const std::vector<Point> controls = bezier_controls(p, t, closed, smooth);
      return std::vector<Point>{controls[3 * k], controls[3 * k + 1], controls[3 * k + 2],
                                controls[(3 * k + 3) % controls.size()]};
    };
    return c;
  };
  cases.push_back(bezier_case(false));
  cases.push_back(bezier_case(true));
  {
    SplineCase c{"uniform_bspline",
                 [](const std::vector<Point>& p, int d, const OptionalTimes&, bool closed) {
                   return uniform_bspline(p, d, closed);
                 },
                 false,
                 2,
                 true,
                 false};
    c.uses_times = false;
    c.hull = [](const std::vector<Point>& p, const OptionalTimes&, bool closed, std::size_t k) {
      const std::size_t n = p.size(), first = closed ? k + n - 1 : k;
      return std::vector<Point>{p[first % n], p[(first + 1) % n], p[(first + 2) % n], p[(first + 3) % n]};
    };
    cases.push_back(c);
  }
  for (MonotoneMethod method : {MonotoneMethod::Steffen, MonotoneMethod::Pchip}) {
    SplineCase c{method == MonotoneMethod::Steffen ? "monotone_steffen" : "monotone_pchip",
                 [method](const std::vector<Point>& p, int d, const OptionalTimes& t, bool) {
                   // Monotone interpolation needs explicit times; default to 0..N-1 here.
                   return monotone_cubic(p, d, t ? *t : uniform_times(p.size()), method);
                 },
                 true,
                 1,
                 false,
                 false};
    c.max_dimension = 1;
    cases.push_back(c);
  }
  return cases;
}

}  // namespace pathpace::testing
