// Hostile inputs at the native layer (issue 15): extreme scales, caps on work and output, shape
// parameter ranges, and messages that name the offending index and value.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "pathpace/arc_length.hpp"
#include "pathpace/bezier.hpp"
#include "pathpace/catmull_rom.hpp"
#include "pathpace/frames.hpp"
#include "pathpace/kochanek_bartels.hpp"
#include "pathpace/limits.hpp"
#include "pathpace/norms.hpp"
#include "pathpace/rotation.hpp"
#include "test_support.hpp"

namespace pathpace {
namespace {

using testing::error_of;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- scale-safe norms ---------------------------------------------------------------------

TEST(Limits, ScaledLengthIsHomogeneousAtEveryScale) {
  const Point v(3.0, 4.0, 12.0, 0.0);  // |v| = 13
  for (double scale : {1e-300, 1e-158, 1.0, 1e155, 1e300}) {
    EXPECT_NEAR(scaled_length(v * scale) / scale, 13.0, 13.0 * 4e-16) << scale;
  }
  EXPECT_EQ(scaled_length(Point(0.0)), 0.0);
}

// ---- arc length at extreme scales (row 13) --------------------------------------------------

TEST(Limits, ArcLengthIsProportionalToTheScaleAndCostsTheSamePanels) {
  // The curve: at 1e-158 |P'|^2 underflowed and the adaptive rule subdivided to depth 48.
  const std::vector<Point> unit{Point(0, 0, 0, 0), Point(1, 2, 0, 0), Point(3, 0, 0, 0), Point(4, 1, 1, 0)};
  const ArcLength reference(catmull_rom(unit, 3, std::nullopt, {}));
  for (double scale : {1e-300, 1e-158, 1e-150, 1e150, 1e300}) {
    std::vector<Point> scaled = unit;
    for (auto& p : scaled) p *= scale;
    const ArcLength a(catmull_rom(scaled, 3, std::nullopt, {}));
    EXPECT_NEAR(a.length() / scale, reference.length(), 1e-12 * reference.length()) << scale;
    EXPECT_EQ(a.interval_count(), reference.interval_count()) << scale;
    EXPECT_EQ(a.unsettled_error(), 0.0) << scale;
  }
}

TEST(Limits, NoSpeedCanMakeTheTableExceedItsPanelCap) {
  // A speed that no rule ever agrees on (values from a hash of u: no smoothness at all) would
  // subdivide every panel to depth 48 (2^48 panels) without the cap.
  auto noise = [](std::size_t, double u) {
    const double x = std::sin(u * 12345.6789e3) * 43758.5453;
    return 1.0 + (x - std::floor(x));
  };
  SpeedIntegralOptions options;
  options.relative = 1e-12;
  const SpeedIntegral table({0.0, 1.0, 2.0}, noise, options);
  EXPECT_LE(table.interval_count(), 2 * (kMaxPanelsPerSegment + 2 * kMaxSubdivisionDepth));
  EXPECT_GE(table.interval_count(), 2 * kMaxPanelsPerSegment);  // it did try
  EXPECT_GT(table.unsettled_error(), 0.0);                      // and says it fell short
  EXPECT_TRUE(std::isfinite(table.total()));
}

// ---- quaternion keys at extreme scales (row 12) ---------------------------------------------

TEST(Limits, HugeQuaternionKeysNormalizeInsteadOfBecomingZero) {
  // 1e155^2 overflowed to inf: the key became (0, 0, 0, 0) and every value NaN.
  const RotationSpline spline({Quat(1e155, 0, 0, 0), Quat(1, 0, 0, 0)}, std::nullopt);
  EXPECT_EQ(spline.keys()[0], Quat(1, 0, 0, 0));
  const RotationSpline turn({Quat(1e300, 0, 0, 1e300), Quat(3, 0, 0, 0)}, std::nullopt);
  EXPECT_NEAR(turn.keys()[0].w, std::sqrt(0.5), 2e-16);
  EXPECT_NEAR(turn.total_angle(), kPi / 2.0, 1e-12);
  const Quat middle = turn.evaluate(0.5);
  EXPECT_TRUE(std::isfinite(middle.w) && std::isfinite(middle.z));
  EXPECT_TRUE(contains(error_of([] { checked_unit_quaternion(Quat(1e-13, 0, 0, 0), 4, "keys"); }),
                       "keys[4] = (1e-13, 0, 0, 0) has norm 1e-13"));
}

// ---- shape parameters (row 8) ---------------------------------------------------------------

TEST(Limits, ShapeParametersOutsideTheirRangeAreRefusedWithTheValue) {
  const std::vector<Point> p{Point(0.0), Point(1.0), Point(3.0), Point(2.0)};
  KochanekBartelsOptions kb;
  kb.tension = {1e308};
  EXPECT_EQ(error_of([&] { kochanek_bartels(p, 1, std::nullopt, kb); }), "tension must be in [-1, 1], got 1e+308");
  kb.tension = {0.0};
  kb.bias = {0.0, 0.5, -1.5, 0.0};
  EXPECT_EQ(error_of([&] { kochanek_bartels(p, 1, std::nullopt, kb); }), "bias[2] must be in [-1, 1], got -1.5");
  kb.bias = {-1.0};
  kb.continuity = {1.0};  // the ends of the range are accepted
  EXPECT_EQ(error_of([&] { kochanek_bartels(p, 1, std::nullopt, kb); }), "");
  CatmullRomOptions cr;
  cr.tension = 1.0000001;
  EXPECT_TRUE(contains(error_of([&] { catmull_rom(p, 1, std::nullopt, cr); }), "tension must be in [-1, 1], got 1.0"));
  RotationSplineOptions rot;
  rot.method = RotationMethod::KochanekBartels;
  rot.continuity = -1e30;
  EXPECT_EQ(error_of([&] {
              RotationSpline({Quat(1, 0, 0, 0), Quat(0, 1, 0, 0)}, std::nullopt, rot);
            }),
            "continuity must be in [-1, 1], got -1e+30");
}

TEST(Limits, FinitePointsWhoseCoefficientsOverflowAreRefusedNamingTheSegment) {
  // Differences of +-1e308 overflow: the curve would carry inf handles.
  const std::vector<Point> p{Point(0.0), Point(1e308, 0, 0, 0), Point(-1e308, 0, 0, 0), Point(0.0)};
  EXPECT_EQ(error_of([&] { catmull_rom(p, 1, std::nullopt, {}); }),
            "points[1] and points[2] are too far apart for double precision (their difference overflows)");
  CatmullRomOptions uniform;
  uniform.alpha = 0.0;
  const std::string message = error_of([&] { catmull_rom(p, 1, std::nullopt, uniform); });
  EXPECT_TRUE(contains(message, "the curve's segment ")) << message;
  EXPECT_TRUE(contains(message, "non-finite coefficient")) << message;
  EXPECT_TRUE(contains(message, "too large")) << message;
  // Large but harmless points (3e38, float's limit) are fine in double precision.
  const std::vector<Point> big{Point(-3e38, 0, 0, 0), Point(3e38, 0, 0, 0), Point(-3e38, 0, 0, 0)};
  EXPECT_EQ(error_of([&] { catmull_rom(big, 1, std::nullopt, {}); }), "");
}

// ---- output and degree caps (row 14) --------------------------------------------------------

TEST(Limits, SampleCountsAboveTheCapAreRefusedSayingWhy) {
  const ArcLength a(catmull_rom({Point(0.0), Point(1.0), Point(3.0)}, 1, std::nullopt, {}));
  EXPECT_EQ(error_of([&] { a.sample_uniform(1'000'000'000'000); }),
            "count 1000000000000 exceeds the limit of 10000000 samples (80 MB per coordinate)");
  EXPECT_TRUE(contains(error_of([&] { a.parameters_uniform(kMaxSamples + 1); }), "exceeds the limit"));
  EXPECT_EQ(a.parameters_uniform(1000).size(), 1000u);
  EXPECT_TRUE(contains(error_of([&] { ArcLengthTable(a.curve(), kMaxSamples + 1); }), "exceeds the limit"));
}

TEST(Limits, BezierDegreeAboveTheCapIsRefused) {
  std::vector<Point> controls(kMaxBezierControlPoints, Point(1.0));
  EXPECT_DOUBLE_EQ(bezier_point(controls, 0.3).x, 1.0);  // the largest accepted degree works
  controls.push_back(Point(1.0));
  EXPECT_TRUE(contains(error_of([&] { bezier_point(controls, 0.3); }), "at most 1025 control points"));
}

// ---- minimal-twist grid budget (row 6) -------------------------------------------------------

TEST(Limits, MinimalTwistGridStaysWithinItsBudget) {
  EXPECT_EQ(minimal_twist_steps(1000, 1000, kMinimalTwistStepsPerSegment), kMinimalTwistStepsPerSegment);
  for (std::size_t segments : {std::size_t{100'000}, std::size_t{1'000'000}, std::size_t{10'000'000}}) {
    const int steps = minimal_twist_steps(segments, segments, kMinimalTwistStepsPerSegment);
    EXPECT_GE(steps, 1);
    EXPECT_LE(static_cast<std::size_t>(steps) * segments, std::max(kMinimalTwistGridPoints, segments)) << segments;
  }
  // Never coarser than the request itself: 50 samples per segment keep 50 steps.
  EXPECT_EQ(minimal_twist_steps(1'000'000, 50'000'000, kMinimalTwistStepsPerSegment), 50);
}

TEST(Limits, MinimalTwistOfAPlanarCurveKeepsUpNormalToThePlaneWithAFewStepsPerSegment) {
  // A planar curve's rotation-minimizing frame keeps up on the plane's normal for any step count.
  std::mt19937 rng(15);
  std::vector<Point> points = testing::random_points(rng, 40, 2);
  const PiecewiseCubic curve = catmull_rom(points, 3, std::nullopt, {});
  std::vector<double> t;
  for (int i = 0; i <= 400; ++i) t.push_back(curve.t_begin() + (curve.t_end() - curve.t_begin()) * i / 400.0);
  PathFrameOptions options;
  options.mode = FrameMode::MinimalTwist;
  options.minimal_twist_steps = 2;
  for (const Quat& q : path_frames(curve, t, options)) EXPECT_NEAR(std::abs(rotate(q, Vec3(0, 0, 1)).z), 1.0, 1e-12);
}

// ---- linear-time smoothing (row 7) -----------------------------------------------------------

// The exact truncated Gaussian with share weights, written out independently.
std::vector<double> gaussian_reference(const std::vector<double>& t, const std::vector<double>& v, double width) {
  const std::size_t m = t.size();
  std::vector<double> out(m);
  for (std::size_t i = 0; i < m; ++i) {
    double sum = 0.0, weight = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      if (std::abs(t[j] - t[i]) > width / 2.0) continue;
      const double share = 0.5 * (t[std::min(j + 1, m - 1)] - t[j == 0 ? 0 : j - 1]);
      const double z = (t[j] - t[i]) / (width / 6.0);
      sum += std::exp(-0.5 * z * z) * share * v[j];
      weight += std::exp(-0.5 * z * z) * share;
    }
    out[i] = sum / weight;
  }
  return out;
}

TEST(Limits, SmoothingCostIsLinearInTheSampleCountForAnyWidth) {
  std::size_t work_small = 0, work_large = 0;
  for (std::size_t m : {std::size_t{10'000}, std::size_t{100'000}}) {
    std::vector<double> t(m), v(m);
    for (std::size_t i = 0; i < m; ++i) t[i] = static_cast<double>(i), v[i] = std::sin(0.01 * i);
    std::size_t work = 0;
    smooth_samples(t, v, 1e9, &work);
    (m == 10'000 ? work_small : work_large) = work;
    EXPECT_LE(work, 20 * m) << m;  // 1e9 frames wide: the exact Gaussian would be m^2 terms
  }
  EXPECT_LE(work_large, 11 * work_small);
}

TEST(Limits, OrdinaryWidthsStayExactAndWideOnesStayWithinTheDocumentedBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0), gap(0.5, 1.5);
  std::vector<double> t{0.0}, v{value(rng)};
  for (int i = 1; i < 6000; ++i) t.push_back(t.back() + gap(rng)), v.push_back(value(rng));
  // Ordinary: 12 frames wide, far below kSmoothingExactTerms, the exact Gaussian.
  const std::vector<double> exact = smooth_samples(t, v, 12.0);
  const std::vector<double> reference = gaussian_reference(t, v, 12.0);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(exact[i], reference[i], 1e-13);
  // Wide: 8000 frames around each of 6000 samples is ~3e7 terms, above the cap: the box cascade.
  std::size_t work = 0;
  const std::vector<double> wide = smooth_samples(t, v, 8000.0, &work);
  EXPECT_LT(work, 100'000u);
  const std::vector<double> wide_reference = gaussian_reference(t, v, 8000.0);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(wide[i], wide_reference[i], 0.026 * 2.0) << i;
}

// ---- messages naming the index and value -----------------------------------------------------

TEST(Limits, MessagesNameTheOffendingSampleAndValue) {
  std::vector<Vec3> positions{Vec3(0.0), Vec3(1.0, -INFINITY, 0.0)};
  std::vector<Quat> rotations{Quat(1, 0, 0, 0), Quat(1, 0, 0, 0)};
  EXPECT_EQ(error_of([&] { world_to_parent_space({glm::dmat4(1.0)}, positions, rotations); }),
            "positions[1][1] must be finite, got -inf");
  const PiecewiseCubic curve = catmull_rom({Point(0.0), Point(1.0), Point(3.0)}, 1, std::nullopt, {});
  const double t[3] = {0.0, 0.5, NAN};
  double out[3];
  EXPECT_EQ(error_of([&] { curve.evaluate_many(t, 3, 0, out); }), "parameters[2] must not be NaN (of 3 parameters)");
}

}  // namespace
}  // namespace pathpace
