#pragma once
// The ADMM terms of a subsystem's cost (docs/admm.md), added by the solver
// side to the problem's configured terms: consensus on the base twist of stages 1..N,
// rho/2 ||W (v_base,k - z_k + y_k)||^2; the pull of the interface wrench toward its target,
// wrench_weight/2 ||F_k - wrench_k||^2; and the proximal term sigma/2 ||x - x_prev||^2. None is
// scaled by dt; all are zero for the centralized problem.

#include "common/control/subsystem_io.hpp"
#include "solver/cost_terms.hpp"

namespace concord::solver {

/// The ADMM inputs of one call, and the proximal target: the solver's own last iterate.
struct AdmmTerms : control::AdmmInputs {
  rbd::VectorX x_prev;  ///< all variables
};

/// Adds the ADMM terms to p's cost, once (a second call finds them), and returns their inputs,
/// which the caller sets before each call; they live as long as p. Until set, the interface
/// wrench is pinned (AdmmInputs' default weight) and nothing else acts.
AdmmTerms& add_admm_terms(OcpProblem& p);

}  // namespace concord::solver
