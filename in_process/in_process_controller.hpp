#pragma once
// A scenario's whole controller in one process: its coordinator and every solver's core, run by
// the coordinator's TickRunner over a DirectLink. The same rules as the processes, without the
// transport; the solvers run one after the other, so times here are sums, not the parallel tick.

#include <memory>
#include <vector>

#include "in_process/direct_link.hpp"

namespace concord::in_process {

class InProcessController {
 public:
  explicit InProcessController(const config::Scenario& scenario,
                               const solver::SolverOptions& options = {});
  /// One MPC tick from the state of tick `tick`: the record of the tick (its command first).
  const control::TickRecord& tick(const control::RobotState& state, std::int64_t tick);
  coordinator::Coordinator& coordinator() { return coordinator_; }
  coordinator::TickRunner& runner() { return runner_; }
  DirectLink& link() { return link_; }
  solver::SolverCore& solver(int i) { return *solvers_[i]; }
  int num_solvers() const { return static_cast<int>(solvers_.size()); }

 private:
  static std::vector<solver::SolverCore*> pointers(
      const std::vector<std::unique_ptr<solver::SolverCore>>& solvers);

  coordinator::Coordinator coordinator_;
  std::vector<std::unique_ptr<solver::SolverCore>> solvers_;
  DirectLink link_;
  coordinator::TickRunner runner_;
};

}  // namespace concord::in_process
