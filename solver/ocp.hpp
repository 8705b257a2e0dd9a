#pragma once
// The optimal control problem of one subsystem (docs/ocp.md): a floating base plus its own joints
// and feet over a horizon of N stages, transcribed for Ipopt. The whole robot with no interface is
// the centralized case; the same code solves both. Decision variables, per stage k = 0..N-1:
// [v_k (nv), q_k (nq, quaternion coordinates), tau_k (joints), lambda_k (3 per foot), and for a
// subsystem with an interface F_k (6, the interface wrench)], then the terminal [v_N, q_N].
// Constraint rows per stage: the transition (implicit dynamics, nv rows; integration, nq rows),
// fixed here, then the path constraints of ocp.constraints in their listed order, each a term
// (solver/constraint_terms.hpp: the friction pyramid, no slip, a foot's height). The contact
// schedule acts through bounds only, or with ContactEncoding::kConstantStructure through
// placeholder forces; the problem's sparsity never changes. The cost is a list of terms
// (solver/cost_terms.hpp, listed in ocp.costs; the solver side adds the ADMM terms); its Hessian is
// Gauss-Newton (docs/ocp.md says why). What each evaluation computes per stage is its StageData
// (solver/ocp_data.hpp), preallocated here.

#include <memory>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/control/subsystem_io.hpp"
#include "common/rbd/algorithms.hpp"
#include "solver/constraint_terms.hpp"
#include "solver/cost_terms.hpp"
#include "solver/ocp_layout.hpp"
#include "solver/ocp_data.hpp"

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
  /// Sizes and indices (fixed when the problem is built).
  const OcpLayout& layout() const { return layout_; }
  int num_stages() const { return layout_.N; }
  int num_variables() const { return layout_.num_variables(); }
  int num_constraints() const { return layout_.num_constraints(); }
  int nnz_jacobian() const { return nnz_jac_; }
  int nnz_hessian() const { return nnz_hess_; }
  int stage_size() const { return layout_.stage_size(); }  ///< variables per stage (x plus u)
  int idx_v(int k) const { return layout_.idx_v(k); }
  int idx_q(int k) const { return layout_.idx_q(k); }
  int idx_tau(int k) const { return layout_.idx_tau(k); }
  int idx_lambda(int k) const { return layout_.idx_lambda(k); }
  int idx_wrench(int k) const { return layout_.idx_wrench(k); }  ///< when has_interface()
  /// Own joint j's angle in q_k and rate in v_k.
  int idx_joint_q(int k, int j) const { return layout_.idx_joint_q(k, j); }
  int idx_joint_v(int k, int j) const { return layout_.idx_joint_v(k, j); }
  bool has_interface() const { return layout_.nw > 0; }
  /// First constraint row of stage k < N: its transition rows, then its path rows.
  int constraint_offset(int k) const { return layout_.constraint_offset(k); }
  int num_dynamics_rows() const { return layout_.nv; }
  int num_integration_rows() const { return layout_.nq; }
  /// The transition rows per stage (dynamics, then integration): square in x_{k+1}.
  int num_transition_rows() const { return layout_.num_transition_rows(); }
  /// Constraint rows per stage: the transition rows and every listed path constraint's.
  int rows_per_stage() const { return layout_.rows_per_stage; }

  const rbd::Model& model() const { return model_; }
  const config::Config& config() const { return config_; }
  const config::SubsystemConfig& subsystem() const { return sub_; }
  double stage_dt(int k) const { return dt_[k]; }
  /// Robot-foot index (config.robot.feet) of the subsystem's foot i.
  int robot_foot(int i) const { return foot_robot_index_[i]; }
  int num_feet() const { return layout_.nf; }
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
  const VectorX& term_costs() const { return data_.term_cost; }
  /// Derivatives (gradient, Hessian) of term t alone, or of all terms with -1; for the
  /// finite-difference tests of each term. The cost value is always the total.
  void derivatives_of_term(int t) { only_term_ = t; }

  // The path constraints of ocp.constraints, in row order.
  int num_constraint_terms() const { return static_cast<int>(constraints_.size()); }
  const ConstraintTerm& constraint_term(int t) const { return *constraints_[t]; }
  /// The index of the listed constraint `name`, -1 when it is not listed.
  int find_constraint(const std::string& name) const;
  /// The first row of constraint term t at stage k < N.
  int constraint_row(int k, int t) const { return layout_.constraint_row(k, t); }
  /// Foot i's first row of term t (which has rows per foot) at stage k.
  int foot_row(int k, int t, int i) const {
    return constraint_row(k, t) + constraints_[t]->rows_per_foot() * i;
  }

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
  /// First rows of foot i's friction pyramid (4 rows), no-slip rows (3) and height row (1:
  /// swing_floor and foot_ceiling, constraint_terms.hpp) at stage k; -1 when not listed.
  int friction_row(int k, int i) const { return listed_foot_row(k, friction_term_, i); }
  int no_slip_row(int k, int i) const { return listed_foot_row(k, no_slip_term_, i); }
  int clearance_row(int k, int i) const { return listed_foot_row(k, foot_height_term_, i); }
  bool has_clearance_rows() const { return foot_height_term_ >= 0; }
  /// Whether foot i's position depends on q's coordinate `col` (the base's, or a joint's on the
  /// foot's chain), and on tangent index `t` (likewise, in v's order).
  bool foot_reads_coordinate(int i, int col) const {
    return col < rbd::kBaseCoordinates ||
           foot_chain_v_[i][col - rbd::kBaseCoordinates + rbd::kBaseTangents] != 0;
  }
  bool foot_reads_tangent(int i, int t) const { return foot_chain_v_[i][t] != 0; }

  // Ipopt's view.
  void bounds(double* x_l, double* x_u, double* g_l, double* g_u) const;
  void jacobian_structure(int* rows, int* cols) const;
  void hessian_structure(int* rows, int* cols) const;
  /// Evaluates everything at x (cost, gradient, constraints, Jacobian and Hessian values).
  void evaluate(const double* x);
  /// Evaluates the cost and the constraints alone at x (Ipopt's trial points): no derivatives.
  /// gradient(), jacobian_values() and hessian_values() keep their last values.
  void evaluate_values(const double* x);
  double cost() const { return data_.cost; }
  const VectorX& gradient() const { return data_.gradient; }
  const VectorX& constraints() const { return data_.constraints; }
  const VectorX& jacobian_values() const { return data_.jacobian; }
  /// The cost Hessian's values (obj_factor = 1).
  const VectorX& hessian_values() const { return data_.hessian; }
  /// The coupling terms of stage k < N at the last evaluated point x (docs/admm.md): the
  /// base twist at stage k+1 without the interface wrench, free_twist = J_F (v_{k+1} - M^-1 r0)
  /// with r0 the dynamics residual without F, and the interface mobility A = J_F M^-1 J_F^T.
  /// The wrench itself is the variable F_k of x (zero without an interface).
  void interface_terms(const double* x, int k, Vector6& free_twist, rbd::Matrix6& mobility) const;
  /// Largest absolute dynamics (and integration) residual at the last evaluated point.
  double max_dynamics_residual() const;

 private:
  void emit_jacobian(TripletWriter& w) const;
  int listed_foot_row(int k, int t, int i) const { return t < 0 ? -1 : foot_row(k, t, i); }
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
  OcpLayout layout_;
  // Short names of the layout's sizes for the evaluation code: the layout's own, not copies.
  const int &N_ = layout_.N, &nv_ = layout_.nv, &nq_ = layout_.nq, &nj_ = layout_.nj,
            &nf_ = layout_.nf, &nw_ = layout_.nw;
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
  std::vector<std::unique_ptr<ConstraintTerm>> constraints_;
  int friction_term_ = -1, no_slip_term_ = -1, foot_height_term_ = -1;
  std::vector<std::unique_ptr<CostTerm>> costs_;
  int only_term_ = -1;
  ContactEncoding encoding_ = ContactEncoding::kBounds;
  OcpData data_;
};

}  // namespace concord::solver
