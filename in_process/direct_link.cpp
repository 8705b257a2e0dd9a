#include "in_process/direct_link.hpp"

#include <algorithm>

namespace concord::in_process {

DirectLink::DirectLink(coordinator::Coordinator& coordinator,
                       std::vector<solver::SolverCore*> solvers)
    : coordinator_(coordinator), solvers_(std::move(solvers)) {}

void DirectLink::send(int i, const control::AdmmIterate& iterate) {
  const int n = calls_ ? std::max(1, calls_(i, iterate)) : 1;
  for (int call = 0; call < n; ++call) {
    const control::SubsystemSolution& answer = solvers_[i]->solve(iterate);
    if (observer_) observer_(i, iterate, answer);
    coordinator_.accept(answer);  // a repeated call's answer is a duplicate: not taken
  }
}

}  // namespace concord::in_process
