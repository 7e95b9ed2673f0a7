// Properties every spline type promises, run over every case in spline_cases.hpp and over
// point dimensions 1 to 4, open and closed, uniform and uneven knots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <random>

#include "spline_cases.hpp"
#include "test_support.hpp"

namespace pathpace::testing {
namespace {

// Finite-difference step and tolerances: central differences of a cubic have error
// O(h^2 |P'''|), so with h = 1e-5 and O(1) data the error is ~1e-9; roundoff ~1e-11 / h.
constexpr double kStep = 1e-5;
constexpr double kDerivativeTolerance = 1e-5;
constexpr double kValueTolerance = 1e-12;

// Barycentric coordinates of a convex combination of at most 4 random points, recovered by a
// small least-squares solve (condition ~1e3 for random windows): negative beyond this means outside.
constexpr double kHullTolerance = 1e-9;

// Solves the m x m system a x = b (m <= 3) by Gaussian elimination with partial pivoting;
// false when a is (numerically) singular, i.e. the vertices are affinely dependent.
bool solve_small(double a[3][3], double b[3], int m, double x[3]) {
  for (int col = 0; col < m; ++col) {
    int pivot = col;
    for (int r = col + 1; r < m; ++r)
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
    if (std::abs(a[pivot][col]) < 1e-12) return false;
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    for (int r = col + 1; r < m; ++r) {
      const double f = a[r][col] / a[col][col];
      for (int c = col; c < m; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  for (int r = m - 1; r >= 0; --r) {
    double sum = b[r];
    for (int c = r + 1; c < m; ++c) sum -= a[r][c] * x[c];
    x[r] = sum / a[r][r];
  }
  return true;
}

// x (first dim components) lies in the simplex spanned by the vertices: x - v_0 is in the span
// of the edges e_j = v_j - v_0 (zero least-squares residual) with coefficients lambda_j >= 0
// summing to at most 1.
bool in_simplex(const Point& x, const std::vector<Point>& v, int dim) {
  const int m = static_cast<int>(v.size()) - 1;
  double gram[3][3] = {}, rhs[3] = {}, lambda[3] = {};
  auto dot = [dim](const Point& a, const Point& b) {
    double sum = 0.0;
    for (int d = 0; d < dim; ++d) sum += a[d] * b[d];
    return sum;
  };
  for (int j = 0; j < m; ++j) {
    rhs[j] = dot(v[j + 1] - v[0], x - v[0]);
    for (int k = 0; k < m; ++k) gram[j][k] = dot(v[j + 1] - v[0], v[k + 1] - v[0]);
  }
  if (m > 0 && !solve_small(gram, rhs, m, lambda)) return false;
  Point residual = x - v[0];
  double lambda_sum = 0.0;
  for (int j = 0; j < m; ++j) {
    residual -= lambda[j] * (v[j + 1] - v[0]);
    lambda_sum += lambda[j];
    if (lambda[j] < -kHullTolerance) return false;
  }
  for (int d = 0; d < dim; ++d)
    if (std::abs(residual[d]) > kHullTolerance) return false;
  return lambda_sum <= 1.0 + kHullTolerance;
}

// Caratheodory: a point of R^D lies in the convex hull of a finite set iff it lies in the simplex
// of some min(D + 1, |set|) of its points; try every such subset (|set| = 4: at most 4 of them).
bool in_convex_hull(const Point& x, const std::vector<Point>& set, int dim) {
  const std::size_t size = std::min<std::size_t>(static_cast<std::size_t>(dim) + 1, set.size());
  for (unsigned mask = 0; mask < (1u << set.size()); ++mask) {
    std::vector<Point> vertices;
    for (std::size_t i = 0; i < set.size(); ++i)
      if (mask & (1u << i)) vertices.push_back(set[i]);
    if (vertices.size() == size && in_simplex(x, vertices, dim)) return true;
  }
  return false;
}

double max_abs(const Point& p) {
  return std::max(std::max(std::abs(p.x), std::abs(p.y)), std::max(std::abs(p.z), std::abs(p.w)));
}

struct Scenario {
  SplineCase spline;
  int dimension;
  bool closed;
  bool explicit_times;
};

std::string scenario_name(const ::testing::TestParamInfo<Scenario>& info) {
  std::string name = info.param.spline.name + "_" + std::to_string(info.param.dimension) + "d" +
                     (info.param.closed ? "_closed" : "_open") + (info.param.explicit_times ? "_times" : "_knots");
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

std::vector<Scenario> all_scenarios() {
  std::vector<Scenario> out;
  for (const auto& spline : spline_cases())
    for (int dim = 1; dim <= spline.max_dimension; ++dim)
      for (bool closed : {false, true})
        for (bool times : {false, true})
          if ((!closed || spline.supports_closed) && (!times || spline.uses_times))
            out.push_back({spline, dim, closed, times});
  return out;
}

// The scenarios a property applies to: each property suite is instantiated only where its
// promise is made, so no case is run just to be skipped.
template <typename Predicate>
std::vector<Scenario> scenarios_where(Predicate applies) {
  std::vector<Scenario> out;
  for (const Scenario& s : all_scenarios())
    if (applies(s)) out.push_back(s);
  return out;
}

class SplineProperties : public ::testing::TestWithParam<Scenario> {
 protected:
  void SetUp() override {
    const Scenario& s = GetParam();
    std::mt19937 rng(1234 + s.dimension);
    points = random_points(rng, 7, s.dimension);
    if (s.explicit_times) times = uneven_times(rng, s.closed ? points.size() + 1 : points.size());
    curve.emplace(s.spline.build(points, s.dimension, times, s.closed));
  }
  std::vector<Point> points;
  std::optional<std::vector<double>> times;
  std::optional<PiecewiseCubic> curve;
};

// Property suites over subsets of the scenarios (see the instantiations at the end).
class InterpolatingSplines : public SplineProperties {};
class SplinesBelowC2 : public SplineProperties {};
class HullSplines : public SplineProperties {};
class ClosedSplines : public SplineProperties {};
class NaturalEndSplines : public SplineProperties {};

TEST_P(InterpolatingSplines, PassesThroughEveryPointAtItsKnot) {
  const auto& knots = curve->knots();
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_LT(max_abs(curve->evaluate(knots[i]) - points[i]), kValueTolerance) << "point " << i;
  if (GetParam().closed) EXPECT_LT(max_abs(curve->evaluate(knots.back()) - points[0]), kValueTolerance);
}

TEST_P(SplineProperties, ContinuousAtJointsToItsClass) {
  const auto& knots = curve->knots();
  for (std::size_t k = 1; k + 1 < knots.size(); ++k) {
    for (int derivative = 0; derivative <= GetParam().spline.continuity; ++derivative) {
      const Point left = curve->evaluate_segment(k - 1, 1.0, derivative);
      const Point right = curve->evaluate_segment(k, 0.0, derivative);
      const double scale = 1.0 + max_abs(left);
      EXPECT_LT(max_abs(left - right) / scale, 1e-10) << "joint " << k << " derivative " << derivative;
    }
  }
}

TEST_P(SplinesBelowC2, ContinuityClassIsSharp) {
  // The next derivative does jump somewhere on random data: the stated class is not an understatement
  // of a smoother curve, nor is a C0 type (Kochanek-Bartels continuity) silently C1. (evaluate()
  // gives derivatives up to 2, so C2 types are not in this suite.)
  const int next = GetParam().spline.continuity + 1;
  double largest_jump = 0.0;
  for (std::size_t k = 1; k < curve->segment_count(); ++k) {
    const Point left = curve->evaluate_segment(k - 1, 1.0, next), right = curve->evaluate_segment(k, 0.0, next);
    largest_jump = std::max(largest_jump, max_abs(left - right) / (1.0 + max_abs(left)));
  }
  EXPECT_GT(largest_jump, 1e-3);
}

TEST_P(HullSplines, SegmentsLieInTheConvexHullOfTheirControls) {
  const SplineCase& spline = GetParam().spline;
  for (std::size_t k = 0; k < curve->segment_count(); ++k) {
    const std::vector<Point> window = spline.hull(points, times, GetParam().closed, k);
    for (int i = 0; i <= 20; ++i) {
      const Point x = curve->evaluate_segment(k, i / 20.0);
      EXPECT_TRUE(in_convex_hull(x, window, GetParam().dimension)) << "segment " << k << " u " << i / 20.0;
    }
  }
}

TEST_P(SplineProperties, DerivativesMatchCentralDifferences) {
  const auto [t0, t1] = std::pair(curve->t_begin(), curve->t_end());
  for (int i = 1; i < 40; ++i) {
    const double t = t0 + (t1 - t0) * (i + 0.37) / 41.0;
    const Point d1 = (curve->evaluate(t + kStep) - curve->evaluate(t - kStep)) / (2 * kStep);
    const Point d2 = (curve->evaluate(t + kStep, 1) - curve->evaluate(t - kStep, 1)) / (2 * kStep);
    EXPECT_LT(max_abs(curve->evaluate(t, 1) - d1) / (1 + max_abs(d1)), kDerivativeTolerance) << "t " << t;
    EXPECT_LT(max_abs(curve->evaluate(t, 2) - d2) / (1 + max_abs(d2)), kDerivativeTolerance) << "t " << t;
  }
}

TEST_P(ClosedSplines, ClosedCurvesArePeriodic) {
  const std::size_t last = curve->segment_count() - 1;
  for (int derivative = 0; derivative <= GetParam().spline.continuity; ++derivative) {
    const Point start = curve->evaluate_segment(0, 0.0, derivative);
    const Point end = curve->evaluate_segment(last, 1.0, derivative);
    EXPECT_LT(max_abs(start - end) / (1 + max_abs(start)), 1e-10) << "derivative " << derivative;
  }
  const double period = curve->t_end() - curve->t_begin();
  const double t = curve->t_begin() + 0.3 * period;
  EXPECT_LT(max_abs(curve->evaluate(t + 2 * period) - curve->evaluate(t)), 1e-9);
}

TEST_P(NaturalEndSplines, NaturalEndsHaveZeroSecondDerivative) {
  EXPECT_LT(max_abs(curve->evaluate_segment(0, 0.0, 2)), 1e-9);
  EXPECT_LT(max_abs(curve->evaluate_segment(curve->segment_count() - 1, 1.0, 2)), 1e-9);
}

TEST_P(SplineProperties, BezierExportReproducesEvaluate) {
  const auto controls = curve->to_bezier();
  const auto& knots = curve->knots();
  for (std::size_t k = 0; k < controls.size(); ++k) {
    for (double u : {0.0, 0.1, 0.35, 0.5, 0.8, 1.0}) {
      const double v = 1 - u;
      const auto& b = controls[k];
      const Point bezier = v * v * v * b[0] + 3 * u * v * v * b[1] + 3 * u * u * v * b[2] + u * u * u * b[3];
      const Point direct = curve->evaluate(knots[k] + u * (knots[k + 1] - knots[k]));
      EXPECT_LT(max_abs(bezier - direct), 1e-11) << "segment " << k << " u " << u;
    }
  }
}

TEST_P(SplineProperties, BulkEvaluationMatchesScalarInAnyOrder) {
  std::vector<double> t;
  const double t0 = curve->t_begin(), t1 = curve->t_end();
  for (int i = 0; i <= 200; ++i) t.push_back(t0 + (t1 - t0) * i / 200.0);
  std::mt19937 rng(7);
  std::vector<double> shuffled = t;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  for (const auto* params : {&t, &shuffled}) {
    const int dim = curve->dimension();
    std::vector<double> out(params->size() * dim);
    curve->evaluate_many(params->data(), params->size(), 1, out.data());
    for (std::size_t i = 0; i < params->size(); ++i) {
      const Point single = curve->evaluate((*params)[i], 1);
      for (int d = 0; d < dim; ++d) EXPECT_EQ(out[i * dim + d], single[d]);
    }
  }
}

TEST_P(SplineProperties, PaddingComponentsStayZero) {
  const int dim = GetParam().dimension;
  for (double t : {curve->t_begin(), 0.5 * (curve->t_begin() + curve->t_end()), curve->t_end()})
    for (int derivative = 0; derivative <= 2; ++derivative)
      for (int d = dim; d < 4; ++d) EXPECT_EQ(curve->evaluate(t, derivative)[d], 0.0);
}

TEST(ConvexHullCheck, AcceptsInsideAndRejectsOutside) {
  // The unit tetrahedron's corners, embedded in each dimension's first components.
  const std::vector<Point> corners = {Point(0, 0, 0, 0), Point(1, 0, 0, 0), Point(0, 1, 0, 0), Point(0, 0, 1, 0)};
  EXPECT_TRUE(in_convex_hull(Point(0.2, 0.3, 0.4, 0), corners, 3));
  EXPECT_FALSE(in_convex_hull(Point(0.4, 0.4, 0.4, 0), corners, 3));    // beyond the face x + y + z = 1
  EXPECT_FALSE(in_convex_hull(Point(0.2, 0.2, 0.2, 0.1), corners, 4));  // off the tetrahedron's 3-space
  EXPECT_TRUE(in_convex_hull(Point(0.6, 0.3, 0, 0), corners, 2));       // inside the triangle of 3 corners
  EXPECT_FALSE(in_convex_hull(Point(0.6, 0.6, 0, 0), corners, 2));
  EXPECT_TRUE(in_convex_hull(Point(0.5, 0, 0, 0), corners, 1));
  EXPECT_FALSE(in_convex_hull(Point(-0.1, 0, 0, 0), corners, 1));
}

INSTANTIATE_TEST_SUITE_P(AllSplines, SplineProperties, ::testing::ValuesIn(all_scenarios()), scenario_name);
INSTANTIATE_TEST_SUITE_P(AllSplines, InterpolatingSplines,
                         ::testing::ValuesIn(scenarios_where([](const Scenario& s) { return s.spline.interpolates; })),
                         scenario_name);
INSTANTIATE_TEST_SUITE_P(AllSplines, SplinesBelowC2, ::testing::ValuesIn(scenarios_where([](const Scenario& s) {
                           return s.spline.continuity < 2;
                         })),
                         scenario_name);
INSTANTIATE_TEST_SUITE_P(AllSplines, HullSplines,
                         ::testing::ValuesIn(scenarios_where([](const Scenario& s) { return bool(s.spline.hull); })),
                         scenario_name);
INSTANTIATE_TEST_SUITE_P(AllSplines, ClosedSplines,
                         ::testing::ValuesIn(scenarios_where([](const Scenario& s) { return s.closed; })),
                         scenario_name);
INSTANTIATE_TEST_SUITE_P(AllSplines, NaturalEndSplines, ::testing::ValuesIn(scenarios_where([](const Scenario& s) {
                           return !s.closed && s.spline.natural_ends;
                         })),
                         scenario_name);

}  // namespace
}  // namespace pathpace::testing
