// Specific facts about the core: the notes' Catmull-Rom matrix, the tridiagonal solvers,
// extrapolation, and the error messages bad input gets.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <random>

#include "pathpace/catmull_rom.hpp"
#include "pathpace/knots.hpp"
#include "pathpace/kochanek_bartels.hpp"
#include "pathpace/natural.hpp"
#include "pathpace/tridiagonal.hpp"
#include "test_support.hpp"

namespace pathpace {
namespace {

std::vector<Point> integer_points() {
  // Integer coordinates: every quantity in the matrix form is a multiple of 1/2, exact in
  // binary, so the comparison below can demand equality.
  return {Point(0, 0, 0, 0), Point(2, 1, -3, 0), Point(5, -2, 1, 0),
          Point(6, 4, 2, 0), Point(3, 7, -1, 0), Point(-1, 2, 0, 0)};
}

TEST(CatmullRomMatrix, UniformAlphaZeroIsTheNotesMatrixFormExactly) {
  const auto p = integer_points();
  const PiecewiseCubic curve = catmull_rom(p, 3, std::nullopt, CatmullRomOptions{0.0, 0.0, false});
  // Notes: [a b c d]^T = 1/2 [[-1 3 -3 1] [2 -5 4 -1] [-1 0 1 0] [0 2 0 0]] [p_{k-1} p_k p_{k+1} p_{k+2}]^T,
  // P(u) = a u^3 + b u^2 + c u + d, on every segment with two neighbours.
  const double M[4][4] = {{-1, 3, -3, 1}, {2, -5, 4, -1}, {-1, 0, 1, 0}, {0, 2, 0, 0}};
  for (std::size_t k = 1; k + 2 < p.size(); ++k) {
    Point abcd[4];
    for (int r = 0; r < 4; ++r)
      abcd[r] = 0.5 * (M[r][0] * p[k - 1] + M[r][1] * p[k] + M[r][2] * p[k + 1] + M[r][3] * p[k + 2]);
    const CubicSegment& s = curve.segment(k);
    EXPECT_EQ(s.c3, abcd[0]) << "segment " << k;
    EXPECT_EQ(s.c2, abcd[1]) << "segment " << k;
    EXPECT_EQ(s.c1, abcd[2]) << "segment " << k;
    EXPECT_EQ(s.c0, abcd[3]) << "segment " << k;
    EXPECT_EQ(curve.knots()[k], static_cast<double>(k));
  }
}

TEST(CatmullRomMatrix, TheNotesBlendingPolynomialsAgree) {
  const auto p = integer_points();
  const PiecewiseCubic curve = catmull_rom(p, 3, std::nullopt, CatmullRomOptions{0.0, 0.0, false});
  const std::size_t k = 2;
  for (double u : {0.125, 0.25, 0.5, 0.75}) {
    // P(u) = p_{k-1}(-0.5u^3 + u^2 - 0.5u) + p_k(1.5u^3 - 2.5u^2 + 1) + p_{k+1}(-1.5u^3 + 2u^2 + 0.5u) + p_{k+2}(0.5u^3
    // - 0.5u^2)
    const double u2 = u * u, u3 = u2 * u;
    const Point expected = p[k - 1] * (-0.5 * u3 + u2 - 0.5 * u) + p[k] * (1.5 * u3 - 2.5 * u2 + 1) +
                           p[k + 1] * (-1.5 * u3 + 2 * u2 + 0.5 * u) + p[k + 2] * (0.5 * u3 - 0.5 * u2);
    EXPECT_EQ(curve.evaluate(k + u), expected);
  }
}

TEST(CatmullRom, CentripetalKnotsFollowChordLengths) {
  const std::vector<Point> p = {Point(0.0), Point(4, 0, 0, 0), Point(4, 9, 0, 0)};
  const PiecewiseCubic curve = catmull_rom(p, 2, std::nullopt, CatmullRomOptions{0.5, 0.0, false});
  EXPECT_DOUBLE_EQ(curve.knots()[1], 2.0);
  EXPECT_DOUBLE_EQ(curve.knots()[2], 5.0);
}

TEST(CatmullRom, TwoPointsMakeTheStraightLine) {
  const std::vector<Point> p = {Point(1, 1, 0, 0), Point(3, 5, 0, 0)};
  const PiecewiseCubic curve = catmull_rom(p, 2, std::vector<double>{10.0, 12.0});
  EXPECT_EQ(curve.evaluate(11.0), Point(2, 3, 0, 0));
  EXPECT_EQ(curve.evaluate(11.0, 2), Point(0.0));
}

TEST(CatmullRom, RepeatedPointsAreRejectedWithAlphaAndAcceptedUniform) {
  const std::vector<Point> p = {Point(0.0), Point(1, 0, 0, 0), Point(1, 0, 0, 0), Point(2, 1, 0, 0)};
  try {
    catmull_rom(p, 2, std::nullopt, CatmullRomOptions{0.5, 0.0, false});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("points[1] and points[2] are equal"), std::string::npos) << e.what();
  }
  const PiecewiseCubic uniform = catmull_rom(p, 2, std::nullopt, CatmullRomOptions{0.0, 0.0, false});
  EXPECT_EQ(uniform.evaluate(1.0), Point(1, 0, 0, 0));
  EXPECT_EQ(uniform.evaluate(2.0), Point(1, 0, 0, 0));
  EXPECT_EQ(uniform.segment_count(), 3u);
}

TEST(Knots, UniformKnotsAndTheSeamNeighbours) {
  EXPECT_EQ(uniform_knots(3), (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  // Closed, 3 keys on knots 1, 2, 4 and back at 7 (period 6): key 0's previous neighbour is key 2
  // one period earlier (4 - 6), key 2's next one is key 0 at the closing knot 7.
  const std::vector<double> knots = {1.0, 2.0, 4.0, 7.0};
  const KeyNeighbours first = key_neighbours(knots, 3, 0, true), last = key_neighbours(knots, 3, 2, true);
  EXPECT_EQ(first.previous, 2u);
  EXPECT_EQ(first.t_previous, -2.0);
  EXPECT_EQ(first.next, 1u);
  EXPECT_EQ(first.t_next, 2.0);
  EXPECT_EQ(last.previous, 1u);
  EXPECT_EQ(last.next, 0u);
  EXPECT_EQ(last.t_next, 7.0);
  const KeyNeighbours open = key_neighbours({0.0, 1.0, 3.0}, 3, 1, false);
  EXPECT_EQ(open.previous, 0u);
  EXPECT_EQ(open.next, 2u);
  EXPECT_EQ(open.t_previous, 0.0);
  EXPECT_EQ(open.t_next, 3.0);
}

TEST(Validation, MessagesQuoteTheOffendingValue) {
  const std::vector<Point> p = {Point(0.0), Point(1, 0, 0, 0), Point(2, 1, 0, 0)};
  EXPECT_EQ(testing::error_of([&] {
              catmull_rom(p, 2, std::vector<double>{0.0, 2.0, 2.0});
            }),
            "times must increase strictly: times[2] = 2 after times[1] = 2");
  EXPECT_EQ(testing::error_of([&] { catmull_rom({Point(0.0)}, 2, std::nullopt); }),
            "a Catmull-Rom curve needs at least 2 points, got 1");
  std::vector<Point> with_nan = p;
  with_nan[1].y = std::nan("");
  EXPECT_EQ(testing::error_of([&] { natural_cubic(with_nan, 2, std::nullopt); }),
            "points[1][1] must be finite, got nan");
  EXPECT_EQ(testing::error_of([&] { parse_end_condition("periodic"); }),
            "unknown end condition 'periodic' (expected 'natural', 'clamped' or 'not_a_knot')");
  EXPECT_EQ(testing::error_of([&] {
              catmull_rom(p, 2, std::vector<double>{0.0, 1.0});
            }),
            "times must have 3 entries for 3 points, got 2");
  EXPECT_EQ(testing::error_of([&] {
              catmull_rom(p, 2, std::nullopt, CatmullRomOptions{1.5, 0.0, false});
            }),
            "alpha must be in [0, 1], got 1.5");
  EXPECT_EQ(testing::error_of([&] {
              natural_cubic(p, 2, std::nullopt, NaturalCubicOptions{EndCondition::Clamped, {}, {}, false});
            }),
            "end condition 'clamped' needs start_tangent and end_tangent");
}

TEST(Validation, OptionsThatWouldBeIgnoredAreRejected) {
  const std::vector<Point> p = {Point(0.0), Point(1, 0, 0, 0), Point(2, 1, 0, 0)};
  const std::vector<double> times = {0.0, 1.0, 3.0};
  // alpha only sets knots when no times are given.
  EXPECT_EQ(
      testing::error_of([&] {
        catmull_rom(p, 2, times, CatmullRomOptions{0.5, 0.0, false});
      }),
      "alpha sets the knots only when no times are given; got alpha = 0.5 together with times (pass one or the other)");
  KochanekBartelsOptions kb;
  kb.alpha = 1.0;
  EXPECT_NE(testing::error_of([&] { kochanek_bartels(p, 2, times, kb); }).find("got alpha = 1 together with times"),
            std::string::npos);
  // Tangents only apply to clamped ends; clamped ends only to open splines.
  NaturalCubicOptions natural;
  natural.start_tangent = Point(1, 2, 0, 0);
  EXPECT_EQ(testing::error_of([&] { natural_cubic(p, 2, std::nullopt, natural); }),
            "start_tangent applies to end='clamped' only, got start_tangent = (1, 2) with end='natural'");
  NaturalCubicOptions not_a_knot;
  not_a_knot.end = EndCondition::NotAKnot;
  not_a_knot.end_tangent = Point(0.5, 0, 0, 0);
  EXPECT_EQ(testing::error_of([&] { natural_cubic(p, 2, std::nullopt, not_a_knot); }),
            "end_tangent applies to end='clamped' only, got end_tangent = (0.5, 0) with end='not_a_knot'");
  const NaturalCubicOptions clamped_closed{EndCondition::Clamped, Point(1, 0, 0, 0), Point(1, 0, 0, 0), true};
  EXPECT_EQ(testing::error_of([&] { natural_cubic(p, 2, std::nullopt, clamped_closed); }),
            "end='clamped' needs the ends of an open spline; a closed spline (closed=True) is periodic and has none");
}

TEST(NaturalCubic, ClampedEndsHaveTheGivenTangents) {
  const std::vector<Point> p = {Point(0.0), Point(1, 2, 0, 0), Point(3, 1, 0, 0), Point(4, 4, 0, 0)};
  NaturalCubicOptions o{EndCondition::Clamped, Point(1, -1, 0, 0), Point(0.5, 2, 0, 0), false};
  const PiecewiseCubic curve = natural_cubic(p, 2, std::vector<double>{0, 1, 2.5, 3}, o);
  EXPECT_LT(glm::length(curve.evaluate(0.0, 1) - Point(1, -1, 0, 0)), 1e-12);
  EXPECT_LT(glm::length(curve.evaluate(3.0, 1) - Point(0.5, 2, 0, 0)), 1e-12);
}

TEST(NaturalCubic, NotAKnotReproducesACubicExactly) {
  // A single cubic sampled at uneven knots: not-a-knot recovers it (third derivative constant).
  auto f = [](double t) { return 0.5 * t * t * t - 2 * t * t + t - 3; };
  std::vector<double> t = {0.0, 0.7, 1.1, 2.5, 3.0, 4.2};
  std::vector<Point> p;
  for (double x : t) p.push_back(Point(f(x), 0, 0, 0));
  NaturalCubicOptions o;
  o.end = EndCondition::NotAKnot;
  const PiecewiseCubic curve = natural_cubic(p, 1, t, o);
  for (double x = 0.0; x <= 4.2; x += 0.05) EXPECT_NEAR(curve.evaluate(x).x, f(x), 1e-11) << x;
}

TEST(Tridiagonal, CyclicSolveMatchesTheDenseSystem) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> small(-1.0, 1.0);
  const std::size_t n = 9;
  std::vector<double> lower(n), diagonal(n), upper(n);
  std::vector<Point> rhs(n);
  for (std::size_t i = 0; i < n; ++i) {
    lower[i] = small(rng);
    upper[i] = small(rng);
    diagonal[i] = 4.0 + small(rng);
    rhs[i] = Point(small(rng), small(rng), small(rng), small(rng));
  }
  const auto x = solve_cyclic_tridiagonal(lower, diagonal, upper, rhs);
  for (std::size_t i = 0; i < n; ++i) {
    const Point row = lower[i] * x[(i + n - 1) % n] + diagonal[i] * x[i] + upper[i] * x[(i + 1) % n];
    EXPECT_LT(glm::length(row - rhs[i]), 1e-13);
  }
}

TEST(Extrapolation, ClampLinearCyclic) {
  const std::vector<Point> p = {Point(0.0), Point(1, 1, 0, 0), Point(3, 0, 0, 0)};
  PiecewiseCubic curve = catmull_rom(p, 2, std::vector<double>{0, 1, 2});
  EXPECT_EQ(curve.evaluate(-1.0), p[0]);
  EXPECT_EQ(curve.evaluate(5.0), p[2]);
  EXPECT_EQ(curve.evaluate(5.0, 1), Point(0.0));
  curve.set_extrapolation(Extrapolation::Linear);
  EXPECT_LT(glm::length(curve.evaluate(3.0) - (p[2] + curve.evaluate(2.0, 1))), 1e-12);
  EXPECT_EQ(curve.evaluate(3.0, 2), Point(0.0));
  curve.set_extrapolation(Extrapolation::Cyclic);
  EXPECT_LT(glm::length(curve.evaluate(2.5) - curve.evaluate(0.5)), 1e-12);
  EXPECT_LT(glm::length(curve.evaluate(-1.5) - curve.evaluate(0.5)), 1e-12);
}

// Curves for the extrapolation properties: the mode is a property of PiecewiseCubic, whatever
// built it; uneven knots so that a period or tangent scale error shows.
std::vector<PiecewiseCubic> extrapolation_curves() {
  std::mt19937 rng(41);
  const std::vector<double> times = testing::uneven_times(rng, 6, -1.25);
  KochanekBartelsOptions closed_tcb;  // closed: cyclic by default, the other modes set explicitly
  closed_tcb.tension = {0.2};
  closed_tcb.closed = true;
  return {catmull_rom(testing::random_points(rng, 6, 3), 3, times),
          natural_cubic(testing::random_points(rng, 6, 2), 2, times),
          kochanek_bartels(testing::random_points(rng, 5, 2), 2, std::nullopt, closed_tcb)};
}

// Extrapolated values against the end data they come from: a few roundings of O(10) numbers.
constexpr double kExtrapolationTolerance = 1e-12;

TEST(Extrapolation, LinearContinuesTheEndTangentOnBothSides) {
  // Before t_0: P(t) = P(t_0) + P'(t_0) (t - t_0); after t_S: P(t_S) + P'(t_S) (t - t_S); P'' = 0.
  // The end data from the monomial coefficients (P'(t) = dP/du / h): P(t_0) = c0 and
  // P'(t_0) = c1 / h of the first segment, P(t_S) = c0 + c1 + c2 + c3 and
  // P'(t_S) = (c1 + 2 c2 + 3 c3) / h of the last.
  for (PiecewiseCubic curve : extrapolation_curves()) {
    curve.set_extrapolation(Extrapolation::Linear);
    const CubicSegment &first = curve.segment(0), &last = curve.segment(curve.segment_count() - 1);
    const Point start = first.c0, start_tangent = first.c1 / curve.segment_length_in_t(0);
    const Point end = last.c0 + last.c1 + last.c2 + last.c3;
    const Point end_tangent =
        (last.c1 + 2.0 * last.c2 + 3.0 * last.c3) / curve.segment_length_in_t(curve.segment_count() - 1);
    for (double d : {1e-9, 0.4, 1.7, 12.0}) {
      const double before = curve.t_begin() - d, after = curve.t_end() + d;
      EXPECT_LT(glm::length(curve.evaluate(before) - (start - d * start_tangent)), kExtrapolationTolerance) << d;
      EXPECT_LT(glm::length(curve.evaluate(before, 1) - start_tangent), kExtrapolationTolerance) << d;
      EXPECT_EQ(curve.evaluate(before, 2), Point(0.0)) << d;
      EXPECT_LT(glm::length(curve.evaluate(after) - (end + d * end_tangent)), kExtrapolationTolerance) << d;
      EXPECT_LT(glm::length(curve.evaluate(after, 1) - end_tangent), kExtrapolationTolerance) << d;
      EXPECT_EQ(curve.evaluate(after, 2), Point(0.0)) << d;
    }
  }
}

TEST(Extrapolation, ClampHoldsBothEndsAtRest) {
  for (PiecewiseCubic curve : extrapolation_curves()) {
    curve.set_extrapolation(Extrapolation::Clamp);
    const CubicSegment& last = curve.segment(curve.segment_count() - 1);
    for (double d : {1e-9, 3.0}) {
      EXPECT_EQ(curve.evaluate(curve.t_begin() - d), curve.segment(0).c0);
      EXPECT_LT(glm::length(curve.evaluate(curve.t_end() + d) - (last.c0 + last.c1 + last.c2 + last.c3)),
                kExtrapolationTolerance);
      for (int derivative : {1, 2}) {
        EXPECT_EQ(curve.evaluate(curve.t_begin() - d, derivative), Point(0.0));
        EXPECT_EQ(curve.evaluate(curve.t_end() + d, derivative), Point(0.0));
      }
    }
  }
}

TEST(Extrapolation, CyclicRepeatsValueAndDerivativesWithThePeriod) {
  // P(t + k T) = P(t) for T = t_S - t_0 and any integer k, and so for every derivative.
  // Wrapping t + k T back rounds t by ~1e-15 |k T|: far inside kExtrapolationTolerance even for
  // the second derivative (|P'''| ~ 10 here).
  std::mt19937 rng(42);
  for (PiecewiseCubic curve : extrapolation_curves()) {
    curve.set_extrapolation(Extrapolation::Cyclic);
    const double period = curve.t_end() - curve.t_begin();
    std::uniform_real_distribution<double> inside(curve.t_begin(), curve.t_end());
    for (int i = 0; i < 8; ++i) {
      const double t = inside(rng);
      for (int k : {-3, -1, 1, 2, 7}) {
        for (int derivative = 0; derivative <= 2; ++derivative) {
          const Point here = curve.evaluate(t, derivative), there = curve.evaluate(t + k * period, derivative);
          EXPECT_LT(glm::length(there - here), kExtrapolationTolerance * (1.0 + glm::length(here)))
              << "t = " << t << ", k = " << k << ", derivative " << derivative;
        }
      }
    }
  }
}

}  // namespace
}  // namespace pathpace
