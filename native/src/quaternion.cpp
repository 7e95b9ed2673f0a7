#include "pathpace/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "pathpace/errors.hpp"
#include "pathpace/norms.hpp"

namespace pathpace {

namespace {

// Below this squared angle the series forms of sin(r)/r, (r cos r - sin r)/r^3 and of the
// logarithm's coefficients are used: their truncation error is below 1e-18 there, while the
// closed forms lose digits to cancellation (their errors stay far below 1e-15 in every product
// they enter, but the series also avoid 0/0 at r = 0).
constexpr double kSeriesThreshold = 1e-6;

// Jacobi sweeps for the 3x3 symmetric eigenproblem stop when the off-diagonal part is below
// this fraction of the matrix norm (quadratic convergence: 4-6 sweeps for any input).
constexpr double kJacobiTolerance = 1e-30;
constexpr int kJacobiSweeps = 50;

Vec3 vec(const Quat& q) { return Vec3(q.x, q.y, q.z); }

void require_finite_quaternion(const Quat& q, std::size_t index, const char* name) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
    fail(name, "[", index, "] = (", q.w, ", ", q.x, ", ", q.y, ", ", q.z, ") must be finite (w, x, y, z)");
}

// Eigen decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations (Golub & Van Loan,
// Matrix Computations, 8.5): a = V diag(values) V^T, V's columns the eigenvectors.
void symmetric_eigen(glm::dmat3 a, Vec3& values, glm::dmat3& vectors) {
  vectors = glm::dmat3(1.0);
  double norm = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) norm += a[c][r] * a[c][r];
  for (int sweep = 0; sweep < kJacobiSweeps; ++sweep) {
    const double off = a[1][0] * a[1][0] + a[2][0] * a[2][0] + a[2][1] * a[2][1];
    if (off <= kJacobiTolerance * norm) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[q][p] == 0.0) continue;
        // Rotation in the (p, q) plane zeroing a_pq: theta = (a_qq - a_pp) / (2 a_pq),
        // t = sign(theta) / (|theta| + sqrt(theta^2 + 1)), c = 1 / sqrt(t^2 + 1), s = t c.
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[q][p]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        glm::dmat3 j(1.0);
        j[p][p] = c, j[q][q] = c, j[q][p] = s, j[p][q] = -s;  // column q row p = s
        a = glm::transpose(j) * a * j;
        vectors = vectors * j;
      }
  }
  values = Vec3(a[0][0], a[1][1], a[2][2]);
}

}  // namespace

QuatJet constant_jet(const Quat& q) { return {q, Quat(0.0, 0.0, 0.0, 0.0)}; }

QuatJet operator*(const QuatJet& a, const QuatJet& b) { return {a.q * b.q, a.dq * b.q + a.q * b.dq}; }

QuatJet conjugate(const QuatJet& a) { return {glm::conjugate(a.q), glm::conjugate(a.dq)}; }

// exp(v) = (cos r, sinc(r) v), r = |v|. With v.dv = r dr:
//   d exp = (-sinc(r) (v.dv),  g(r) (v.dv) v + sinc(r) dv),   g(r) = (r cos r - sin r) / r^3.
QuatJet exp_jet(const VecJet& x) {
  const double r2 = glm::dot(x.v, x.v);
  const double r = std::sqrt(r2);
  double sinc, g;
  if (r2 < kSeriesThreshold) {
    sinc = 1.0 - r2 / 6.0 + r2 * r2 / 120.0;
    g = -1.0 / 3.0 + r2 / 30.0 - r2 * r2 / 840.0;
  } else {
    sinc = std::sin(r) / r;
    g = (r * std::cos(r) - std::sin(r)) / (r2 * r);
  }
  const double vdv = glm::dot(x.v, x.dv);
  const Vec3 value = sinc * x.v;
  const Vec3 rate = g * vdv * x.v + sinc * x.dv;
  return {Quat(std::cos(r), value.x, value.y, value.z), Quat(-sinc * vdv, rate.x, rate.y, rate.z)};
}

// log q = phi(s, w) u for q = (w, u), s = |u|, phi = atan2(s, w) / s, n^2 = s^2 + w^2:
//   d log = phi du + (psi (u.du) - dw / n^2) u,    psi = (w s - n^2 atan2(s, w)) / (n^2 s^3).
// For w > 0 and z = s / w small, atan(z) = z - z^3/3 + z^5/5 - ... gives
//   phi = (1 - z^2/3 + z^4/5 - z^6/7) / w,   psi = (-2/3 + 2 z^2/15 - 2 z^4/35) / (w^3 (1 + z^2)).
VecJet log_jet(const QuatJet& x) {
  const Vec3 u = vec(x.q), du = vec(x.dq);
  const double w = x.q.w, dw = x.dq.w;
  const double s2 = glm::dot(u, u);
  const double n2 = s2 + w * w;
  double phi, psi;
  if (w > 0.0 && s2 < kSeriesThreshold * w * w) {
    const double z2 = s2 / (w * w);
    phi = (1.0 - z2 / 3.0 + z2 * z2 / 5.0 - z2 * z2 * z2 / 7.0) / w;
    psi = (-2.0 / 3.0 + 2.0 * z2 / 15.0 - 2.0 * z2 * z2 / 35.0) / (w * w * w * (1.0 + z2));
  } else if (s2 > 0.0) {
    const double s = std::sqrt(s2);
    const double theta = std::atan2(s, w);
    phi = theta / s;
    psi = (w * s - n2 * theta) / (n2 * s2 * s);
  } else {
    // q = -|q|: a full turn, log undefined; only reachable from antipodal inputs, which the
    // sign canonicalization of keys excludes.
    return {Vec3(0.0), Vec3(0.0)};
  }
  return {phi * u, phi * du + (psi * glm::dot(u, du) - dw / n2) * u};
}

QuatJet slerp_jet(const QuatJet& a, const QuatJet& b, const ScalarJet& u) {
  const VecJet l = log_jet(conjugate(a) * b);
  return a * exp_jet({u.v * l.v, u.dv * l.v + u.v * l.dv});
}

Quat quat_exp(const Vec3& v) { return exp_jet({v, Vec3(0.0)}).q; }

Vec3 quat_log(const Quat& q) { return log_jet(constant_jet(q)).v; }

Quat slerp(const Quat& a, const Quat& b, double u) { return a * quat_exp(u * quat_log(glm::conjugate(a) * b)); }

Quat slerp_shortest(const Quat& a, const Quat& b, double u) {
  if (!std::isfinite(u)) fail("slerp parameter t must be finite, got ", u);
  return slerp(a, glm::dot(a, b) < 0.0 ? -b : b, u);
}

Vec3 rotate(const Quat& q, const Vec3& v) { return q * v; }

Quat compose(const Quat& q, const Quat& p) { return q * p; }

Vec3 angular_velocity_from_derivative(const Quat& q, const Quat& dq) { return 2.0 * vec(dq * glm::conjugate(q)); }

double rotation_angle_between(const Quat& a, const Quat& b) {
  // The relative rotation a* b has angle 2 atan2(|vec|, |w|) (|w|: either sign is the same rotation).
  const Quat r = glm::conjugate(a) * b;
  return 2.0 * std::atan2(glm::length(vec(r)), std::abs(r.w));
}

Quat checked_unit_quaternion(const Quat& q, std::size_t index, const char* name) {
  require_finite_quaternion(q, index, name);
  // Scale-safe: q is first scaled by a power of two (exact) so its largest entry lies in
  // [0.5, 1); squaring then neither overflows (1e155^2 = inf made such a key the zero quaternion,
  // and every value of the spline NaN) nor underflows.
  const int exponent = scale_exponent(q);
  const Quat scaled = scaled_by_power_of_two(q, -exponent);
  const double scaled_norm =
      std::sqrt(scaled.w * scaled.w + scaled.x * scaled.x + scaled.y * scaled.y + scaled.z * scaled.z);
  const double norm = std::ldexp(scaled_norm, exponent);
  if (!(norm >= kMinQuaternionNorm))
    fail(name, "[", index, "] = (", q.w, ", ", q.x, ", ", q.y, ", ", q.z, ") has norm ", norm,
         ", too small to be a rotation (needs at least ", kMinQuaternionNorm, ")");
  return scaled / scaled_norm;
}

void make_sign_continuous(Quat* q, std::size_t count) {
  for (std::size_t i = 1; i < count; ++i)
    if (glm::dot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];
}

void make_sign_continuous(std::vector<Quat>& quaternions) {
  make_sign_continuous(quaternions.data(), quaternions.size());
}

glm::dmat3 quaternion_to_matrix(const Quat& q) { return glm::mat3_cast(q); }

Quat matrix_to_quaternion(const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) fail("rotation matrix entry [", r, "][", c, "] must be finite, got ", m[c][r]);
  Quat q = glm::normalize(glm::quat_cast(m));
  return q.w < 0.0 ? -q : q;
}

glm::dmat3 nearest_rotation(const glm::dmat3& m) {
  // m = U S V^T; with m^T m = V S^2 V^T the polar factor is U V^T = m V S^-1 V^T.
  Vec3 s2;
  glm::dmat3 v;
  symmetric_eigen(glm::transpose(m) * m, s2, v);
  const double largest = std::max({s2.x, s2.y, s2.z});
  if (!(s2.x > 0.0 && s2.y > 0.0 && s2.z > 0.0) || !std::isfinite(largest))
    fail("a rotation needs an invertible, finite matrix; its squared singular values are (", s2.x, ", ", s2.y, ", ",
         s2.z, ")");
  glm::dmat3 inverse_root(0.0);
  for (int i = 0; i < 3; ++i) inverse_root += glm::outerProduct(v[i], v[i]) / std::sqrt(s2[i]);
  glm::dmat3 q = m * inverse_root;
  // Two Newton steps for the polar factor, q <- (q + q^-T) / 2 (Higham 1986, quadratic
  // convergence), remove what squaring the condition number in m^T m cost.
  for (int step = 0; step < 2; ++step) q = 0.5 * (q + glm::transpose(glm::inverse(q)));
  if (glm::determinant(m) >= 0.0) return q;
  // Mirror: q is improper; the nearest proper rotation reflects the direction m shrinks most.
  const double smallest = std::min({s2.x, s2.y, s2.z});
  glm::dmat3 projector(0.0);  // onto the singular space of the smallest singular value
  for (int i = 0; i < 3; ++i)
    if (s2[i] <= smallest + kSingularValueTie * largest) projector += glm::outerProduct(v[i], v[i]);
  Vec3 direction(0.0);
  double longest = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 e(0.0);
    e[axis] = 1.0;
    const Vec3 p = projector * e;
    // Strictly longer wins, and only by more than roundoff, so X, Y, Z break exact ties in order.
    if (glm::length(p) > longest + 1e-12) {
      longest = glm::length(p);
      direction = p / longest;
    }
  }
  return q * (glm::dmat3(1.0) - 2.0 * glm::outerProduct(direction, direction));
}

std::vector<AxisAngle> quaternions_to_axis_angle(const std::vector<Quat>& quaternions) {
  std::vector<Quat> q(quaternions.size());
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = checked_unit_quaternion(quaternions[i], i, "quaternions");
  make_sign_continuous(q);
  std::vector<AxisAngle> out(q.size());
  Vec3 axis(0.0, 1.0, 0.0);  // Blender's default axis
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double s = glm::length(vec(q[i]));
    if (s > kAxisAngleDegenerate) axis = vec(q[i]) / s;
    out[i] = {2.0 * std::atan2(s, q[i].w), axis};
  }
  return out;
}

Quat axis_angle_to_quaternion(double angle, const Vec3& axis) {
  require_finite(angle, "axis-angle angle");
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(axis[d])) fail("axis-angle axis[", d, "] must be finite, got ", axis[d]);
  const double length = glm::length(axis);
  if (!(length > 0.0)) return Quat(1.0, 0.0, 0.0, 0.0);
  const Vec3 v = std::sin(0.5 * angle) * axis / length;
  return Quat(std::cos(0.5 * angle), v.x, v.y, v.z);
}

void world_to_parent_space(const std::vector<glm::dmat4>& parents, std::vector<Vec3>& positions,
                           std::vector<Quat>& rotations, int mirror_axis) {
  if (mirror_axis < 0 || mirror_axis > 2) fail("mirror_axis must be 0 (X), 1 (Y) or 2 (Z), got ", mirror_axis);
  glm::dmat3 flip(1.0);
  flip[mirror_axis][mirror_axis] = -1.0;
  if (positions.size() != rotations.size())
    fail("positions and quaternions must have the same number of samples, got ", positions.size(), " and ",
         rotations.size());
  if (parents.size() != 1 && parents.size() != positions.size())
    fail("parent matrices must be one (4, 4) matrix or one per sample (", positions.size(), "), got ", parents.size());
  glm::dmat4 inverse(1.0);
  bool mirrored = false;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (i == 0 || parents.size() > 1) {
      const glm::dmat4& p = parents[parents.size() > 1 ? i : 0];
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          if (!std::isfinite(p[c][r]))
            fail("parent matrix [", i, "] entry [", r, "][", c, "] must be finite, got ", p[c][r]);
      const double determinant = glm::determinant(glm::dmat3(p));
      if (determinant == 0.0) fail("parent matrix [", i, "] is singular (a zero scale)");
      mirrored = determinant < 0.0;
      inverse = glm::inverse(p);
    }
    // Checked before the transform: inf * 0 in the product would reach the builders as NaN
    // ("points[1][1] must be finite, got -nan"), naming neither the key nor its value.
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(positions[i][d])) fail("positions[", i, "][", d, "] must be finite, got ", positions[i][d]);
    positions[i] = Vec3(inverse * glm::dvec4(positions[i], 1.0));
    const Quat q = checked_unit_quaternion(rotations[i], i, "quaternions");
    const glm::dmat3 local = glm::dmat3(inverse) * quaternion_to_matrix(q);
    rotations[i] = matrix_to_quaternion(nearest_rotation(mirrored ? local * flip : local));
  }
  make_sign_continuous(rotations);
}

}  // namespace pathpace
