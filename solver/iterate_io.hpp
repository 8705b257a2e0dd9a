#pragma once
// Translators between the solver's problem and its LCM messages (tested in test/solver).

#include <concord/admm_iterate_t.hpp>
#include <concord/subsystem_solution_t.hpp>

#include "solver/ipopt_solver.hpp"

namespace concord::solver {

struct CallSettings {
  int max_ipopt_iterations = 1;
  double time_budget = 0;  ///< s
};

/// Sets the problem's inputs from an iterate: this subsystem's part of the measured state, the
/// references, and the ADMM terms (the proximal target is the solver's own last iterate, x_prev).
/// The message must have been validated for the robot's sizes. Returns the call's settings.
CallSettings apply_iterate(const concord::admm_iterate_t& msg, OcpProblem& problem,
                           const VectorX& x_prev);

/// Fills the answer to msg from the solver's last iterate and the call's result.
void fill_solution(const concord::admm_iterate_t& msg, const OcpProblem& problem,
                   const SubsystemSolver& solver, const SolveResult& result,
                   concord::subsystem_solution_t& out);

}  // namespace concord::solver
