#pragma once
// Spatial (6D) algebra in the world frame, Featherstone's Plucker coordinates with the LINEAR part
// first: a motion is m = [v; w] (v: velocity of the body point at the world origin, w: angular
// velocity), a force is f = [f; n] (n: moment about the world origin).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace concord::rbd {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix63 = Eigen::Matrix<double, 6, 3>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// [a]x: the 3x3 cross-product matrix, skew(a) b = a x b.
inline Matrix3 skew(const Vector3& a) {
  Matrix3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

/// Motion cross product m1 x m2.
inline Vector6 cross_motion(const Vector6& m1, const Vector6& m2) {
  Vector6 r;
  r.head<3>() = m1.tail<3>().cross(m2.head<3>()) + m1.head<3>().cross(m2.tail<3>());
  r.tail<3>() = m1.tail<3>().cross(m2.tail<3>());
  return r;
}

/// Force cross product m x* f.
inline Vector6 cross_force(const Vector6& m, const Vector6& f) {
  Vector6 r;
  r.head<3>() = m.tail<3>().cross(f.head<3>());
  r.tail<3>() = m.tail<3>().cross(f.tail<3>()) + m.head<3>().cross(f.head<3>());
  return r;
}

/// Matrix of m x (.) acting on motions.
inline Matrix6 cross_motion_matrix(const Vector6& m) {
  Matrix6 c = Matrix6::Zero();
  c.topLeftCorner<3, 3>() = skew(m.tail<3>());
  c.topRightCorner<3, 3>() = skew(m.head<3>());
  c.bottomRightCorner<3, 3>() = skew(m.tail<3>());
  return c;
}

/// Matrix of m x* (.) acting on forces (= -cross_motion_matrix(m)^T).
inline Matrix6 cross_force_matrix(const Vector6& m) {
  Matrix6 c = Matrix6::Zero();
  c.topLeftCorner<3, 3>() = skew(m.tail<3>());
  c.bottomLeftCorner<3, 3>() = skew(m.head<3>());
  c.bottomRightCorner<3, 3>() = skew(m.tail<3>());
  return c;
}

/// Matrix X of the map m -> m x* h for a fixed force h (Featherstone's "x-bar-star").
inline Matrix6 cross_force_bar_matrix(const Vector6& h) {
  Matrix6 c = Matrix6::Zero();
  c.topRightCorner<3, 3>() = -skew(h.head<3>());
  c.bottomLeftCorner<3, 3>() = -skew(h.head<3>());
  c.bottomRightCorner<3, 3>() = -skew(h.tail<3>());
  return c;
}

/// Spatial inertia about the world origin of a body of mass m, centre of mass c (world) and
/// rotational inertia Ic about the centre of mass, expressed in world axes.
inline Matrix6 spatial_inertia(double m, const Vector3& c, const Matrix3& Ic) {
  Matrix6 I;
  const Matrix3 cx = skew(c);
  I.topLeftCorner<3, 3>() = m * Matrix3::Identity();
  I.topRightCorner<3, 3>() = -m * cx;
  I.bottomLeftCorner<3, 3>() = m * cx;
  I.bottomRightCorner<3, 3>() = Ic - m * cx * cx;
  return I;
}

/// Adjoint of a pose (R, p): maps a motion in the pose's frame (about its origin) to world Plucker
/// coordinates about the world origin.
inline Matrix6 adjoint(const Matrix3& R, const Vector3& p) {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = R;
  X.topRightCorner<3, 3>() = skew(p) * R;
  X.bottomRightCorner<3, 3>() = R;
  return X;
}

}  // namespace concord::rbd
