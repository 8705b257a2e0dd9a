#pragma once
// Where the floating base sits in a configuration q and a velocity v (docs/conventions.md): q =
// [position (3, world, m), quaternion (4: w, x, y, z), joint angles], v = [linear velocity (3),
// angular velocity (3), joint rates], both of the base in the base frame. Header-only and free of
// the model, so that the plain data (common/control) and the messages' translation use the same
// names as the dynamics.

#include <Eigen/Geometry>

namespace concord::rbd {

/// The base's entries in q and v: joint j's angle is q[kBaseCoordinates + j], its rate
/// v[kBaseTangents + j] (a model of revolute joints after the base, build_model).
constexpr int kBaseCoordinates = 7;
constexpr int kBaseTangents = 6;
/// Where the base's quaternion starts in q, and its angular velocity in v.
constexpr int kBaseQuaternion = 3;
constexpr int kBaseAngular = 3;

/// The base's quaternion (w, x, y, z) in a configuration q (a vector, a Map or a block of one).
template <typename Q>
auto base_quaternion(Q& q) {
  return q.template segment<4>(kBaseQuaternion);
}
/// The base's orientation in a configuration q, as an Eigen quaternion (not normalized).
template <typename Q>
Eigen::Quaterniond base_orientation(const Q& q) {
  return Eigen::Quaterniond(q[kBaseQuaternion], q[kBaseQuaternion + 1], q[kBaseQuaternion + 2],
                            q[kBaseQuaternion + 3]);
}

}  // namespace concord::rbd
