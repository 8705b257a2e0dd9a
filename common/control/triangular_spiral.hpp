#pragma once
// The end-effector trajectory "triangular_spiral" of docs/motions.md (the paper's Fig. 1,
// bottom), written once: the coordinator's references follow it, the log report scores against
// it. Everything is in the world frame.
//
// At the spiral's start time t_s the path is anchored: c = (x0 + 0.45, y0, z0 + 0.30), with
// (x0, y0, z0) the trunk origin's world position at t_s. For 0 <= tau = t - t_s <= 12 s,
//   p(tau) = c + r(tau) P((tau mod 4) / 4),   r(tau) = 0.04 + 0.08 tau / 12 (m),
// with P(f) the point at arc-length fraction f along the boundary of the equilateral triangle of
// unit circumradius in the world's y-z plane whose vertices, in (y, z), are (0, 1),
// (sqrt(3)/2, -1/2), (-sqrt(3)/2, -1/2), traversed in that order from (0, 1): three laps of 4 s,
// the radius growing from 0.04 to 0.12 m.

#include <Eigen/Core>

namespace concord::control::triangular_spiral {

inline constexpr double kDuration = 12.0;      ///< s, tau's range [0, kDuration]
inline constexpr double kLap = 4.0;            ///< s per lap of the triangle
inline constexpr double kRadiusStart = 0.04;   ///< m, r(0)
inline constexpr double kRadiusGrowth = 0.08;  ///< m over kDuration: r(12) = 0.12
inline constexpr double kApproach = 1.0;       ///< s before t_s: from the target to p(0)
inline constexpr double kReturn = 1.0;         ///< s after t_s + 12: from p(12) back
inline constexpr double kCentreOffset[3] = {0.45, 0.0, 0.30};  ///< m, world axes, from the trunk

/// P(f): the point (y, z) at arc-length fraction f of the triangle's boundary; f is taken
/// modulo 1 (f = 0 and f = 1 are the vertex (0, 1)).
Eigen::Vector2d triangle_point(double f);

/// r(tau) (m), tau (s) clamped to [0, kDuration].
double radius(double tau);

/// c (m, world) for the trunk origin's world position at t_s.
Eigen::Vector3d centre(const Eigen::Vector3d& trunk_origin_at_start);

/// p(tau) (m, world) around centre c; tau (s) clamped to [0, kDuration].
Eigen::Vector3d position(const Eigen::Vector3d& centre, double tau);

}  // namespace concord::control::triangular_spiral
