#pragma once
// The OCP's path constraints as terms (docs/ocp.md, "Constraints"), as the costs are
// (cost_terms.hpp): each family of rows is one class with its rows per stage, their bounds, values
// and Jacobian at a stage point, registered by name and listed in the robot config
// (ocp.constraints), whose order is the rows' order within a stage, after the transition rows
// (dynamics and integration, fixed in the problem: the Riccati recursion relies on them). Variable
// bounds (joint, velocity, torque and force limits) stay variable bounds. A new family is one class
// in constraint_terms.cpp, one line in its registry and one name in the config; the
// finite-difference battery (test/solver/test_ocp_derivatives.cpp) tests every listed term.

#include <memory>
#include <string>
#include <vector>

#include "solver/ocp_data.hpp"
#include "solver/triplets.hpp"

namespace concord::solver {

class OcpProblem;

/// An infinite bound: beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19).
constexpr double kInfinity = 2e19;

/// What a constraint term sees at stage k < N: the problem (layout, references, contacts), the
/// variables, stage k's data (kinematics at q_k, the feet's velocities at (q_k, v_{k+1})) and
/// stage k + 1's (kinematics at q_{k+1}).
struct ConstraintPoint {
  const OcpProblem& problem;
  int k = 0;
  const double* x = nullptr;  ///< all variables; null in the sparsity pass
  const StageData& stage;
  const StageData& next;
};

/// The variables of stages k and k + 1 that a term's rows at stage k may read.
struct StageVariables {
  bool v = false, q = false, u = false;  ///< v_k, q_k, u_k = [tau_k, lambda_k, F_k]
  bool v_next = false, q_next = false;   ///< v_{k+1}, q_{k+1}
};

class ConstraintTerm {
 public:
  virtual ~ConstraintTerm() = default;
  virtual std::string name() const = 0;
  /// Rows per stage: the same at every stage k < N and for every contact schedule.
  virtual int rows(const OcpProblem& p) const = 0;
  /// Rows per foot when the rows are foot by foot (foot i's first row is i times this), else 0.
  virtual int rows_per_foot() const = 0;
  /// The variables the rows read; the battery checks the Jacobian against it.
  virtual StageVariables reads() const = 0;
  /// Lower and upper bounds of the rows at stage k (rows() each), for p's contact encoding and
  /// references. Under ContactEncoding::kConstantStructure a row's kind (an equality, or an
  /// inequality with the same finite sides) must not depend on the contacts.
  virtual void bounds(const OcpProblem& p, int k, double* lower, double* upper) const = 0;
  /// The rows' values at s (rows() of them).
  virtual void values(const ConstraintPoint& s, double* g) const = 0;
  /// The rows' Jacobian entries, row first_row + local row, in one fixed order (structure and
  /// values alike). Reads the stage data and the problem, never s.x: the sparsity pass has none.
  virtual void jacobian(const ConstraintPoint& s, int first_row, TripletWriter& w) const = 0;
};

/// The terms of p's ocp.constraints, in that order; throws naming the entry on an unknown or
/// repeated name, or on ocp.swing_clearance or ocp.touchdown_height without foot_height listed.
std::vector<std::unique_ptr<ConstraintTerm>> make_constraint_terms(const OcpProblem& p);

/// The names ocp.constraints may list.
std::vector<std::string> known_constraint_terms();

/// m: the lowest height of foot i's frame at the end of stage k (foot_height): while it swings in
/// stage k (a gait's swing, a lift of at most gait.step_height), the floor plus
/// ocp.swing_clearance of the reference's lift at k + 1; else a metre under the floor (never
/// active, yet finite: the row stays an inequality with a lower bound whatever the contacts).
double swing_floor(const OcpProblem& p, int k, int i);
/// m: the highest height of foot i's frame at the end of stage k (foot_height): with
/// ocp.touchdown_height h, the floor plus h at a touchdown (stage k in stance, k - 1 not, k > 0),
/// else 10 m above it (finite, the row's kind constant); without it none (infinite).
double foot_ceiling(const OcpProblem& p, int k, int i);

}  // namespace concord::solver
