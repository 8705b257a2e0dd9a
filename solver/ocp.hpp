#pragma once
// The optimal control problem of one subsystem (docs/ocp.md): a floating base plus its own joints
// and feet over a horizon of N stages, transcribed for Ipopt. The whole robot with no interface is
// the centralized case; the same code solves both. Decision variables, per stage k = 0..N-1:
// [v_k (nv), q_k (nq, quaternion coordinates), tau_k (joints), lambda_k (3 per foot), and for a
// subsystem with an interface F_k (6, the interface wrench)], then the terminal [v_N, q_N].
// Constraints per stage: implicit dynamics (nv rows), integration (nq rows), friction pyramid (4
// per foot), no-slip (3 per foot). The contact schedule acts through bounds only, so the structure
// never changes. The cost Hessian is Gauss-Newton (docs/ocp.md says why).

#include <memory>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/control/subsystem_io.hpp"
#include "common/rbd/algorithms.hpp"

namespace concord::solver {

using rbd::MatrixX;
using rbd::Vector3;
using rbd::Vector6;
using rbd::VectorX;

using control::StageReference;

/// The ADMM terms of the subsystem's cost (section 2 of the design; all zero for the centralized
/// problem), and the proximal target: the solver's own last iterate.
struct AdmmTerms : control::AdmmInputs {
  VectorX x_prev;  ///< proximal target (the last iterate), all variables
};

class OcpProblem {
 public:
  /// Builds the model of subsystem `name` of `config` and the problem structure; throws naming the
  /// config entry on an unknown subsystem or joint.
  OcpProblem(const config::Config& config, const std::string& name, int threads = 1);
  ~OcpProblem();
  OcpProblem(const OcpProblem&) = delete;
  OcpProblem& operator=(const OcpProblem&) = delete;

  // Sizes and layout.
  int num_stages() const { return N_; }
  int num_variables() const { return n_; }
  int num_constraints() const { return m_; }
  int nnz_jacobian() const { return nnz_jac_; }
  int nnz_hessian() const { return nnz_hess_; }
  int stage_size() const { return nx_ + nu_; }  ///< variables per stage (x plus u)
  int idx_v(int k) const { return k * (nx_ + nu_); }
  int idx_q(int k) const { return idx_v(k) + nv_; }
  int idx_tau(int k) const { return idx_q(k) + nq_; }
  int idx_lambda(int k) const { return idx_tau(k) + nj_; }
  int idx_wrench(int k) const { return idx_lambda(k) + 3 * nf_; }  ///< when has_interface()
  bool has_interface() const { return nw_ > 0; }
  int constraint_offset(int k) const { return k * rows_per_stage_; }
  int num_dynamics_rows() const { return nv_; }
  int num_integration_rows() const { return nq_; }

  const rbd::Model& model() const { return model_; }
  const config::Config& config() const { return config_; }
  const config::SubsystemConfig& subsystem() const { return sub_; }
  double stage_dt(int k) const { return dt_[k]; }
  /// Robot-foot index (config.robot.feet) of the subsystem's foot i.
  int robot_foot(int i) const { return foot_robot_index_[i]; }
  int num_feet() const { return nf_; }
  /// Indices of this subsystem's joints in the whole robot's joint order.
  const std::vector<int>& robot_joint_index() const { return joint_robot_index_; }

  // Inputs that change between calls (nothing is rebuilt).
  /// Measured state of this subsystem: q (nq), v (nv).
  void set_initial_state(const VectorX& q, const VectorX& v);
  /// This subsystem's part (base and own joints) of the whole robot's q and v.
  void state_from_robot(const double* q_robot, const double* v_robot, VectorX& q, VectorX& v) const;
  /// One reference per stage, N + 1 of them.
  void set_reference(const std::vector<StageReference>& reference);
  AdmmTerms& admm() { return admm_; }
  const std::vector<StageReference>& reference() const { return ref_; }

  // Ipopt's view.
  void bounds(double* x_l, double* x_u, double* g_l, double* g_u) const;
  void jacobian_structure(int* rows, int* cols) const;
  void hessian_structure(int* rows, int* cols) const;
  /// Evaluates everything at x (cost, gradient, constraints, Jacobian and Hessian values).
  void evaluate(const double* x);
  double cost() const { return cost_; }
  const VectorX& gradient() const { return grad_; }
  const VectorX& constraints() const { return g_; }
  const VectorX& jacobian_values() const { return jac_; }
  const VectorX& hessian_values() const { return hess_; }  ///< cost Hessian (obj_factor = 1)
  /// The coupling terms of stage k < N at the last evaluated point x (DESIGN.md section 2): the
  /// base twist at stage k+1 without the interface wrench, free_twist = J_F (v_{k+1} - M^-1 r0)
  /// with r0 the dynamics residual without F, and the interface mobility A = J_F M^-1 J_F^T.
  /// The wrench itself is the variable F_k of x (zero without an interface).
  void interface_terms(const double* x, int k, Vector6& free_twist, rbd::Matrix6& mobility) const;
  /// Largest absolute dynamics (and integration) residual at the last evaluated point.
  double max_dynamics_residual() const;

  /// This subsystem's variables taken out of those of `whole` (a problem over the whole robot with
  /// the same horizon), e.g. to start a subsystem from the centralized solution.
  VectorX restrict_from(const OcpProblem& whole, const VectorX& x_whole) const;
  /// A feasible-looking start: every stage at the measured state, stance forces at their share.
  VectorX initial_guess() const;
  /// The receding-horizon warm start: keep the last solution unshifted, overwrite the initial
  /// state, give feet that became stance a nominal force (and zero their multipliers), clip into
  /// the bounds. x: n, z_l/z_u: n bound multipliers, lambda: m constraint multipliers.
  void prepare_warm_start(VectorX& x, VectorX& z_l, VectorX& z_u, VectorX& lambda) const;

 private:
  struct StageCache;
  template <typename Emit>
  void emit_jacobian(Emit&& emit) const;
  template <typename Emit>
  void emit_hessian(Emit&& emit) const;
  void evaluate_stage(int k, const double* x);
  /// True when stage k's variables equal those of its last evaluation (and records them).
  bool stage_inputs_unchanged(int k, const double* x);
  void add_costs(const double* x);
  bool related(int r, int c) const { return related_(r, c) != 0; }

  config::Config config_;
  config::SubsystemConfig sub_;
  rbd::Model model_;
  int threads_;
  int N_, nv_, nq_, nj_, nf_, nw_, nx_, nu_, n_, m_, rows_per_stage_;
  int nnz_jac_ = 0, nnz_hess_ = 0;
  std::vector<double> dt_;
  std::vector<int> foot_frame_, foot_body_, foot_robot_index_, joint_robot_index_;
  std::vector<std::vector<int>> foot_chain_v_;  ///< tangent indices on each foot's chain
  int ee_frame_ = -1;                    ///< end-effector frame, -1 when not in this subsystem
  Vector3 ee_target_ = Vector3::Zero();  ///< m, trunk frame
  Eigen::MatrixXi related_;              ///< tangent index pairs that can couple
  VectorX posture_;                      ///< joint posture reference
  VectorX q0_, v0_;
  std::vector<StageReference> ref_;
  AdmmTerms admm_;
  std::vector<std::unique_ptr<StageCache>> cache_;
  double cost_ = 0;
  VectorX grad_, g_, jac_, hess_, hess_diag_;
  mutable VectorX warm_l_, warm_u_, warm_gl_, warm_gu_;  // bounds buffers of prepare_warm_start
};

}  // namespace concord::solver
