// The SO(3) logarithm and its derivative (the orientation error of the OCP), at any attitude:
// against Eigen's angle-axis, as the inverse of Exp, and its Jacobian against central finite
// differences near 0, in between and near pi.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/rbd/lie.hpp"
#include "common/rbd/spatial.hpp"

namespace concord::rbd {
namespace {

Vector3 random_axis(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Vector3(n(rng), n(rng), n(rng)).normalized();
}

const double kAngles[] = {0.0, 1e-9, 1e-6, 1e-3, 0.3, 1.0, 2.0, 3.0, M_PI - 1e-3, M_PI - 1e-6};

TEST(SO3Log, InvertsExpAtAnyAngle) {
  std::mt19937_64 rng(20261217);
  for (double angle : kAngles) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vector3 w = angle * random_axis(rng);
      const Eigen::Quaterniond q = quaternion_exp(w);
      EXPECT_LT((log_quaternion(q) - w).norm(), 1e-12 * std::max(1.0, angle)) << angle;
      // -q is the same rotation.
      const Eigen::Quaterniond minus(-q.w(), -q.x(), -q.y(), -q.z());
      EXPECT_LT((log_quaternion(minus) - w).norm(), 1e-12 * std::max(1.0, angle)) << angle;
      if (angle > 1e-6 && angle < M_PI - 1e-3) {  // Eigen's angle-axis is exact there
        EXPECT_LT((log_so3(q.toRotationMatrix()) - w).norm(), 1e-9) << angle;
      }
    }
  }
}

TEST(SO3Log, RightJacobianInverseInvertsTheRightJacobian) {
  std::mt19937_64 rng(7);
  for (double angle : kAngles) {
    const Vector3 w = angle * random_axis(rng);
    const Matrix3 product = right_jacobian_inverse_so3(w) * right_jacobian_so3(w);
    EXPECT_LT((product - Matrix3::Identity()).norm(), 1e-9) << angle;
  }
}

TEST(SO3Log, DerivativeAgainstFiniteDifferences) {
  // d/dd Log(q Exp(d)) at d = 0 is Jr^-1(Log q): the orientation error's Jacobian in the body
  // tangent. Central differences with step h have error O(h^2 |third derivative|).
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (double angle : kAngles) {
    if (angle > M_PI - 1e-4) continue;  // the steps would cross pi, where Log jumps
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::Quaterniond q = quaternion_exp(angle * random_axis(rng));
      const Matrix3 J = right_jacobian_inverse_so3(log_quaternion(q));
      Matrix3 fd;
      for (int c = 0; c < 3; ++c) {
        const Vector3 d = h * Vector3::Unit(c);
        fd.col(c) =
            (log_quaternion(q * quaternion_exp(d)) - log_quaternion(q * quaternion_exp(-d))) /
            (2 * h);
      }
      EXPECT_LT((J - fd).norm(), 1e-6 * std::max(1.0, J.norm())) << "angle " << angle;
    }
  }
}

}  // namespace
}  // namespace concord::rbd
