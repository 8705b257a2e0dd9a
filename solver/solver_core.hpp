#pragma once
// One subsystem's solver without any transport: its OCP, its Ipopt instance, and the rules for
// answering an iterate (written once; SolverNode runs them over LCM, the in-process harnesses and
// the offline re-solve call them directly).

#include <memory>
#include <string>

#include "common/config/config.hpp"
#include "common/control/subsystem_io.hpp"
#include "solver/ipopt_solver.hpp"

namespace concord::solver {

/// Where the time of the one-iteration calls went (the warm ones, not the cold first tick's).
struct CallTotals {
  long calls = 0, points = 0, factorizations = 0;
  double wall = 0, eval = 0, factor = 0, backsolve = 0;  ///< s, summed
  void add(const SolveResult& r, const KktFactorCacheStats& before,
           const KktFactorCacheStats& after);
  /// "N one-iteration calls, mean X ms = evaluation ... + KKT factorization ... + back-solves ...
  /// + Ipopt's own work ... ms" (benchmark/bench_distributed.sh reads it).
  std::string summary() const;
};

/// The parts of an answer that come from the problem at its point x: base twists and poses, the
/// coupling terms (free twists, mobilities), the interface wrenches and the first-stage joints.
/// The problem must have been evaluated last at x (its coupling terms come from that evaluation).
void solution_terms(const OcpProblem& problem, const VectorX& x,
                    control::SubsystemSolution& answer);

class SolverCore {
 public:
  /// Builds subsystem `subsystem` of `config` (throws naming the config entry when unknown).
  SolverCore(const config::Config& config, const std::string& subsystem,
             const SolverOptions& options = {}, int threads = 1);

  /// The answer to one iterate addressed to this subsystem, by these rules: the iterate of the last
  /// answer again (same tick and iteration: a re-send) gets that answer again, unsolved; a tick
  /// lower than the last one starts cold (a new coordinator); the proximal target is the last
  /// iterate; the call gets the iterate's Ipopt iterations (at least cold_ipopt_iterations from a
  /// cold start) and time budget; after an unusable result the next call starts cold.
  /// receive_to_send (and its CPU time) is the time spent in here.
  const control::SubsystemSolution& solve(const control::AdmmIterate& iterate);

  /// Forgets the warm start.
  void reset();
  const std::string& subsystem() const { return subsystem_; }
  /// Sizes of the whole robot the iterates carry (for checking them).
  int robot_nq() const { return robot_nq_; }
  int robot_nv() const { return robot_nv_; }
  int robot_feet() const { return static_cast<int>(problem_->config().robot.feet.size()); }
  OcpProblem& problem() { return *problem_; }
  SubsystemSolver& solver() { return *solver_; }
  const SolveResult& last_result() const { return result_; }
  std::int64_t answered() const { return answered_; }
  /// Re-sent iterates answered again from the last answer.
  std::int64_t repeats() const { return repeats_; }
  const CallTotals& one_iteration_calls() const { return one_iteration_; }

 private:
  /// Sets the problem's inputs: this subsystem's part of the measured state, the references, the
  /// ADMM terms and the proximal target.
  void apply(const control::AdmmIterate& iterate);
  /// The solution from the last iterate and the call's result.
  void fill_solution(const control::AdmmIterate& iterate);

  std::string subsystem_;
  std::unique_ptr<OcpProblem> problem_;
  std::unique_ptr<SubsystemSolver> solver_;
  int robot_nq_ = 0, robot_nv_ = 0;
  std::int64_t last_tick_ = -1, answered_ = 0, repeats_ = 0;
  bool warm_ = false;  ///< the last call's result is the warm start of the next
  SolveResult result_;
  control::SubsystemSolution answer_;
  CallTotals one_iteration_;
  VectorX q_, v_;  ///< this subsystem's part of the measured state
};

}  // namespace concord::solver
