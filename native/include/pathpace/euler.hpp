// Quaternions to continuous Euler angles, for writing baked orientation to objects whose
// rotation mode is an Euler order.
//
// Blender's Euler order "XYZ" rotates about X first, then Y, then Z, all about the fixed
// (world/parent) axes: R = Rz(c) Ry(b) Rx(a). For order (i, j, k) and parity s = +1 when
// (i, j, k) is a cyclic permutation of (0, 1, 2), else -1 (Shoemake, Graphics Gems IV, "Euler
// angle conversion", static frame):
//   a = atan2(s R[k][j], R[k][k]),  b = atan2(-s R[k][i], sqrt(R[i][i]^2 + R[j][i]^2)),
//   c = atan2(s R[j][i], R[i][i])            (R[row][column])
// Every rotation also has the twin (a + pi, pi - b, c + pi). Continuity: each angle of both
// candidates is moved by whole turns toward the previous sample, and the candidate nearer to
// the previous sample wins, so a baked Euler channel never jumps by 2 pi.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace pathpace {

// Axis indices of an order name ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"); throws otherwise.
glm::ivec3 parse_euler_order(const std::string& order);

// Euler angles (radians) of each quaternion (normalized first by checked_unit_quaternion, which
// throws naming quaternions[n] for NaN or zero norm), continuous from sample to sample; the
// first sample is made continuous with `reference` (e.g. the object's current rotation_euler).
std::vector<glm::dvec3> quaternions_to_euler(const std::vector<glm::dquat>& quaternions, const std::string& order,
                                             const glm::dvec3& reference = glm::dvec3(0.0));

// The quaternion of Euler angles in the given order (inverse of the above up to sign).
glm::dquat euler_to_quaternion(const glm::dvec3& angles, const std::string& order);

}  // namespace pathpace
