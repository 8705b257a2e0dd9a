#include "common/rbd/lie.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace concord::rbd {
namespace {
Eigen::Quaterniond base_quaternion(const VectorX& q) {
  return Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
}
void set_base_quaternion(VectorX& q, const Eigen::Quaterniond& r) {
  q[3] = r.w();
  q[4] = r.x();
  q[5] = r.y();
  q[6] = r.z();
}
}  // namespace

Eigen::Quaterniond quaternion_exp(const Vector3& w) {
  const double angle = w.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  const Vector3 axis = w / angle;
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

Matrix3 right_jacobian_so3(const Vector3& w) {
  const double t = w.norm();
  const Matrix3 W = skew(w);
  if (t < 1e-6) return Matrix3::Identity() - 0.5 * W + W * W / 6.0;
  return Matrix3::Identity() - (1.0 - std::cos(t)) / (t * t) * W +
         (t - std::sin(t)) / (t * t * t) * W * W;
}

Vector3 log_quaternion(const Eigen::Quaterniond& q) {
  // q and -q are the same rotation: take the one with w >= 0, whose angle is in [0, pi].
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  const double w = sign * q.w();
  const Vector3 v = sign * q.vec();
  const double s = v.norm();
  const double angle = 2.0 * std::atan2(s, w);
  // angle / s = 2 atan2(s, w) / s, its series 2 / w (1 - s^2 / (3 w^2)) for small s.
  const double scale = s < 1e-8 ? 2.0 / w * (1.0 - s * s / (3.0 * w * w)) : angle / s;
  return scale * v;
}

Matrix3 right_jacobian_inverse_so3(const Vector3& w) {
  const double t = w.norm();
  const Matrix3 W = skew(w);
  // I + W / 2 + (1 / t^2 - cot(t / 2) / (2 t)) W^2 (cot(t / 2) = (1 + cos t) / sin t, without
  // the cancellation near pi, where it goes to 0); the coefficient's series near 0 is
  // 1 / 12 + t^2 / 720.
  const double c = t < 1e-4 ? 1.0 / 12.0 + t * t / 720.0
                            : 1.0 / (t * t) - std::cos(0.5 * t) / (2.0 * t * std::sin(0.5 * t));
  return Matrix3::Identity() + 0.5 * W + c * W * W;
}

Vector3 log_so3(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

void check_quaternion(const VectorX& q, double tol) {
  const double n = q.segment<4>(3).norm();
  if (!(std::abs(n - 1.0) <= tol)) {
    std::ostringstream msg;
    msg << "base quaternion (w, x, y, z) = (" << q[3] << ", " << q[4] << ", " << q[5] << ", "
        << q[6] << ") is not unit (norm " << n << ")";
    throw std::invalid_argument(msg.str());
  }
}

VectorX integrate(const Model& model, const VectorX& q, const VectorX& v, double dt) {
  VectorX out = q;
  const Eigen::Quaterniond r = base_quaternion(q);
  out.head<3>() += r.toRotationMatrix() * v.head<3>() * dt;
  set_base_quaternion(out, (r * quaternion_exp(v.segment<3>(3) * dt)).normalized());
  const int nj = model.nv - 6;
  out.tail(nj) += v.tail(nj) * dt;
  return out;
}

void integrate_derivatives(const Model& model, const VectorX& /*q*/, const VectorX& v, double dt,
                           MatrixX& dq_dq, MatrixX& dq_dv) {
  const int nv = model.nv;
  dq_dq.setIdentity(nv, nv);
  dq_dv.setZero(nv, nv);
  const Vector3 wdt = v.segment<3>(3) * dt;
  const Matrix3 E = quaternion_exp(wdt).toRotationMatrix();  // R+ = R E
  // p+ = p + R v_lin dt; in the tangent at q+ the linear part is R+^T dp+ = E^T R^T dp+.
  dq_dq.block<3, 3>(0, 0) = E.transpose();
  dq_dq.block<3, 3>(0, 3) = -E.transpose() * skew(v.head<3>() * dt);
  dq_dq.block<3, 3>(3, 3) = E.transpose();
  dq_dv.block<3, 3>(0, 0) = E.transpose() * dt;
  dq_dv.block<3, 3>(3, 3) = right_jacobian_so3(wdt) * dt;
  dq_dv.bottomRightCorner(nv - 6, nv - 6).diagonal().setConstant(dt);
}

VectorX difference(const Model& model, const VectorX& q0, const VectorX& q1) {
  VectorX d(model.nv);
  const Matrix3 R0 = base_quaternion(q0).toRotationMatrix();
  const Matrix3 R1 = base_quaternion(q1).toRotationMatrix();
  d.head<3>() = R0.transpose() * (q1.head<3>() - q0.head<3>());
  d.segment<3>(3) = log_so3(R0.transpose() * R1);
  d.tail(model.nv - 6) = q1.tail(model.nq - 7) - q0.tail(model.nq - 7);
  return d;
}

MatrixX tangent_from_coordinates(const Model& model, const VectorX& q) {
  MatrixX T;
  tangent_from_coordinates(model, q, T);
  return T;
}

void tangent_from_coordinates(const Model& model, const VectorX& q, MatrixX& T) {
  T.setZero(model.nv, model.nq);
  const Eigen::Vector4d c = q.segment<4>(3);  // w, x, y, z (possibly not unit)
  const double n = c.norm();
  const Eigen::Quaterniond r(c[0] / n, c[1] / n, c[2] / n, c[3] / n);
  T.block<3, 3>(0, 0) = r.toRotationMatrix().transpose();
  // d_ang = 2 vec(r^* (x) dr), with dr the change of the normalized quaternion:
  // dr = (I - r r^T) dc / n, and the projection drops out because vec(r^* (x) r) = 0.
  const double w = r.w(), x = r.x(), y = r.y(), z = r.z();
  Eigen::Matrix<double, 3, 4> L;
  L << -x, w, z, -y,  //
      -y, -z, w, x,   //
      -z, y, -x, w;
  T.block<3, 4>(3, 3) = 2.0 / n * L;
  T.bottomRightCorner(model.nv - 6, model.nq - 7).setIdentity();
}

}  // namespace concord::rbd
