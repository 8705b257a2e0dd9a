#pragma once
// MUMPS behind Ipopt's MA27 interface, with the symbolic analysis kept per sparsity pattern.
//
// Why: Ipopt 3.11 redoes MUMPS's analysis (ordering, symbolic factorization) on every
// ReOptimizeTNLP, about a quarter of a one-iteration call, although a tick's KKT pattern depends
// only on which feet are in stance at each stage, and a gait cycles through a few dozen patterns.
// Ipopt's linear-solver loader takes MA27 routines from the application (LSL_setMA27); ours keep
// one MUMPS instance per pattern, analysed once, and only refactorize and solve on later calls.
// The numerics are MUMPS's threshold-pivoting LDL^T with Ipopt's pivot tolerances; only the fill-in
// ordering differs from Ipopt's MUMPS interface (computed once per pattern, see the .cpp), so the
// iterates agree with it to rounding (test_kkt_factor_cache).
//
// Use: a KktFactorCache per SubsystemSolver; the solver makes it the calling thread's active cache
// (KktFactorCache::Activation) around each Ipopt call and sets linear_solver = ma27.

#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "solver/riccati_kkt.hpp"

namespace concord::solver {

struct KktFactorCacheStats {
  long patterns = 0;        ///< distinct KKT patterns met (cache entries made)
  long analyses = 0;        ///< MUMPS analyses (at a pattern's first MUMPS factorization)
  long reuses = 0;          ///< Ipopt calls that found their pattern in the cache
  long factorizations = 0;  ///< numeric factorizations (including retries for wrong inertia)
  /// Of those, with a pivot tolerance Ipopt raised above kInitialPivotTolerance (after an
  /// inaccurate solve; the lean call then re-initializes the linear solver, lean_ipopt.hpp).
  long raised_pivot_tolerance = 0;
  long evictions = 0;  ///< patterns dropped because the cache was full
  // Of the last MUMPS factorization (its RINFOG(3), INFOG(9), INFOG(13)):
  double last_flops = 0;         ///< floating-point operations of the elimination
  long last_factor_entries = 0;  ///< entries of the factors
  long last_delayed_pivots = 0;  ///< pivots delayed to a parent front for stability
  // With the Riccati recursion (riccati_kkt.hpp) in front of MUMPS:
  long riccati_factorizations = 0;  ///< factorizations done by the recursion
  long mumps_factorizations = 0;    ///< factorizations done by MUMPS (all of them)
  long riccati_fallbacks = 0;       ///< of those, systems of a stage-form pattern it handed over
  const char* last_fallback = "";   ///< why it handed over the last one
  long mumps_only_patterns = 0;     ///< patterns not in stage form (e.g. Ipopt's restoration phase)
  double factorize_seconds = 0;     ///< wall time in factorizations (either solver)
  double solve_seconds = 0;         ///< wall time in back-solves
};

/// One line for the logs: patterns, factorizations by solver, reuses, evictions.
std::string kkt_summary(const KktFactorCacheStats& s);

class KktFactorCache {
 public:
  /// Ipopt's first pivot tolerance (ma27_pivtol, set by SubsystemSolver). Ipopt raises it when a
  /// solve was not accurate enough; the recursion has no pivoting to tighten, so a raised
  /// tolerance sends the factorization to MUMPS.
  static constexpr double kInitialPivotTolerance = 1e-6;

  /// capacity: how many patterns keep their analysis (least recently used dropped first);
  /// icntl: MUMPS ICNTL(i) = value settings over the defaults below (1-based i, as in MUMPS's
  /// guide); riccati: factorize with the stage recursion when the active layout allows it (see
  /// set_stage_layout), MUMPS otherwise.
  explicit KktFactorCache(int capacity = 96, std::vector<std::pair<int, int>> icntl = {},
                          bool riccati = false);
  ~KktFactorCache();
  KktFactorCache(const KktFactorCache&) = delete;
  KktFactorCache& operator=(const KktFactorCache&) = delete;

  const KktFactorCacheStats& stats() const { return stats_; }
  int size() const { return static_cast<int>(entries_.size()); }
  int capacity() const { return capacity_; }

  /// Makes `cache` the calling thread's active cache for the lifetime of this object.
  class Activation {
   public:
    explicit Activation(KktFactorCache& cache);
    ~Activation();
    Activation(const Activation&) = delete;
    Activation& operator=(const Activation&) = delete;

   private:
    KktFactorCache* previous_;
  };

  /// Registers the MA27 routines with Ipopt's linear-solver loader (once per process).
  static void register_with_ipopt();

  // The MA27 entry points' work (called through the C functions registered with Ipopt).
  struct Pattern;
  /// Finds the pattern or adds it (analysed at its first factorization, when values exist);
  /// returns its handle, or -1 with *error set.
  int analyse(int n, int nz, const int* irn, const int* jcn, int* error);
  /// Factorizes the values (in the pattern's entry order) for the pattern `handle` of size n with
  /// nz entries, analysing it first if new. Returns the MA27 INFO(1) code (0, 3 = singular, < 0 =
  /// error), the number of negative pivots and the rank (n unless singular).
  int factorize(int handle, int n, int nz, const double* values, double pivot_tolerance,
                int* negative_pivots, int* rank);
  /// Solves in place (n values) with the last factorization of `handle`; false on a MUMPS error
  /// or a handle or size that is not this cache's.
  bool solve(int handle, int n, double* rhs);

  static KktFactorCache* active();

  /// The stage layout of the KKT systems Ipopt will pass next (the caller keeps it alive while
  /// Ipopt runs); a pattern is identified by its triplets and this layout. Null: MUMPS only.
  void set_stage_layout(const KktStageLayout* layout) { layout_ = layout; }
  bool uses_riccati() const { return riccati_; }

 private:
  Pattern* find(int handle);

  int capacity_;
  std::vector<std::pair<int, int>> icntl_;
  bool riccati_ = false;
  const KktStageLayout* layout_ = nullptr;
  bool warned_ = false;  // the recursion's analysis refused a pattern (said once)
  std::list<std::unique_ptr<Pattern>> entries_;  ///< most recently used first
  KktFactorCacheStats stats_;
};

}  // namespace concord::solver
