// Timing: every construction is monotone from 0 to 1, its rate is the derivative of its
// fraction (finite differences) and matches the closed form, and bad input names itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "pathpace/constants.hpp"
#include "pathpace/timing.hpp"

namespace pathpace::testing {
namespace {

// Central differences with step h: truncation ~ h^2 |phi'''| / 6 with |phi'''| ~ |phi'| / w^2 for
// a ramp or key interval w frames wide (w >= 1 here), roundoff ~ 1e-16 / h; at h = 1e-4 both stay
// below 1e-8 of the largest rate (or acceleration) of the timing, checked at 1e-7 of it.
constexpr double kStep = 1e-4;
constexpr double kDerivativeTolerance = 1e-7;

struct TimingCase {
  std::string name;
  Timing timing;
  std::vector<double> breakpoints;  // frames where the acceleration may jump
};

std::vector<TimingCase> timing_cases() {
  std::vector<TimingCase> cases;
  cases.push_back({"constant", Timing::constant(5.0, 45.0), {}});
  for (EaseShape shape : {EaseShape::Sine, EaseShape::Parabolic, EaseShape::Cubic, EaseShape::Quintic}) {
    EaseOptions peak{34.0, 34.0, shape};
    cases.push_back({std::string("ease_peak_") + ease_shape_name(shape), Timing::ease(22.0, 67.0, peak), {34.0}});
    EaseOptions cruise{30.0, 55.0, shape};
    cases.push_back(
        {std::string("ease_cruise_") + ease_shape_name(shape), Timing::ease(22.0, 67.0, cruise), {30.0, 55.0}});
    EaseOptions defaults;
    defaults.shape = shape;
    cases.push_back(
        {std::string("ease_default_") + ease_shape_name(shape), Timing::ease(-3.0, 27.0, defaults), {7.0, 17.0}});
  }
  const std::vector<double> key_frames = {10.0, 14.0, 20.0, 21.0, 30.0, 42.0};
  cases.push_back({"keys", Timing::from_keys(key_frames, {0.0, 0.05, 0.4, 0.4, 0.9, 1.0}), key_frames});
  cases.push_back({"speed", Timing::from_speed(key_frames, {0.0, 2.0, 3.0, 0.5, 0.5, 0.0}), key_frames});
  return cases;
}

bool near_breakpoint(const TimingCase& c, double f) {
  for (double b : c.breakpoints)
    if (std::abs(f - b) < 3.0 * kStep) return true;
  return false;
}

TEST(Timing, EveryTimingIsMonotoneFromZeroToOne) {
  for (const TimingCase& c : timing_cases()) {
    const Timing& t = c.timing;
    EXPECT_EQ(t.fraction(t.start()), 0.0) << c.name;
    EXPECT_EQ(t.fraction(t.end()), 1.0) << c.name;
    EXPECT_EQ(t.fraction(t.start() - 7.0), 0.0) << c.name;
    EXPECT_EQ(t.fraction(t.end() + 7.0), 1.0) << c.name;
    EXPECT_EQ(t.rate(t.start() - 7.0), 0.0) << c.name;
    EXPECT_EQ(t.rate(t.end() + 7.0), 0.0) << c.name;
    EXPECT_EQ(t.acceleration(t.end() + 7.0), 0.0) << c.name;
    double previous = 0.0;
    for (int i = 0; i <= 2000; ++i) {
      const double f = t.start() + (t.end() - t.start()) * i / 2000.0;
      const double phi = t.fraction(f);
      EXPECT_GE(phi, previous) << c.name << " at " << f;
      EXPECT_GE(t.rate(f), 0.0) << c.name << " at " << f;
      EXPECT_LE(phi, 1.0);
      previous = phi;
    }
  }
}

TEST(Timing, RateAndAccelerationAreDerivatives) {
  for (const TimingCase& c : timing_cases()) {
    const Timing& t = c.timing;
    const double span = t.end() - t.start();
    double rate_scale = 0.0, acceleration_scale = 1e-300;
    for (int i = 0; i <= 1000; ++i) {
      const double f = t.start() + span * i / 1000.0;
      rate_scale = std::max(rate_scale, std::abs(t.rate(f)));
      acceleration_scale = std::max(acceleration_scale, std::abs(t.acceleration(f)));
    }
    for (int i = 1; i < 97; ++i) {
      const double f = t.start() + span * (i + 0.31) / 98.0;
      const double rate_fd = (t.fraction(f + kStep) - t.fraction(f - kStep)) / (2.0 * kStep);
      EXPECT_NEAR(t.rate(f), rate_fd, kDerivativeTolerance * rate_scale) << c.name << " at " << f;
      if (near_breakpoint(c, f)) continue;
      const double acceleration_fd = (t.rate(f + kStep) - t.rate(f - kStep)) / (2.0 * kStep);
      EXPECT_NEAR(t.acceleration(f), acceleration_fd, kDerivativeTolerance * acceleration_scale)
          << c.name << " at " << f;
    }
  }
}

TEST(Timing, FractionIsTheIntegralOfTheRate) {
  // Composite Simpson of the rate from start, piecewise between breakpoints (the rate is smooth
  // on each piece), must land on the fraction: a check that the two closed forms agree.
  for (const TimingCase& c : timing_cases()) {
    const Timing& t = c.timing;
    std::vector<double> pieces = {t.start()};
    for (double b : c.breakpoints)
      if (b > t.start() && b < t.end()) pieces.push_back(b);
    pieces.push_back(t.end());
    double integral = 0.0;
    for (std::size_t p = 0; p + 1 < pieces.size(); ++p) {
      const int panels = 400;
      const double a = pieces[p], b = pieces[p + 1], h = (b - a) / panels;
      double sum = t.rate(a) + t.rate(b - 1e-12 * (b - a));
      for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * t.rate(a + i * h);
      integral += sum * h / 3.0;
      EXPECT_NEAR(integral, t.fraction(b - 1e-12 * (b - a)), 1e-9) << c.name << " up to " << b;
    }
  }
}

// ---- closed forms ----------------------------------------------------------------------------

TEST(Timing, NotesExampleParabolicIsATriangleOfSpeed) {
  // At rest at 22, constant acceleration to the peak at 34, constant deceleration to rest at 67:
  // the speed is a triangle of area 1 and height 2/45, so
  //   phi = (f - 22)^2 / (12 * 45) before 34,   phi = 1 - (67 - f)^2 / (33 * 45) after.
  const Timing t = Timing::ease(22.0, 67.0, EaseOptions{34.0, 34.0, EaseShape::Parabolic});
  for (double f = 22.0; f <= 67.0; f += 0.25) {
    const double phi = f <= 34.0 ? (f - 22.0) * (f - 22.0) / 540.0 : 1.0 - (67.0 - f) * (67.0 - f) / 1485.0;
    const double rate = f <= 34.0 ? 2.0 * (f - 22.0) / 540.0 : 2.0 * (67.0 - f) / 1485.0;
    EXPECT_NEAR(t.fraction(f), phi, 1e-15) << f;
    EXPECT_NEAR(t.rate(f), rate, 1e-15) << f;
  }
  EXPECT_NEAR(t.rate(34.0), 2.0 / 45.0, 1e-16);
  EXPECT_NEAR(t.acceleration(25.0), 2.0 / 540.0, 1e-18);
  EXPECT_NEAR(t.acceleration(50.0), -2.0 / 1485.0, 1e-18);
}

// A closed form of a few flops against the timing's own: both round within a few ulps of the
// quantity's peak (1 for the fraction, the peak rate or acceleration for those).
constexpr double kClosedForm = 1e-15;

TEST(Timing, ConstantIsTheLinearRampAndClampsOutside) {
  // phi = (f - start) / (end - start), phi' = 1 / (end - start), phi'' = 0 on [start, end];
  // 0 before start and 1 after end, with zero derivatives.
  const double start = -3.5, end = 17.25, span = end - start;
  const Timing t = Timing::constant(start, end);
  EXPECT_EQ(t.kind(), Timing::Kind::Constant);
  for (int i = 0; i <= 83; ++i) {
    const double f = start + span * i / 83.0;
    EXPECT_NEAR(t.fraction(f), (f - start) / span, kClosedForm) << f;
    EXPECT_NEAR(t.rate(f), 1.0 / span, kClosedForm / span) << f;
    EXPECT_EQ(t.acceleration(f), 0.0) << f;
  }
  for (double f : {start - 100.0, start - 1e-9, std::nextafter(start, -1e300)}) {
    EXPECT_EQ(t.fraction(f), 0.0) << f;
    EXPECT_EQ(t.rate(f), 0.0) << f;
    EXPECT_EQ(t.acceleration(f), 0.0) << f;
  }
  for (double f : {end + 100.0, end + 1e-9, std::nextafter(end, 1e300)}) {
    EXPECT_EQ(t.fraction(f), 1.0) << f;
    EXPECT_EQ(t.rate(f), 0.0) << f;
    EXPECT_EQ(t.acceleration(f), 0.0) << f;
  }
}

TEST(Timing, SineEaseIsParentsClosedForm) {
  // Parent 3.2, sine ease-in/ease-out with ramps r = sin(pi sigma / 2), in normalized time
  // tau = (f - start) / span, ramps over [0, k1] and [k2, 1] and cruise speed v0. A ramp of
  // length k covers v0 k int_0^1 sin(pi sigma / 2) d sigma = (2/pi) v0 k, so covering the path
  // in total gives v0 = 1 / ((k2 - k1) + (2/pi) (k1 + 1 - k2)), and
  //   tau <= k1:  phi = (2/pi) v0 k1 (1 - cos(pi tau / (2 k1)))              (phi(k1) = (2/pi) v0 k1)
  //   tau <= k2:  phi = (2/pi) v0 k1 + v0 (tau - k1)
  //   tau >= k2:  phi = 1 - (2/pi) v0 (1 - k2) (1 - cos(pi (1 - tau) / (2 (1 - k2))))
  // with rate d phi / df = v0 sin(...) / span and acceleration +-v0 (pi/2) cos(...) / (k span^2).
  // Ramps of unequal length (10 and 15 frames), start away from 0.
  const double start = 12.0, accel_end = 22.0, decel_start = 37.0, end = 52.0, span = end - start;
  const Timing t = Timing::ease(start, end, EaseOptions{accel_end, decel_start, EaseShape::Sine});
  const double k1 = (accel_end - start) / span, k2 = (decel_start - start) / span;
  const double v0 = 1.0 / ((k2 - k1) + 2.0 / kPi * (k1 + 1.0 - k2));
  const double peak_acceleration = v0 * kPi / 2.0 / (std::min(k1, 1.0 - k2) * span * span);
  EXPECT_NEAR(t.fraction(accel_end), 2.0 / kPi * v0 * k1, kClosedForm);
  EXPECT_NEAR(t.fraction(decel_start), 2.0 / kPi * v0 * k1 + v0 * (k2 - k1), kClosedForm);
  EXPECT_NEAR(t.rate(30.0), v0 / span, kClosedForm / span);  // the cruise
  for (int i = 0; i <= 160; ++i) {
    const double f = start + span * (i + 0.3 * (i % 3)) / 160.5, tau = (f - start) / span;
    double phi, rate, acceleration;
    if (tau <= k1) {
      const double angle = kPi * tau / (2.0 * k1);
      phi = 2.0 / kPi * v0 * k1 * (1.0 - std::cos(angle));
      rate = v0 * std::sin(angle) / span;
      acceleration = v0 * kPi / 2.0 * std::cos(angle) / (k1 * span * span);
    } else if (tau <= k2) {
      phi = 2.0 / kPi * v0 * k1 + v0 * (tau - k1);
      rate = v0 / span;
      acceleration = 0.0;
    } else {
      const double angle = kPi * (1.0 - tau) / (2.0 * (1.0 - k2));
      phi = 1.0 - 2.0 / kPi * v0 * (1.0 - k2) * (1.0 - std::cos(angle));
      rate = v0 * std::sin(angle) / span;
      acceleration = -v0 * kPi / 2.0 * std::cos(angle) / ((1.0 - k2) * span * span);
    }
    EXPECT_NEAR(t.fraction(f), phi, kClosedForm) << f;
    EXPECT_NEAR(t.rate(f), rate, kClosedForm / span) << f;
    // At accel_end / decel_start the acceleration jumps; the timing gives the next piece's value.
    if (f != accel_end && f != decel_start)
      EXPECT_NEAR(t.acceleration(f), acceleration, kClosedForm * peak_acceleration) << f;
  }
}

TEST(Timing, NotesExampleEveryShapeRestsAtTheEndsAndPeaksAt34) {
  for (EaseShape shape : {EaseShape::Sine, EaseShape::Parabolic, EaseShape::Cubic, EaseShape::Quintic}) {
    const Timing t = Timing::ease(22.0, 67.0, EaseOptions{34.0, 34.0, shape});
    EXPECT_EQ(t.rate(22.0), 0.0) << ease_shape_name(shape);
    EXPECT_NEAR(t.rate(67.0), 0.0, 1e-18) << ease_shape_name(shape);
    double best_frame = 0.0, best_rate = -1.0;
    for (double f = 22.0; f <= 67.0; f += 0.01) {
      if (t.rate(f) > best_rate) {
        best_rate = t.rate(f);
        best_frame = f;
      }
    }
    EXPECT_NEAR(best_frame, 34.0, 0.006) << ease_shape_name(shape);
    // With no cruise the distance covered by the peak is the time share of the ease-in.
    EXPECT_NEAR(t.fraction(34.0), 12.0 / 45.0, 1e-15) << ease_shape_name(shape);
    EXPECT_EQ(t.accel_end(), 34.0);
    EXPECT_EQ(t.decel_start(), 34.0);
  }
}

// The speed profile of an ease, written from the shape definitions: ramp r over [s, a], 1 over
// [a, d], ramp down over [d, e]; normalized here by its numerically integrated area.
double ramp_shape(EaseShape shape, double x) {
  switch (shape) {
    case EaseShape::Sine:
      return std::sin(kPi * x / 2.0);
    case EaseShape::Parabolic:
      return x;
    case EaseShape::Cubic:
      return x * x * (3.0 - 2.0 * x);
    case EaseShape::Quintic:
      return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
  }
  return 0.0;
}

TEST(Timing, EaseRateMatchesTheSpeedProfile) {
  const double s = 10.0, a = 16.0, d = 31.0, e = 40.0;
  for (EaseShape shape : {EaseShape::Sine, EaseShape::Parabolic, EaseShape::Cubic, EaseShape::Quintic}) {
    auto profile = [&](double f) {
      if (f < a) return ramp_shape(shape, (f - s) / (a - s));
      if (f < d) return 1.0;
      return ramp_shape(shape, (e - f) / (e - d));
    };
    double area = 0.0;  // Simpson per piece, 2000 panels
    for (auto [lo, hi] : {std::pair{s, a}, std::pair{a, d}, std::pair{d, e}}) {
      const int n = 2000;
      const double h = (hi - lo) / n;
      double sum = profile(lo) + profile(hi - 1e-13);
      for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * profile(lo + i * h);
      area += sum * h / 3.0;
    }
    const Timing t = Timing::ease(s, e, EaseOptions{a, d, shape});
    for (double f = s; f <= e; f += 0.37) EXPECT_NEAR(t.rate(f), profile(f) / area, 1e-12) << ease_shape_name(shape);
  }
}

TEST(Timing, EaseDefaultsAreAThirdOfTheSpanEach) {
  const Timing t = Timing::ease(0.0, 30.0);
  EXPECT_EQ(t.accel_end(), 10.0);
  EXPECT_EQ(t.decel_start(), 20.0);
  EXPECT_EQ(t.shape(), EaseShape::Sine);
  EaseOptions late;
  late.accel_end = 25.0;
  EXPECT_EQ(Timing::ease(0.0, 30.0, late).decel_start(), 25.0);
  EaseOptions early;
  early.decel_start = 5.0;
  EXPECT_EQ(Timing::ease(0.0, 30.0, early).accel_end(), 5.0);
  // Full-speed start and abrupt stop are allowed: accel_end = start, decel_start = end is constant speed.
  const Timing flat = Timing::ease(0.0, 30.0, EaseOptions{0.0, 30.0, EaseShape::Cubic});
  for (double f = 0.0; f <= 30.0; f += 1.5) EXPECT_NEAR(flat.fraction(f), f / 30.0, 1e-15);
}

TEST(Timing, KeysAreInterpolatedMonotonically) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> gap(0.5, 6.0), step(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> frames{1.0}, fractions{0.0};
    for (int i = 0; i < 7; ++i) {
      frames.push_back(frames.back() + gap(rng));
      fractions.push_back(fractions.back() + (i == 3 ? 0.0 : step(rng)));  // one plateau
    }
    for (double& v : fractions) v /= fractions.back();
    fractions.back() = 1.0;
    const Timing t = Timing::from_keys(frames, fractions);
    for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_NEAR(t.fraction(frames[i]), fractions[i], 1e-15);
    double previous = 0.0;
    for (double f = frames.front(); f <= frames.back(); f += 0.01) {
      EXPECT_GE(t.fraction(f), previous - 1e-16);
      EXPECT_GE(t.rate(f), 0.0);
      previous = t.fraction(f);
    }
    // On the plateau the object stands still.
    EXPECT_EQ(t.rate(0.5 * (frames[3] + frames[4])), 0.0);
  }
  // Collinear keys give constant speed (Steffen reproduces straight lines).
  const Timing line = Timing::from_keys({0.0, 10.0, 15.0, 40.0}, {0.0, 0.25, 0.375, 1.0});
  for (double f = 0.0; f <= 40.0; f += 0.5) EXPECT_NEAR(line.rate(f), 1.0 / 40.0, 1e-15);
}

TEST(Timing, KeyedRatesAreSteffensSlopes) {
  // frames 0, 1, 3; fractions 0, 2/3, 1: d = 2/3, 1/6; interior p = (2/3 * 2 + 1/6 * 1)/3 = 1/2,
  // m_1 = 2 min(2/3, 1/6, 1/4) = 1/3; m_0: p_0 = 2/3 (1 + 1/3) - 1/6 / 3 = 5/6 (<= 2 d_0) -> 5/6;
  // m_2: p_2 = 1/6 (1 + 2/3) - 2/3 * 2/3 = -1/6 (opposite sign to d) -> 0.
  const Timing keyed = Timing::from_keys({0.0, 1.0, 3.0}, {0.0, 2.0 / 3.0, 1.0});
  EXPECT_NEAR(keyed.rate(0.0), 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(keyed.rate(1.0), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(keyed.rate(3.0), 0.0, 1e-15);
}

TEST(Timing, SpeedKeysAreIntegratedAndScaled) {
  // Constant relative speed is constant timing, whatever its value.
  const Timing flat = Timing::from_speed({2.0, 5.0, 12.0}, {3.0, 3.0, 3.0});
  for (double f = 2.0; f <= 12.0; f += 0.25) EXPECT_NEAR(flat.fraction(f), (f - 2.0) / 10.0, 1e-15);
  // Two keys 0 -> v: a linear speed ramp, phi = ((f - 22) / 45)^2.
  const Timing ramp = Timing::from_speed({22.0, 67.0}, {0.0, 7.0});
  for (double f = 22.0; f <= 67.0; f += 0.5) {
    EXPECT_NEAR(ramp.fraction(f), std::pow((f - 22.0) / 45.0, 2), 1e-15);
    EXPECT_NEAR(ramp.rate(f), 2.0 * (f - 22.0) / (45.0 * 45.0), 1e-16);
  }
  // At the keys the rate is proportional to the keyed speeds.
  const std::vector<double> frames = {0.0, 4.0, 9.0, 20.0}, speeds = {1.0, 4.0, 2.0, 0.0};
  const Timing keyed = Timing::from_speed(frames, speeds);
  const double scale = keyed.rate(0.0) / speeds[0];
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_NEAR(keyed.rate(frames[i]), scale * speeds[i], 1e-15);
  // The notes' shape as speed keys: rest, peak at 34, rest.
  const Timing notes = Timing::from_speed({22.0, 34.0, 67.0}, {0.0, 1.0, 0.0});
  EXPECT_EQ(notes.rate(22.0), 0.0);
  EXPECT_NEAR(notes.rate(67.0), 0.0, 1e-18);
  for (double f = 22.0; f <= 67.0; f += 0.1) EXPECT_LE(notes.rate(f), notes.rate(34.0) + 1e-16);
}

// ---- validation -------------------------------------------------------------------------------

void expect_error(const std::function<void()>& build, const std::string& fragment) {
  try {
    build();
    ADD_FAILURE() << "no exception, expected one mentioning '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Timing, InconsistentInputSaysWhich) {
  expect_error([] { Timing::constant(10.0, 10.0); }, "end must come after start: start = 10, end = 10");
  expect_error([] { Timing::ease(67.0, 22.0); }, "end must come after start");
  expect_error(
      [] {
        Timing::ease(22.0, 67.0, EaseOptions{40.0, 30.0, EaseShape::Sine});
      },
      "accel_end must not come after decel_start: accel_end = 40, decel_start = 30");
  expect_error(
      [] {
        Timing::ease(22.0, 67.0, EaseOptions{70.0, std::nullopt, EaseShape::Sine});
      },
      "accel_end must be in [start, end] = [22, 67], got 70");
  expect_error(
      [] {
        Timing::ease(22.0, 67.0, EaseOptions{std::nullopt, 10.0, EaseShape::Sine});
      },
      "decel_start must be in [start, end]");
  expect_error([] { parse_ease_shape("linear"); }, "unknown ease shape 'linear'");
  expect_error(
      [] {
        Timing::from_keys({0.0, 1.0, 2.0}, {0.0, 0.6, 0.5});
      },
      "fractions must not decrease (the object cannot move backwards along the path): fractions[2] = 0.5");
  expect_error([] { Timing::from_keys({0.0, 1.0}, {0.1, 1.0}); }, "fractions must start at 0");
  expect_error([] { Timing::from_keys({0.0, 1.0}, {0.0, 0.9}); }, "fractions must end at 1");
  expect_error([] { Timing::from_keys({0.0, 1.0, 1.0}, {0.0, 0.5, 1.0}); }, "frames must increase strictly");
  expect_error([] { Timing::from_keys({0.0, 1.0}, {0.0, 0.5, 1.0}); }, "same length");
  expect_error([] { Timing::from_keys({0.0}, {0.0}); }, "at least 2 keys");
  expect_error(
      [] {
        Timing::from_speed({0.0, 1.0, 2.0}, {1.0, -0.5, 1.0});
      },
      "speeds must be >= 0 (speed along the path, relative), got speeds[1] = -0.5");
  expect_error([] { Timing::from_speed({0.0, 1.0}, {0.0, 0.0}); }, "speeds must not all be zero");
  expect_error([] { Timing::from_speed({0.0, 1.0}, {0.0, std::nan("")}); }, "speeds[1] must be finite");
  expect_error([] { Timing::constant(0.0, 1.0).fraction(std::nan("")); }, "frame must not be NaN");
}

}  // namespace
}  // namespace pathpace::testing
