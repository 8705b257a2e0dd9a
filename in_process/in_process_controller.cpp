#include "in_process/in_process_controller.hpp"

#include <stdexcept>

namespace concord::in_process {
namespace {

std::vector<std::unique_ptr<solver::SolverCore>> make_solvers(
    const config::Scenario& scenario, const solver::SolverOptions& options) {
  std::vector<std::unique_ptr<solver::SolverCore>> solvers;
  for (const auto& name : scenario.solvers)
    solvers.push_back(std::make_unique<solver::SolverCore>(scenario.config, name, options));
  return solvers;
}

}  // namespace

std::vector<solver::SolverCore*> InProcessController::pointers(
    const std::vector<std::unique_ptr<solver::SolverCore>>& solvers) {
  std::vector<solver::SolverCore*> p;
  for (const auto& s : solvers) p.push_back(s.get());
  return p;
}

InProcessController::InProcessController(const config::Scenario& scenario,
                                         const solver::SolverOptions& options)
    : coordinator_(scenario),
      solvers_(make_solvers(scenario, options)),
      link_(coordinator_, pointers(solvers_)),
      runner_(coordinator_, link_, coordinator::Dispatch::kParallel) {}

const control::TickRecord& InProcessController::tick(const control::RobotState& state,
                                                     std::int64_t tick) {
  if (runner_.on_state(state, tick) != coordinator::TickRunner::Outcome::kCommand)
    throw std::logic_error("InProcessController::tick: tick " + std::to_string(tick) +
                           " was not a new tick");
  return runner_.record();
}

}  // namespace concord::in_process
