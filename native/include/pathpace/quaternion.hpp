// The quaternion toolkit: every quaternion operation PathPace needs, in one place, on GLM's
// glm::dquat. Rotation splines, frames along paths, Euler conversion and the Python transforms
// all call these; nothing else re-implements normalisation, matrix <-> quaternion or sign
// continuity.
//
// Convention (the one Blender and GLM use, and PathPace with them):
//
//     Rot_q(v) = q v q^-1            (v as the pure quaternion (0, v), q a unit quaternion)
//     Rot_q(Rot_p(v)) = q (p v p^-1) q^-1 = (qp) v (qp)^-1 = Rot_{qp}(v)
//
// so compose(q, p) = q p is "p first, then q", and Rot_q^-1 = Rot_{q*}. The lecture notes write
// Rot_q(v) = q^-1 v q, for which Rot_q(Rot_p(v)) = Rot_{pq}(v); that is this convention with q
// replaced by its conjugate q* (= q^-1 for a unit quaternion), so the notes' law is ours read
// through conjugates: Rot'_q(Rot'_p(v)) = Rot_{q* p*}(v) = Rot_{(pq)*}(v) = Rot'_{pq}(v).
//
// Storage: glm::dquat, constructed glm::dquat(w, x, y, z) (GLM stores x, y, z, w in memory;
// always construct and read through w, x, y, z). Python exchanges (w, x, y, z) arrays.
// Matrices: glm::dmat3 is column-major, m[column][row]; they act on column vectors.
//
// Logarithm and exponential: exp(v) = (cos|v|, sin|v| v/|v|) is the rotation by 2|v| about v;
// log is its inverse on unit quaternions with w > -1, |log q| in [0, pi/2] when w >= 0.
// slerp(a, b, u) = a (a* b)^u = a exp(u log(a* b)) (Shoemake 1985, "Animating rotation with
// quaternion curves", SIGGRAPH).
#pragma once

#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace pathpace {

using Quat = glm::dquat;
using Vec3 = glm::dvec3;

// A quaternion whose norm is below this has no usable direction: normalizing it would amplify
// roundoff into an arbitrary rotation, so it is rejected instead.
inline constexpr double kMinQuaternionNorm = 1e-12;

// Below this rotation angle (radians) an axis-angle pair has no defined axis: the previous
// sample's axis is kept (Blender's default (0, 1, 0) before the first defined one).
inline constexpr double kAxisAngleDegenerate = 1e-12;

// A mirroring parent's local matrix M: singular values whose squares agree to this fraction of
// the largest count as equal (a uniformly scaled mirror), and the tie is broken by local axis.
inline constexpr double kSingularValueTie = 1e-9;

// exp(v) = (cos|v|, sin|v| v / |v|): the rotation by the angle 2|v| about the axis v.
Quat quat_exp(const Vec3& v);

// Values with their derivative with respect to a parameter t, propagated by the chain rule
// (forward-mode differentiation) through exp, log and slerp: the rotation splines' angular
// velocities come out exact, not differenced.
struct VecJet {
  Vec3 v, dv;
};
struct ScalarJet {
  double v, dv;
};
struct QuatJet {
  Quat q, dq;
};
QuatJet constant_jet(const Quat& q);
QuatJet operator*(const QuatJet& a, const QuatJet& b);
QuatJet conjugate(const QuatJet& a);
QuatJet exp_jet(const VecJet& x);
VecJet log_jet(const QuatJet& x);
// slerp(a, b, u) = a exp(u log(a* b)) with a, b and u all varying with t.
QuatJet slerp_jet(const QuatJet& a, const QuatJet& b, const ScalarJet& u);

// Inverse of quat_exp for a unit quaternion: atan2(|vec q|, w) vec q / |vec q|. For w < 0 the
// result has length > pi/2 (the longer way round); the identity and -1 map to zero.
Vec3 quat_log(const Quat& q);

// Slerp along the arc from a to b as given (no sign change): a exp(u log(a* b)).
Quat slerp(const Quat& a, const Quat& b, double u);

// Slerp on the shorter arc: b is negated first when a . b < 0, so the rotation angle between
// the two ends is at most pi. u must be finite (throws naming it otherwise).
Quat slerp_shortest(const Quat& a, const Quat& b, double u);

// Rot_q(v) = q v q^-1 (GLM's q * v); q must be unit.
Vec3 rotate(const Quat& q, const Vec3& v);

// The rotation "p, then q": Rot_q(Rot_p(v)) = Rot_{compose(q, p)}(v), compose(q, p) = q p.
Quat compose(const Quat& q, const Quat& p);

// World-frame angular velocity 2 vec(q' q*) of a unit quaternion q with derivative q'.
Vec3 angular_velocity_from_derivative(const Quat& q, const Quat& dq);

// The rotation angle (radians, in [0, pi]) between two orientations, ignoring quaternion sign.
double rotation_angle_between(const Quat& a, const Quat& b);

// Normalized copy of a user quaternion; throws naming `name[index]` and the value when a
// component is NaN/Inf or the norm is below kMinQuaternionNorm.
Quat checked_unit_quaternion(const Quat& q, std::size_t index, const char* name);

// Flips signs in place so that consecutive quaternions have a non-negative dot product (the
// same rotations, no jump between neighbours); the first keeps its sign. The pointer form works
// on `count` quaternions at `q`.
void make_sign_continuous(Quat* q, std::size_t count);
void make_sign_continuous(std::vector<Quat>& quaternions);

// The rotation matrix of a unit quaternion (acting on column vectors):
//   [1 - 2(y^2 + z^2)   2(xy - wz)        2(xz + wy)     ]
//   [2(xy + wz)         1 - 2(x^2 + z^2)  2(yz - wx)     ]
//   [2(xz - wy)         2(yz + wx)        1 - 2(x^2 + y^2)]
glm::dmat3 quaternion_to_matrix(const Quat& q);

// The unit quaternion of a rotation matrix, w >= 0. Shepperd's method (GLM's quat_cast): the
// largest of 4w^2 - 1 = trace, 4x^2 - 1 = m00 - m11 - m22, ... is the pivot, so no division by a
// small component, for any rotation including half turns. Throws for non-finite entries.
Quat matrix_to_quaternion(const glm::dmat3& m);

// The proper rotation nearest to an invertible matrix m (Frobenius norm): the orthogonal polar
// factor m (m^T m)^-1/2 when det m > 0. When det m < 0 (a mirror) no rotation matches; the
// nearest one is the polar factor times the reflection I - 2 v v^T, v the right singular vector
// of m's smallest singular value, i.e. the mirror is put on the local direction m shrinks most.
// Where that singular value is repeated (within kSingularValueTie: a uniformly scaled mirror)
// v is the projection onto its singular space of the local axis (X, Y, Z, the first on a tie)
// nearest to that space: a uniform mirror keeps local Y and Z and mirrors local X.
glm::dmat3 nearest_rotation(const glm::dmat3& m);

// Blender's axis-angle (angle, axis) of a sequence: the quaternions are normalized (checked) and
// made sign-continuous, angle = 2 atan2(|vec q|, w) (so in [0, 2 pi]), axis = vec q / |vec q|;
// where the angle is below kAxisAngleDegenerate the previous axis is kept (before any defined
// one: (0, 1, 0)) so the axis channels do not jump.
struct AxisAngle {
  double angle;
  Vec3 axis;
};
std::vector<AxisAngle> quaternions_to_axis_angle(const std::vector<Quat>& quaternions);

// (cos(angle/2), sin(angle/2) axis / |axis|); a zero axis gives the identity (as Blender does).
Quat axis_angle_to_quaternion(double angle, const Vec3& axis);

// World poses into the space an object's basis lives in: parents[i] is parent.matrix_world @
// matrix_parent_inverse at sample i (world = parents[i] basis; one matrix for all samples when
// parents has one entry). positions become P^-1 x exactly for any affine parent; rotations
// become nearest_rotation(P3^-1 R(q)) (P3 the 3x3 part), so a scaled parent yields a pure
// rotation; the results are sign-continuous.
//
// A mirroring parent (det P3 < 0) cannot be matched by any rotation: the world pose of the child
// is P3 R, a reflection. The reflection is put on the child's local axis `mirror_axis` (0 X,
// 1 Y, 2 Z): R = nearest_rotation(P3^-1 R(q) F), F = I - 2 e e^T flipping that axis, whose
// determinant is positive. For a uniformly scaled mirror P3^-1 R(q) F is a scaled rotation, so
// the child's other two axes land exactly on the world pose's (a bake passes the axis that is
// neither forward nor up); for any mirror the result is continuous in P and q, unlike a choice
// by singular values, which float32 noise in Blender's matrices makes arbitrary (issue 15, row 3).
void world_to_parent_space(const std::vector<glm::dmat4>& parents, std::vector<Vec3>& positions,
                           std::vector<Quat>& rotations, int mirror_axis = 0);

}  // namespace pathpace
