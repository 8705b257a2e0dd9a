#pragma once
// The lean Ipopt call: Ipopt's own algorithm objects built once and kept across calls, each call
// running Ipopt's iteration from the warm start without re-initializing the algorithm
// (docs/ocp.md, "The lean call"). Built only with the algorithm-level headers of the installed
// Ipopt (cmake/ConcordIpoptAlgorithm.cmake); SubsystemSolver uses it for SolverOptions::ipopt_call
// "lean".
//
// Why: ReOptimizeTNLP re-runs IpoptAlgorithm::Initialize on every call (every option re-read,
// every strategy re-initialized, the restoration phase's included) and, unless the structure is
// declared the same, rebuilds the problem's spaces and the linear solver's structure: about a
// sixth of a one-iteration call of a half's problem. Here the objects are those Ipopt's
// AlgorithmBuilder makes for our options (filter line search, monotone barrier update, exact
// Hessian, the MA27 slot of kkt_factor_cache.hpp), with handles kept to the strategies whose
// state must start fresh in each call; a warm call re-initializes only those (their Initialize
// reads a few options and resets their state), with the restoration phase initialized only when
// a call enters it, and the problem's structure kept (warm_start_same_structure): the NLP's
// structure must never change (ContactEncoding::kConstantStructure).
//
// Same iterate as ReOptimizeTNLP on the same problem and options, call for call
// (test_lean_ipopt, to 1e-9). One difference: a call that enters the restoration phase
// initializes it there rather than before the iteration, which also resets the linear solver's
// pivot tolerance at that point.

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <memory>

namespace concord::solver {

class LeanIpopt {
 public:
  /// app: initialized, with the options of every call (linear_solver ma27, mu_strategy monotone,
  /// the filter line search, the exact Hessian; others throw std::invalid_argument naming the
  /// option); tnlp: the problem, whose structure must never change.
  LeanIpopt(const Ipopt::SmartPtr<Ipopt::IpoptApplication>& app,
            const Ipopt::SmartPtr<Ipopt::TNLP>& tnlp);
  ~LeanIpopt();
  LeanIpopt(const LeanIpopt&) = delete;
  LeanIpopt& operator=(const LeanIpopt&) = delete;

  /// One call (max_iter from the options): from Ipopt's default starting point (cold) or from the
  /// TNLP's starting point and multipliers (warm: warm_start_init_point). The first call, a switch
  /// between cold and warm, and a call after an error initialize the whole algorithm, as
  /// ReOptimizeTNLP does; the others only the per-call state. linear_solver_changed: the last call
  /// raised the linear solver's pivot tolerance (KktFactorCacheStats::raised_pivot_tolerance),
  /// which only re-initializing it resets (otherwise its structure is kept too). Calls the TNLP's
  /// finalize_solution as Ipopt's application does.
  Ipopt::ApplicationReturnStatus optimize(bool warm, bool linear_solver_changed);

  /// Calls that initialized the whole algorithm, and the lean ones.
  long full_initializations() const { return full_; }
  long lean_calls() const { return lean_; }

 private:
  struct Objects;
  std::unique_ptr<Objects> o_;
  long full_ = 0, lean_ = 0;
};

}  // namespace concord::solver
