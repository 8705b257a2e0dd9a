#include "solver/kkt_factor_cache.hpp"

#include <HSLLoader.h>
#include <dmumps_c.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include "common/clock/clock.hpp"

namespace concord::solver {

namespace {

thread_local KktFactorCache* g_active = nullptr;
std::atomic<int> g_next_handle{1};

constexpr int kUseCommWorld = -987654;  // MUMPS's "sequential / MPI_COMM_WORLD" communicator
// Workspace over MUMPS's estimate, in percent; doubled on MUMPS's "not enough memory" (-8, -9).
// Ipopt's own default (1000) would multiply the memory of every cached pattern by ten.
constexpr int kMemoryPercent = 100;
constexpr int kMaxMemoryRetries = 8;

using Clock = clock::Steady;
// Adds the wall time of its scope to *total.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* total) : total_(total), start_(Clock::now()) {}
  ~ScopedTimer() { *total_ += clock::seconds_since(start_); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double* total_;
  Clock::time_point start_;
};

// FNV-1a over 64-bit words.
class Fnv {
 public:
  void mix(std::uint64_t v) {
    h_ ^= v;
    h_ *= 1099511628211ULL;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ULL;
};

std::uint64_t pattern_hash(int n, int nz, const int* irn, const int* jcn) {
  Fnv h;
  h.mix(static_cast<std::uint64_t>(n));
  h.mix(static_cast<std::uint64_t>(nz));
  for (int i = 0; i < nz; ++i) {
    h.mix((static_cast<std::uint64_t>(static_cast<std::uint32_t>(irn[i])) << 32) |
          static_cast<std::uint32_t>(jcn[i]));
  }
  return h.value();
}

std::uint64_t layout_hash(int n, int nz, const KktStageLayout& l) {
  Fnv h;
  h.mix(static_cast<std::uint64_t>(n));
  h.mix(static_cast<std::uint64_t>(nz));
  for (const auto* v : {&l.x_stage, &l.x_state, &l.c_stage, &l.c_transition, &l.d_stage}) {
    h.mix(v->size());
    for (int i : *v) h.mix(static_cast<std::uint32_t>(i));
  }
  return h.value();
}

}  // namespace

struct KktFactorCache::Pattern {
  int handle = 0;
  std::uint64_t hash = 0;
  std::vector<int> irn, jcn;  // our copies: MUMPS reads them again at each factorization
  DMUMPS_STRUC_C mumps{};
  bool initialized = false;
  bool analysed = false;
  KktStageLayout layout;                // with the recursion: part of the pattern's identity
  std::unique_ptr<RiccatiKkt> riccati;  // null: MUMPS only
  bool riccati_factors = false;         // the last factorization is the recursion's

  Pattern(int n, int nz, const int* row, const int* col,
          const std::vector<std::pair<int, int>>& icntl)
      : irn(row, row + nz), jcn(col, col + nz) {
    mumps.job = -1;
    mumps.par = 1;
    mumps.sym = 2;  // general symmetric (indefinite): LDL^T with 1x1 and 2x2 pivots
    mumps.comm_fortran = kUseCommWorld;
    dmumps_c(&mumps);
    initialized = mumps.info[0] >= 0;
    mumps.n = n;
    mumps.nz = nz;
    mumps.nnz = nz;
    mumps.irn = irn.data();
    mumps.jcn = jcn.data();
    // Quiet, no scaling, no iterative refinement inside MUMPS (Ipopt refines). The analysis runs
    // once per pattern, so it can afford an MC64 matching (on the pattern's first values) that
    // pairs each constraint row with a variable for the ordering, and QAMD: 10-15 % off a
    // one-iteration call against Ipopt's settings (no matching, AMF) in
    // `bench_ocp --linear-solver mumps-cached:6=0,7=7 --linear-solver mumps-cached`.
    mumps.icntl[0] = mumps.icntl[1] = mumps.icntl[2] = mumps.icntl[3] = 0;
    mumps.icntl[5] = 5;   // ICNTL(6): MC64 maximum-product matching (used for the ordering)
    mumps.icntl[6] = 6;   // ICNTL(7): QAMD ordering
    mumps.icntl[7] = 0;   // ICNTL(8): no scaling
    mumps.icntl[9] = 0;   // ICNTL(10): no iterative refinement
    mumps.icntl[12] = 1;  // ICNTL(13): no ScaLAPACK root, so the inertia is exact
    mumps.icntl[13] = kMemoryPercent;
    for (const auto& [i, value] : icntl) mumps.icntl[i - 1] = value;
  }
  ~Pattern() {
    if (!initialized) return;
    mumps.job = -2;
    dmumps_c(&mumps);
  }
  Pattern(const Pattern&) = delete;
  Pattern& operator=(const Pattern&) = delete;

  bool matches(std::uint64_t h, int n, int nz, const int* row, const int* col,
               const KktStageLayout* stage_layout) const {
    return h == hash && n == mumps.n && nz == static_cast<int>(irn.size()) &&
           (stage_layout == nullptr || *stage_layout == layout) &&
           std::equal(row, row + nz, irn.begin()) && std::equal(col, col + nz, jcn.begin());
  }
};

std::string kkt_summary(const KktFactorCacheStats& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "KKT: %ld patterns met (%ld evicted), %ld calls reused one; %ld factorizations",
                s.patterns, s.evictions, s.reuses, s.factorizations);
  std::string out = line;
  if (s.riccati_factorizations + s.riccati_fallbacks + s.mumps_only_patterns > 0) {
    std::snprintf(
        line, sizeof line,
        " (%ld by the Riccati recursion, %ld by MUMPS: %ld handed over by the recursion%s%s,"
        " %ld patterns not in stage form)",
        s.riccati_factorizations, s.mumps_factorizations, s.riccati_fallbacks,
        s.riccati_fallbacks > 0 ? ", the last because of " : "", s.last_fallback,
        s.mumps_only_patterns);
    out += line;
  }
  std::snprintf(line, sizeof line, ", %ld MUMPS analyses", s.analyses);
  return out + line;
}

KktFactorCache::KktFactorCache(int capacity, std::vector<std::pair<int, int>> icntl, bool riccati)
    : capacity_(std::max(1, capacity)), icntl_(std::move(icntl)), riccati_(riccati) {
  // Only the options that keep what the MA27 entry points assume (a centralized assembled matrix,
  // one dense right-hand side solved in place, no refinement inside MUMPS).
  for (const auto& [i, value] : icntl_) {
    if (i != 6 && i != 7 && i != 8 && i != 12 && i != 14) {
      throw std::invalid_argument("MUMPS ICNTL(" + std::to_string(i) +
                                  ") cannot be set here (6, 7, 8, 12 or 14)");
    }
  }
}
KktFactorCache::~KktFactorCache() = default;

KktFactorCache::Activation::Activation(KktFactorCache& cache) : previous_(g_active) {
  g_active = &cache;
}
KktFactorCache::Activation::~Activation() { g_active = previous_; }

KktFactorCache* KktFactorCache::active() { return g_active; }

KktFactorCache::Pattern* KktFactorCache::find(int handle) {
  for (auto& p : entries_) {
    if (p->handle == handle) return p.get();
  }
  return nullptr;
}

int KktFactorCache::analyse(int n, int nz, const int* irn, const int* jcn, int* error) {
  const KktStageLayout* stage_layout = riccati_ ? layout_ : nullptr;
  // With a layout, the layout (a tenth of the triplets' size) tells the patterns apart; the
  // triplets are still compared in full for the one that matches.
  const std::uint64_t h =
      stage_layout != nullptr ? layout_hash(n, nz, *stage_layout) : pattern_hash(n, nz, irn, jcn);
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if ((*it)->matches(h, n, nz, irn, jcn, stage_layout)) {
      entries_.splice(entries_.begin(), entries_, it);  // most recently used
      ++stats_.reuses;
      return entries_.front()->handle;
    }
  }
  auto p = std::make_unique<Pattern>(n, nz, irn, jcn, icntl_);
  p->hash = h;
  p->handle = g_next_handle++;  // unique in the process: a handle never names another pattern
  if (!p->initialized) {
    std::fprintf(stderr, "concord: MUMPS initialization failed, INFO(1) = %d\n", p->mumps.info[0]);
    *error = -1;
    return -1;
  }
  if (stage_layout != nullptr) {
    p->layout = *stage_layout;
    p->riccati = std::make_unique<RiccatiKkt>();
    if (!p->riccati->analyse(*stage_layout, n, nz, irn, jcn)) {
      ++stats_.mumps_only_patterns;
      // A system of another size is Ipopt's restoration phase (its own variables): expected.
      const bool other_size = stage_layout->size() != n;
      if (!warned_ && !other_size) {
        std::fprintf(stderr, "concord: KKT pattern not in stage form (%s): MUMPS factorizes it\n",
                     p->riccati->why());
        warned_ = true;
      }
      p->riccati.reset();
    }
  }
  ++stats_.patterns;
  entries_.push_front(std::move(p));
  if (static_cast<int>(entries_.size()) > capacity_) {
    entries_.pop_back();
    ++stats_.evictions;
  }
  return entries_.front()->handle;
}

int KktFactorCache::factorize(int handle, int n, int nz, const double* values,
                              double pivot_tolerance, int* negative_pivots, int* rank) {
  Pattern* p = find(handle);
  if (p == nullptr || p->mumps.n != n || static_cast<int>(p->irn.size()) != nz) {
    std::fprintf(stderr, "concord: KKT factorization for an unknown pattern %d (n %d, nz %d)\n",
                 handle, n, nz);
    return -1;
  }
  const ScopedTimer timer(&stats_.factorize_seconds);
  *rank = n;
  ++stats_.factorizations;
  if (pivot_tolerance > kInitialPivotTolerance) ++stats_.raised_pivot_tolerance;
  p->riccati_factors = false;
  if (p->riccati) {
    if (pivot_tolerance > kInitialPivotTolerance) {
      ++stats_.riccati_fallbacks;
      stats_.last_fallback = "Ipopt asked for a more stable factorization";
    } else if (p->riccati->factorize(values)) {
      ++stats_.riccati_factorizations;
      p->riccati_factors = true;
      *negative_pivots = p->riccati->negative_eigenvalues();
      return 0;
    } else {
      ++stats_.riccati_fallbacks;
      stats_.last_fallback = p->riccati->why();
    }
  }
  ++stats_.mumps_factorizations;
  DMUMPS_STRUC_C& m = p->mumps;
  m.a = const_cast<double*>(values);  // read during analysis and factorization only
  m.cntl[0] = pivot_tolerance;        // CNTL(1): relative threshold for pivoting
  if (!p->analysed) {
    // The analysis runs at the pattern's first factorization, when values exist: options that
    // look at them (a matching, a scaling) are computed once per pattern too.
    m.job = 1;
    dmumps_c(&m);
    if (m.info[0] < 0) {
      std::fprintf(stderr, "concord: MUMPS analysis failed, INFO(1) = %d, INFO(2) = %d\n",
                   m.info[0], m.info[1]);
      m.a = nullptr;
      return -1;
    }
    p->analysed = true;
    ++stats_.analyses;
  }
  m.job = 2;
  dmumps_c(&m);
  for (int retry = 0; retry < kMaxMemoryRetries && (m.info[0] == -8 || m.info[0] == -9); ++retry) {
    m.icntl[13] *= 2;
    dmumps_c(&m);
  }
  stats_.last_flops = m.rinfog[2];           // RINFOG(3)
  stats_.last_factor_entries = m.infog[8];   // INFOG(9)
  stats_.last_delayed_pivots = m.infog[12];  // INFOG(13)
  m.a = nullptr;
  *negative_pivots = m.infog[11];  // INFOG(12)
  if (m.info[0] == -10) {          // numerically singular: Ipopt regularizes and retries
    *rank = m.info[1];             // INFO(2): the pivots eliminated
    return 3;
  }
  if (m.info[0] < 0) {
    std::fprintf(stderr, "concord: MUMPS factorization failed, INFO(1) = %d, INFO(2) = %d\n",
                 m.info[0], m.info[1]);
    return -1;
  }
  return 0;
}

bool KktFactorCache::solve(int handle, int n, double* rhs) {
  Pattern* p = find(handle);
  if (p == nullptr || p->mumps.n != n) return false;
  const ScopedTimer timer(&stats_.solve_seconds);
  if (p->riccati_factors) {
    p->riccati->solve(rhs);
    return true;
  }
  DMUMPS_STRUC_C& m = p->mumps;
  m.rhs = rhs;
  m.nrhs = 1;
  m.lrhs = m.n;
  m.job = 3;
  dmumps_c(&m);
  m.rhs = nullptr;
  if (m.info[0] < 0) {
    std::fprintf(stderr, "concord: MUMPS solve failed, INFO(1) = %d\n", m.info[0]);
    return false;
  }
  return true;
}

// ---- the MA27 entry points Ipopt's Ma27TSolverInterface calls ----------------------------------
// Ipopt keeps IKEEP from MA27AD to MA27BD and IW from MA27BD to MA27CD: the pattern's handle
// travels in IKEEP[0] and IW[0]. INFO(5), INFO(6) (the workspace Ipopt allocates) are minimal:
// the factors live in the MUMPS instance, not in Ipopt's A and IW arrays.
namespace {

void ma27id(ipfint* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 1e-6;
}

void ma27ad(ipfint* n, ipfint* nz, const ipfint* irn, const ipfint* icn, ipfint* /*iw*/,
            ipfint* /*liw*/, ipfint* ikeep, ipfint* /*iw1*/, ipfint* nsteps, ipfint* /*iflag*/,
            ipfint* /*icntl*/, double* /*cntl*/, ipfint* info, double* ops) {
  std::fill(info, info + 20, 0);
  *nsteps = 1;
  *ops = 0;
  KktFactorCache* cache = KktFactorCache::active();
  if (cache == nullptr) {
    std::fprintf(stderr, "concord: Ipopt called MA27 outside a SubsystemSolver call\n");
    info[0] = -1;
    return;
  }
  int error = 0;
  const int handle = cache->analyse(*n, *nz, irn, icn, &error);
  if (handle < 0) {
    info[0] = error;
    return;
  }
  ikeep[0] = handle;
  info[4] = 1;  // INFO(5): real workspace wanted beyond the values (Ipopt keeps max(nz, this))
  info[5] = 1;  // INFO(6): integer workspace wanted (Ipopt allocates a multiple)
}

void ma27bd(ipfint* n, ipfint* nz, const ipfint* /*irn*/, const ipfint* /*icn*/, double* a,
            ipfint* /*la*/, ipfint* iw, ipfint* liw, ipfint* ikeep, ipfint* /*nsteps*/,
            ipfint* maxfrt, ipfint* /*iw1*/, ipfint* /*icntl*/, double* cntl, ipfint* info) {
  std::fill(info, info + 20, 0);
  *maxfrt = 1;
  KktFactorCache* cache = KktFactorCache::active();
  if (cache == nullptr || *liw < 1) {
    info[0] = -1;
    return;
  }
  int negative = 0, rank = *n;
  info[0] = cache->factorize(ikeep[0], *n, *nz, a, cntl[0], &negative, &rank);
  info[1] = rank;       // INFO(2): the rank when singular (ma27_ignore_singularity uses it)
  info[14] = negative;  // INFO(15): negative eigenvalues, Ipopt's inertia check
  iw[0] = ikeep[0];
}

void ma27cd(ipfint* n, double* /*a*/, ipfint* /*la*/, ipfint* iw, ipfint* /*liw*/, double* /*w*/,
            ipfint* /*maxfrt*/, double* rhs, ipfint* /*iw1*/, ipfint* /*nsteps*/, ipfint* /*icntl*/,
            double* /*cntl*/) {
  KktFactorCache* cache = KktFactorCache::active();
  if (cache == nullptr || !cache->solve(iw[0], *n, rhs)) {
    // MA27CD has no error flag: a NaN step makes every trial point fail to evaluate, so Ipopt
    // ends the call with an error status instead of using a wrong step.
    std::fill(rhs, rhs + *n, std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

void KktFactorCache::register_with_ipopt() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(ma27ad, ma27bd, ma27cd, ma27id); });
}

}  // namespace concord::solver
