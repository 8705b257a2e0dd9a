#pragma once
// The OCP's cost as a sum of terms (docs/ocp.md), in the manner of Crocoddyl's residual models:
// each term is a residual r of one stage's variables, weighted per component, and contributes
// 1/2 sum_i w_i r_i^2 to the cost, w_i J_i^T r_i to the gradient and the Gauss-Newton block
// w_i J_i^T J_i to the Hessian. A residual is either a selection (each component one variable
// minus its target, so its Jacobian is 1 on that variable) or a function of the stage's
// configuration q_k with a dense Jacobian on q_k's coordinates: the two shapes the problem's
// Hessian structure (v and u diagonal, the q block dense) can hold. The terms are listed and
// weighted in the YAML (ocp.costs); a new term is one class here and one line of config.

#include <memory>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/control/stage_reference.hpp"
#include "common/rbd/algorithms.hpp"

namespace concord::solver {

class OcpProblem;

/// What a term sees at stage k: the problem's layout, the variables, the stage's reference and
/// its kinematics (computed once per stage by the problem, at the normalized q_k).
struct StagePoint {
  const OcpProblem& problem;
  int k = 0;
  const double* x = nullptr;                 ///< all variables
  const control::StageReference& reference;  ///< stage k's
  const control::StageReference& contact;    ///< the contact schedule of stage min(k, N - 1)
  const rbd::VectorX& q;                     ///< q_k with its quaternion normalized
  const rbd::Data& data;                     ///< forward kinematics at q
  const rbd::MatrixX& T;                     ///< tangent from coordinates at q_k (derivatives)
  const std::vector<rbd::Vector3>& foot_position;    ///< world, the subsystem's feet
  const std::vector<rbd::MatrixX>& foot_position_q;  ///< 3 x nq each, in q_k's coordinates
  bool terminal() const;
};

/// A residual at one stage. Selection: r_i = x[index_i] - target_i. Otherwise r is a function of
/// q_k with Jacobian dq (rows x nq) in its coordinates.
struct Residual {
  rbd::VectorX r;
  bool selection = false;  ///< the term's shape (CostTerm::selection)
  std::vector<int> index;  ///< selection: the variable of each component
  rbd::MatrixX dq;         ///< not a selection: dr / dq_k
  rbd::Matrix6X scratch;   ///< a term's own work space (sized on first use)
  rbd::MatrixX tangent;    ///< likewise
};

class CostTerm {
 public:
  virtual ~CostTerm() = default;
  virtual std::string name() const = 0;
  /// Whether each component is one variable minus a target (else a function of q_k).
  virtual bool selection() const = 0;
  /// Components of the residual at stage k (0 where the term has nothing to say).
  virtual int dimension(const OcpProblem& p, int k) const = 0;
  /// The residual at s; with `derivatives`, also its index (selection) or dq.
  virtual void residual(const StagePoint& s, Residual& out, bool derivatives) const = 0;
  /// The weight of component i at stage k (dt, base share and the YAML's weight included).
  virtual double weight(const OcpProblem& p, int k, int i) const = 0;
};

/// A term of ocp.costs: its weight per component (period = the weight list's length), multiplied
/// by the stage weight (dt_k, or terminal_factor x dt_{N-1}) and, for base terms, the share.
class ConfiguredTerm : public CostTerm {
 public:
  ConfiguredTerm(const config::CostTermConfig& c, bool scales_with_base_share);
  std::string name() const override { return config_.term; }
  int dimension(const OcpProblem& p, int k) const final;
  double weight(const OcpProblem& p, int k, int i) const final;

 protected:
  /// Components at stage k, when the configured stages include it.
  virtual int components(const OcpProblem& p, int k) const = 0;

 private:
  config::CostTermConfig config_;
  bool share_;
};

/// The cost terms of ocp.costs for problem p (built after p's layout); throws naming the entry on
/// an unknown term or a weight list of the wrong length.
std::vector<std::unique_ptr<CostTerm>> make_cost_terms(const OcpProblem& p);

/// The names of the terms ocp.costs may list.
std::vector<std::string> known_cost_terms();

}  // namespace concord::solver
