// The constant-structure contact encoding (ContactEncoding::kConstantStructure, ocp.hpp) and the
// lean Ipopt call on it (solver/lean_ipopt.hpp): the encoding's derivatives and its unchanging
// structure, and the lean call giving ReOptimizeTNLP's iterate on the same problem, call for call,
// over contact switches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "ocp_fixtures.hpp"
#include "solver/ipopt_solver.hpp"
#include "solver/warm_start.hpp"

namespace concord::solver {
namespace {

/// The reference of call `call` of a chain: the FL/RR pair swinging over a window that moves
/// with the call, every fourth call the FR/RL pair, every fifth all feet in stance.
std::vector<StageReference> chain_reference(const OcpProblem& p, int call) {
  if (call % 5 == 4) return testing::standing_reference(p);
  const int from = 1 + call % 4;
  if (call % 4 == 3) return testing::standing_reference(p, {1, 2}, from, from + 6);
  return testing::standing_reference(p, {0, 3}, from, from + 6);
}

double relative_difference(const VectorX& a, const VectorX& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

// A swing foot's placeholder (its derivatives: test_ocp_derivatives, the constant_structure
// cases): its no-slip rows are force - placeholder_force, and its force does not enter the
// dynamics.
TEST(ConstantStructure, APlaceholderIsHeldByItsRowsAndIsNoForce) {
  const config::Config config = testing::aliengo_config();
  OcpProblem p(config, "front");
  p.set_contact_encoding(ContactEncoding::kConstantStructure);
  VectorX q, v;
  testing::standing_state(p, q, v);
  p.set_initial_state(q, v);
  p.set_reference(testing::standing_reference(p, {0}, 2, 7));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  VectorX x = initial_guess(p, {});
  for (int i = 0; i < x.size(); ++i) x[i] += 0.02 * u(rng);
  for (int k = 0; k < p.num_stages(); ++k) {
    for (int i = 0; i < p.num_feet(); ++i) x[p.idx_lambda(k) + 3 * i + 2] += 60 + 20 * u(rng);
  }
  p.evaluate(x.data());
  const int k = 3, foot = 0;  // FL swings over stages 2..6
  ASSERT_FALSE(p.stance(k, foot));
  const Vector3 l = x.segment<3>(p.idx_lambda(k));
  EXPECT_LT((p.constraints().segment<3>(p.no_slip_row(k, foot)) - (l - p.placeholder_force(k)))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  VectorX x2 = x;
  x2.segment<3>(p.idx_lambda(k)) += Vector3(10, -5, 30);
  const VectorX g1 = p.constraints();
  p.evaluate_values(x2.data());
  EXPECT_EQ((p.constraints() - g1).segment(p.constraint_offset(k), p.num_dynamics_rows()).norm(),
            0.0);
}

// Ipopt's structure does not follow the contacts: the same variables fixed (x_0), the same rows
// equalities, the same bounds finite, whatever the swing feet.
TEST(ConstantStructure, StructureIsTheSameForEveryContactPattern) {
  const config::Config config = testing::aliengo_config();
  OcpProblem p(config, "whole");
  p.set_contact_encoding(ContactEncoding::kConstantStructure);
  const int n = p.num_variables(), m = p.num_constraints();
  auto shape = [&](int call) {
    p.set_reference(chain_reference(p, call));
    std::vector<double> xl(n), xu(n), gl(m), gu(m);
    p.bounds(xl.data(), xu.data(), gl.data(), gu.data());
    std::vector<int> s;
    for (int i = 0; i < n; ++i)
      s.push_back((xl[i] == xu[i]) + 2 * (xl[i] > -1e19) + 4 * (xu[i] < 1e19));
    for (int j = 0; j < m; ++j)
      s.push_back((gl[j] == gu[j]) + 2 * (gl[j] > -1e19) + 4 * (gu[j] < 1e19));
    return s;
  };
  const auto first = shape(0);
  const KktStageLayout layout = kkt_stage_layout(p);
  for (int call = 1; call < 10; ++call) {
    EXPECT_EQ(shape(call), first) << "call " << call;
    EXPECT_TRUE(kkt_stage_layout(p) == layout) << "call " << call;
  }
  p.set_contact_encoding(ContactEncoding::kBounds);  // the stock encoding does follow them
  const auto bounds_first = shape(0);
  EXPECT_NE(shape(1), bounds_first);
}

// Both encodings have the same optimum: solved to convergence from cold, the same motion, torques
// and stance forces (a swing foot's placeholder read as no force).
TEST(ConstantStructure, SameSolutionAsTheBoundsEncoding) {
  const config::Config config = testing::aliengo_config();
  std::vector<VectorX> solutions;
  for (const char* encoding : {"bounds", "constant"}) {
    OcpProblem p(config, "whole");
    VectorX q, v;
    testing::standing_state(p, q, v);
    v[0] = 0.2;
    p.set_initial_state(q, v);
    p.set_reference(testing::standing_reference(p, {0, 3}, 3, 9));
    SolverOptions o;
    o.max_iterations = 300;
    o.ipopt_call = "stock";
    o.contact_encoding = encoding;
    SubsystemSolver s(p, o);
    const SolveResult r = s.solve();
    ASSERT_EQ(r.status_text, "Solve_Succeeded") << encoding;
    VectorX x = s.x();
    if (p.contact_encoding() == ContactEncoding::kConstantStructure) {  // FL swings at stage 4
      EXPECT_NEAR(x[p.idx_lambda(4) + 2], p.placeholder_force(4).z(), 1e-6);
    }
    for (int k = 0; k < p.num_stages(); ++k) {
      for (int i = 0; i < p.num_feet(); ++i) {
        if (!p.stance(k, i)) x.segment<3>(p.idx_lambda(k) + 3 * i).setZero();
      }
    }
    solutions.push_back(x);
  }
  const double d = relative_difference(solutions[1], solutions[0]);
  std::printf("constant against bounds encoding, converged: relative max-norm difference %.1e\n",
              d);
  EXPECT_LT(d, 1e-6);
}

// The lean call against ReOptimizeTNLP with the same options on the same problem: each call from
// the same warm start (the stock solver's last iterate, multipliers included), contacts changing
// from call to call, one call of several iterations in the chain.
void expect_lean_matches_stock(const config::Config& config, const std::string& subsystem,
                               const std::string& linear_solver) {
  if (!lean_ipopt_available()) GTEST_SKIP() << "this build has no lean Ipopt call";
  OcpProblem problem(config, subsystem);
  VectorX q, v;
  testing::standing_state(problem, q, v);
  problem.set_initial_state(q, v);
  if (problem.has_interface()) {
    AdmmTerms& admm = add_admm_terms(problem);  // shared by both solvers
    admm.rho = 10;
    admm.sigma = 1e-2;
    for (auto& z : admm.z) z << 0.2, 0, 0, 0, 0, 0;
  }
  SolverOptions lean_options, stock_options;
  lean_options.linear_solver = stock_options.linear_solver = linear_solver;
  lean_options.ipopt_call = "lean";
  stock_options.ipopt_call = "stock";
  stock_options.contact_encoding = "constant";
  SubsystemSolver lean(problem, lean_options), stock(problem, stock_options);
  ASSERT_NE(lean.lean_call(), nullptr);
  ASSERT_EQ(stock.lean_call(), nullptr);
  const int calls = 24;
  double worst_x = 0, worst_multipliers = 0;
  for (int call = 0; call < calls; ++call) {
    problem.set_reference(chain_reference(problem, call));
    const int iterations = call == 9 ? 4 : 1;
    lean.set_max_iterations(iterations);
    stock.set_max_iterations(iterations);
    if (call > 0) lean.warm_start_from(stock);
    const SolveResult rs = stock.solve();
    const SolveResult rl = lean.solve();
    ASSERT_TRUE(rs.usable) << rs.status_text;
    ASSERT_EQ(rl.status, rs.status) << rl.status_text << " / " << rs.status_text;
    ASSERT_EQ(rl.iterations, rs.iterations);
    const double dx = relative_difference(lean.x(), stock.x());
    const double dl =
        relative_difference(lean.constraint_multipliers(), stock.constraint_multipliers());
    EXPECT_LE(dx, 1e-9) << subsystem << ", call " << call;
    EXPECT_LE(dl, 1e-9) << subsystem << ", call " << call;
    worst_x = std::max(worst_x, dx);
    worst_multipliers = std::max(worst_multipliers, dl);
  }
  std::printf(
      "%s, %s: largest relative max-norm difference over %d calls: x %.1e, multipliers "
      "%.1e; %ld full initializations, %ld lean calls\n",
      subsystem.c_str(), linear_solver.c_str(), calls, worst_x, worst_multipliers,
      lean.lean_call()->full_initializations(), lean.lean_call()->lean_calls());
  // Only the cold first call and the switch to warm calls initialize everything (a change of
  // max_iter is per-call state).
  EXPECT_EQ(lean.lean_call()->full_initializations(), 2);
  EXPECT_EQ(lean.lean_call()->lean_calls(), calls - 2);
}

TEST(LeanIpopt, SameIterateAsReOptimizeTnlpForTheWholeRobot) {
  expect_lean_matches_stock(testing::aliengo_config(), "whole", "riccati");
}
TEST(LeanIpopt, SameIterateAsReOptimizeTnlpForTheFrontHalf) {
  expect_lean_matches_stock(testing::aliengo_config(), "front", "riccati");
}
TEST(LeanIpopt, SameIterateAsReOptimizeTnlpForTheArm) {
  expect_lean_matches_stock(testing::aliengo_z1_config(), "arm", "riccati");
}
TEST(LeanIpopt, SameIterateAsReOptimizeTnlpWithCachedMumps) {
  expect_lean_matches_stock(testing::aliengo_config(), "front", "mumps-cached");
}

TEST(LeanIpopt, OptionsItCannotTakeAreClearErrors) {
  const config::Config config = testing::aliengo_config();
  OcpProblem problem(config, "front");
  SolverOptions o;
  o.ipopt_call = "lean";
  o.contact_encoding = "bounds";
  EXPECT_THROW(SubsystemSolver(problem, o), std::invalid_argument);
  o.contact_encoding = "constant";
  o.linear_solver = "mumps";
  EXPECT_THROW(SubsystemSolver(problem, o), std::invalid_argument);
  o.linear_solver = "riccati";
  o.ipopt_call = "fast";
  EXPECT_THROW(SubsystemSolver(problem, o), std::invalid_argument);
  // The default: lean where the build has it.
  EXPECT_EQ(resolved(SolverOptions{}).ipopt_call, lean_ipopt_available() ? "lean" : "stock");
  EXPECT_EQ(resolved(SolverOptions{}).contact_encoding,
            lean_ipopt_available() ? "constant" : "bounds");
  if (lean_ipopt_available()) {
    o.ipopt_call = "lean";
    o.mu_strategy = "adaptive";
    EXPECT_THROW(SubsystemSolver(problem, o), std::invalid_argument);
  }
}

}  // namespace
}  // namespace concord::solver
