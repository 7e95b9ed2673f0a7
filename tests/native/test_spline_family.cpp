// Specific facts about the rest of the spline family: Hermite, Kochanek-Bartels (and Cardinal),
// Bezier paths and single Bezier curves, uniform cubic B-splines, monotone cubics. The shared
// properties (interpolation, continuity, derivatives, periodicity, convex hulls) run over every
// type in test_spline_properties.cpp; here each type meets an independent closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <random>

#include "pathpace/bezier.hpp"
#include "pathpace/bspline.hpp"
#include "pathpace/catmull_rom.hpp"
#include "pathpace/hermite.hpp"
#include "pathpace/kochanek_bartels.hpp"
#include "pathpace/monotone.hpp"
#include "pathpace/rotation.hpp"
#include "test_support.hpp"

namespace pathpace {
namespace {

// Roundoff on O(1) data after a few dozen flops per coefficient.
constexpr double kExact = 1e-12;

double max_abs(const Point& p) {
  return std::max(std::max(std::abs(p.x), std::abs(p.y)), std::max(std::abs(p.z), std::abs(p.w)));
}

std::string message_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

using testing::random_points;

std::vector<double> random_times(std::mt19937& rng, std::size_t n) {
  return testing::uneven_times(rng, n, -2.0, 0.2, 3.0);
}

void expect_same_curve(const PiecewiseCubic& a, const PiecewiseCubic& b, double tolerance) {
  ASSERT_EQ(a.segment_count(), b.segment_count());
  for (std::size_t k = 0; k <= a.segment_count(); ++k) EXPECT_NEAR(a.knots()[k], b.knots()[k], tolerance);
  for (std::size_t k = 0; k < a.segment_count(); ++k) {
    const CubicSegment &s = a.segment(k), &r = b.segment(k);
    const double scale = 1.0 + max_abs(r.c0) + max_abs(r.c1) + max_abs(r.c2) + max_abs(r.c3);
    EXPECT_LT(max_abs(s.c0 - r.c0) + max_abs(s.c1 - r.c1) + max_abs(s.c2 - r.c2) + max_abs(s.c3 - r.c3),
              tolerance * scale)
        << "segment " << k;
  }
}

// ---- Hermite --------------------------------------------------------------------------------

// The cubic q(t) = (1 - 2t + 0.5 t^2 - 0.25 t^3, 3 + t^3 / 7) and its derivative.
Point cubic_q(double t) { return Point(1 - 2 * t + 0.5 * t * t - 0.25 * t * t * t, 3 + t * t * t / 7, 0, 0); }
Point cubic_q_prime(double t) { return Point(-2 + t - 0.75 * t * t, 3 * t * t / 7, 0, 0); }

TEST(Hermite, ExactSlopesOfACubicReproduceTheCubic) {
  // Hermite interpolation is exact for cubics: with q's values and slopes at any knots, every
  // segment is q itself.
  const std::vector<double> times = {-1.0, -0.2, 0.5, 2.0, 2.25};
  std::vector<Point> points, tangents;
  for (double t : times) {
    points.push_back(cubic_q(t));
    tangents.push_back(cubic_q_prime(t));
  }
  const PiecewiseCubic curve = hermite(points, tangents, 2, times);
  for (double t = -1.0; t <= 2.25; t += 0.0625) {
    EXPECT_LT(max_abs(curve.evaluate(t) - cubic_q(t)), kExact) << t;
    EXPECT_LT(max_abs(curve.evaluate(t, 1) - cubic_q_prime(t)), 1e-11) << t;
  }
}

TEST(Hermite, SegmentIsTheHermiteBasisCombination) {
  const std::vector<Point> p = {Point(0, 1, 0, 0), Point(2, -1, 0, 0), Point(3, 3, 0, 0)};
  const std::vector<Point> m = {Point(1, 0, 0, 0), Point(-2, 4, 0, 0), Point(0.5, 0.5, 0, 0)};
  const PiecewiseCubic curve = hermite(p, m, 2);  // uniform knots 0, 1, 2
  EXPECT_EQ(curve.knots(), (std::vector<double>{0.0, 1.0, 2.0}));
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    const double u2 = u * u, u3 = u2 * u;
    const Point expected =
        (2 * u3 - 3 * u2 + 1) * p[1] + (u3 - 2 * u2 + u) * m[1] + (-2 * u3 + 3 * u2) * p[2] + (u3 - u2) * m[2];
    EXPECT_LT(max_abs(curve.evaluate(1.0 + u) - expected), kExact) << u;
  }
  EXPECT_LT(max_abs(curve.evaluate(1.0, 1) - m[1]), kExact);
}

TEST(Hermite, ClosedUsesTheFirstKeyAgainAtTheEnd) {
  const std::vector<Point> p = {Point(0.0), Point(1, 0, 0, 0), Point(1, 1, 0, 0)};
  const std::vector<Point> m = {Point(1, -1, 0, 0), Point(0, 1, 0, 0), Point(-1, 0, 0, 0)};
  const PiecewiseCubic curve = hermite(p, m, 2, std::vector<double>{0, 1, 3, 4}, true);
  EXPECT_EQ(curve.segment_count(), 3u);
  EXPECT_LT(max_abs(curve.evaluate(4.0) - p[0]), kExact);
  EXPECT_LT(max_abs(curve.evaluate(4.0, 1) - m[0]), kExact);
  EXPECT_EQ(curve.extrapolation(), Extrapolation::Cyclic);
}

TEST(Hermite, BadInputIsRejectedNamingIt) {
  const std::vector<Point> p = {Point(0.0), Point(1, 0, 0, 0), Point(2, 1, 0, 0)};
  std::vector<Point> m(3, Point(0.0));
  EXPECT_EQ(message_of([&] { hermite(p, {Point(0.0)}, 2); }),
            "a Hermite curve needs one tangent per point: 3 points, got 1 tangents");
  m[2].y = INFINITY;
  EXPECT_EQ(message_of([&] { hermite(p, m, 2); }), "tangents[2][1] must be finite, got inf");
  m[2].y = 0.0;
  EXPECT_EQ(message_of([&] {
              hermite(p, m, 2, std::vector<double>{0, 1});
            }),
            "times must have 3 entries for 3 points, got 2");
  EXPECT_EQ(message_of([&] { hermite({Point(0.0)}, {Point(0.0)}, 2); }),
            "a Hermite curve needs at least 2 points, got 1");
}

// ---- Kochanek-Bartels and Cardinal ----------------------------------------------------------

TEST(KochanekBartels, ZeroTcbIsCatmullRomForEveryKnotSequence) {
  std::mt19937 rng(99);
  for (int dim : {1, 3}) {
    for (bool closed : {false, true}) {
      const auto points = random_points(rng, 8, dim);
      const auto times = random_times(rng, closed ? 9 : 8);
      for (double alpha : {0.0, 0.5, 1.0}) {
        KochanekBartelsOptions o;
        o.alpha = alpha;
        o.closed = closed;
        expect_same_curve(kochanek_bartels(points, dim, std::nullopt, o),
                          catmull_rom(points, dim, std::nullopt, CatmullRomOptions{alpha, 0.0, closed}), kExact);
      }
      KochanekBartelsOptions o;
      o.closed = closed;
      expect_same_curve(kochanek_bartels(points, dim, times, o),
                        catmull_rom(points, dim, times, CatmullRomOptions{std::nullopt, 0.0, closed}), kExact);
    }
  }
}

TEST(KochanekBartels, TensionAloneIsTheCardinalSpline) {
  std::mt19937 rng(5);
  const auto points = random_points(rng, 7, 2);
  const auto times = random_times(rng, 7);
  for (double tension : {-0.5, 0.3, 1.0}) {
    KochanekBartelsOptions o;
    o.tension = {tension};
    expect_same_curve(kochanek_bartels(points, 2, times, o),
                      catmull_rom(points, 2, times, CatmullRomOptions{std::nullopt, tension, false}), kExact);
  }
}

TEST(KochanekBartels, UniformKnotsGiveThePapersArrivingAndLeavingTangents) {
  // Kochanek & Bartels 1984, eqs. 8-9 (as splines-py and TCB tools use them), coded here
  // independently of the library:
  //   arriving at p_i: (1-t)(1-c)(1+b)/2 (p_i - p_{i-1}) + (1-t)(1+c)(1-b)/2 (p_{i+1} - p_i)
  //   leaving p_i:     (1-t)(1+c)(1+b)/2 (p_i - p_{i-1}) + (1-t)(1-c)(1-b)/2 (p_{i+1} - p_i)
  std::mt19937 rng(17);
  const auto p = random_points(rng, 6, 3);
  KochanekBartelsOptions o;
  o.tension = {0.0, 0.3, -0.2, 0.5, 0.1, 0.0};
  o.continuity = {0.0, -0.6, 0.4, 0.9, -1.0, 0.0};
  o.bias = {0.0, 0.7, -0.5, 0.2, 1.0, 0.0};
  o.alpha = 0.0;
  const PiecewiseCubic curve = kochanek_bartels(p, 3, std::nullopt, o);
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double t = o.tension[i], c = o.continuity[i], b = o.bias[i];
    const Point arriving =
        (1 - t) * (1 - c) * (1 + b) / 2 * (p[i] - p[i - 1]) + (1 - t) * (1 + c) * (1 - b) / 2 * (p[i + 1] - p[i]);
    const Point leaving =
        (1 - t) * (1 + c) * (1 + b) / 2 * (p[i] - p[i - 1]) + (1 - t) * (1 - c) * (1 - b) / 2 * (p[i + 1] - p[i]);
    EXPECT_LT(max_abs(curve.evaluate_segment(i - 1, 1.0, 1) - arriving), kExact) << "key " << i;
    EXPECT_LT(max_abs(curve.evaluate_segment(i, 0.0, 1) - leaving), kExact) << "key " << i;
  }
}

TEST(KochanekBartels, UnevenKnotsWeightTheOneSidedSlopesLikeBarryGoldman) {
  // Full bias (b = 1, t = c = 0) keeps only the incoming side: 2 w_in v_in with
  // w_in = h_i / (h_{i-1} + h_i), v_in = (p_i - p_{i-1}) / h_{i-1}.
  const std::vector<Point> p = {Point(0.0), Point(1, 2, 0, 0), Point(4, 0, 0, 0), Point(5, 5, 0, 0)};
  const std::vector<double> times = {0.0, 1.0, 4.0, 4.5};
  KochanekBartelsOptions o;
  o.bias = {1.0};
  const PiecewiseCubic curve = kochanek_bartels(p, 2, times, o);
  const Point expected = 2.0 * (3.0 / 4.0) * (p[1] - p[0]) / 1.0;
  EXPECT_LT(max_abs(curve.evaluate_segment(1, 0.0, 1) - expected), kExact);
  EXPECT_LT(max_abs(curve.evaluate_segment(0, 1.0, 1) - expected), kExact);
}

TEST(KochanekBartels, ContinuityMinusOneGivesStraightSegments) {
  // c = -1: each side of a key follows its own chord ("box corners"): leaving p_i along
  // p_{i+1} - p_i, arriving along p_i - p_{i-1}; every segment, ends included, is the straight
  // piece between its keys, for uniform and uneven knots, open and closed.
  const std::vector<Point> p = {Point(0.0), Point(1, 1, 0, 0), Point(2, 0, 0, 0), Point(3, 1, 0, 0)};
  KochanekBartelsOptions o;
  o.continuity = {-1.0};
  o.alpha = 0.0;
  const PiecewiseCubic uniform = kochanek_bartels(p, 2, std::nullopt, o);
  EXPECT_LT(max_abs(uniform.evaluate_segment(1, 0.0, 1) - (p[2] - p[1])), kExact);
  EXPECT_LT(max_abs(uniform.evaluate_segment(0, 1.0, 1) - (p[1] - p[0])), kExact);
  std::mt19937 rng(43);
  const auto q = random_points(rng, 6, 3);
  const std::vector<double> times = testing::uneven_times(rng, 6), closed_times = testing::uneven_times(rng, 7);
  for (bool closed : {false, true}) {
    o.closed = closed;
    KochanekBartelsOptions timed = o;
    timed.alpha = std::nullopt;
    for (const PiecewiseCubic& curve :
         {kochanek_bartels(q, 3, std::nullopt, o), kochanek_bartels(q, 3, closed ? closed_times : times, timed)}) {
      for (std::size_t k = 0; k < curve.segment_count(); ++k) {
        const Point a = q[k], b = q[(k + 1) % q.size()];
        for (double u = 0.0; u <= 1.0; u += 0.125) {
          const Point v = curve.evaluate_segment(k, u) - a;
          // The point's distance from the chord's line.
          const Point off = v - glm::dot(v, b - a) / glm::dot(b - a, b - a) * (b - a);
          EXPECT_LT(max_abs(off), kExact) << "segment " << k << ", u = " << u << (closed ? ", closed" : "");
        }
      }
    }
  }
}

TEST(KochanekBartels, AgreesWithTheRotationSplineAboutOneAxis) {
  // Rotations about one fixed axis a by angles theta_i: q_i = (cos(theta_i / 2), sin(theta_i / 2) a).
  // The rotation spline's arc rates are (theta_{k+1} - theta_k) / h_k a and slerps about a are
  // linear in the angle, so its angle is the 1-D Kochanek-Bartels spline of the key angles: both
  // weight the one-sided rates by the Barry-Goldman time weights and have natural open ends
  // (rotation.hpp). Small key angles keep the keys and each segment's Bezier control rotations
  // well within half a turn of each other (slerp takes the shorter arc; the 1-D spline never wraps).
  const Vec3 axis = glm::normalize(Vec3(1.0, 2.0, -0.5));
  std::mt19937 rng(47);
  std::uniform_real_distribution<double> angle(-0.7, 0.7);
  std::vector<Point> angles;
  std::vector<Quat> keys;
  for (int i = 0; i < 6; ++i) {
    const double theta = angle(rng);
    angles.push_back(Point(theta, 0, 0, 0));
    keys.push_back(Quat(std::cos(theta / 2), std::sin(theta / 2) * axis.x, std::sin(theta / 2) * axis.y,
                        std::sin(theta / 2) * axis.z));
  }
  struct Tcb {
    double t, c, b;
  };
  for (bool closed : {false, true}) {
    const std::vector<double> uneven = testing::uneven_times(rng, closed ? 7 : 6);
    for (const auto& times : {std::optional<std::vector<double>>{}, std::optional<std::vector<double>>{uneven}}) {
      for (const Tcb& p : {Tcb{0.0, 0.0, 0.0}, Tcb{0.3, -0.6, 0.4}, Tcb{-0.2, 0.8, -0.7}, Tcb{0.0, -1.0, 0.0}}) {
        RotationSplineOptions ro;
        ro.method = RotationMethod::KochanekBartels;
        ro.closed = closed;
        ro.tension = p.t;
        ro.continuity = p.c;
        ro.bias = p.b;
        const RotationSpline rotation(keys, times, ro);
        KochanekBartelsOptions ko;
        ko.tension = {p.t};
        ko.continuity = {p.c};
        ko.bias = {p.b};
        if (!times) ko.alpha = 0.0;  // uniform knots, as the rotation spline's default
        ko.closed = closed;
        const PiecewiseCubic channel = kochanek_bartels(angles, 1, times, ko);
        for (int i = 0; i <= 200; ++i) {
          const double t = channel.t_begin() + (channel.t_end() - channel.t_begin()) * i / 200.0;
          const double theta = channel.evaluate(t).x;
          const Quat expected(std::cos(theta / 2), std::sin(theta / 2) * axis.x, std::sin(theta / 2) * axis.y,
                              std::sin(theta / 2) * axis.z);
          EXPECT_LT(rotation_angle_between(rotation.evaluate(t), expected), 1e-12)
              << "t = " << t << ", c = " << p.c << (closed ? ", closed" : "");
          const Vec3 omega = rotation.angular_velocity(t), expected_omega = channel.evaluate(t, 1).x * axis;
          EXPECT_LT(glm::length(omega - expected_omega), 1e-11)
              << "t = " << t << ", c = " << p.c << (closed ? ", closed" : "");
        }
      }
    }
  }
}

TEST(KochanekBartels, BadParametersAreRejectedNamingThem) {
  const std::vector<Point> p = {Point(0.0), Point(1, 0, 0, 0), Point(2, 1, 0, 0)};
  KochanekBartelsOptions o;
  o.tension = {0.1, 0.2};
  EXPECT_EQ(message_of([&] { kochanek_bartels(p, 2, std::nullopt, o); }),
            "tension must be one value or one per point (3), got 2 values");
  o.tension = {0.0};
  o.bias = {0.0, NAN, 0.0};
  EXPECT_EQ(message_of([&] { kochanek_bartels(p, 2, std::nullopt, o); }), "bias[1] must be in [-1, 1], got nan");
  o.bias = {0.0};
  o.continuity = {INFINITY};
  EXPECT_EQ(message_of([&] { kochanek_bartels(p, 2, std::nullopt, o); }), "continuity must be in [-1, 1], got inf");
  o.continuity = {0.0};
  o.closed = true;
  EXPECT_EQ(message_of([&] {
              kochanek_bartels({Point(0.0), Point(1.0)}, 2, std::nullopt, o);
            }),
            "a closed Kochanek-Bartels curve needs at least 3 points, got 2");
}

TEST(Cardinal, UniformSegmentsAreTheCardinalMatrixForm) {
  // Cardinal spline with s = (1 - tension) / 2 (Hearn & Baker, Computer Graphics, "Cardinal splines"; s = 1/2 is
  // Catmull-Rom): [a b c d]^T = [[-s 2-s s-2 s] [2s s-3 3-2s -s] [-s 0 s 0] [0 1 0 0]] [p_{k-1} .. p_{k+2}]^T.
  std::mt19937 rng(3);
  const auto p = random_points(rng, 6, 3);
  for (double tension : {0.0, 0.4, -0.3}) {
    const double s = (1 - tension) / 2;
    const double M[4][4] = {{-s, 2 - s, s - 2, s}, {2 * s, s - 3, 3 - 2 * s, -s}, {-s, 0, s, 0}, {0, 1, 0, 0}};
    const PiecewiseCubic curve = catmull_rom(p, 3, std::nullopt, CatmullRomOptions{0.0, tension, false});
    for (std::size_t k = 1; k + 2 < p.size(); ++k) {
      Point abcd[4];
      for (int r = 0; r < 4; ++r)
        abcd[r] = M[r][0] * p[k - 1] + M[r][1] * p[k] + M[r][2] * p[k + 1] + M[r][3] * p[k + 2];
      const CubicSegment& seg = curve.segment(k);
      EXPECT_LT(
          max_abs(seg.c3 - abcd[0]) + max_abs(seg.c2 - abcd[1]) + max_abs(seg.c1 - abcd[2]) + max_abs(seg.c0 - abcd[3]),
          kExact)
          << "tension " << tension << " segment " << k;
    }
  }
}

// ---- Bezier ---------------------------------------------------------------------------------

double binomial(int n, int k) {
  double b = 1.0;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

// The Bernstein sum B(u) = sum_i C(n, i) u^i (1 - u)^(n - i) b_i, independent of de Casteljau.
Point bernstein(const std::vector<Point>& b, double u) {
  const int n = static_cast<int>(b.size()) - 1;
  Point sum(0.0);
  for (int i = 0; i <= n; ++i) sum += binomial(n, i) * std::pow(u, i) * std::pow(1 - u, n - i) * b[i];
  return sum;
}

TEST(BezierPoint, DeCasteljauEqualsTheBernsteinSumForEveryDegree) {
  std::mt19937 rng(11);
  for (std::size_t degree = 0; degree <= 7; ++degree) {
    const auto b = random_points(rng, degree + 1, 3);
    for (double u : {0.0, 0.13, 0.5, 0.77, 1.0})
      EXPECT_LT(max_abs(bezier_point(b, u) - bernstein(b, u)), kExact) << "degree " << degree << " u " << u;
  }
}

TEST(BezierPoint, TheNotesEndPropertiesHold) {
  // P(0) = p_0, P(1) = p_n, P'(0) = n (p_1 - p_0), P'(1) = n (p_n - p_{n-1}).
  std::mt19937 rng(12);
  for (std::size_t degree = 1; degree <= 6; ++degree) {
    const auto b = random_points(rng, degree + 1, 2);
    const double n = static_cast<double>(degree);
    EXPECT_EQ(bezier_point(b, 0.0), b.front());
    EXPECT_EQ(bezier_point(b, 1.0), b.back());
    EXPECT_LT(max_abs(bezier_point(b, 0.0, 1) - n * (b[1] - b[0])), kExact);
    EXPECT_LT(max_abs(bezier_point(b, 1.0, 1) - n * (b[degree] - b[degree - 1])), kExact);
    // Beyond the degree every derivative vanishes.
    EXPECT_EQ(bezier_point(b, 0.4, static_cast<int>(degree) + 1), Point(0.0));
  }
}

TEST(BezierPoint, DerivativesMatchCentralDifferences) {
  std::mt19937 rng(13);
  const auto b = random_points(rng, 6, 3);
  constexpr double step = 1e-5;  // central differences: O(step^2) truncation, O(1e-16/step) roundoff
  for (double u : {0.1, 0.45, 0.9}) {
    const Point d1 = (bezier_point(b, u + step) - bezier_point(b, u - step)) / (2 * step);
    const Point d2 = (bezier_point(b, u + step, 1) - bezier_point(b, u - step, 1)) / (2 * step);
    EXPECT_LT(max_abs(bezier_point(b, u, 1) - d1), 1e-6 * (1 + max_abs(d1)));
    EXPECT_LT(max_abs(bezier_point(b, u, 2) - d2), 1e-6 * (1 + max_abs(d2)));
  }
}

TEST(BezierPoint, CubicAgreesWithTheSegmentAndBulkWithScalar) {
  std::mt19937 rng(14);
  const auto b = random_points(rng, 4, 4);
  const CubicSegment s = bezier_segment(b[0], b[1], b[2], b[3]);
  std::vector<double> u = {0.0, 0.3, 0.6, 1.0, 1.5};
  std::vector<double> out(u.size() * 4);
  bezier_points(b, 4, u.data(), u.size(), 1, out.data());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double x = u[i];
    EXPECT_LT(max_abs(bezier_point(b, x) - (s.c0 + x * (s.c1 + x * (s.c2 + x * s.c3)))), kExact);
    const Point d = bezier_point(b, x, 1);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(out[i * 4 + k], d[k]);
  }
}

TEST(BezierPoint, StaysInsideTheControlPolygonsBoundingInterval) {
  // 1-D convex hull: the curve never leaves [min b_i, max b_i] on u in [0, 1].
  const std::vector<Point> b = {Point(0.0), Point(5, 0, 0, 0), Point(-2, 0, 0, 0), Point(1, 0, 0, 0),
                                Point(3, 0, 0, 0)};
  for (int i = 0; i <= 100; ++i) {
    const double x = bezier_point(b, i / 100.0).x;
    EXPECT_GE(x, -2.0);
    EXPECT_LE(x, 5.0);
  }
}

TEST(BezierPath, ExportsTheControlsItWasGivenInBlendersOrder) {
  std::mt19937 rng(15);
  for (bool closed : {false, true}) {
    const auto controls = random_points(rng, closed ? 9 : 10, 3);  // 3 segments either way
    const PiecewiseCubic path = bezier_path(controls, 3, std::vector<double>{0.0, 2.0, 2.5, 6.0}, closed);
    ASSERT_EQ(path.segment_count(), 3u);
    const auto exported = path.to_bezier();
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t i = 0; i < 4; ++i)
        EXPECT_LT(max_abs(exported[j][i] - controls[(3 * j + i) % controls.size()]), kExact) << j << " " << i;
    // Through the anchors, leaving a_j along 3 (r_j - a_j) / h_j.
    EXPECT_LT(max_abs(path.evaluate(2.5) - controls[6]), kExact);
    EXPECT_LT(max_abs(path.evaluate(2.0, 1) - 3.0 * (controls[4] - controls[3]) / 0.5), 1e-11);
    EXPECT_LT(max_abs(path.evaluate(6.0) - (closed ? controls[0] : controls[9])), kExact);
  }
}

TEST(BezierPath, BadCountsAndTimesAreRejected) {
  const std::vector<Point> five(5, Point(0.0));
  EXPECT_EQ(message_of([&] { bezier_path(five, 2); }),
            "an open Bezier path needs 3k + 1 control points (anchor, right handle, left handle, anchor, ...), k >= 1, "
            "got 5");
  EXPECT_EQ(
      message_of([&] { bezier_path(five, 2, std::nullopt, true); }),
      "a closed Bezier path needs 3k control points (anchor, right handle, left handle, ...; the last is the first "
      "anchor's left handle), k >= 1, got 5");
  const std::vector<Point> seven(7, Point(0.0));
  EXPECT_EQ(message_of([&] {
              bezier_path(seven, 2, std::vector<double>{0, 1});
            }),
            "times must have 3 entries (one per anchor) for 2 Bezier segments, got 2");
  EXPECT_EQ(message_of([&] { bezier_point({}, 0.5); }), "a Bezier curve needs at least 1 control point, got 0");
  EXPECT_EQ(message_of([&] { bezier_point(seven, NAN); }), "Bezier parameter u must be finite, got nan");
  EXPECT_EQ(message_of([&] { bezier_point(seven, 0.5, -1); }), "derivative must be >= 0, got -1");
}

// ---- uniform cubic B-spline -----------------------------------------------------------------

TEST(UniformBSpline, SegmentsAreTheBasisFunctionsClosedForm) {
  // Uniform cubic B-spline basis on u in [0, 1]: (1-u)^3/6, (3u^3 - 6u^2 + 4)/6,
  // (-3u^3 + 3u^2 + 3u + 1)/6, u^3/6.
  std::mt19937 rng(21);
  const auto p = random_points(rng, 7, 3);
  const PiecewiseCubic open = uniform_bspline(p, 3);
  const PiecewiseCubic closed = uniform_bspline(p, 3, true);
  EXPECT_EQ(open.segment_count(), 4u);
  EXPECT_EQ(closed.segment_count(), 7u);
  EXPECT_EQ(open.t_end(), 4.0);
  for (std::size_t k = 0; k < 7; ++k) {
    for (double u : {0.0, 0.25, 0.6, 1.0}) {
      const double b0 = std::pow(1 - u, 3) / 6, b1 = (3 * u * u * u - 6 * u * u + 4) / 6,
                   b2 = (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, b3 = u * u * u / 6;
      if (k < 4) {
        const Point expected = b0 * p[k] + b1 * p[k + 1] + b2 * p[k + 2] + b3 * p[k + 3];
        EXPECT_LT(max_abs(open.evaluate_segment(k, u) - expected), kExact);
      }
      const Point expected = b0 * p[(k + 6) % 7] + b1 * p[k] + b2 * p[(k + 1) % 7] + b3 * p[(k + 2) % 7];
      EXPECT_LT(max_abs(closed.evaluate_segment(k, u) - expected), kExact);
    }
  }
}

TEST(UniformBSpline, ReproducesEvenlySpacedCollinearControlsAsUniformMotion) {
  // Linear precision: p_i = a + i v gives P(t) = a + (t + 1) v on the open curve.
  const Point a(1, -2, 0.5, 0), v(0.5, 1, -1, 0);
  std::vector<Point> p;
  for (int i = 0; i < 6; ++i) p.push_back(a + static_cast<double>(i) * v);
  const PiecewiseCubic curve = uniform_bspline(p, 3);
  for (double t = 0.0; t <= 3.0; t += 0.125) {
    EXPECT_LT(max_abs(curve.evaluate(t) - (a + (t + 1) * v)), kExact);
    EXPECT_LT(max_abs(curve.evaluate(t, 1) - v), kExact);
    EXPECT_LT(max_abs(curve.evaluate(t, 2)), kExact);
  }
}

TEST(UniformBSpline, TripledEndPointsAreInterpolated) {
  const std::vector<Point> p = {Point(0.0),        Point(0.0),        Point(0.0),       Point(2, 3, 0, 0),
                                Point(5, 1, 0, 0), Point(5, 1, 0, 0), Point(5, 1, 0, 0)};
  const PiecewiseCubic curve = uniform_bspline(p, 2);
  EXPECT_LT(max_abs(curve.evaluate(0.0) - p.front()), kExact);
  EXPECT_LT(max_abs(curve.evaluate(curve.t_end()) - p.back()), kExact);
}

TEST(UniformBSpline, TooFewControlPointsAreRejected) {
  const std::vector<Point> three(3, Point(0.0));
  EXPECT_EQ(message_of([&] { uniform_bspline(three, 2); }),
            "an open uniform cubic B-spline needs at least 4 points, got 3");
  EXPECT_EQ(uniform_bspline(three, 2, true).segment_count(), 3u);
  EXPECT_EQ(message_of([&] {
              uniform_bspline({Point(0.0), Point(1.0)}, 2, true);
            }),
            "a closed uniform cubic B-spline needs at least 3 points, got 2");
}

// 2-D convex hull by Andrew's monotone chain: the hull's vertices counter-clockwise, collinear
// points dropped (cross <= 0 pops).
double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

std::vector<Point> convex_hull_2d(std::vector<Point> points) {
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Point> hull(2 * points.size());
  std::size_t k = 0;
  for (const Point& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

// A point is inside a counter-clockwise convex polygon when it is left of (or on) every edge:
// cross(v_i, v_{i+1}, x) >= -tolerance * |edge| (a distance of at most `tolerance` outside).
bool inside_convex_polygon(const Point& x, const std::vector<Point>& hull, double tolerance) {
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point &a = hull[i], &b = hull[(i + 1) % hull.size()];
    if (cross(a, b, x) < -tolerance * glm::length(b - a)) return false;
  }
  return true;
}

// de Casteljau forms convex combinations only: the points it returns lie in the hull up to
// the rounding of a few dozen such steps on coordinates of size 3.
constexpr double kHullDistance = 1e-13;

TEST(BezierPoint, StaysInTheConvexHullOfItsControlPolygon) {
  std::mt19937 rng(15);
  for (std::size_t degree : {3u, 4u, 6u}) {
    for (int trial = 0; trial < 20; ++trial) {
      const auto b = random_points(rng, degree + 1, 2);
      const std::vector<Point> hull = convex_hull_2d(b);
      // The hull test itself: the centroid is inside, a vertex pushed outwards is not.
      Point centroid(0.0);
      for (const Point& v : hull) centroid += v / static_cast<double>(hull.size());
      ASSERT_TRUE(inside_convex_polygon(centroid, hull, 0.0));
      ASSERT_FALSE(inside_convex_polygon(hull[0] + 0.01 * (hull[0] - centroid), hull, kHullDistance));
      for (int i = 0; i <= 200; ++i) {
        const Point p = bezier_point(b, i / 200.0);
        EXPECT_TRUE(inside_convex_polygon(p, hull, kHullDistance))
            << "degree " << degree << " trial " << trial << " u = " << i / 200.0;
      }
    }
  }
}

// ---- monotone cubic -------------------------------------------------------------------------

std::vector<Point> as_points(const std::vector<double>& values) {
  std::vector<Point> p;
  for (double v : values) p.push_back(Point(v, 0, 0, 0));
  return p;
}

TEST(MonotoneCubic, TangentsFollowThePapersFormulas) {
  // times 0, 1, 2, 4; values 0, 1, 3, 4: h = (1, 1, 2), s = (1, 2, 0.5). By hand from the header:
  // steffen: m_1 = 2 min(1, 2, 1.5/2) = 1.5, m_2 = 2 min(2, 0.5, 1.5/2) = 1, ends 0.5 and 0
  //          (p_3 = 0.5 (1 + 2/3) - 2 (2/3) = -0.5 has the wrong sign);
  // pchip:   m_1 = 6 / (3/1 + 3/2) = 4/3, m_2 = 9 / (5/2 + 4/0.5) = 6/7, ends d_0 = 0.5,
  //          d_3 = ((4 + 1) 0.5 - 2 * 2) / 3 = -0.5 -> 0.
  const std::vector<double> values = {0, 1, 3, 4}, times = {0, 1, 2, 4};
  const std::vector<double> steffen = monotone_tangents(values, times, MonotoneMethod::Steffen);
  const std::vector<double> pchip = monotone_tangents(values, times, MonotoneMethod::Pchip);
  const std::vector<double> steffen_expected = {0.5, 1.5, 1.0, 0.0}, pchip_expected = {0.5, 4.0 / 3.0, 6.0 / 7.0, 0.0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(steffen[i], steffen_expected[i], kExact) << i;
    EXPECT_NEAR(pchip[i], pchip_expected[i], kExact) << i;
  }
  const PiecewiseCubic curve = monotone_cubic(as_points(values), 1, times);
  EXPECT_NEAR(curve.evaluate(1.0, 1).x, 1.5, kExact);
}

TEST(MonotoneCubic, NeverOvershootsRandomMonotoneData) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> step(0.0, 2.0);
  std::bernoulli_distribution flat(0.2);
  for (int trial = 0; trial < 40; ++trial) {
    const double direction = trial % 2 ? 1.0 : -1.0;
    const std::size_t n = 3 + trial % 9;
    const std::vector<double> times = random_times(rng, n);
    std::vector<double> values{0.0};
    for (std::size_t i = 1; i < n; ++i) values.push_back(values.back() + (flat(rng) ? 0.0 : direction * step(rng)));
    for (MonotoneMethod method : {MonotoneMethod::Steffen, MonotoneMethod::Pchip}) {
      const PiecewiseCubic curve = monotone_cubic(as_points(values), 1, times, method);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        double previous = values[k];
        for (int i = 1; i <= 64; ++i) {
          const double y = curve.evaluate_segment(k, i / 64.0).x;
          // Monotone along the data's direction (roundoff aside) and so between the keys.
          EXPECT_GE(direction * (y - previous), -kExact) << "trial " << trial << " segment " << k;
          previous = y;
        }
        EXPECT_NEAR(previous, values[k + 1], kExact);
      }
    }
  }
}

TEST(MonotoneCubic, ExtremaSitAtKeysOnArbitraryData) {
  // Not monotone overall, still no overshoot: every segment stays between its two key values.
  std::mt19937 rng(32);
  std::normal_distribution<double> value(0.0, 2.0);
  const std::size_t n = 25;
  const std::vector<double> times = random_times(rng, n);
  std::vector<double> values(n);
  for (auto& v : values) v = value(rng);
  for (MonotoneMethod method : {MonotoneMethod::Steffen, MonotoneMethod::Pchip}) {
    const PiecewiseCubic curve = monotone_cubic(as_points(values), 1, times, method);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double low = std::min(values[k], values[k + 1]), high = std::max(values[k], values[k + 1]);
      for (int i = 0; i <= 64; ++i) {
        const double y = curve.evaluate_segment(k, i / 64.0).x;
        EXPECT_GE(y, low - kExact);
        EXPECT_LE(y, high + kExact);
      }
    }
  }
}

TEST(MonotoneCubic, DerivativeInsideEachSegmentHasItsChordsSign) {
  // On arbitrary data (with plateaus) each segment is monotone in the direction of its chord:
  // strictly inside, sign(P') = sign(s_k), and P' = 0 exactly on a plateau (both tangents 0).
  std::mt19937 rng(33);
  std::normal_distribution<double> value(0.0, 2.0);
  for (int trial = 0; trial < 24; ++trial) {
    const std::size_t n = 3 + trial;
    const std::vector<double> times = random_times(rng, n);
    std::vector<double> values(n);
    for (auto& v : values) v = value(rng);
    // A plateau ending at key 1, in the middle or at the last key (or none).
    const std::size_t plateau_end[] = {1, n / 2, n - 1};
    if (trial % 4 < 3) values[plateau_end[trial % 4]] = values[plateau_end[trial % 4] - 1];
    for (MonotoneMethod method : {MonotoneMethod::Steffen, MonotoneMethod::Pchip}) {
      const PiecewiseCubic curve = monotone_cubic(as_points(values), 1, times, method);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        const double slope = values[k + 1] - values[k];
        for (int i = 1; i < 64; ++i) {
          const double derivative = curve.evaluate_segment(k, i / 64.0, 1).x;
          if (slope == 0.0)
            EXPECT_EQ(derivative, 0.0) << "trial " << trial << " segment " << k << " u = " << i / 64.0;
          else
            EXPECT_GT(derivative * slope, 0.0) << "trial " << trial << " segment " << k << " u = " << i / 64.0;
        }
      }
    }
  }
}

TEST(MonotoneCubic, TangentsVanishExactlyAtTheLocalExtrema) {
  // An interior key is a local extremum (or on a plateau's edge) when s_{k-1} s_k <= 0: both
  // methods set its tangent to 0 there, and only there. At the ends both test the same
  // three-point slope d = ((2 h_0 + h_1) s_0 - h_0 s_1) / (h_0 + h_1) against s_0, so steffen's
  // zero end tangents are pchip's.
  std::mt19937 rng(34);
  std::normal_distribution<double> value(0.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 3 + trial;
    const std::vector<double> times = random_times(rng, n);
    std::vector<double> values(n);
    for (auto& v : values) v = value(rng);
    if (trial % 3 == 0) values[n / 2] = values[n / 2 - 1];  // a plateau
    const std::vector<double> steffen = monotone_tangents(values, times, MonotoneMethod::Steffen);
    const std::vector<double> pchip = monotone_tangents(values, times, MonotoneMethod::Pchip);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const bool extremum = (values[i] - values[i - 1]) * (values[i + 1] - values[i]) <= 0.0;
      EXPECT_EQ(steffen[i] == 0.0, extremum) << "trial " << trial << " key " << i;
      EXPECT_EQ(pchip[i] == 0.0, extremum) << "trial " << trial << " key " << i;
    }
    for (std::size_t i : {std::size_t{0}, n - 1})
      EXPECT_EQ(steffen[i] == 0.0, pchip[i] == 0.0) << "trial " << trial << " end key " << i;
  }
}

TEST(MonotoneCubic, FlatKeysStayFlatAndTwoKeysAreALine) {
  const PiecewiseCubic plateau = monotone_cubic(as_points({0, 2, 2, 5}), 1, {0, 1, 3, 4});
  for (double t = 1.0; t <= 3.0; t += 0.25) EXPECT_EQ(plateau.evaluate(t).x, 2.0);
  const PiecewiseCubic line = monotone_cubic(as_points({1, 4}), 1, {2, 5}, MonotoneMethod::Pchip);
  EXPECT_NEAR(line.evaluate(3.0).x, 2.0, kExact);
  EXPECT_NEAR(line.evaluate(3.0, 2).x, 0.0, kExact);
}

TEST(MonotoneCubic, BadInputIsRejectedNamingIt) {
  const std::vector<Point> p = {Point(0, 1, 0, 0), Point(1, 2, 0, 0), Point(2, 2, 0, 0)};
  EXPECT_EQ(message_of([&] {
              monotone_cubic(p, 2, {0, 1, 2});
            }),
            "monotone cubic interpolation takes 1-D values (one channel, e.g. an F-curve), got points of dimension 2; "
            "interpolate each channel separately");
  EXPECT_EQ(message_of([&] {
              monotone_cubic(as_points({0, 1, 2}), 1, {0, 1});
            }),
            "times must have 3 entries for 3 points, got 2");
  EXPECT_EQ(message_of([&] {
              monotone_cubic(as_points({0, 1, 2}), 1, {0, 2, 1});
            }),
            "times must increase strictly: times[2] = 1 after times[1] = 2");
  EXPECT_EQ(message_of([&] { monotone_cubic(as_points({0}), 1, {0}); }),
            "a monotone cubic needs at least 2 points, got 1");
  EXPECT_EQ(message_of([&] { parse_monotone_method("akima"); }),
            "unknown monotone method 'akima' (expected 'steffen' or 'pchip')");
}

}  // namespace
}  // namespace pathpace
