#pragma once
// Rigid-body algorithms as free functions over (Model, Data), all quantities in the world frame
// internally (spatial algebra of spatial.hpp). Calling contract: an algorithm fills the fields of
// Data it documents; a derivative reads what its primal algorithm wrote at the same (q, v, a).
// Dimensions: nq = model.nq, nv = model.nv; "tangent" means nv-dimensional perturbations of q with
// q (+) d = (p + R d_lin, R Exp(d_ang), joints + d_joints), see lie.hpp.

#include <vector>

#include "common/rbd/model.hpp"

namespace concord::rbd {

/// A point force at a frame's origin: world-aligned force (N).
struct PointForce {
  int frame = 0;
  Vector3 force = Vector3::Zero();
};

/// Preallocated work space for one Model; reuse it, nothing allocates after construction.
struct Data {
  explicit Data(const Model& model);

  // Per body, world frame (filled by forward_kinematics).
  std::vector<Matrix3> R;  ///< body orientation
  std::vector<Vector3> p;  ///< body origin (m)
  Matrix6X S;              ///< 6 x nv world motion subspace, columns of body i at idx_v
  // Per body (filled by the dynamics algorithms when v, a are given).
  std::vector<Vector6> vel, acc;  ///< spatial velocity and acceleration (acc includes -gravity)
  std::vector<Matrix6> I;         ///< spatial inertia about the world origin
  std::vector<Vector6> f;         ///< net force of the body (inertial minus external)
  // Composite (subtree) quantities.
  std::vector<Matrix6> IC, BC;
  std::vector<Vector6> fC;
  std::vector<Matrix63> GC;
  Matrix6X IS, BS;  ///< IC_i S_i and BC_i^T S_i, 6 x nv
  Matrix3X GS;      ///< GC_i^T S_i, 3 x nv

  MatrixX M;                           ///< nv x nv joint-space inertia (crba)
  VectorX tau;                         ///< nv generalized forces (rnea)
  MatrixX dtau_dq;                     ///< nv x nv (rnea_derivatives)
  MatrixX dtau_dv;                     ///< nv x nv (rnea_derivatives)
  std::vector<Vector3> contact_point;  ///< world position of each PointForce (rnea)
};

/// Placements of every body and the world motion subspace S. q: nq (quaternion must be unit to
/// 1e-6, else std::invalid_argument naming the value).
void forward_kinematics(const Model& model, Data& data, const VectorX& q);

/// World pose of a frame, after forward_kinematics.
void frame_placement(const Model& model, const Data& data, int frame, Matrix3& R, Vector3& p);

/// Position of a frame's origin in the base (trunk) frame, R_base^T (p_frame - p_base), after
/// forward_kinematics: e.g. where the end effector is relative to the trunk.
Vector3 frame_position_in_base(const Model& model, const Data& data, int frame);

enum class ReferenceFrame {
  kLocalWorldAligned,  ///< twist of the frame origin, world axes: [v_origin; w]
  kLocal,              ///< the same twist expressed in the frame's own axes
};

/// 6 x nv frame Jacobian J with [v; w] = J v, after forward_kinematics.
void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                    Matrix6X& J);

/// World-aligned twist [v_origin; w] of a frame, after forward_kinematics, given v.
Vector6 frame_velocity(const Model& model, const Data& data, int frame, const VectorX& v);

/// Derivatives of the frame origin's world-aligned linear velocity with respect to q (tangent,
/// 3 x nv) and v (3 x nv, the linear rows of the Jacobian); the position's derivative with respect
/// to q is the same 3 x nv Jacobian. After forward_kinematics at q.
void frame_velocity_derivatives(const Model& model, const Data& data, int frame, const VectorX& v,
                                Matrix3X& dvel_dq, Matrix3X& dvel_dv);

/// Joint-space inertia matrix M(q) into data.M (runs forward_kinematics).
const MatrixX& crba(const Model& model, Data& data, const VectorX& q);

/// Inverse dynamics tau = M(q) a + b(q, v) - sum_c J_c(q)^T f_c into data.tau (runs
/// forward_kinematics). forces: point forces at frames, world-aligned.
const VectorX& rnea(const Model& model, Data& data, const VectorX& q, const VectorX& v,
                    const VectorX& a, const std::vector<PointForce>& forces = {});

/// Bias forces b(q, v) = rnea(q, v, 0): Coriolis, centrifugal and gravity.
const VectorX& nonlinear_effects(const Model& model, Data& data, const VectorX& q,
                                 const VectorX& v);

/// rnea plus its exact derivatives: data.dtau_dq (tangent), data.dtau_dv and data.M (= dtau/da).
/// The derivative with respect to a point force f_c is -J_c^T (linear rows of the frame Jacobian).
void rnea_derivatives(const Model& model, Data& data, const VectorX& q, const VectorX& v,
                      const VectorX& a, const std::vector<PointForce>& forces = {});

}  // namespace concord::rbd
