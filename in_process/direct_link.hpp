#pragma once
// The coordinator's link to solvers in the same process: send() calls the solver's core and hands
// its answer straight back to the coordinator (no messages, no waiting). The in-process controller
// and the offline re-solve run TickRunner over it, so they follow the process's rules exactly.

#include <functional>
#include <vector>

#include "coordinator/tick_runner.hpp"
#include "solver/solver_core.hpp"

namespace concord::in_process {

class DirectLink : public coordinator::SolverLink {
 public:
  /// Called after every solver call with the solver's index, the iterate and the answer.
  using CallObserver =
      std::function<void(int, const control::AdmmIterate&, const control::SubsystemSolution&)>;
  /// How many times solver i answers an iterate (default once). More than once is what a solver
  /// process does when a re-sent iterate reaches it after it answered the first copy: SolverCore
  /// answers it from its last answer, without solving again; the coordinator takes the first only.
  using CallCount = std::function<int(int, const control::AdmmIterate&)>;

  /// solvers[i] answers the coordinator's solver i; all must outlive the link.
  DirectLink(coordinator::Coordinator& coordinator, std::vector<solver::SolverCore*> solvers);
  void set_observer(CallObserver observer) { observer_ = std::move(observer); }
  void set_call_count(CallCount calls) { calls_ = std::move(calls); }

  void send(int solver, const control::AdmmIterate& iterate) override;
  void receive(double) override {}  // every answer came with its send

 private:
  coordinator::Coordinator& coordinator_;
  std::vector<solver::SolverCore*> solvers_;
  CallObserver observer_;
  CallCount calls_;
};

}  // namespace concord::in_process
