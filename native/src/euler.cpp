#include "pathpace/euler.hpp"

#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/mat3x3.hpp>

#include "pathpace/errors.hpp"
#include "pathpace/quaternion.hpp"

namespace pathpace {

glm::ivec3 parse_euler_order(const std::string& order) {
  if (order.size() == 3) {
    glm::ivec3 axes;
    bool seen[3] = {false, false, false};
    bool valid = true;
    for (int n = 0; n < 3; ++n) {
      const int axis = order[n] - 'X';
      if (axis < 0 || axis > 2 || seen[axis]) {
        valid = false;
        break;
      }
      seen[axis] = true;
      axes[n] = axis;
    }
    if (valid) return axes;
  }
  fail("unknown Euler order '", order, "' (expected XYZ, XZY, YXZ, YZX, ZXY or ZYX)");
}

namespace {

double parity(const glm::ivec3& axes) { return (axes[1] - axes[0] + 3) % 3 == 1 ? 1.0 : -1.0; }

// Moves `angle` by whole turns to lie within pi of `previous`.
double nearest_turn(double angle, double previous) {
  const double turn = 2.0 * glm::pi<double>();
  return angle + turn * std::round((previous - angle) / turn);
}

glm::dvec3 nearest(const glm::dvec3& angles, const glm::dvec3& previous) {
  return {nearest_turn(angles.x, previous.x), nearest_turn(angles.y, previous.y), nearest_turn(angles.z, previous.z)};
}

double distance(const glm::dvec3& a, const glm::dvec3& b) {
  return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
}

}  // namespace

std::vector<glm::dvec3> quaternions_to_euler(const std::vector<glm::dquat>& quaternions, const std::string& order,
                                             const glm::dvec3& reference) {
  const glm::ivec3 axes = parse_euler_order(order);
  const int i = axes[0], j = axes[1], k = axes[2];
  const double s = parity(axes);
  const double pi = glm::pi<double>();
  std::vector<glm::dvec3> result(quaternions.size());
  glm::dvec3 previous(reference[i], reference[j], reference[k]);  // in the order's axis sequence
  for (std::size_t n = 0; n < quaternions.size(); ++n) {
    // glm matrices are column-major: m[column][row]; R(row, column) below.
    const glm::dmat3 m = quaternion_to_matrix(checked_unit_quaternion(quaternions[n], n, "quaternions"));
    auto R = [&](int row, int column) { return m[column][row]; };
    const glm::dvec3 first(std::atan2(s * R(k, j), R(k, k)),
                           std::atan2(-s * R(k, i), std::sqrt(R(i, i) * R(i, i) + R(j, i) * R(j, i))),
                           std::atan2(s * R(j, i), R(i, i)));
    const glm::dvec3 twin(first.x + pi, pi - first.y, first.z + pi);
    const glm::dvec3 a = nearest(first, previous), b = nearest(twin, previous);
    // Angles are stored per axis of the order: (angle about axes[0], axes[1], axes[2]) ->
    // written back as (X, Y, Z) components.
    const glm::dvec3 chosen = distance(a, previous) <= distance(b, previous) ? a : b;
    result[n] = chosen;
    previous = chosen;
  }
  // Reorder from (first, second, third axis of the order) to (X, Y, Z).
  for (auto& angles : result) {
    glm::dvec3 xyz;
    xyz[i] = angles[0];
    xyz[j] = angles[1];
    xyz[k] = angles[2];
    angles = xyz;
  }
  return result;
}

glm::dquat euler_to_quaternion(const glm::dvec3& angles, const std::string& order) {
  const glm::ivec3 axes = parse_euler_order(order);
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  for (int n = 0; n < 3; ++n) {
    glm::dvec3 axis(0.0);
    axis[axes[n]] = 1.0;
    q = glm::angleAxis(angles[axes[n]], axis) * q;  // later rotations multiply from the left
  }
  return q;
}

}  // namespace pathpace
