#include "solver/solver_cli.hpp"

namespace concord::solver {

void add_solver_options(cli::Parser& parser, SolverOptions& options, const std::string& whose) {
  parser
      .choice("--linear-solver", options.linear_solver, {"riccati", "mumps-cached", "mumps"},
              whose + " KKT solver (docs/ocp.md; default riccati)")
      .choice("--ipopt-call", options.ipopt_call, {"lean", "stock"},
              whose + " Ipopt call: lean (Ipopt's algorithm objects kept; the default\n" +
                  "where the build has it) or stock (ReOptimizeTNLP; docs/ocp.md)")
      .choice("--contact-encoding", options.contact_encoding, {"constant", "bounds"},
              "the contact schedule as placeholder forces (constant, the lean call's) or\n"
              "as bounds (the stock call's default; docs/ocp.md)");
}

}  // namespace concord::solver
