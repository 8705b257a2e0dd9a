#pragma once
// What the OCP computes at each evaluation and keeps for the next: its data, in the sense of
// Pinocchio's Model/Data (the model being the problem's layout, terms and sparsity, fixed when
// built). Per stage a StageData: its kinematics and dynamics, their derivatives and the inputs
// they were computed from (stage k < N holds the transition from k to k + 1; the terminal stage N
// holds kinematics); for the whole problem the cost, gradient, constraint and Jacobian and
// Hessian values. Preallocated when the problem is built; the sparsity pass reads the zeroed
// stage blocks before the first evaluation, so every block is sized and zeroed here.

#include <memory>
#include <vector>

#include "common/rbd/algorithms.hpp"
#include "solver/cost_terms.hpp"

namespace concord::solver {

struct StageData {
  StageData(const rbd::Model& m, int nf)
      : data(m),
        T(m.nv, m.nq),
        dyn(m.nv),
        dyn_q(m.nv, m.nq),
        dyn_v(m.nv, m.nv),
        Jc(nf),
        integ(m.nq),
        dpos_dquat(3, 4),
        dquat_dquat(4, 4),
        dquat_dw(4, 3),
        slip(nf),
        slip_qc(nf),
        foot_pos(nf),
        foot_pos_qc(nf),
        q(m.nq) {
    forces.resize(nf);
    T.setZero();
    dyn_q.setZero();
    dyn_v.setZero();
    dpos_dquat.setZero();
    dquat_dquat.setZero();
    dquat_dw.setZero();
    R.setZero();
    Rdt.setZero();
    for (int f = 0; f < nf; ++f) {
      Jc[f].setZero(3, m.nv);
      slip_qc[f].setZero(3, m.nq);
      foot_pos_qc[f].setZero(3, m.nq);
    }
    Hq.setZero(m.nq, m.nq);
  }
  rbd::Data data;
  rbd::MatrixX T;  ///< tangent_from_coordinates at q_k
  rbd::VectorX dyn;
  rbd::MatrixX dyn_q,
      dyn_v;  ///< d dyn / d q_k (coordinates), d dyn / d v_k; d / d v_{k+1} is data.M
  std::vector<rbd::Matrix3X> Jc;  ///< linear Jacobians of the feet at q_k (3 x nv)
  rbd::VectorX integ;             ///< q_{k+1} - f(q_k, v_{k+1})
  Eigen::Matrix3d R, Rdt;         ///< base orientation; d pos / d v_lin
  rbd::MatrixX dpos_dquat, dquat_dquat, dquat_dw;
  std::vector<rbd::Vector3> slip;         ///< foot velocity at (q_k, v_{k+1}) (m/s, world)
  std::vector<rbd::MatrixX> slip_qc;      ///< its derivative in q_k's coordinates, 3 x nq
  std::vector<rbd::Vector3> foot_pos;     ///< foot frame position at q_k (m, world)
  std::vector<rbd::MatrixX> foot_pos_qc;  ///< its derivative in q_k's coordinates, 3 x nq
  std::vector<rbd::PointForce> forces;
  rbd::VectorX q;  ///< q_k with its quaternion normalized
  rbd::VectorX a;  ///< (v_{k+1} - v_k) / dt
  rbd::Matrix6X J6;
  rbd::Matrix3X dvdq, dvdv;
  rbd::MatrixX Hq;  ///< dense q-block of the cost Hessian
  /// The stage's own variables at the last evaluation, and what was computed there: level 0
  /// nothing, 1 values, 2 values and derivatives (OcpProblem::evaluate_stage).
  rbd::VectorX input;
  unsigned contact_mask = 0;  ///< the stance feet (bit i: foot i) when the forces depend on them
  bool input_valid = false;
  int level = 0;
};

/// Everything one evaluation of the problem writes, preallocated when the problem is built (and
/// when the solver adds a cost term or changes the contact encoding, before any solve).
struct OcpData {
  std::vector<std::unique_ptr<StageData>> stages;  ///< N + 1
  double cost = 0;
  std::vector<std::vector<Residual>> residuals;  ///< [cost term][stage]
  rbd::VectorX term_cost;                        ///< each cost term's share of cost
  rbd::VectorX gradient;                         ///< of the cost, num_variables
  rbd::VectorX hessian_diagonal;  ///< the selection terms' Gauss-Newton diagonal, num_variables
  rbd::VectorX constraints;       ///< num_constraints
  rbd::VectorX jacobian;          ///< values in the sparsity's order, nnz_jacobian
  rbd::VectorX hessian;           ///< cost Hessian values in the sparsity's order, nnz_hessian
};

}  // namespace concord::solver
