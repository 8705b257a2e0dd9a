#pragma once
// Ipopt on one OcpProblem: one IpoptApplication and one TNLP for the solver's lifetime, the first
// call cold, every later call warm-started (primal and all multipliers): through the lean call
// (lean_ipopt.hpp: Ipopt's algorithm objects kept) where the build has it, else ReOptimizeTNLP.
// Two uses: solve to tolerance, or a fixed number of iterations per call (one, for ADMM).

#include <IpIpoptApplication.hpp>
#include <string>
#include <utility>
#include <vector>

#include "solver/admm_terms.hpp"
#include "solver/kkt_factor_cache.hpp"
#include "solver/lean_ipopt.hpp"
#include "solver/ocp.hpp"
#include "solver/warm_start.hpp"

namespace concord::solver {

struct SolverOptions {
  int max_iterations = 1;   ///< per call; 1 for the real-time iteration / ADMM
  double tolerance = 1e-8;  ///< Ipopt's tol, when solving to convergence
  double mu_init = 1e-4;    ///< barrier parameter each call starts from (docs/ocp.md)
  std::string mu_strategy = "monotone";
  double warm_start_push = 1e-9;  ///< all four warm_start_*_push options
  double time_budget = 0;         ///< s per call, 0 = none (checked in intermediate_callback)
  int print_level = 0;
  /// "riccati": a Riccati recursion over the stages (riccati_kkt.hpp), MUMPS (cached) wherever it
  /// does not apply; "mumps-cached": MUMPS with its analysis kept per KKT pattern
  /// (kkt_factor_cache.hpp); "mumps": Ipopt's own MUMPS interface (analysis on every call).
  std::string linear_solver = "riccati";
  /// Evaluate values alone at a point Ipopt asks only values of (eval_f, eval_g: a line-search
  /// trial), and the derivatives when it asks for them. Off: everything at every new point,
  /// which is cheaper when the trial is accepted (its derivatives come next; the one-iteration
  /// calls accept it: bench_ocp --value-only-trials measures both).
  bool value_only_trials = false;
  /// KKT patterns kept analysed (mumps-cached; about 1.3 MB each for the whole quadruped; the
  /// default trot meets 68).
  int kkt_cache_capacity = 96;
  /// MUMPS ICNTL(i) = value over kkt_factor_cache.cpp's defaults (mumps-cached only; i in 6, 7, 8,
  /// 12, 14: matching, ordering, scaling, compressed ordering, workspace).
  std::vector<std::pair<int, int>> mumps_icntl;
  /// Any further Ipopt options, name -> value (parsed as integer, number or string, in that order).
  std::vector<std::pair<std::string, std::string>> extra;
  /// How each call runs Ipopt: "lean" (lean_ipopt.hpp: the algorithm objects kept, each call one
  /// run of Ipopt's iteration from the warm start; needs a build with the algorithm headers and the
  /// "constant" contact encoding), "stock" (ReOptimizeTNLP, everything re-initialized), or empty:
  /// lean where the build has it (lean_ipopt_available()) and linear_solver is not "mumps".
  std::string ipopt_call;
  /// The contact encoding (ocp.hpp, ContactEncoding): "constant" (kConstantStructure), "bounds"
  /// (kBounds), or empty: constant with the lean call, bounds with the stock one.
  std::string contact_encoding;
};

/// The options with ipopt_call and contact_encoding resolved (never empty); throws
/// std::invalid_argument on an unknown value, "lean" in a build without it, or "lean" with the
/// "bounds" encoding or Ipopt's own MUMPS interface.
SolverOptions resolved(SolverOptions options);

struct SolveResult {
  int status = 0;  ///< Ipopt::ApplicationReturnStatus
  int iterations = 0;
  double cost = 0;
  double wall_time = 0;              ///< s, the whole call
  double eval_time = 0;              ///< s, inside our evaluation callbacks
  int evaluations = 0;               ///< points evaluated (the start, then each line-search trial)
  double max_dynamics_residual = 0;  ///< at the returned iterate
  bool usable = false;               ///< the iterate is finite and may be applied
  std::string status_text;
};

class IpoptTnlp;

class SubsystemSolver {
 public:
  /// Adds the ADMM terms to problem's cost (admm(): zero until set).
  SubsystemSolver(OcpProblem& problem, const SolverOptions& options);
  ~SubsystemSolver();
  SubsystemSolver(const SubsystemSolver&) = delete;
  SubsystemSolver& operator=(const SubsystemSolver&) = delete;

  /// One call of Ipopt on the problem's current inputs. The first call (or after reset()) starts
  /// from initial_guess(); later ones from the last iterate (WarmStart, warm_start.hpp).
  SolveResult solve();
  /// Changes the iterations per call (e.g. many on the first tick, then one).
  void set_max_iterations(int n);
  void set_time_budget(double seconds);
  /// Forgets the warm start: the next solve is cold.
  void reset();
  /// The next solve starts warm from x (multipliers zero), e.g. from another solver's solution.
  void warm_start_from(const VectorX& x);
  /// The next solve starts warm from other's last iterate, its multipliers included (other's
  /// problem must have this one's layout).
  void warm_start_from(const SubsystemSolver& other);
  /// The last iterate (all variables) and its multipliers.
  const VectorX& x() const;
  VectorX& mutable_x();
  const VectorX& constraint_multipliers() const;
  bool has_solution() const;
  const SolverOptions& options() const { return options_; }
  /// The ADMM inputs of the next call (solver/admm_terms.hpp).
  AdmmTerms& admm() { return admm_; }
  /// The KKT pattern cache's counters (all zero with linear_solver "mumps").
  const KktFactorCacheStats& kkt_cache_stats() const { return kkt_cache_.stats(); }
  /// The lean call, null with ipopt_call "stock".
  const LeanIpopt* lean_call() const { return lean_.get(); }

 private:
  OcpProblem& problem_;
  AdmmTerms& admm_;
  WarmStart warm_start_;
  SolverOptions options_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<IpoptTnlp> tnlp_;
  KktFactorCache kkt_cache_;
  KktStageLayout kkt_layout_;                      // of the current call's KKT systems (riccati)
  std::unique_ptr<LeanIpopt> lean_;                // with ipopt_call "lean"
  bool last_call_raised_pivot_tolerance_ = false;  // Ipopt asked for a more accurate solve
  bool first_call_ = true;
};

/// The stage layout of Ipopt's KKT systems for the problem's current bounds, by Ipopt 3.11's rules
/// (TNLPAdapter): variables with equal bounds are removed, rows with equal bounds are equalities.
KktStageLayout kkt_stage_layout(const OcpProblem& problem);

/// Ipopt's status as text, e.g. "Maximum_Iterations_Exceeded".
std::string status_name(int status);

/// True when this build defines Ipopt's CPU-time functions as returning 0
/// (CONCORD_IPOPT_FREE_TIMERS, solver/ipopt_timers.cpp): Ipopt's timers then make no system calls,
/// and its max_cpu_time never triggers.
bool ipopt_timers_free();
/// True when this build has the lean Ipopt call (the algorithm-level headers of the installed
/// Ipopt were found at configure time: cmake/ConcordIpoptAlgorithm.cmake).
bool lean_ipopt_available();

}  // namespace concord::solver
