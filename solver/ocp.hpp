#pragma once
// The optimal control problem of one subsystem (docs/ocp.md): a floating base plus its own joints
// and feet over a horizon of N stages, transcribed for Ipopt. The whole robot with no interface is
// the centralized case; the same code solves both. Decision variables, per stage k = 0..N-1:
// [v_k (nv), q_k (nq, quaternion coordinates), tau_k (joints), lambda_k (3 per foot), and for a
// subsystem with an interface F_k (6, the interface wrench)], then the terminal [v_N, q_N].
// Constraints per stage: implicit dynamics (nv rows), integration (nq rows), friction pyramid (4
// per foot), no-slip (3 per foot), and with ocp.swing_clearance or ocp.touchdown_height a foot's
// height (1 per foot: a foot in swing may not stay on the floor, one touching down must reach it).
// The contact schedule acts through bounds only, or with ContactEncoding::kConstantStructure
// through placeholder forces; the problem's sparsity never changes. The cost is a list of terms
// (solver/cost_terms.hpp, listed in ocp.costs; the solver side adds the ADMM terms); its Hessian is
// Gauss-Newton (docs/ocp.md says why).

#include <memory>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/control/subsystem_io.hpp"
#include "common/rbd/algorithms.hpp"
#include "solver/cost_terms.hpp"

namespace concord::solver {

using rbd::MatrixX;
using rbd::Vector3;
using rbd::Vector6;
using rbd::VectorX;

using control::StageReference;

/// How the contact schedule enters the problem (docs/ocp.md, "Constraints"). Both have the
/// same solutions; they differ in what Ipopt's problem looks like.
enum class ContactEncoding {
  /// A swing foot's force is fixed at zero by its bounds, its friction and no-slip rows are
  /// relaxed to (-inf, inf): which variables Ipopt keeps and which rows are equalities change
  /// with the contacts.
  kBounds,
  /// A swing foot's force is a placeholder that does not enter the dynamics, held at
  /// placeholder_force(k) by the foot's no-slip rows (stance: the foot's velocity is zero; swing:
  /// the force equals the placeholder), under the stance bounds and friction rows: every
  /// variable stays a variable and every row keeps its kind, so the structure of Ipopt's problem
  /// never changes (the lean Ipopt call needs that, solver/lean_ipopt.hpp).
  kConstantStructure,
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
  /// The joint posture reference (robot.nominal_joints), own joints.
  const VectorX& posture() const { return posture_; }
  /// The joint-posture cost's target at stage k, own joints: posture(), or with
  /// ocp.posture_follows_stance, for a leg in stance at stage k, its inverse kinematics computed
  /// in set_reference (after set_initial_state): its foot at stage 0's reference position (for a
  /// stance foot, where it is) under the trunk at stage 0's reference height and attitude and at
  /// its measured x and y.
  double posture_target(int k, int joint) const {
    return config_.ocp.posture_follows_stance && joint_foot_[joint] >= 0 &&
                   (k == N_ ? stance(N_ - 1, joint_foot_[joint]) : stance(k, joint_foot_[joint]))
               ? stance_posture_[joint]
               : posture_[joint];
  }
  /// The end-effector frame, -1 when the subsystem has none.
  int end_effector_frame() const { return ee_frame_; }
  /// Stage k's cost weight: dt_k, and terminal_factor x dt_{N-1} at k = N.
  double stage_weight(int k) const;
  /// Measured state (set_initial_state).
  const VectorX& initial_q() const { return q0_; }
  const VectorX& initial_v() const { return v0_; }

  // The cost terms: those of ocp.costs, then any the solver side adds (the ADMM terms).
  CostTerm& add_cost(std::unique_ptr<CostTerm> term);
  int num_cost_terms() const { return static_cast<int>(costs_.size()); }
  const CostTerm& cost_term(int t) const { return *costs_[t]; }
  CostTerm& cost_term(int t) { return *costs_[t]; }
  /// Each term's cost at the last evaluation.
  const VectorX& term_costs() const { return term_cost_; }
  /// Derivatives (gradient, Hessian) of term t alone, or of all terms with -1; for the
  /// finite-difference tests of each term. The cost value is always the total.
  void derivatives_of_term(int t) { only_term_ = t; }

  // Inputs that change between calls (nothing is rebuilt).
  /// Measured state of this subsystem: q (nq), v (nv).
  void set_initial_state(const VectorX& q, const VectorX& v);
  /// This subsystem's part (base and own joints) of the whole robot's q and v.
  void state_from_robot(const double* q_robot, const double* v_robot, VectorX& q, VectorX& v) const;
  /// One reference per stage, N + 1 of them.
  void set_reference(const std::vector<StageReference>& reference);
  const std::vector<StageReference>& reference() const { return ref_; }

  /// Changes the contact encoding (default kBounds); changes nnz_jacobian(). Only before the
  /// problem is handed to a solver (SubsystemSolver sets it from its options).
  void set_contact_encoding(ContactEncoding encoding);
  ContactEncoding contact_encoding() const { return encoding_; }
  /// The force (N, world) a swing foot's placeholder is held at in stage k < N with
  /// kConstantStructure: (0, 0, the stage's nominal force), inside the friction pyramid.
  Vector3 placeholder_force(int k) const;
  /// True when the subsystem's foot i is in stance at stage k (the reference's contact flags).
  bool stance(int k, int i) const { return ref_[k].contact[foot_robot_index_[i]]; }
  /// Foot i's force at stage k < N is a placeholder (kConstantStructure, swing).
  bool placeholder(int k, int i) const {
    return encoding_ == ContactEncoding::kConstantStructure && !stance(k, i);
  }
  /// First constraint rows of foot i's friction pyramid (4 rows) and no-slip rows (3) at stage k.
  int friction_row(int k, int i) const { return constraint_offset(k) + nv_ + nq_ + 4 * i; }
  int no_slip_row(int k, int i) const { return constraint_offset(k) + nv_ + nq_ + 4 * nf_ + 3 * i; }
  /// The row of foot i's height at the end of stage k (with has_clearance_rows()): its frame's
  /// height at q_{k+1}, at least swing_floor(k, i) and at most foot_ceiling(k, i). The end, not
  /// the start: the start of a swing's first stage is where the stance left the foot, on the floor.
  int clearance_row(int k, int i) const { return constraint_offset(k) + nv_ + nq_ + 7 * nf_ + i; }
  bool has_clearance_rows() const { return nh_ > 0; }
  /// m: the lowest height of foot i's frame at the end of stage k: while it swings in stage k (a
  /// gait's swing, a lift of at most gait.step_height), the floor plus ocp.swing_clearance of the
  /// reference's lift at k + 1; else a metre under the floor (never active, yet finite: the row
  /// stays an inequality with a lower bound whatever the contacts).
  double swing_floor(int k, int i) const;
  /// m: the highest height of foot i's frame at the end of stage k: with ocp.touchdown_height h,
  /// the floor plus h at a touchdown (stage k in stance, k - 1 not, k > 0), else 10 m above it
  /// (finite, the row's kind constant); without it none (infinite).
  double foot_ceiling(int k, int i) const;

  // Ipopt's view.
  void bounds(double* x_l, double* x_u, double* g_l, double* g_u) const;
  void jacobian_structure(int* rows, int* cols) const;
  void hessian_structure(int* rows, int* cols) const;
  /// Evaluates everything at x (cost, gradient, constraints, Jacobian and Hessian values).
  void evaluate(const double* x);
  /// Evaluates the cost and the constraints alone at x (Ipopt's trial points): no derivatives.
  /// gradient(), jacobian_values() and hessian_values() keep their last values.
  void evaluate_values(const double* x);
  double cost() const { return cost_; }
  const VectorX& gradient() const { return grad_; }
  const VectorX& constraints() const { return g_; }
  const VectorX& jacobian_values() const { return jac_; }
  const VectorX& hessian_values() const { return hess_; }  ///< cost Hessian (obj_factor = 1)
  /// The coupling terms of stage k < N at the last evaluated point x (docs/admm.md): the
  /// base twist at stage k+1 without the interface wrench, free_twist = J_F (v_{k+1} - M^-1 r0)
  /// with r0 the dynamics residual without F, and the interface mobility A = J_F M^-1 J_F^T.
  /// The wrench itself is the variable F_k of x (zero without an interface).
  void interface_terms(const double* x, int k, Vector6& free_twist, rbd::Matrix6& mobility) const;
  /// Largest absolute dynamics (and integration) residual at the last evaluated point.
  double max_dynamics_residual() const;

 private:
  struct StageCache;
  template <typename Emit>
  void emit_jacobian(Emit&& emit) const;
  template <typename Emit>
  void emit_hessian(Emit&& emit) const;
  void evaluate_stage(int k, const double* x, bool derivatives);
  /// True when stage k's variables equal those of its last evaluation (and records them).
  bool stage_inputs_unchanged(int k, const double* x);
  void evaluate_stages(const double* x, bool derivatives);
  void add_costs(const double* x, bool derivatives);
  void fill_constraints(const double* x);
  bool related(int r, int c) const { return related_(r, c) != 0; }

  config::Config config_;
  config::SubsystemConfig sub_;
  rbd::Model model_;
  int threads_;
  int N_, nv_, nq_, nj_, nf_, nw_, nh_, nx_, nu_, n_, m_, rows_per_stage_;
  int nnz_jac_ = 0, nnz_hess_ = 0;
  std::vector<double> dt_;
  std::vector<int> foot_frame_, foot_body_, foot_robot_index_, joint_robot_index_;
  std::vector<std::vector<int>> foot_chain_v_;  ///< tangent indices on each foot's chain
  int ee_frame_ = -1;            ///< end-effector frame, -1 when not in this subsystem
  Eigen::MatrixXi related_;      ///< tangent index pairs that can couple
  VectorX posture_;              ///< joint posture reference
  VectorX stance_posture_;       ///< each leg's inverse kinematics at stage 0 (posture_target)
  std::vector<int> joint_foot_;  ///< the foot whose chain a joint is on, -1 for none
  std::unique_ptr<rbd::Data> ik_data_;  ///< update_stance_posture's, made on its first call
  void update_stance_posture();
  VectorX q0_, v0_;
  std::vector<StageReference> ref_;
  std::vector<std::unique_ptr<StageCache>> cache_;
  std::vector<std::unique_ptr<CostTerm>> costs_;
  std::vector<std::vector<Residual>> residuals_;  ///< [term][stage], sized by add_cost
  VectorX term_cost_;
  int only_term_ = -1;
  ContactEncoding encoding_ = ContactEncoding::kBounds;
  double cost_ = 0;
  VectorX grad_, g_, jac_, hess_, hess_diag_;
};

}  // namespace concord::solver
