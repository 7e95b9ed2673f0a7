// The quaternion toolkit against closed forms: Rodrigues' matrix, elementary rotation matrices
// for every Euler order, axis-angle, the nearest rotation of scaled and mirrored matrices, sign
// continuity, and moving poses into parent space.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <random>

#include "pathpace/constants.hpp"
#include "pathpace/euler.hpp"
#include "pathpace/quaternion.hpp"
#include "test_support.hpp"

namespace pathpace {
namespace {

using testing::error_of;

Vec3 random_axis(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return glm::normalize(Vec3(normal(rng), normal(rng), normal(rng)));
}

// Rodrigues: R = I + sin(theta) K + (1 - cos(theta)) K^2, K the cross-product matrix of the unit axis.
glm::dmat3 rodrigues(const Vec3& axis, double theta) {
  glm::dmat3 k(0.0);  // column-major: k[column][row]
  k[1][0] = -axis.z, k[2][0] = axis.y;
  k[0][1] = axis.z, k[2][1] = -axis.x;
  k[0][2] = -axis.y, k[1][2] = axis.x;
  return glm::dmat3(1.0) + std::sin(theta) * k + (1.0 - std::cos(theta)) * (k * k);
}

double matrix_distance(const glm::dmat3& a, const glm::dmat3& b) {
  double d = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

double distance_up_to_sign(const Quat& a, const Quat& b) { return std::min(glm::length(a - b), glm::length(a + b)); }

// The closed-form quaternion of a rotation by theta about a unit axis.
Quat axis_angle(const Vec3& axis, double theta) {
  const Vec3 v = std::sin(0.5 * theta) * axis;
  return Quat(std::cos(0.5 * theta), v.x, v.y, v.z);
}

TEST(QuaternionMatrix, MatchesRodriguesAndRoundTripsIncludingHalfTurns) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  std::vector<double> angles;
  for (int i = 0; i < 200; ++i) angles.push_back(angle(rng));
  // Near and at the half turn, where w -> 0 and a trace-based conversion divides by ~0.
  for (double gap : {1e-3, 1e-6, 1e-9, 1e-12, 0.0}) angles.push_back(kPi - gap);
  for (double theta : angles) {
    const Vec3 axis = random_axis(rng);
    const Quat q = axis_angle(axis, theta);
    const glm::dmat3 r = rodrigues(axis, theta);
    EXPECT_LT(matrix_distance(quaternion_to_matrix(q), r), 1e-15) << theta;
    const Quat back = matrix_to_quaternion(r);
    EXPECT_GE(back.w, 0.0);
    EXPECT_NEAR(glm::length(back), 1.0, 1e-15);
    EXPECT_LT(distance_up_to_sign(back, q), 1e-14) << theta;
  }
  // Half turns about the coordinate axes: the pivot is x, y or z.
  for (int a = 0; a < 3; ++a) {
    Vec3 axis(0.0);
    axis[a] = 1.0;
    EXPECT_LT(distance_up_to_sign(matrix_to_quaternion(rodrigues(axis, kPi)), axis_angle(axis, kPi)), 1e-15);
  }
  EXPECT_NE(error_of([] {
              glm::dmat3 m(1.0);
              m[1][2] = NAN;
              matrix_to_quaternion(m);
            }).find("must be finite"),
            std::string::npos);
}

// Elementary rotations about the fixed axes.
glm::dmat3 elementary(int axis, double angle) {
  Vec3 e(0.0);
  e[axis] = 1.0;
  return rodrigues(e, angle);
}

TEST(QuaternionEuler, EveryOrderIsTheProductOfFixedAxisRotationsAndRoundTrips) {
  // Blender's "XYZ": about X first, then Y, then Z, all fixed axes: R = Rz(c) Ry(b) Rx(a).
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    const glm::ivec3 axes = parse_euler_order(order);
    for (int n = 0; n < 50; ++n) {
      const glm::dvec3 xyz(angle(rng), 0.5 * angle(rng), angle(rng));  // (X, Y, Z) components
      const glm::dmat3 expected =
          elementary(axes[2], xyz[axes[2]]) * elementary(axes[1], xyz[axes[1]]) * elementary(axes[0], xyz[axes[0]]);
      const Quat q = euler_to_quaternion(xyz, order);
      EXPECT_LT(matrix_distance(quaternion_to_matrix(q), expected), 1e-14) << order;
      // Back to angles (continuous with the original as reference: the same angles).
      const glm::dvec3 back = quaternions_to_euler({q}, order, xyz)[0];
      EXPECT_LT(glm::length(back - xyz), 1e-12) << order;
    }
  }
  EXPECT_NE(error_of([] {
              quaternions_to_euler({Quat(1, 0, 0, 0), Quat(0, 0, 0, 0)}, "XYZ");
            }).find("quaternions[1]"),
            std::string::npos);
}

TEST(QuaternionEuler, ContinuousThroughManyTurnsStartingNearTheReference) {
  // Three turns about a tilted axis: no angle may jump by a whole turn between samples, and the
  // angles still describe the rotations.
  const Vec3 axis = glm::normalize(Vec3(0.3, 0.2, 0.93));
  std::vector<Quat> q;
  for (int i = 0; i < 2000; ++i) q.push_back(axis_angle(axis, 6.0 * kPi * i / 1999.0));
  for (const char* order : {"XYZ", "ZXY"}) {
    const auto angles = quaternions_to_euler(q, order);
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (i > 0) EXPECT_LT(glm::length(angles[i] - angles[i - 1]), 0.1) << order << i;
      EXPECT_LT(distance_up_to_sign(euler_to_quaternion(angles[i], order), q[i]), 1e-10) << order << i;
    }
  }
  // The first sample is moved by whole turns toward the reference.
  const Quat first = euler_to_quaternion(glm::dvec3(0.1, 0.2, 0.3), "XYZ");
  const glm::dvec3 near = quaternions_to_euler({first}, "XYZ", glm::dvec3(2.0 * kPi, 0.0, -2.0 * kPi))[0];
  EXPECT_LT(glm::length(near - glm::dvec3(0.1 + 2.0 * kPi, 0.2, 0.3 - 2.0 * kPi)), 1e-12);
}

TEST(QuaternionAxisAngle, ClosedFormAndTheAxisIsCarriedWhereTheAngleVanishes) {
  const Vec3 axis = glm::normalize(Vec3(1, 2, 2));
  EXPECT_LT(glm::length(axis_angle_to_quaternion(1.2, 3.0 * axis) - axis_angle(axis, 1.2)), 1e-16);
  EXPECT_EQ(axis_angle_to_quaternion(0.7, Vec3(0.0)), Quat(1, 0, 0, 0));  // a zero axis: identity, as Blender
  // Identity first (no axis yet: Blender's default), then a turn, then identity again (axis kept).
  const auto aa = quaternions_to_axis_angle({Quat(1, 0, 0, 0), 2.0 * axis_angle(axis, 0.5), Quat(1, 0, 0, 0)});
  EXPECT_EQ(aa[0].angle, 0.0);
  EXPECT_EQ(aa[0].axis, Vec3(0, 1, 0));
  EXPECT_NEAR(aa[1].angle, 0.5, 1e-15);
  EXPECT_LT(glm::length(aa[1].axis - axis), 1e-15);
  EXPECT_EQ(aa[2].angle, 0.0);
  EXPECT_EQ(aa[2].axis, aa[1].axis);
  // Sign continuity first: -q after q is read as the same orientation the long way round.
  const auto flipped = quaternions_to_axis_angle({axis_angle(axis, 0.5), -axis_angle(axis, 0.6)});
  EXPECT_NEAR(flipped[1].angle, 0.6, 1e-15);
}

TEST(QuaternionSigns, ContinuousRunsKeepRotationsAndTheFirstSign) {
  std::mt19937 rng(43);
  std::vector<Quat> q;
  for (int i = 0; i < 100; ++i) q.push_back(axis_angle(Vec3(0, 0, 1), 0.2 * i));  // passes 2 pi: w changes sign
  std::vector<Quat> scrambled = q;
  std::bernoulli_distribution coin;
  for (auto& x : scrambled)
    if (coin(rng)) x = -x;
  scrambled[0] = q[0];
  std::vector<Quat> fixed = scrambled;
  make_sign_continuous(fixed);
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(fixed[i], q[i]) << i;  // exactly the original run (each flip is exact)
    if (i > 0) EXPECT_GE(glm::dot(fixed[i - 1], fixed[i]), 0.0);
  }
  // The pointer form works run by run: the second run starts fresh.
  std::vector<Quat> two = {q[0], -q[1], -q[0], q[1]};
  make_sign_continuous(two.data(), 2);
  make_sign_continuous(two.data() + 2, 2);
  EXPECT_EQ(two[1], q[1]);
  EXPECT_EQ(two[2], -q[0]);
  EXPECT_EQ(two[3], -q[1]);
}

TEST(QuaternionChecks, UnitQuaternionsAndSlerpParameterAreValidated) {
  EXPECT_LT(glm::length(checked_unit_quaternion(Quat(2, 0, 0, 0), 0, "q") - Quat(1, 0, 0, 0)), 1e-16);
  EXPECT_NE(error_of([] { checked_unit_quaternion(Quat(0, 0, 0, 0), 3, "q"); }).find("q[3]"), std::string::npos);
  EXPECT_NE(error_of([] { checked_unit_quaternion(Quat(1, INFINITY, 0, 0), 1, "q"); }).find("finite"),
            std::string::npos);
  EXPECT_NE(error_of([] { slerp_shortest(Quat(1, 0, 0, 0), Quat(0, 1, 0, 0), NAN); }).find("must be finite"),
            std::string::npos);
}

// M = U diag(s) V^T from two random rotations.
glm::dmat3 from_svd(const glm::dmat3& u, const Vec3& s, const glm::dmat3& v) {
  glm::dmat3 d(0.0);
  d[0][0] = s.x, d[1][1] = s.y, d[2][2] = s.z;
  return u * d * glm::transpose(v);
}

TEST(NearestRotation, RemovesScaleAndPutsAMirrorOnTheSmallestSingularValue) {
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  glm::dmat3 flip_z(1.0);
  flip_z[2][2] = -1.0;
  for (int n = 0; n < 50; ++n) {
    const glm::dmat3 u = rodrigues(random_axis(rng), angle(rng)), v = rodrigues(random_axis(rng), angle(rng));
    // Proper: M = U S V^T -> U V^T, for any positive scales.
    EXPECT_LT(matrix_distance(nearest_rotation(from_svd(u, Vec3(3.0, 0.4, 1.5), v)), u * glm::transpose(v)), 1e-13);
    // Mirror with distinct singular values s1 > s2 > s3: the reflection goes on the third.
    const glm::dmat3 mirror = from_svd(u * flip_z, Vec3(2.0, 1.0, 0.5), v);  // det < 0
    ASSERT_LT(glm::determinant(mirror), 0.0);
    const glm::dmat3 r = nearest_rotation(mirror);
    EXPECT_LT(matrix_distance(r, u * glm::transpose(v)), 1e-13);
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-13);
  }
  // A uniformly scaled mirror: every singular value ties; local X is mirrored, Y and Z kept.
  const glm::dmat3 q = rodrigues(random_axis(rng), 1.1);
  glm::dmat3 flip_x(1.0);
  flip_x[0][0] = -1.0;
  const glm::dmat3 uniform = 2.5 * q * flip_x;  // columns: -2.5 q e_x, 2.5 q e_y, 2.5 q e_z
  const glm::dmat3 r = nearest_rotation(uniform);
  EXPECT_LT(glm::length(r[1] - q[1]), 1e-14);
  EXPECT_LT(glm::length(r[2] - q[2]), 1e-14);
  EXPECT_LT(glm::length(r[0] - q[0]), 1e-14);  // a proper rotation: X follows from Y and Z
  EXPECT_NE(error_of([] { nearest_rotation(glm::dmat3(0.0)); }).find("invertible"), std::string::npos);
}

TEST(ParentSpace, PositionsExactRotationsNearestAndSignContinuous) {
  std::mt19937 rng(45);
  std::uniform_real_distribution<double> angle(0.0, kPi), offset(-3.0, 3.0);
  std::vector<glm::dmat4> parents;
  std::vector<Vec3> world_positions, positions;
  std::vector<Quat> world_rotations, rotations;
  for (int n = 0; n < 40; ++n) {
    // parent = translation * rotation * scale (non-uniform, positive)
    glm::dmat4 p(rodrigues(random_axis(rng), angle(rng)) * glm::dmat3(0.5, 0, 0, 0, 2.0, 0, 0, 0, 1.3));
    p[3] = glm::dvec4(offset(rng), offset(rng), offset(rng), 1.0);
    parents.push_back(p);
    world_positions.push_back(Vec3(offset(rng), offset(rng), offset(rng)));
    world_rotations.push_back(axis_angle(random_axis(rng), angle(rng)));
  }
  positions = world_positions;
  rotations = world_rotations;
  world_to_parent_space(parents, positions, rotations);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    EXPECT_LT(glm::length(Vec3(parents[i] * glm::dvec4(positions[i], 1.0)) - world_positions[i]), 1e-13);
    EXPECT_NEAR(glm::length(rotations[i]), 1.0, 1e-15);
    if (i > 0) EXPECT_GE(glm::dot(rotations[i - 1], rotations[i]), 0.0);
    const glm::dmat3 local = glm::inverse(glm::dmat3(parents[i])) * quaternion_to_matrix(world_rotations[i]);
    EXPECT_LT(matrix_distance(quaternion_to_matrix(rotations[i]), nearest_rotation(local)), 1e-14);
  }
  // One matrix for all samples: a uniformly scaled mirror keeps local Y and Z on their world directions.
  glm::dmat4 mirror(1.0);
  mirror[0][0] = -2.0, mirror[1][1] = 2.0, mirror[2][2] = 2.0;
  std::vector<Vec3> x{Vec3(1, 2, 3)};
  std::vector<Quat> r{axis_angle(glm::normalize(Vec3(1, 1, 0)), 0.8)};
  world_to_parent_space({mirror}, x, r);
  EXPECT_LT(glm::length(x[0] - Vec3(-0.5, 1.0, 1.5)), 1e-15);
  const glm::dmat3 world = quaternion_to_matrix(axis_angle(glm::normalize(Vec3(1, 1, 0)), 0.8));
  const glm::dmat3 shown = 0.5 * glm::dmat3(mirror) * quaternion_to_matrix(r[0]);  // what the child's axes point at
  EXPECT_LT(glm::length(shown[1] - world[1]), 1e-14);
  EXPECT_LT(glm::length(shown[2] - world[2]), 1e-14);
  EXPECT_LT(glm::length(shown[0] + world[0]), 1e-14);  // local X mirrored
  EXPECT_NE(error_of([&] { world_to_parent_space({mirror, mirror}, x, r); }).find("one per sample"), std::string::npos);
  EXPECT_NE(error_of([&] { world_to_parent_space({glm::dmat4(0.0)}, x, r); }).find("singular"), std::string::npos);
}

// Issue 15, row 3: a mirroring parent as Blender stores it (float32 noise breaks every tie between
// singular values) must not flip the child's axes from sample to sample: the reflection goes onto
// the requested local axis, the other two land on the world pose's for a uniform mirror, and the
// local rotation is continuous for any mirror.
TEST(WorldToParentSpace, MirrorGoesOntoTheRequestedAxisWhateverTheNoise) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> noise(-1e-7, 1e-7);
  for (const Vec3 scale : {Vec3(-1, 1, 1), Vec3(1, 1, -1), Vec3(-1, -1, -1), Vec3(2, -3, 0.5)}) {
    const bool uniform = std::abs(scale.x) == std::abs(scale.y) && std::abs(scale.y) == std::abs(scale.z);
    glm::dmat3 p3 =
        rodrigues(glm::normalize(Vec3(0.3, -0.2, 0.9)), 1.1) * glm::dmat3(scale.x, 0, 0, 0, scale.y, 0, 0, 0, scale.z);
    for (int mirror_axis = 0; mirror_axis < 3; ++mirror_axis) {
      std::vector<glm::dmat4> parents;
      std::vector<Vec3> x;
      std::vector<Quat> world;
      for (int n = 0; n < 200; ++n) {  // a smooth turn, the parent matrix noisy per sample
        glm::dmat3 noisy = p3;
        for (int c = 0; c < 3; ++c)
          for (int r = 0; r < 3; ++r) noisy[c][r] += noise(rng);
        parents.push_back(glm::dmat4(noisy));
        x.push_back(Vec3(0.0));
        world.push_back(axis_angle(glm::normalize(Vec3(0.2, 0.1, 1.0)), 0.01 * n));
      }
      std::vector<Quat> local = world;
      world_to_parent_space(parents, x, local, mirror_axis);
      for (std::size_t i = 0; i < local.size(); ++i) {
        if (i > 0) EXPECT_LT(rotation_angle_between(local[i - 1], local[i]), 0.02) << "sample " << i;
        if (!uniform) continue;
        const glm::dmat3 shown = glm::dmat3(parents[i]) * quaternion_to_matrix(local[i]);
        const glm::dmat3 target = quaternion_to_matrix(world[i]);
        for (int axis = 0; axis < 3; ++axis) {
          const double sign = axis == mirror_axis ? -1.0 : 1.0;
          EXPECT_LT(glm::length(glm::normalize(shown[axis]) - sign * target[axis]), 1e-6) << "axis " << axis;
        }
      }
    }
  }
  std::vector<Vec3> x{Vec3(0.0)};
  std::vector<Quat> r{Quat(1, 0, 0, 0)};
  EXPECT_NE(error_of([&] {
              world_to_parent_space({glm::dmat4(1.0)}, x, r, 3);
            }).find("mirror_axis must be 0 (X), 1 (Y) or 2 (Z), got 3"),
            std::string::npos);
}

}  // namespace
}  // namespace pathpace
