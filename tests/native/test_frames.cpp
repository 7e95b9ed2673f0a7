// Frames along sampled paths: tangent frames, rotation-minimizing frames against the analytic
// RMF of a helix, closing on a closed knot, Frenet frames and their straight-run fallback,
// banking, smoothing, and the quaternions that carry the object's local axes onto the frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <random>

#include "pathpace/catmull_rom.hpp"
#include "pathpace/constants.hpp"
#include "pathpace/frames.hpp"
#include "pathpace/timing.hpp"
#include "test_support.hpp"

namespace pathpace {
namespace {

constexpr double kTight = 1e-12;

// Circular helix of radius a and pitch 2 pi b, parametrized by arc length s (c = sqrt(a^2 + b^2)):
//   x = (a cos(s/c), a sin(s/c), b s/c),  T = (-a sin, a cos, b) / c,  N = (-cos, -sin, 0),
//   B = T x N = (b sin, -b cos, a) / c,   curvature a / c^2,  torsion tau = b / c^2.
// Frenet-Serret: N' = -kappa T + tau B, B' = -tau N. A rotation-minimizing normal
// r = cos(theta) N + sin(theta) B has r' = -kappa cos(theta) T + (theta' + tau)(cos(theta) B - sin(theta) N),
// which is along T exactly when theta' = -tau: theta(s) = theta_0 - tau s. The tangent-mode start
// U_0 = normalize(z - (z . T) T) = B(0), i.e. theta_0 = pi/2, so r(s) = sin(tau s) N + cos(tau s) B.
struct Helix {
  double a = 2.0, b = 0.7;
  double c() const { return std::hypot(a, b); }
  double tau() const { return b / (c() * c()); }
  Vec3 position(double s) const { return Vec3(a * std::cos(s / c()), a * std::sin(s / c()), b * s / c()); }
  Vec3 tangent(double s) const { return Vec3(-a * std::sin(s / c()), a * std::cos(s / c()), b) / c(); }
  Vec3 second(double s) const { return Vec3(-a * std::cos(s / c()), -a * std::sin(s / c()), 0.0) / (c() * c()); }
  Vec3 normal(double s) const { return Vec3(-std::cos(s / c()), -std::sin(s / c()), 0.0); }
  Vec3 binormal(double s) const { return Vec3(b * std::sin(s / c()), -b * std::cos(s / c()), a) / c(); }
  Vec3 rmf_up(double s) const { return std::sin(tau() * s) * normal(s) + std::cos(tau() * s) * binormal(s); }
};

struct Samples {
  std::vector<double> s;
  std::vector<Vec3> x, d1, d2;
};

Samples sample_helix(const Helix& h, double length, int count) {
  Samples out;
  for (int i = 0; i < count; ++i) {
    const double s = length * i / (count - 1);
    out.s.push_back(s);
    out.x.push_back(h.position(s));
    out.d1.push_back(h.tangent(s));
    out.d2.push_back(h.second(s));
  }
  return out;
}

// Twist rate about the tangent, (dU/ds) . (T x U): the tangential component of the frame's
// angular velocity (for U normal to T, (omega x U) . (T x U) = omega . T). Central differences.
std::vector<double> twist_rates(const Samples& p, const FrameVectors& f) {
  std::vector<double> rates;
  for (std::size_t i = 1; i + 1 < f.up.size(); ++i) {
    const double ds = glm::length(p.x[i + 1] - p.x[i]) + glm::length(p.x[i] - p.x[i - 1]);
    rates.push_back(glm::dot((f.up[i + 1] - f.up[i - 1]) / ds, glm::cross(f.forward[i], f.up[i])));
  }
  return rates;
}

using testing::error_of;

// ---- minimal twist --------------------------------------------------------------------------

TEST(MinimalTwistFrames, HelixMatchesTheAnalyticRotationMinimizingFrame) {
  const Helix h;
  const double length = 4.0 * kPi * h.c();  // two turns
  const Samples p = sample_helix(h, length, 2001);
  const FrameVectors f = minimal_twist_frames(p.x, p.d1, Vec3(0, 0, 1), false);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    EXPECT_LT(glm::length(f.forward[i] - h.tangent(p.s[i])), kTight);
    worst = std::max(worst, glm::length(f.up[i] - h.rmf_up(p.s[i])));
  }
  EXPECT_LT(worst, 1e-6);
  // The comparison is not vacuous: the frame has turned far from its start and from Frenet.
  EXPECT_GT(glm::length(f.up.back() - f.up.front()), 0.5);
  EXPECT_GT(glm::length(f.up.back() - h.binormal(length)), 0.5);
}

TEST(MinimalTwistFrames, HelixTwistRateIsZeroWhileFrenetTwistsAtTheTorsion) {
  const Helix h;
  // Central differences of U err by h^2 |U'''| / 6 ~ 1e-7 in the twist rate at this spacing (h = 0.005).
  const Samples p = sample_helix(h, 3.0 * kPi * h.c(), 4001);
  const auto rmf = twist_rates(p, minimal_twist_frames(p.x, p.d1, Vec3(0, 0, 1), false));
  const auto frenet = twist_rates(p, frenet_frames(p.d1, p.d2, Vec3(0, 0, 1)));
  for (std::size_t i = 0; i < rmf.size(); ++i) {
    EXPECT_NEAR(rmf[i], 0.0, 1e-6) << i;
    EXPECT_NEAR(frenet[i], h.tau(), 1e-4) << i;  // B' . (T x B) = -tau N . (-N) = tau
  }
}

// Trefoil knot: closed, not planar, so transporting the frame once around leaves a twist.
Samples sample_trefoil(int count) {
  Samples out;
  for (int i = 0; i < count; ++i) {
    const double t = 2.0 * kPi * i / (count - 1);
    const double r = 2.0 + std::cos(3 * t), dr = -3.0 * std::sin(3 * t);
    out.s.push_back(t);
    out.x.push_back(Vec3(r * std::cos(2 * t), r * std::sin(2 * t), std::sin(3 * t)));
    out.d1.push_back(Vec3(dr * std::cos(2 * t) - 2 * r * std::sin(2 * t),
                          dr * std::sin(2 * t) + 2 * r * std::cos(2 * t), 3 * std::cos(3 * t)));
  }
  out.x.back() = out.x.front();  // exactly closed
  out.d1.back() = out.d1.front();
  return out;
}

TEST(MinimalTwistFrames, ClosedLoopSpreadsTheLeftoverTwistEvenlyAndCloses) {
  const Samples p = sample_trefoil(4001);
  const FrameVectors open = minimal_twist_frames(p.x, p.d1, Vec3(0, 0, 1), false);
  const FrameVectors closed = minimal_twist_frames(p.x, p.d1, Vec3(0, 0, 1), true);
  const Vec3 t0 = open.forward[0];
  const double phi =
      std::atan2(glm::dot(glm::cross(open.up.back(), open.up[0]), t0), glm::dot(open.up.back(), open.up[0]));
  EXPECT_GT(std::abs(phi), 1e-2);  // without the correction it would not close
  EXPECT_LT(glm::length(closed.up.back() - closed.up.front()), kTight);
  // Twist rate: zero for the RMF, the constant phi / L once the leftover is spread.
  double length = 0.0;
  for (std::size_t i = 1; i < p.x.size(); ++i) length += glm::length(p.x[i] - p.x[i - 1]);
  const auto rates = twist_rates(p, closed);
  for (std::size_t i = 0; i < rates.size(); ++i) EXPECT_NEAR(rates[i], phi / length, 1e-5) << i;
}

TEST(MinimalTwistFrames, ClosedNeedsTheLoopToEndAtItsStart) {
  const Helix h;
  const Samples p = sample_helix(h, 5.0, 50);
  EXPECT_NE(error_of([&] { minimal_twist_frames(p.x, p.d1, Vec3(0, 0, 1), true); }).find("back at the first"),
            std::string::npos);
}

// ---- tangent mode ---------------------------------------------------------------------------

TEST(TangentFrames, UpLiesInThePlaneOfTangentAndWorldUp) {
  const Vec3 w = glm::normalize(Vec3(0.2, -0.3, 1.0));
  const Helix h;
  const Samples p = sample_helix(h, 20.0, 101);
  const FrameVectors f = tangent_frames(p.d1, w);
  for (std::size_t i = 0; i < p.s.size(); ++i) {
    const Vec3 T = f.forward[i], U = f.up[i];
    EXPECT_LT(glm::length(T - glm::normalize(p.d1[i])), kTight);
    EXPECT_NEAR(glm::length(U), 1.0, kTight);
    EXPECT_NEAR(glm::dot(T, U), 0.0, kTight);
    EXPECT_NEAR(glm::dot(glm::cross(T, U), w), 0.0, kTight);  // coplanar with T and w
    EXPECT_GT(glm::dot(U, w), 0.0);                           // toward world up, not away
  }
}

TEST(TangentFrames, VerticalTangentsKeepThePreviousUp) {
  const Vec3 z(0, 0, 1);
  // Tilted, then vertical: the vertical sample keeps the tilted sample's up, projected.
  FrameVectors f = tangent_frames({Vec3(1, 0, 1), Vec3(0, 0, 2), Vec3(0, 0, -1)}, z);
  const Vec3 first = glm::normalize(Vec3(-1, 0, 1));
  EXPECT_LT(glm::length(f.up[0] - first), kTight);
  EXPECT_LT(glm::length(f.up[1] - Vec3(-1, 0, 0)), kTight);
  EXPECT_LT(glm::length(f.up[2] - Vec3(-1, 0, 0)), kTight);
  // Starting vertical: the leading samples take the first usable sample's up.
  f = tangent_frames({Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(1, 0, 1)}, z);
  EXPECT_LT(glm::length(f.up[0] - Vec3(-1, 0, 0)), kTight);
  EXPECT_LT(glm::length(f.up[2] - first), kTight);
  // Vertical everywhere: the world axis least aligned with the tangent.
  f = tangent_frames({Vec3(0, 0, 1), Vec3(0, 0, 3)}, z);
  EXPECT_LT(glm::length(f.up[0] - Vec3(1, 0, 0)), kTight);
  EXPECT_LT(glm::length(f.up[1] - Vec3(1, 0, 0)), kTight);
}

TEST(TangentFrames, ZeroTangentsCarryTheNeighboursDirection) {
  const FrameVectors f = tangent_frames({Vec3(0.0), Vec3(0, 2, 0), Vec3(0.0), Vec3(3, 0, 0)}, Vec3(0, 0, 1));
  EXPECT_LT(glm::length(f.forward[0] - Vec3(0, 1, 0)), kTight);
  EXPECT_LT(glm::length(f.forward[2] - Vec3(0, 1, 0)), kTight);
  EXPECT_LT(glm::length(f.forward[3] - Vec3(1, 0, 0)), kTight);
  EXPECT_NE(error_of([] {
              tangent_frames({Vec3(0.0), Vec3(0.0)}, Vec3(0, 0, 1));
            }).find("does not move"),
            std::string::npos);
  EXPECT_NE(error_of([] { tangent_frames({Vec3(1, 0, 0)}, Vec3(0.0)); }).find("world_up"), std::string::npos);
}

// ---- Frenet ---------------------------------------------------------------------------------

TEST(FrenetFrames, HelixUpIsTheBinormal) {
  const Helix h;
  const Samples p = sample_helix(h, 15.0, 61);
  const FrameVectors f = frenet_frames(p.d1, p.d2, Vec3(0, 0, 1));
  for (std::size_t i = 0; i < p.s.size(); ++i) EXPECT_LT(glm::length(f.up[i] - h.binormal(p.s[i])), kTight);
}

TEST(FrenetFrames, StraightRunsCarryTheLastValidNormal) {
  // Straight along +x, a left quarter circle (centre (0, 1, 0)), straight along +y: N is +y on
  // the arc's start, so B = T x N = +z, carried over both straight runs.
  std::vector<Vec3> d1, d2;
  for (int i = 0; i < 5; ++i) d1.push_back(Vec3(1, 0, 0)), d2.push_back(Vec3(0.0));
  for (int i = 0; i <= 8; ++i) {
    const double a = 0.5 * kPi * i / 8;
    d1.push_back(Vec3(std::cos(a), std::sin(a), 0));
    d2.push_back(Vec3(-std::sin(a), std::cos(a), 0));
  }
  for (int i = 0; i < 5; ++i) d1.push_back(Vec3(0, 1, 0)), d2.push_back(Vec3(0.0));
  const FrameVectors f = frenet_frames(d1, d2, Vec3(0, 0, 1));
  for (std::size_t i = 0; i < d1.size(); ++i) EXPECT_LT(glm::length(f.up[i] - Vec3(0, 0, 1)), kTight) << i;
  // A line has no normal anywhere: the tangent-mode frame.
  const FrameVectors line = frenet_frames({Vec3(1, 0, 0), Vec3(1, 0, 0)}, {Vec3(0.0), Vec3(2, 0, 0)}, Vec3(0, 0, 1));
  EXPECT_LT(glm::length(line.up[1] - Vec3(0, 0, 1)), kTight);
}

// ---- banking and smoothing ------------------------------------------------------------------

TEST(Banking, LevelTurnBanksByLateralAccelerationIntoTheTurn) {
  const double radius = 4.0, v = 1.5, bank = 0.3;
  const Vec3 z(0, 0, 1);
  std::vector<Vec3> d1, d2, x;
  std::vector<double> speeds;
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * kPi * i / 16;
    x.push_back(radius * Vec3(std::cos(a), std::sin(a), 0));
    d1.push_back(v * Vec3(-std::sin(a), std::cos(a), 0));  // counter-clockwise: a left turn
    d2.push_back(v * v / radius * Vec3(-std::cos(a), -std::sin(a), 0));
    speeds.push_back(v);
  }
  const auto left = bank_angles(d1, d2, speeds, z, bank, 1.0);
  for (double angle : left) EXPECT_NEAR(angle, bank * v * v / radius, kTight);  // kappa v^2 = v^2 / R
  // The object's up axis then leans toward the centre of the turn.
  const FrameVectors f = tangent_frames(d1, z);
  const auto q = frame_orientations(f, left, Vec3(0, 1, 0), Vec3(0, 0, 1));
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Vec3 up = rotate(q[i], Vec3(0, 0, 1));
    EXPECT_NEAR(std::acos(glm::dot(up, z)), left[i], 1e-12);
    EXPECT_GT(glm::dot(up, -x[i]), 0.0) << i;                                    // -x is toward the centre
    EXPECT_LT(glm::length(rotate(q[i], Vec3(0, 1, 0)) - f.forward[i]), kTight);  // roll keeps forward
  }
  // Clockwise: the other way; and the clamp.
  std::vector<Vec3> d1r;
  for (const auto& d : d1) d1r.push_back(-d);
  for (double angle : bank_angles(d1r, d2, speeds, z, bank, 1.0)) EXPECT_NEAR(angle, -bank * v * v / radius, kTight);
  for (double angle : bank_angles(d1, d2, speeds, z, 100.0, 0.25)) EXPECT_EQ(angle, 0.25);
}

TEST(Banking, ZeroOnStraightRunsAndInVerticalLoops) {
  const Vec3 z(0, 0, 1);
  const Vec3 dir = glm::normalize(Vec3(0.3, -0.7, 0.2));
  // A straight run with acceleration along it (speeding up), and one with none.
  const auto straight = bank_angles({dir, 2.0 * dir}, {0.37 * dir, Vec3(0.0)}, {1.0, 2.0}, z, 5.0, 1.0);
  EXPECT_EQ(straight[0], 0.0);
  EXPECT_EQ(straight[1], 0.0);
  // A loop in the xz plane turns about y: no sideways lean.
  const auto loop =
      bank_angles({Vec3(1, 0, 0), Vec3(0, 0, 1)}, {Vec3(0, 0, 1), Vec3(-1, 0, 0)}, {1.0, 1.0}, z, 5.0, 1.0);
  EXPECT_NEAR(loop[0], 0.0, kTight);
  EXPECT_NEAR(loop[1], 0.0, kTight);
  EXPECT_NE(
      error_of([] { bank_angles({Vec3(1, 0, 0)}, {Vec3(0.0)}, {1.0}, Vec3(0, 0, 1), 1.0, -0.1); }).find("max_bank"),
      std::string::npos);
}

TEST(Smoothing, GaussianWindowKeepsLinesAndBoundsAndLowersPeaks) {
  std::vector<double> t, line, spike;
  for (int i = 0; i < 101; ++i) {
    t.push_back(0.5 * i);
    line.push_back(3.0 - 0.25 * t.back());
    spike.push_back(i == 50 ? 1.0 : 0.0);
  }
  // A symmetric kernel on uniform samples reproduces a line where the window (+-6 samples) does
  // not reach an end sample (whose share of the axis is half).
  const auto smooth_line = smooth_samples(t, line, 6.0);
  EXPECT_GT(std::abs(smooth_line[0] - line[0]), 0.1);  // at the ends it cannot
  for (int i = 7; i <= 93; ++i) EXPECT_NEAR(smooth_line[i], line[i], 1e-12) << i;
  const auto smooth_spike = smooth_samples(t, spike, 6.0);
  EXPECT_LT(smooth_spike[50], 0.25);
  EXPECT_GT(smooth_spike[50], 0.0);
  EXPECT_NEAR(smooth_spike[49], smooth_spike[51], 1e-14);
  EXPECT_EQ(smooth_spike[40], 0.0);  // outside the window of +-3
  for (double v : smooth_spike) EXPECT_GE(v, 0.0);
  EXPECT_EQ(smooth_samples(t, spike, 0.0), spike);
  std::vector<double> backwards = t;
  backwards[7] = -1.0;
  EXPECT_NE(error_of([&] { smooth_samples(backwards, spike, 2.0); }).find("parameters[7]"), std::string::npos);
}

// ---- orientations ---------------------------------------------------------------------------

TEST(FrameOrientations, EveryAxisPairLandsOnTheFrame) {
  const Helix h;
  const Samples p = sample_helix(h, 10.0, 21);
  const FrameVectors f = minimal_twist_frames(p.x, p.d1, Vec3(0, 0, 1), false);
  const std::vector<double> roll(p.s.size(), 0.0);
  const char* names[] = {"X", "-X", "Y", "-Y", "Z", "-Z"};
  int pairs = 0;
  for (const char* forward : names)
    for (const char* up : names) {
      if (forward[std::strlen(forward) - 1] == up[std::strlen(up) - 1]) {
        EXPECT_NE(error_of([&] { require_distinct_axes(forward, up); }).find("different axes"), std::string::npos);
        continue;
      }
      ++pairs;
      const Vec3 fa = parse_local_axis(forward, "forward"), ua = parse_local_axis(up, "up");
      const auto q = frame_orientations(f, roll, fa, ua);
      EXPECT_GE(q[0].w, 0.0);
      for (std::size_t i = 0; i < q.size(); ++i) {
        EXPECT_NEAR(glm::length(q[i]), 1.0, kTight);
        EXPECT_LT(glm::length(rotate(q[i], fa) - f.forward[i]), kTight) << forward << up;
        EXPECT_LT(glm::length(rotate(q[i], ua) - f.up[i]), kTight) << forward << up;
        if (i > 0) EXPECT_GE(glm::dot(q[i - 1], q[i]), 0.0);
      }
    }
  EXPECT_EQ(pairs, 24);
  EXPECT_NE(error_of([] { parse_local_axis("W", "forward"); }).find("'W'"), std::string::npos);
}

TEST(FrameOrientations, SignsStayContinuousOverManyTurns) {
  // Three full turns of a flat circle: the rotation angle passes 2 pi repeatedly, where a
  // matrix-to-quaternion conversion alone would flip sign.
  std::vector<Vec3> d1;
  for (int i = 0; i <= 300; ++i) d1.push_back(Vec3(-std::sin(0.0628 * i), std::cos(0.0628 * i), 0.0));
  const FrameVectors f = tangent_frames(d1, Vec3(0, 0, 1));
  const auto q = frame_orientations(f, std::vector<double>(d1.size(), 0.0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  for (std::size_t i = 1; i < q.size(); ++i) EXPECT_GT(glm::dot(q[i - 1], q[i]), 0.99) << i;
  // And the sequence really went round: some quaternion is the negative of its key's.
  bool negated = false;
  for (const auto& x : q) negated = negated || x.w < -0.5;
  EXPECT_TRUE(negated);
}

// ---- path_frames end to end --------------------------------------------------------------------

// The helix as a C1 Hermite curve through exact points and tangents at `knots` knots over
// s in [0, length], parametrized by s (position error ~ h^4 |x''''| / 384 ~ 1e-7 at h ~ 0.1).
PiecewiseCubic hermite_helix(const Helix& h, double length, int knots) {
  std::vector<double> s;
  std::vector<Point> points, tangents;
  for (int i = 0; i < knots; ++i) {
    s.push_back(length * i / (knots - 1));
    points.push_back(Point(h.position(s.back()), 0.0));
    tangents.push_back(Point(h.tangent(s.back()), 0.0));
  }
  return PiecewiseCubic::from_hermite(s, points, tangents, 3);
}

double distance_up_to_sign(const Quat& a, const Quat& b) { return std::min(glm::length(a - b), glm::length(a + b)); }

Vec3 tangent_of(const PiecewiseCubic& curve, double t) { return glm::normalize(Vec3(curve.evaluate(t, 1))); }

PathFrameOptions mode_options(FrameMode mode) {
  PathFrameOptions options;
  options.mode = mode;
  return options;
}

std::vector<double> random_parameters(std::mt19937& rng, const PiecewiseCubic& curve, int count) {
  std::uniform_real_distribution<double> t(curve.t_begin(), curve.t_end());
  std::vector<double> out(count);
  for (double& x : out) x = t(rng);
  std::sort(out.begin(), out.end());
  return out;
}

PiecewiseCubic random_curve(std::mt19937& rng, bool closed = false) {
  auto points = testing::random_points(rng, 7, 3);
  CatmullRomOptions options;
  options.closed = closed;
  return catmull_rom(points, 3, std::nullopt, options);
}

TEST(PathFrames, MinimalTwistOnAHelixCurveIsTheAnalyticRmf) {
  const Helix h;
  const double length = 4.0 * kPi * h.c();  // two turns
  const PiecewiseCubic curve = hermite_helix(h, length, 257);
  std::vector<double> s;
  for (int i = 0; i < 157; ++i) s.push_back(std::min(length * i / 156.0, curve.t_end()));  // off the grid
  const auto rmf = path_frames(curve, s, mode_options(FrameMode::MinimalTwist));
  double worst = 0.0, far_from_frenet = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_LT(glm::length(rotate(rmf[i], Vec3(0, 1, 0)) - tangent_of(curve, s[i])), kTight);
    worst = std::max(worst, glm::length(rotate(rmf[i], Vec3(0, 0, 1)) - h.rmf_up(s[i])));
    far_from_frenet = std::max(far_from_frenet, glm::length(rotate(rmf[i], Vec3(0, 0, 1)) - h.binormal(s[i])));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(far_from_frenet, 0.5);  // it is not the Frenet frame
}

TEST(PathFrames, MinimalTwistDependsOnlyOnItsOwnParameterAndConvergesWithTheGrid) {
  std::mt19937 rng(7);
  const PiecewiseCubic curve = random_curve(rng);
  const std::vector<double> t = random_parameters(rng, curve, 50);
  const PathFrameOptions options = mode_options(FrameMode::MinimalTwist);
  const auto full = path_frames(curve, t, options);
  std::vector<double> subset, reversed(t.rbegin(), t.rend());
  for (std::size_t i = 0; i < t.size(); i += 7) subset.push_back(t[i]);
  const auto some = path_frames(curve, subset, options), backwards = path_frames(curve, reversed, options);
  for (std::size_t i = 0; i < subset.size(); ++i) EXPECT_EQ(distance_up_to_sign(some[i], full[7 * i]), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(distance_up_to_sign(backwards[t.size() - 1 - i], full[i]), 0.0);
  // Against a 16 times finer transport grid: within the double reflection's O(h^4) error.
  PathFrameOptions fine = options;
  fine.minimal_twist_steps = 16 * kMinimalTwistStepsPerSegment;
  const auto reference = path_frames(curve, t, fine);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    worst = std::max(worst, glm::length(rotate(full[i], Vec3(0, 0, 1)) - rotate(reference[i], Vec3(0, 0, 1))));
  EXPECT_LT(worst, 1e-7);
  EXPECT_GT(worst, 0.0);  // the grids differ: the comparison is not of a thing with itself
}

TEST(PathFrames, ClosedCurveFrameClosesRepeatsEachLoopAndStartsFromTheTangentFrame) {
  std::vector<Point> points;
  for (int i = 0; i < 12; ++i) {
    const double t = 2.0 * kPi * i / 12.0, r = 2.0 + std::cos(3 * t);
    points.push_back(Point(r * std::cos(2 * t), r * std::sin(2 * t), std::sin(3 * t), 0.0));  // trefoil
  }
  CatmullRomOptions closed;
  closed.closed = true;
  PiecewiseCubic curve = catmull_rom(points, 3, std::nullopt, closed);
  curve.set_extrapolation(Extrapolation::Cyclic);
  const double t0 = curve.t_begin(), period = curve.t_end() - curve.t_begin();
  const PathFrameOptions options = mode_options(FrameMode::MinimalTwist);
  const auto ends = path_frames(curve, {t0, t0 + period}, options);
  EXPECT_LT(distance_up_to_sign(ends[0], ends[1]), kTight);
  EXPECT_LT(distance_up_to_sign(ends[0], path_frames(curve, {t0}, PathFrameOptions{})[0]), kTight);
  std::vector<double> t, shifted;
  for (int i = 0; i < 1200; ++i) t.push_back(t0 + 3.0 * period * i / 1199.0);
  for (int i = 0; i < 400; ++i) shifted.push_back(t[i] + period);
  const auto q = path_frames(curve, t, options), later = path_frames(curve, shifted, options);
  for (std::size_t i = 1; i < q.size(); ++i) EXPECT_GT(glm::dot(q[i - 1], q[i]), 0.9) << i;
  for (std::size_t i = 0; i < later.size(); ++i) EXPECT_LT(distance_up_to_sign(later[i], q[i]), kTight) << i;
  // The loop really leaves a twist to close: transported open along the same grid it does not.
  std::vector<Vec3> x, d1;
  for (int i = 0; i <= 12 * kMinimalTwistStepsPerSegment; ++i) {
    const double u = t0 + period * i / (12.0 * kMinimalTwistStepsPerSegment);
    x.push_back(Vec3(curve.evaluate(u)));
    d1.push_back(Vec3(curve.evaluate(u, 1)));
  }
  x.back() = x.front();
  const FrameVectors open = minimal_twist_frames(x, d1, Vec3(0, 0, 1), false);
  EXPECT_GT(glm::length(open.up.back() - open.up.front()), 1e-2);
}

// Signed roll of `banked` against `plain` about the forward (+Y) axis: positive leans left.
double roll_between(const Quat& banked, const Quat& plain) {
  const Quat relative = banked * glm::conjugate(plain);
  const Vec3 tangent = rotate(plain, Vec3(0, 1, 0));
  return -2.0 * std::atan2(glm::dot(Vec3(relative.x, relative.y, relative.z), tangent), relative.w);
}

TEST(PathFrames, MotionPathUsesCurveDirectionsAtItsParametersAndSpeedsPerFrame) {
  const std::vector<Point> points{Point(0, 0, 0, 0), Point(2, 0, 0, 0), Point(4, 0, 0, 0),  Point(6, 0, 0, 0),
                                  Point(8, 2, 0, 0), Point(8, 4, 0, 0), Point(10, 6, 0, 0), Point(12, 6, 0, 0)};
  CatmullRomOptions uniform;
  uniform.alpha = 0.0;
  const PiecewiseCubic curve = catmull_rom(points, 3, std::nullopt, uniform);
  const MotionPath path(curve, Timing::ease(1.0, 90.0));
  std::vector<double> frames;
  for (int f = 1; f <= 90; ++f) frames.push_back(f);
  std::vector<double> parameters(frames.size());
  path.sample_many(frames.data(), frames.size(), MotionQuantity::Parameter, parameters.data());
  for (FrameMode mode : {FrameMode::Tangent, FrameMode::MinimalTwist, FrameMode::Frenet}) {
    const auto along = path_frames(path, frames, mode_options(mode)),
               on_curve = path_frames(curve, parameters, mode_options(mode));
    for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(along[i], on_curve[i]);
  }
  // At rest (frame 1) it still faces along the curve; the bank uses the speed in units per frame.
  PathFrameOptions banked;
  banked.bank = 3.0;
  banked.max_bank = 1.0;
  const auto plain = path_frames(path, frames, PathFrameOptions{}), q = path_frames(path, frames, banked);
  EXPECT_LT(glm::length(rotate(q[0], Vec3(0, 1, 0)) - Vec3(1, 0, 0)), kTight);
  double largest = 0.0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const MotionSample s = path.sample(frames[i]);
    const Vec3 d1(curve.evaluate(s.parameter, 1)), d2(curve.evaluate(s.parameter, 2));
    const double kappa = glm::cross(d1, d2).z / std::pow(glm::length(d1), 3);
    const double speed = glm::length(Vec3(s.velocity));
    const double expected = std::clamp(3.0 * kappa * speed * speed, -1.0, 1.0);
    EXPECT_NEAR(roll_between(q[i], plain[i]), expected, kTight) << i;
    largest = std::max(largest, std::abs(expected));
  }
  EXPECT_GT(largest, 0.01);  // speeds per frame are small: the check is not 0 = 0
}

TEST(PathFrames, OptionsAreValidatedOnceWithTheValueInTheMessage) {
  std::mt19937 rng(8);
  const PiecewiseCubic curve = random_curve(rng);
  EXPECT_EQ(error_of([] { parse_frame_mode("x"); }),
            "unknown frame mode 'x' (expected 'tangent', 'minimal_twist' or 'frenet')");
  EXPECT_EQ(error_of([] { parse_axis("W", "forward"); }),
            "unknown forward axis 'W' (expected 'X', '-X', 'Y', '-Y', 'Z' or '-Z')");
  for (const auto& entry : kFrameModeNames) EXPECT_EQ(parse_frame_mode(entry.name), entry.value);
  for (const auto& entry : kAxisNames) {
    EXPECT_EQ(parse_axis(entry.name, "up"), entry.value);
    EXPECT_EQ(glm::length(axis_vector(entry.value)), 1.0);
  }
  auto error_with = [&](auto change) {
    PathFrameOptions options;
    change(options);
    return error_of([&] { path_frames(curve, {0.5}, options); });
  };
  EXPECT_EQ(error_with([](PathFrameOptions& o) { o.forward = Axis::Z, o.up = Axis::NegativeZ; }),
            "forward and up must be different axes, got forward = 'Z' and up = '-Z'");
  EXPECT_NE(error_with([](PathFrameOptions& o) { o.world_up = Vec3(0.0); }).find("world_up"), std::string::npos);
  EXPECT_NE(error_with([](PathFrameOptions& o) { o.max_bank = -1.0; }).find("max_bank"), std::string::npos);
  EXPECT_NE(error_with([](PathFrameOptions& o) { o.bank = NAN; }).find("bank must be finite"), std::string::npos);
  EXPECT_NE(error_with([](PathFrameOptions& o) { o.bank_smoothing = -2.0; }).find("-2"), std::string::npos);
  EXPECT_NE(error_with([](PathFrameOptions& o) { o.minimal_twist_steps = 0; }).find("at least 1"), std::string::npos);
  const PiecewiseCubic flat = catmull_rom(testing::random_points(rng, 4, 2), 2, std::nullopt);
  EXPECT_NE(error_of([&] { path_frames(flat, {0.5}, PathFrameOptions{}); }).find("3-D"), std::string::npos);
  // Checked before sampling: even with nothing to sample.
  EXPECT_NE(error_of([&] { path_frames(flat, {}, PathFrameOptions{}); }).find("3-D"), std::string::npos);
  EXPECT_TRUE(path_frames(curve, {}, PathFrameOptions{}).empty());
  EXPECT_NE(error_of([&] { path_frames(curve, {NAN}, PathFrameOptions{}); }).find("NaN"), std::string::npos);
}

}  // namespace
}  // namespace pathpace
