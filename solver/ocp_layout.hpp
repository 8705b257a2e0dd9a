#pragma once
// Where everything is in one subsystem's OCP (docs/ocp.md, "Variables" and "Constraints"): the
// sizes, the variables' and the constraint rows' indices. Fixed when the problem is built (from
// the subsystem's model and the listed constraint terms); the Ipopt adapter and the KKT solver read
// it. Variables per stage k < N: [v_k (nv), q_k (nq), tau_k (nj), lambda_k (3 nf), F_k (nw)], then
// the terminal [v_N, q_N]. Rows per stage k < N: the transition (dynamics nv, integration nq),
// then each constraint term's rows in the listed order.

#include <algorithm>
#include <vector>

#include "common/rbd/model.hpp"

namespace concord::solver {

struct OcpLayout {
  int N = 0;                           ///< stages
  int nv = 0, nq = 0, nj = 0, nf = 0;  ///< tangent size, coordinates, own joints, own feet
  int nw = 0;                          ///< interface wrench: 6, or 0 for the whole robot
  int rows_per_stage = 0;              ///< the transition rows and every term's
  std::vector<int> term_row;           ///< each constraint term's first row after the transition

  int nx() const { return nv + nq; }              ///< state [v, q]
  int nu() const { return nj + 3 * nf + nw; }     ///< control [tau, lambda, F]
  int stage_size() const { return nx() + nu(); }  ///< variables per stage k < N
  int num_variables() const { return N * stage_size() + nx(); }
  int num_transition_rows() const { return nv + nq; }  ///< square in x_{k+1}
  int num_constraints() const { return N * rows_per_stage; }

  int idx_v(int k) const { return k * stage_size(); }
  int idx_q(int k) const { return idx_v(k) + nv; }
  int idx_tau(int k) const { return idx_q(k) + nq; }
  int idx_lambda(int k) const { return idx_tau(k) + nj; }
  int idx_wrench(int k) const { return idx_lambda(k) + 3 * nf; }
  /// Own joint j's angle in q_k and rate in v_k.
  int idx_joint_q(int k, int j) const { return idx_q(k) + rbd::kBaseCoordinates + j; }
  int idx_joint_v(int k, int j) const { return idx_v(k) + rbd::kBaseTangents + j; }

  /// First row of stage k < N (its transition rows), and of constraint term t there.
  int constraint_offset(int k) const { return k * rows_per_stage; }
  int constraint_row(int k, int t) const {
    return constraint_offset(k) + num_transition_rows() + term_row[static_cast<std::size_t>(t)];
  }
  /// The stage variable i belongs to (N: the terminal state), and constraint row j.
  int stage_of_variable(int i) const { return std::min(i / stage_size(), N); }
  int stage_of_row(int j) const { return j / rows_per_stage; }
};

}  // namespace concord::solver
