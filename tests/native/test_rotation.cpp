// Quaternion rotation and rotation splines: the composition law in PathPace's convention and in
// the notes', slerp, and for every spline method interpolation at keys, unit norm, sign
// continuity, C1 across keys with uneven times (measured by finite differences of the values),
// exact angular velocities, agreement with the Euclidean Catmull-Rom on coaxial keys and with
// Shoemake's squad on uniform keys, and the accumulated angle.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "pathpace/catmull_rom.hpp"
#include "pathpace/rotation.hpp"
#include "test_support.hpp"

namespace pathpace {
namespace {

// Roundoff bound for a handful of quaternion products and trig calls on O(1) data.
constexpr double kTight = 1e-13;
// One-sided second-order differences q'(t) ~ (3 q(t) - 4 q(t - d) + q(t - 2d)) / (2d) with
// d = 1e-4: truncation d^2 |q'''| / 3 ~ 1e-8 for the O(1)-O(10) derivatives below, roundoff 1e-12.
constexpr double kStep = 1e-4;
constexpr double kDifferenceTolerance = 1e-6;

const RotationMethod kAllMethods[] = {RotationMethod::Slerp, RotationMethod::Squad, RotationMethod::CatmullRom,
                                      RotationMethod::KochanekBartels};
const RotationMethod kSmoothMethods[] = {RotationMethod::Squad, RotationMethod::CatmullRom,
                                         RotationMethod::KochanekBartels};

Quat random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(Quat(g(rng), g(rng), g(rng), g(rng)));
}

Vec3 random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> c(-scale, scale);
  return Vec3(c(rng), c(rng), c(rng));
}

// Keys a random walk apart (each step a rotation of up to ~100 degrees), with arbitrary signs
// and norms so the spline has to canonicalize and normalize them.
std::vector<Quat> walk_keys(std::mt19937& rng, std::size_t n) {
  std::vector<Quat> keys{random_unit(rng)};
  std::uniform_real_distribution<double> scale(0.5, 3.0);
  for (std::size_t i = 1; i < n; ++i) keys.push_back(keys.back() * quat_exp(random_vector(rng, 0.5)));
  for (std::size_t i = 0; i < n; ++i) keys[i] *= (i % 3 == 1 ? -1.0 : 1.0) * scale(rng);
  return keys;
}

std::vector<double> uneven_times(std::mt19937& rng, std::size_t n) {
  return testing::uneven_times(rng, n, -1.5, 0.25, 4.0);
}

double distance_up_to_sign(const Quat& a, const Quat& b) { return std::min(glm::length(a - b), glm::length(a + b)); }

// World angular velocity 2 vec(q' q*) from a derivative estimate.
Vec3 omega_from(const Quat& q, const Quat& dq) { return angular_velocity_from_derivative(q, dq); }

Vec3 left_difference(const RotationSpline& s, double t) {
  const Quat q = s.evaluate(t);
  return omega_from(q, (3.0 * q - 4.0 * s.evaluate(t - kStep) + s.evaluate(t - 2 * kStep)) / (2 * kStep));
}

Vec3 right_difference(const RotationSpline& s, double t) {
  const Quat q = s.evaluate(t);
  return omega_from(q, (-3.0 * q + 4.0 * s.evaluate(t + kStep) - s.evaluate(t + 2 * kStep)) / (2 * kStep));
}

RotationSplineOptions options_for(RotationMethod method, bool closed = false) {
  RotationSplineOptions o;
  o.method = method;
  o.closed = closed;
  if (method == RotationMethod::KochanekBartels) {
    o.tension = 0.2;
    o.bias = -0.3;  // continuity 0: still C1
  }
  return o;
}

// ---- convention --------------------------------------------------------------------------------

TEST(RotationConvention, RotateIsQVQInverse) {
  std::mt19937 rng(1);
  for (int i = 0; i < 20; ++i) {
    const Quat q = random_unit(rng);
    const Vec3 v = random_vector(rng, 2.0);
    const Quat product = q * Quat(0.0, v.x, v.y, v.z) * glm::conjugate(q);
    EXPECT_NEAR(product.w, 0.0, kTight);
    EXPECT_LT(glm::length(rotate(q, v) - Vec3(product.x, product.y, product.z)), kTight);
  }
}

TEST(RotationConvention, CompositionAppliesTheRightFactorFirst) {
  // Rot_q(Rot_p(v)) = Rot_{qp}(v), and Rot_{q*} undoes Rot_q.
  std::mt19937 rng(2);
  for (int i = 0; i < 20; ++i) {
    const Quat q = random_unit(rng), p = random_unit(rng);
    const Vec3 v = random_vector(rng, 2.0);
    EXPECT_LT(glm::length(rotate(compose(q, p), v) - rotate(q, rotate(p, v))), kTight);
    EXPECT_LT(glm::length(rotate(glm::conjugate(q), rotate(q, v)) - v), kTight);
    // Order matters: pq is a different rotation for generic q, p (so the law above is not vacuous).
    EXPECT_GT(glm::length(rotate(compose(p, q), v) - rotate(q, rotate(p, v))), 1e-3);
  }
}

TEST(RotationConvention, TheNotesLawHoldsForTheNotesConvention) {
  // Notes: Rot'_q(v) = q^-1 v q, Rot'_q(Rot'_p(v)) = Rot'_{pq}(v), Rot'^-1(Rot'(v)) = v.
  auto notes_rotate = [](const Quat& q, const Vec3& v) {
    const Quat r = glm::inverse(q) * Quat(0.0, v.x, v.y, v.z) * q;
    return Vec3(r.x, r.y, r.z);
  };
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const Quat q = random_unit(rng), p = random_unit(rng);
    const Vec3 v = random_vector(rng, 2.0);
    EXPECT_LT(glm::length(notes_rotate(q, notes_rotate(p, v)) - notes_rotate(p * q, v)), kTight);
    const Vec3 there = notes_rotate(q, v);
    const Quat back = q * Quat(0.0, there.x, there.y, there.z) * glm::inverse(q);
    EXPECT_LT(glm::length(Vec3(back.x, back.y, back.z) - v), kTight);
    // The notes' rotation is ours by the conjugate.
    EXPECT_LT(glm::length(notes_rotate(q, v) - rotate(glm::conjugate(q), v)), kTight);
  }
}

TEST(RotationConvention, GlmConstructorIsWxyz) {
  const Quat q(0.5, 0.1, 0.2, 0.3);
  EXPECT_EQ(q.w, 0.5);
  EXPECT_EQ(q.x, 0.1);
  EXPECT_EQ(q.z, 0.3);
}

// ---- exp, log, slerp ---------------------------------------------------------------------------

TEST(QuaternionExpLog, RoundTripFromTinyToLargeAngles) {
  for (double length : {0.0, 1e-12, 1e-7, 1e-4, 1e-2, 0.5, 1.2, 1.5}) {
    const Vec3 v = length * glm::normalize(Vec3(0.3, -0.5, 0.8));
    const Quat q = quat_exp(v);
    EXPECT_NEAR(glm::length(q), 1.0, kTight);
    EXPECT_LT(glm::length(quat_log(q) - v), kTight * std::max(1.0, length)) << length;
    // exp(v) is the rotation by 2|v| about v.
    if (length > 0.0) EXPECT_LT(distance_up_to_sign(q, glm::angleAxis(2.0 * length, glm::normalize(v))), kTight);
  }
}

TEST(Slerp, EndpointsShorterArcAndConstantAngularVelocity) {
  std::mt19937 rng(4);
  for (int i = 0; i < 10; ++i) {
    const Quat a = random_unit(rng);
    Quat b = random_unit(rng);
    if (glm::dot(a, b) > 0.0) b = -b;  // force the sign canonicalization to matter
    EXPECT_LT(glm::length(slerp_shortest(a, b, 0.0) - a), kTight);
    EXPECT_LT(glm::length(slerp_shortest(a, b, 1.0) + b), kTight);
    const double total = rotation_angle_between(a, b);
    EXPECT_LE(total, 3.14159265358979 + kTight);
    for (double u : {0.1, 0.25, 0.5, 0.9}) {
      const Quat q = slerp_shortest(a, b, u);
      EXPECT_NEAR(glm::length(q), 1.0, kTight);
      EXPECT_NEAR(rotation_angle_between(a, q), u * total, 1e-12);
      EXPECT_NEAR(rotation_angle_between(q, b), (1.0 - u) * total, 1e-12);
    }
  }
}

// ---- rotation splines: properties of every method ----------------------------------------------

struct SplineCase {
  RotationMethod method;
  bool closed;
};

class RotationSplineProperties : public ::testing::TestWithParam<SplineCase> {
 protected:
  void SetUp() override {
    std::mt19937 rng(10 + static_cast<int>(GetParam().method));
    raw = walk_keys(rng, 6);
    times = uneven_times(rng, GetParam().closed ? 7 : 6);
    spline.emplace(raw, times, options_for(GetParam().method, GetParam().closed));
  }
  std::vector<Quat> raw;
  std::vector<double> times;
  std::optional<RotationSpline> spline;
};

TEST_P(RotationSplineProperties, KeysAreNormalizedSignContinuousAndInterpolated) {
  const auto& keys = spline->keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_NEAR(glm::length(keys[i]), 1.0, kTight);
    EXPECT_LT(distance_up_to_sign(keys[i], glm::normalize(raw[i])), kTight);
    if (i > 0) EXPECT_GE(glm::dot(keys[i - 1], keys[i]), 0.0);
    EXPECT_LT(distance_up_to_sign(spline->evaluate(times[i]), keys[i]), 1e-12) << "key " << i;
  }
}

TEST_P(RotationSplineProperties, UnitNormAndNoSignFlipsBetweenSamples) {
  const double t0 = spline->t_begin() - 1.0, t1 = spline->t_end() + 1.0;
  Quat previous = spline->evaluate(t0);
  for (int i = 1; i <= 2000; ++i) {
    const Quat q = spline->evaluate(t0 + (t1 - t0) * i / 2000.0);
    EXPECT_NEAR(glm::length(q), 1.0, kTight);
    ASSERT_GT(glm::dot(previous, q), 0.9) << "sample " << i;  // steps of < 0.01 in t turn little
    previous = q;
  }
}

TEST_P(RotationSplineProperties, AngularVelocityIsTheDerivativeOfTheValues) {
  for (std::size_t k = 0; k + 1 < times.size(); ++k)
    for (double u : {0.2, 0.5, 0.8}) {
      const double t = times[k] + u * (times[k + 1] - times[k]);
      const Vec3 exact = spline->angular_velocity(t);
      EXPECT_LT(glm::length(exact - left_difference(*spline, t)), kDifferenceTolerance) << "t = " << t;
      EXPECT_LT(glm::length(exact - right_difference(*spline, t)), kDifferenceTolerance) << "t = " << t;
    }
}

TEST_P(RotationSplineProperties, SmoothMethodsAreC1AcrossKeysAndSlerpIsNot) {
  const bool smooth = GetParam().method != RotationMethod::Slerp;
  double largest_jump = 0.0;
  const std::size_t first = GetParam().closed ? 0 : 1, last = times.size() - 1;
  for (std::size_t k = first; k < last; ++k) {
    const double t = times[k];
    // closed: at t_begin the left side is the end of the previous period
    const Vec3 left = left_difference(*spline, t), right = right_difference(*spline, t);
    const double jump = glm::length(left - right);
    largest_jump = std::max(largest_jump, jump);
    if (smooth) {
      EXPECT_LT(jump, kDifferenceTolerance * std::max(1.0, glm::length(right))) << "key " << k;
      EXPECT_LT(glm::length(spline->angular_velocity(t) - right), kDifferenceTolerance) << "key " << k;
    }
  }
  if (!smooth) EXPECT_GT(largest_jump, 0.05);  // piecewise slerp turns corners at keys
}

TEST_P(RotationSplineProperties, AngleAccumulatesSpeedAndInverts) {
  // Reference: composite Simpson on 1000 panels per segment (error ~1e-12 for smooth |omega|).
  double reference = 0.0;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const int n = 1000;
    const double h = (times[k + 1] - times[k]) / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      // stay inside segment k at its ends (the speed jumps there for slerp)
      const double t = std::min(std::max(times[k] + i * h, times[k]), std::nextafter(times[k + 1], times[k]));
      sum += w * glm::length(spline->angular_velocity(t));
    }
    reference += sum * h / 3.0;
    EXPECT_NEAR(spline->angle(times[k + 1]), reference, 1e-9) << "segment " << k;
  }
  EXPECT_NEAR(spline->total_angle(), reference, 1e-9);
  for (double fraction : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
    const double a = fraction * spline->total_angle();
    const double t = spline->parameter_at_angle(a);
    EXPECT_NEAR(spline->angle(t), a, 1e-11) << fraction;
  }
  // Monotone.
  double previous = -1.0;
  for (int i = 0; i <= 200; ++i) {
    const double a = spline->angle(times.front() + (times.back() - times.front()) * i / 200.0);
    EXPECT_GE(a, previous);
    previous = a;
  }
}

std::string case_name(const ::testing::TestParamInfo<SplineCase>& info) {
  return std::string(rotation_method_name(info.param.method)) + (info.param.closed ? "_closed" : "_open");
}

INSTANTIATE_TEST_SUITE_P(
    AllMethods, RotationSplineProperties,
    ::testing::Values(SplineCase{RotationMethod::Slerp, false}, SplineCase{RotationMethod::Slerp, true},
                      SplineCase{RotationMethod::Squad, false}, SplineCase{RotationMethod::Squad, true},
                      SplineCase{RotationMethod::CatmullRom, false}, SplineCase{RotationMethod::CatmullRom, true},
                      SplineCase{RotationMethod::KochanekBartels, false},
                      SplineCase{RotationMethod::KochanekBartels, true}),
    case_name);

// ---- rotation splines: independent references --------------------------------------------------

// Rotations about one axis commute, so every quaternion spline reduces to a scalar spline of the
// angle: Bezier control quaternions q exp(h w / 6) are the angles theta + h w / 3, De Casteljau of
// coaxial slerps is De Casteljau of the angles, and a coaxial squad is a cubic with the same end
// values and slopes. All three must equal the Euclidean Catmull-Rom of the angles.
TEST(RotationSplineReference, CoaxialKeysFollowTheEuclideanCatmullRomOfTheAngles) {
  std::mt19937 rng(20);
  const std::vector<double> times = uneven_times(rng, 7);
  std::uniform_real_distribution<double> step(-1.2, 1.2);
  std::vector<Point> angles{Point(0.3, 0, 0, 0)};
  for (int i = 1; i < 7; ++i) angles.push_back(angles.back() + Point(step(rng), 0, 0, 0));
  const Vec3 axis = glm::normalize(Vec3(1.0, -2.0, 0.5));
  std::vector<Quat> keys;
  for (const auto& a : angles) keys.push_back(glm::angleAxis(a.x, axis));
  for (double tension : {0.0, 0.4}) {
    const PiecewiseCubic reference = catmull_rom(angles, 1, times, CatmullRomOptions{std::nullopt, tension, false});
    for (RotationMethod method : kSmoothMethods) {
      if (method == RotationMethod::Squad && tension != 0.0) continue;
      RotationSplineOptions o;
      o.method = method;
      o.tension = tension;
      const RotationSpline spline(keys, times, o);
      for (int i = 0; i <= 300; ++i) {
        const double t = times.front() + (times.back() - times.front()) * i / 300.0;
        const Quat expected = glm::angleAxis(reference.evaluate(t).x, axis);
        EXPECT_LT(distance_up_to_sign(spline.evaluate(t), expected), 1e-12)
            << rotation_method_name(method) << " t=" << t;
        EXPECT_LT(glm::length(spline.angular_velocity(t) - reference.evaluate(t, 1).x * axis), 1e-11)
            << rotation_method_name(method) << " t=" << t;
      }
    }
  }
}

TEST(RotationSplineReference, SquadWithUniformTimesIsShoemakes) {
  // s_i = q_i exp(-(log(q_i* q_{i+1}) + log(q_i* q_{i-1})) / 4),
  // squad(u) = slerp(slerp(q_k, q_{k+1}, u), slerp(s_k, s_{k+1}, u), 2u(1-u)) on interior segments.
  std::mt19937 rng(21);
  const std::vector<Quat> raw = walk_keys(rng, 7);
  RotationSplineOptions o;
  o.method = RotationMethod::Squad;
  const RotationSpline spline(raw, std::nullopt, o);
  const auto& q = spline.keys();
  auto inner = [&](std::size_t i) {
    return q[i] *
           quat_exp(-0.25 * (quat_log(glm::conjugate(q[i]) * q[i + 1]) + quat_log(glm::conjugate(q[i]) * q[i - 1])));
  };
  for (std::size_t k = 1; k + 2 < q.size(); ++k)
    for (double u : {0.0, 0.15, 0.5, 0.71, 1.0}) {
      const Quat expected = slerp(slerp(q[k], q[k + 1], u), slerp(inner(k), inner(k + 1), u), 2.0 * u * (1.0 - u));
      EXPECT_LT(distance_up_to_sign(spline.evaluate(static_cast<double>(k) + u), expected), 1e-13);
    }
}

TEST(RotationSplineReference, TwoKeysGiveTheSlerpForEveryMethod) {
  std::mt19937 rng(22);
  const Quat a = random_unit(rng), b = random_unit(rng);
  for (RotationMethod method : kAllMethods) {
    RotationSplineOptions o;
    o.method = method;
    const RotationSpline spline({a, b}, std::vector<double>{2.0, 5.0}, o);
    for (double u : {0.0, 0.3, 0.5, 1.0})
      EXPECT_LT(distance_up_to_sign(spline.evaluate(2.0 + 3.0 * u), slerp_shortest(a, b, u)), 1e-13)
          << rotation_method_name(method);
  }
}

TEST(RotationSpline, SlerpSegmentsTurnAtConstantAngularVelocity) {
  std::mt19937 rng(23);
  const std::vector<Quat> raw = walk_keys(rng, 4);
  const std::vector<double> times{0.0, 1.0, 3.5, 4.0};
  const RotationSpline spline(raw, times);
  const auto& keys = spline.keys();
  for (std::size_t k = 0; k < 3; ++k) {
    const Vec3 expected =
        rotate(keys[k], 2.0 * quat_log(glm::conjugate(keys[k]) * keys[k + 1])) / (times[k + 1] - times[k]);
    for (double u : {0.0, 0.3, 0.999})
      EXPECT_LT(glm::length(spline.angular_velocity(times[k] + u * (times[k + 1] - times[k])) - expected), 1e-12);
  }
}

TEST(RotationSpline, ContinuityParameterBreaksC1OnPurpose) {
  std::mt19937 rng(24);
  const std::vector<Quat> raw = walk_keys(rng, 5);
  const std::vector<double> times = uneven_times(rng, 5);
  RotationSplineOptions o;
  o.method = RotationMethod::KochanekBartels;
  o.continuity = 0.5;
  const RotationSpline spline(raw, times, o);
  EXPECT_GT(glm::length(left_difference(spline, times[2]) - right_difference(spline, times[2])), 1e-3);
}

TEST(RotationSpline, ClosedLoopRepeatsContinuouslyInSign) {
  // Keys whose loop ends at -q_0: the second period must continue from there, not jump back.
  std::vector<Quat> keys;
  for (int i = 0; i < 4; ++i) keys.push_back(glm::angleAxis(i * 2.0 * 3.14159265358979 / 4.0, Vec3(0, 0, 1)));
  RotationSplineOptions o;
  o.method = RotationMethod::CatmullRom;
  o.closed = true;
  const RotationSpline spline(keys, std::nullopt, o);  // period 4
  const double t_end = spline.t_end();
  EXPECT_LT(glm::length(spline.evaluate(t_end) + spline.keys()[0]), kTight);  // one full turn: -q_0
  Quat previous = spline.evaluate(-4.0);
  for (int i = 1; i <= 1600; ++i) {
    const Quat q = spline.evaluate(-4.0 + i * 0.01);
    ASSERT_GT(glm::dot(previous, q), 0.99) << "t = " << -4.0 + i * 0.01;
    previous = q;
  }
  EXPECT_LT(glm::length(spline.evaluate(1.3 + 4.0) + spline.evaluate(1.3)), kTight);
  EXPECT_LT(glm::length(spline.evaluate(1.3 + 8.0) - spline.evaluate(1.3)), kTight);
  EXPECT_NEAR(spline.total_angle(), 2.0 * 3.14159265358979, 1e-9);  // uniform coaxial quarter turns
  EXPECT_NEAR(spline.angle(1.3 + 8.0), spline.angle(1.3) + 2.0 * spline.total_angle(), 1e-9);
  EXPECT_NEAR(spline.parameter_at_angle(spline.angle(2.2) + spline.total_angle()), 2.2 + 4.0, 1e-9);
}

TEST(RotationSpline, OpenSplineHoldsItsEndsOutsideTheDomain) {
  std::mt19937 rng(25);
  const RotationSpline spline(walk_keys(rng, 3), std::vector<double>{1.0, 2.0, 4.0},
                              options_for(RotationMethod::CatmullRom));
  EXPECT_LT(glm::length(spline.evaluate(-3.0) - spline.keys()[0]), kTight);
  EXPECT_LT(glm::length(spline.evaluate(9.0) - spline.keys()[2]), kTight);
  EXPECT_EQ(glm::length(spline.angular_velocity(9.0)), 0.0);
  EXPECT_EQ(spline.angle(9.0), spline.total_angle());
  EXPECT_EQ(spline.parameter_at_angle(-1.0), 1.0);
  EXPECT_EQ(spline.parameter_at_angle(1e9), 4.0);
}

TEST(RotationSpline, PausesKeepTheAngleFlat) {
  const Quat a(1, 0, 0, 0), b = glm::angleAxis(1.0, Vec3(0, 1, 0));
  const RotationSpline spline({a, b, b, a}, std::vector<double>{0, 1, 2, 3});  // slerp: still on [1, 2]
  EXPECT_NEAR(spline.angle(1.0), 1.0, 1e-12);
  EXPECT_NEAR(spline.angle(1.7), 1.0, 1e-12);
  EXPECT_NEAR(spline.total_angle(), 2.0, 1e-12);
  // Every parameter of the pause has angle 1; whichever is returned shows the pause's orientation.
  EXPECT_LT(distance_up_to_sign(spline.evaluate(spline.parameter_at_angle(1.0)), b), 1e-12);
  EXPECT_NEAR(spline.parameter_at_angle(1.5), 2.5, 1e-12);
}

// ---- validation ---------------------------------------------------------------------------------

using testing::error_of;

TEST(RotationSplineValidation, BadInputIsRejectedWithTheValue) {
  const Quat a(1, 0, 0, 0), b(0, 1, 0, 0);
  EXPECT_NE(error_of([&] {
              RotationSpline({a, Quat(0, 0, 0, 0), b}, std::nullopt);
            }).find("quaternions[1]"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              RotationSpline({a, b, Quat(NAN, 0, 0, 1)}, std::nullopt);
            }).find("quaternions[2]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { RotationSpline({a}, std::nullopt); }).find("at least 2"), std::string::npos);
  EXPECT_NE(error_of([&] {
              RotationSpline({a, b}, std::vector<double>{0.0, 0.0});
            }).find("increase strictly"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              RotationSpline({a, b}, std::vector<double>{0.0, 1.0}, options_for(RotationMethod::Slerp, true));
            }).find("3 entries"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_rotation_method("bezier"); }).find("'bezier'"), std::string::npos);
  RotationSplineOptions o;
  o.method = RotationMethod::CatmullRom;
  o.bias = 0.5;
  EXPECT_NE(error_of([&] { RotationSpline({a, b}, std::nullopt, o); }).find("kochanek_bartels"), std::string::npos);
  o.method = RotationMethod::KochanekBartels;
  o.bias = 1.5;
  EXPECT_NE(error_of([&] { RotationSpline({a, b}, std::nullopt, o); }).find("1.5"), std::string::npos);
  const RotationSpline ok({a, b}, std::nullopt);
  EXPECT_NE(error_of([&] { ok.evaluate(NAN); }).find("NaN"), std::string::npos);
}

}  // namespace
}  // namespace pathpace
