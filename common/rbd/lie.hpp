#pragma once
// The configuration manifold R^3 x SO(3) x R^n of a floating-base model and its tangent space.
// q = [p, quaternion (w, x, y, z), joints]; a tangent vector d = [d_lin (base frame), d_ang (base
// frame), d_joints] acts as q (+) d = (p + R d_lin, R Exp(d_ang), joints + d_joints). The same
// retraction integrates the dynamics: q+ = q (+) v dt (R^3 x SO(3), not SE(3): the base position
// moves along R(q) v_lin, the orientation by the body-frame angular velocity).

#include "common/rbd/model.hpp"

namespace concord::rbd {

/// Exp of so(3) as a unit quaternion (w, x, y, z), exact for any angle.
Eigen::Quaterniond quaternion_exp(const Vector3& w);
/// Right Jacobian of SO(3): Exp(w + dw) = Exp(w) Exp(Jr(w) dw) to first order.
Matrix3 right_jacobian_so3(const Vector3& w);
/// Log of a rotation matrix, angle in [0, pi].
Vector3 log_so3(const Matrix3& R);
/// Log of a unit quaternion's rotation (w, x, y, z; the shorter of q and -q), angle in [0, pi],
/// accurate at any angle: near 0 (series) and near pi (the angle from atan2, not from a cosine).
Vector3 log_quaternion(const Eigen::Quaterniond& q);
/// Inverse of the right Jacobian of SO(3) at w = Log(R): Log(R Exp(d)) = w + Jr^-1(w) d to first
/// order, for |w| < pi (it grows without bound as |w| -> 2 pi; at pi it is finite).
Matrix3 right_jacobian_inverse_so3(const Vector3& w);

/// q (+) v dt. q: nq, v: nv. The result's quaternion is normalized.
VectorX integrate(const Model& model, const VectorX& q, const VectorX& v, double dt);

/// Derivatives of q+ = q (+) v dt in tangent coordinates: dq+/dq (nv x nv, from the tangent at q to
/// the tangent at q+) and dq+/dv (nv x nv).
void integrate_derivatives(const Model& model, const VectorX& q, const VectorX& v, double dt,
                           MatrixX& dq_dq, MatrixX& dq_dv);

/// The tangent vector d with q0 (+) d = q1 (exact inverse of integrate with dt = 1).
VectorX difference(const Model& model, const VectorX& q0, const VectorX& q1);

/// nv x nq Jacobian of the tangent coordinates with respect to the coordinates of q at q: the
/// chain rule from tangent-space derivatives to derivatives in q's coordinates (the quaternion
/// block treats a function of q as a function of the normalized quaternion).
MatrixX tangent_from_coordinates(const Model& model, const VectorX& q);
/// The same into a preallocated T (nv x nq): no allocation once T has its size.
void tangent_from_coordinates(const Model& model, const VectorX& q, MatrixX& T);

/// Throws std::invalid_argument naming the value when q's quaternion is not unit to tol.
void check_quaternion(const VectorX& q, double tol = 1e-6);

}  // namespace concord::rbd
