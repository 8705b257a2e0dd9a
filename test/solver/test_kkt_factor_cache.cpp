// The KKT factor cache: MUMPS behind Ipopt's MA27 slot with the analysis kept per pattern. It must
// solve indefinite systems with the right inertia, reuse an analysis only for an identical pattern,
// and leave Ipopt's iterates where Ipopt's own MUMPS interface puts them.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <string>

#include "ocp_fixtures.hpp"
#include "solver/ipopt_solver.hpp"
#include "solver/kkt_factor_cache.hpp"

namespace concord::solver {
namespace {

// A 3 x 3 KKT matrix [H A^T; A 0] with H = diag(2, 1), A = [1 1]: lower triangle, 1-based.
const int kIrn[] = {1, 2, 3, 3};
const int kJcn[] = {1, 2, 1, 2};
const double kValues[] = {2.0, 1.0, 1.0, 1.0};

TEST(KktFactorCache, SolvesAnIndefiniteSystemAndCountsItsNegativePivots) {
  KktFactorCache cache;
  int error = 0;
  const int h = cache.analyse(3, 4, kIrn, kJcn, &error);
  ASSERT_GT(h, 0);
  int negative = -1, rank = 0;
  ASSERT_EQ(cache.factorize(h, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  EXPECT_EQ(negative, 1);  // one constraint: one negative eigenvalue
  Eigen::Matrix3d K;
  K << 2, 0, 1, 0, 1, 1, 1, 1, 0;
  const Eigen::Vector3d b(1, 2, 3);
  Eigen::Vector3d x = b;
  ASSERT_TRUE(cache.solve(h, 3, x.data()));
  EXPECT_LT((K * x - b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(KktFactorCache, ReusesTheAnalysisOnlyForTheSamePattern) {
  KktFactorCache cache(2);
  int error = 0, negative = 0, rank = 0;
  const int a = cache.analyse(3, 4, kIrn, kJcn, &error);
  ASSERT_EQ(cache.factorize(a, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  EXPECT_EQ(cache.analyse(3, 4, kIrn, kJcn, &error), a);
  ASSERT_EQ(cache.factorize(a, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  EXPECT_EQ(cache.stats().analyses, 1);
  const int other_jcn[] = {1, 2, 2, 1};  // same rows, the coupling entries swapped
  const int b = cache.analyse(3, 4, kIrn, other_jcn, &error);
  EXPECT_NE(b, a);
  ASSERT_EQ(cache.factorize(b, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  EXPECT_EQ(cache.stats().analyses, 2);
  EXPECT_EQ(cache.stats().reuses, 1);
  // A third pattern evicts the least recently used one (a).
  const int diag_irn[] = {1, 2, 3}, diag_jcn[] = {1, 2, 3};
  cache.analyse(3, 3, diag_irn, diag_jcn, &error);
  EXPECT_EQ(cache.stats().evictions, 1);
  EXPECT_EQ(cache.size(), 2);
  EXPECT_LT(cache.factorize(a, 3, 4, kValues, 1e-6, &negative, &rank),
            0);                                               // gone: an error, not a crash
  const int again = cache.analyse(3, 4, kIrn, kJcn, &error);  // a new entry, analysed again
  EXPECT_NE(again, a);
  ASSERT_EQ(cache.factorize(again, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  EXPECT_EQ(cache.stats().analyses, 3);
}

TEST(KktFactorCache, ReportsASingularMatrix) {
  KktFactorCache cache;
  int error = 0;
  const int h = cache.analyse(3, 4, kIrn, kJcn, &error);
  const double singular[] = {0.0, 0.0, 0.0, 0.0};
  int negative = 0, rank = 0;
  EXPECT_EQ(cache.factorize(h, 3, 4, singular, 1e-6, &negative, &rank),
            3);  // MA27's "rank deficient"
  EXPECT_LT(rank, 3);
}

TEST(KktFactorCache, RefusesAWrongSizeAnUnknownHandleAndUnsupportedOptions) {
  KktFactorCache cache;
  int error = 0, negative = 0, rank = 0;
  const int h = cache.analyse(3, 4, kIrn, kJcn, &error);
  EXPECT_LT(cache.factorize(h, 4, 4, kValues, 1e-6, &negative, &rank),
            0);  // n is not the pattern's
  EXPECT_LT(cache.factorize(h, 3, 3, kValues, 1e-6, &negative, &rank), 0);  // nor is nz
  ASSERT_EQ(cache.factorize(h, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  double rhs[4] = {1, 2, 3, 4};
  EXPECT_FALSE(cache.solve(h, 4, rhs));
  KktFactorCache other;  // handles are unique in the process: h is not the other cache's
  EXPECT_LT(other.factorize(h, 3, 4, kValues, 1e-6, &negative, &rank), 0);
  EXPECT_THROW(KktFactorCache(8, {{18, 1}}), std::invalid_argument);  // distributed input
  EXPECT_NO_THROW(KktFactorCache(8, {{7, 2}, {14, 50}}));
}

// Runs `calls` one-iteration warm calls of both solvers on the same problem, the contacts changing
// from call to call (a trot, every third call standing), and records the largest relative
// deviation of a's iterate from b's in *worst (each call must stay under 1e-7).
void compare_iterates(OcpProblem& problem, SubsystemSolver& a, SubsystemSolver& b, int calls,
                      double* worst) {
  const auto stand = testing::standing_reference(problem);
  const auto trot = testing::standing_reference(problem, {0, 3}, 4, 9);
  *worst = 0;
  for (int call = 0; call < calls; ++call) {
    problem.set_reference(call % 3 == 2 ? stand : trot);
    const SolveResult ra = a.solve();
    const SolveResult rb = b.solve();
    ASSERT_TRUE(ra.usable) << ra.status_text;
    ASSERT_TRUE(rb.usable) << rb.status_text;
    const double scale = 1.0 + b.x().cwiseAbs().maxCoeff();
    const double deviation = (a.x() - b.x()).cwiseAbs().maxCoeff() / scale;
    ASSERT_LT(deviation, 1e-7) << problem.subsystem().name << ", call " << call;
    *worst = std::max(*worst, deviation);
  }
}

// One-iteration warm calls while the contact pattern changes from call to call: the cached solver
// analyses each pattern once and reproduces the iterates of Ipopt's own MUMPS interface (to
// rounding: the two order the KKT matrix differently).
TEST(KktFactorCache, IpoptIteratesMatchIpoptsOwnMumpsInterface) {
  const config::Config config = testing::aliengo_config();
  OcpProblem problem(config, "whole");
  VectorX q, v;
  testing::standing_state(problem, q, v);
  problem.set_initial_state(q, v);
  SolverOptions cached_options, ipopt_options;
  cached_options.linear_solver = "mumps-cached";
  ipopt_options.linear_solver = "mumps";
  // The bounds encoding, whose KKT pattern follows the contacts (ReOptimizeTNLP: the lean call
  // needs the constant structure, test_lean_ipopt).
  cached_options.ipopt_call = ipopt_options.ipopt_call = "stock";
  SubsystemSolver cached(problem, cached_options), reference(problem, ipopt_options);
  const int calls = 24;
  double worst = 0;
  compare_iterates(problem, cached, reference, calls, &worst);
  if (HasFatalFailure()) return;
  std::printf("largest relative deviation of the iterates over %d calls: %.1e\n", calls, worst);
  const auto& s = cached.kkt_cache_stats();
  EXPECT_EQ(s.analyses, 2);  // the two contact patterns
  EXPECT_EQ(s.patterns, 2);
  EXPECT_EQ(s.analyses + s.reuses, calls);
  EXPECT_GE(s.factorizations, calls);
  EXPECT_EQ(reference.kkt_cache_stats().factorizations, 0);
}

// The Riccati recursion against MUMPS on the same Ipopt calls, contacts changing from call to call.
// by_recursion: whether the recursion should factorize every system, or hand every one to MUMPS.
void expect_riccati_matches_mumps(const config::Config& config, const std::string& subsystem,
                                  bool by_recursion) {
  OcpProblem problem(config, subsystem);
  VectorX q, v;
  testing::standing_state(problem, q, v);
  problem.set_initial_state(q, v);
  if (problem.has_interface()) {                // the ADMM terms of a subsystem
    AdmmTerms& admm = add_admm_terms(problem);  // the solvers below share them
    admm.rho = 10;
    admm.sigma = 1e-2;
    for (auto& z : admm.z) z << 0.2, 0, 0, 0, 0, 0;
  }
  SolverOptions riccati_options, mumps_options;
  riccati_options.linear_solver = "riccati";
  mumps_options.linear_solver = "mumps-cached";
  riccati_options.ipopt_call = mumps_options.ipopt_call = "stock";  // the bounds encoding
  SubsystemSolver riccati(problem, riccati_options), mumps(problem, mumps_options);
  const int calls = 24;
  double worst = 0;
  compare_iterates(problem, riccati, mumps, calls, &worst);
  if (::testing::Test::HasFatalFailure()) return;
  const auto& s = riccati.kkt_cache_stats();
  std::printf("%s: largest relative deviation over %d calls %.1e; %s\n", subsystem.c_str(), calls,
              worst, kkt_summary(s).c_str());
  if (by_recursion) {
    EXPECT_EQ(s.riccati_factorizations, s.factorizations);
    EXPECT_EQ(s.mumps_factorizations, 0);
    EXPECT_GE(s.riccati_factorizations, calls);  // every call's step came from the recursion
  } else {
    EXPECT_EQ(s.riccati_fallbacks, s.factorizations);
    EXPECT_EQ(s.mumps_factorizations, s.factorizations);
    EXPECT_STREQ(s.last_fallback, "a singular transition Jacobian");
  }
  EXPECT_EQ(mumps.kkt_cache_stats().riccati_factorizations, 0);
}

TEST(RiccatiKkt, IpoptIteratesMatchMumpsForTheWholeRobot) {
  expect_riccati_matches_mumps(testing::aliengo_config(), "whole", true);
}
TEST(RiccatiKkt, IpoptIteratesMatchMumpsForTheFrontHalf) {
  expect_riccati_matches_mumps(testing::aliengo_config(), "front", true);
}
TEST(RiccatiKkt, IpoptIteratesMatchMumpsForTheArm) {
  expect_riccati_matches_mumps(testing::aliengo_z1_config(), "arm", true);
}
// Without a trunk share the arm's mass matrix is singular (a base rotation about joint 1's axis
// undone by joint 1 moves no mass): the recursion refuses, and MUMPS solves every system.
TEST(RiccatiKkt, HandsASingularTransitionToMumps) {
  config::Config config = testing::aliengo_z1_config();
  for (auto& sub : config.subsystems) {
    if (sub.name == "arm") sub.base_share = 0.0;
  }
  expect_riccati_matches_mumps(config, "arm", false);
}

TEST(KktFactorCache, UnknownLinearSolverIsAClearError) {
  const config::Config config = testing::aliengo_config();
  OcpProblem problem(config, "whole");
  SolverOptions o;
  o.linear_solver = "ma57";
  EXPECT_THROW(SubsystemSolver(problem, o), std::runtime_error);
}

}  // namespace
}  // namespace concord::solver
