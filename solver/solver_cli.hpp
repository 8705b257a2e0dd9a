#pragma once
// The solver options a user picks on a command line (concord_solver, concord_closed_loop): the
// KKT solver, the Ipopt call and the contact encoding, declared once with their help.

#include <string>

#include "common/cli/cli.hpp"
#include "solver/ipopt_solver.hpp"

namespace concord::solver {

/// Adds --linear-solver, --ipopt-call and --contact-encoding, writing into options; `whose` names
/// the solvers in the help ("the solver's", "every solver's").
void add_solver_options(cli::Parser& parser, SolverOptions& options, const std::string& whose);

}  // namespace concord::solver
