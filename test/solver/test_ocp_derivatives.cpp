// The NLP's constraint Jacobian, cost gradient and Gauss-Newton Hessian against central finite
// differences, for the whole quadruped and for its front half with the ADMM terms switched on;
// every cost term's gradient alone (a new term in ocp.costs is tested by being listed); the
// value-only evaluation against the full one; and a re-evaluation (which skips unchanged stages)
// against an evaluation from scratch.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "ocp_fixtures.hpp"
#include "solver/admm_terms.hpp"
#include "solver/warm_start.hpp"

namespace concord::solver {
namespace {

using testing::aliengo_config;
using testing::standing_reference;
using testing::standing_state;

MatrixX dense(int rows, int cols, const std::vector<int>& r, const std::vector<int>& c,
              const VectorX& v) {
  MatrixX m = MatrixX::Zero(rows, cols);
  for (std::size_t i = 0; i < r.size(); ++i) m(r[i], c[i]) += v[i];
  return m;
}

/// A random point near the standing guess, with forces, velocities and torques perturbed.
VectorX random_point(OcpProblem& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  VectorX x = initial_guess(p, {});
  for (int i = 0; i < x.size(); ++i) x[i] += 0.05 * u(rng);
  for (int k = 0; k < p.num_stages(); ++k) {
    for (int i = 0; i < p.num_feet(); ++i) x[p.idx_lambda(k) + 3 * i + 2] += 20 * u(rng);
  }
  return x;
}

struct Case {
  const char* subsystem;
  bool admm;
  const char* config = "aliengo.yaml";
  /// The contact schedule as placeholder forces (ContactEncoding::kConstantStructure), else bounds.
  bool constant_structure = false;
};

config::Config load(const Case& c) {
  return config::load(std::string(CONCORD_CONFIG_DIR) + "/" + c.config);
}

/// The ADMM terms, as the solver adds them, with random inputs in the `admm` cases (else their
/// defaults: the interface wrench pinned, nothing else).
void add_admm(OcpProblem& p, bool random, std::mt19937& rng) {
  AdmmTerms& a = add_admm_terms(p);
  if (!random) return;
  std::uniform_real_distribution<double> u(-1, 1);
  a.rho = 3.0;
  a.sigma = 0.2;
  for (auto& z : a.z) z = Vector6::NullaryExpr([&] { return u(rng); });
  for (auto& y : a.y) y = Vector6::NullaryExpr([&] { return 0.1 * u(rng); });
  for (auto& f : a.wrench) f = Vector6::NullaryExpr([&] { return 20 * u(rng); });
  a.wrench_weight = 0.7;  // a value the finite differences can see
  a.x_prev = random_point(p, rng);
}

/// The variable blocks of stage k that column `col` belongs to, as StageVariables' fields.
bool term_reads(const OcpProblem& p, const StageVariables& reads, int k, int col) {
  const int stage = std::min(col / p.stage_size(), p.num_stages());
  const int local = col - stage * p.stage_size();
  const int nv = p.model().nv, nq = p.model().nq;
  if (stage == k) return local < nv ? reads.v : local < nv + nq ? reads.q : reads.u;
  if (stage == k + 1) return local < nv ? reads.v_next : local < nv + nq ? reads.q_next : false;
  return false;
}

/// Every listed constraint term on its own rows (the battery, as for the cost terms): its
/// Jacobian against the finite differences J_fd, no finite-difference entry outside its declared
/// sparsity, every declared entry among the variables it says it reads, and rows that depend on
/// the variables at all (a term whose Jacobian is zero everywhere would test nothing).
void expect_constraint_terms_match(const OcpProblem& p, const std::vector<int>& jr,
                                   const std::vector<int>& jc, const MatrixX& J,
                                   const MatrixX& J_fd) {
  ASSERT_EQ(p.num_constraint_terms(), static_cast<int>(p.config().ocp.constraints.size()));
  for (int t = 0; t < p.num_constraint_terms(); ++t) {
    const ConstraintTerm& term = p.constraint_term(t);
    SCOPED_TRACE("constraint term " + term.name());
    const int rows = term.rows(p);
    if (rows == 0) continue;  // a family of foot rows in a subsystem without feet (the arm)
    std::vector<int> stage_of_row(static_cast<std::size_t>(p.num_constraints()), -1);
    for (int k = 0; k < p.num_stages(); ++k) {
      for (int r = 0; r < rows; ++r) stage_of_row[p.constraint_row(k, t) + r] = k;
    }
    MatrixX mask = MatrixX::Zero(J.rows(), J.cols());
    int outside_reads = 0;
    for (std::size_t e = 0; e < jr.size(); ++e) {
      const int k = stage_of_row[jr[e]];
      if (k < 0) continue;
      mask(jr[e], jc[e]) = 1;
      if (!term_reads(p, term.reads(), k, jc[e])) ++outside_reads;
    }
    EXPECT_EQ(outside_reads, 0) << "entries on variables the term does not declare it reads";
    double err = 0, outside = 0, largest = 0;
    for (int row = 0; row < J.rows(); ++row) {
      if (stage_of_row[row] < 0) continue;
      for (int c = 0; c < J.cols(); ++c) {
        err = std::max(err, std::abs(J(row, c) - J_fd(row, c)));
        largest = std::max(largest, std::abs(J_fd(row, c)));
        if (mask(row, c) == 0) outside = std::max(outside, std::abs(J_fd(row, c)));
      }
    }
    EXPECT_GT(largest, 0) << "the term's rows depend on nothing";
    EXPECT_LT(err / std::max(1.0, largest), 1e-6) << "Jacobian off by " << err;
    EXPECT_LT(outside, 1e-7) << "a derivative outside the term's declared sparsity";
  }
}

class OcpDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(OcpDerivatives, JacobianAndGradientMatchFiniteDifferences) {
  const auto config = load(GetParam());
  OcpProblem p(config, GetParam().subsystem);
  if (GetParam().constant_structure) p.set_contact_encoding(ContactEncoding::kConstantStructure);
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  p.set_reference(standing_reference(p, {0, 3}, 2, 9));  // FL and RR swing in stages 2..8
  std::mt19937 rng(11);
  add_admm(p, GetParam().admm, rng);
  const int n = p.num_variables(), m = p.num_constraints();
  std::vector<int> jr(p.nnz_jacobian()), jc(p.nnz_jacobian());
  p.jacobian_structure(jr.data(), jc.data());
  const VectorX x = random_point(p, rng);
  p.evaluate(x.data());
  const MatrixX J = dense(m, n, jr, jc, p.jacobian_values());
  const VectorX grad = p.gradient();
  MatrixX J_fd(m, n);
  VectorX grad_fd(n);
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) {
    VectorX xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    p.evaluate(xp.data());
    const VectorX gp = p.constraints();
    const double fp = p.cost();
    p.evaluate(xm.data());
    J_fd.col(i) = (gp - p.constraints()) / (2 * h);
    grad_fd[i] = (fp - p.cost()) / (2 * h);
  }
  const double jac_err =
      (J - J_fd).cwiseAbs().maxCoeff() / std::max(1.0, J_fd.cwiseAbs().maxCoeff());
  EXPECT_LT(jac_err, 1e-6) << "worst Jacobian entry differs by " << jac_err << " (relative)";
  const double grad_err =
      (grad - grad_fd).cwiseAbs().maxCoeff() / std::max(1.0, grad_fd.cwiseAbs().maxCoeff());
  EXPECT_LT(grad_err, 1e-6);
  // Every non-zero of the finite differences lies inside the declared structure.
  MatrixX mask = MatrixX::Zero(m, n);
  for (std::size_t i = 0; i < jr.size(); ++i) mask(jr[i], jc[i]) = 1;
  double outside = 0;
  for (int c = 0; c < n; ++c) {
    for (int r = 0; r < m; ++r) {
      if (mask(r, c) == 0) outside = std::max(outside, std::abs(J_fd(r, c)));
    }
  }
  EXPECT_LT(outside, 1e-7) << "a derivative outside the declared sparsity";
  expect_constraint_terms_match(p, jr, jc, J, J_fd);
}

TEST_P(OcpDerivatives, OrientationErrorGradientAtAnyAttitude) {
  // The trunk's rotation error Log(R_ref^T R) is a proper one at any attitude: its gradient in
  // the quaternion coordinates against central differences, with the reference turned 0.3 rad,
  // 2 rad and pi - 0.05 rad away from the trunk (about a tilted axis). (The gradient w J^T r does
  // not depend on the Jr^-1 in J, since Jr^-T(r) r = r; Jr^-1, which enters the Gauss-Newton
  // Hessian J^T J, is checked against finite differences in test_rbd_lie.)
  const auto config = load(GetParam());
  OcpProblem p(config, GetParam().subsystem);
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  std::mt19937 rng(3);
  const VectorX x = random_point(p, rng);
  for (double angle : {0.3, 2.0, M_PI - 0.05}) {
    std::vector<StageReference> ref = standing_reference(p);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle, Vector3(0.3, -0.5, 0.8).normalized()));
    for (auto& r : ref) r.base_orientation = turn * r.base_orientation;
    p.set_reference(ref);
    p.evaluate(x.data());
    const VectorX grad = p.gradient();
    double worst = 0, scale = 1;
    const double h = 1e-5;  // the cost is O(1e3): smaller steps drown in its rounding
    for (int k = 0; k <= p.num_stages(); ++k) {
      for (int c = 3; c < 7; ++c) {
        const int i = p.idx_q(k) + c;
        VectorX xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        p.evaluate(xp.data());
        const double fp = p.cost();
        p.evaluate(xm.data());
        const double fd = (fp - p.cost()) / (2 * h);
        worst = std::max(worst, std::abs(grad[i] - fd));
        scale = std::max(scale, std::abs(fd));
      }
    }
    EXPECT_LT(worst / scale, 1e-6) << "reference turned by " << angle << " rad";
  }
}

TEST_P(OcpDerivatives, GaussNewtonHessianIsExactWhenResidualsAreLinear) {
  // With every foot in stance the cost residuals are linear in the variables but the rotation
  // error (Log(R_ref^T R), checked by the gradient tests and test_rbd_lie), whose weight is set
  // to 0 here, so the Gauss-Newton Hessian must equal the exact Hessian of the cost.
  // The end-effector residual is nonlinear too: it is left out of the list.
  auto config = load(GetParam());
  auto& costs = config.ocp.costs;
  costs.erase(std::remove_if(costs.begin(), costs.end(),
                             [](const config::CostTermConfig& c) {
                               return c.term == "base_orientation" || c.term == "end_effector";
                             }),
              costs.end());
  OcpProblem p(config, GetParam().subsystem);
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  p.set_reference(standing_reference(p));
  std::mt19937 rng(5);
  add_admm(p, GetParam().admm, rng);
  const VectorX x = random_point(p, rng);
  const int n = p.num_variables();
  std::vector<int> hr(p.nnz_hessian()), hc(p.nnz_hessian());
  p.hessian_structure(hr.data(), hc.data());
  for (std::size_t i = 0; i < hr.size(); ++i) ASSERT_GE(hr[i], hc[i]) << "not lower triangular";
  p.evaluate(x.data());
  MatrixX H = dense(n, n, hr, hc, p.hessian_values());
  H = H.selfadjointView<Eigen::Lower>();
  MatrixX H_fd(n, n);
  const double h = 1e-5;
  for (int i = 0; i < n; ++i) {
    VectorX xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    p.evaluate(xp.data());
    const VectorX gp = p.gradient();
    p.evaluate(xm.data());
    H_fd.col(i) = (gp - p.gradient()) / (2 * h);
  }
  const double err = (H - H_fd).cwiseAbs().maxCoeff() / std::max(1.0, H_fd.cwiseAbs().maxCoeff());
  EXPECT_LT(err, 1e-6);
}

/// The relative max-norm difference between grad, term t's gradient at x, and central differences
/// of the term's own value (value-only evaluations).
double term_gradient_error(OcpProblem& p, int t, const VectorX& x, const VectorX& grad) {
  const int n = p.num_variables();
  VectorX fd(n);
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) {
    VectorX xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    p.evaluate_values(xp.data());
    const double fp = p.term_costs()[t];
    p.evaluate_values(xm.data());
    fd[i] = (fp - p.term_costs()[t]) / (2 * h);
  }
  return (grad - fd).cwiseAbs().maxCoeff() / std::max(1.0, fd.cwiseAbs().maxCoeff());
}

// Each cost term's gradient alone against central differences of its own value, at a point with
// swing feet and, in the admm cases, every ADMM term on; each listed term costs something there.
TEST_P(OcpDerivatives, EveryCostTermMatchesFiniteDifferences) {
  const auto config = load(GetParam());
  OcpProblem p(config, GetParam().subsystem);
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  auto ref = standing_reference(p, {0, 3}, 2, 9);
  for (auto& r : ref) r.end_effector_position += Vector3(0.05, -0.03, 0.02);
  p.set_reference(ref);
  std::mt19937 rng(17);
  add_admm(p, GetParam().admm, rng);
  const VectorX x = random_point(p, rng);
  ASSERT_GE(p.num_cost_terms(), static_cast<int>(config.ocp.costs.size()));
  for (int t = 0; t < p.num_cost_terms(); ++t) {
    const std::string name = p.cost_term(t).name();
    p.derivatives_of_term(t);
    p.evaluate(x.data());
    const VectorX grad = p.gradient();
    const double value = p.term_costs()[t];
    int components = 0;  // e.g. no feet in the arm, no end effector in a half
    for (int k = 0; k <= p.num_stages(); ++k) components += p.cost_term(t).dimension(p, k);
    if (components > 0 && !(name == "admm" && !GetParam().admm)) {
      EXPECT_GT(value, 0) << name;
    }
    const double err = term_gradient_error(p, t, x, grad);
    EXPECT_LT(err, 1e-6) << "term " << name << ": gradient off by " << err << " (relative)";
  }
}

// The end-effector term with world-frame targets (the triangular spiral's: r = p_ee - target,
// the world-aligned frame Jacobian) on some stages and trunk-frame ones on the others, for the
// arm robot's whole problem and its arm subsystem (whose trunk is its own copy), against central
// differences of its own value.
TEST(OcpDerivativesEndEffector, WorldFrameTargetMatchesFiniteDifferences) {
  for (const char* subsystem : {"whole", "arm"}) {
    const auto config = testing::aliengo_z1_config();
    OcpProblem p(config, subsystem);
    VectorX q, v;
    standing_state(p, q, v);
    p.set_initial_state(q, v);
    auto ref = standing_reference(p, {0, 3}, 2, 9);
    for (int k = 0; k <= p.num_stages(); ++k) {
      if (k % 3 == 2) continue;  // trunk frame, as before
      ref[k].end_effector_frame = control::EndEffectorFrame::kWorld;
      ref[k].end_effector_position =
          Vector3(0.45, 0, 0.3748 + 0.30) + 0.01 * k * Vector3(0.2, -0.5, 0.7);
    }
    p.set_reference(ref);
    std::mt19937 rng(31);
    add_admm(p, std::string(subsystem) == "arm", rng);
    const VectorX x = random_point(p, rng);
    int t = 0;
    while (t < p.num_cost_terms() && p.cost_term(t).name() != "end_effector") ++t;
    ASSERT_LT(t, p.num_cost_terms()) << subsystem;
    p.derivatives_of_term(t);
    p.evaluate(x.data());
    const VectorX grad = p.gradient();
    const double value = p.term_costs()[t];
    EXPECT_GT(value, 0) << subsystem;
    // The world residual differs from the trunk one: the same point with every stage in the
    // trunk frame costs something else.
    auto trunk = standing_reference(p, {0, 3}, 2, 9);
    for (int k = 0; k <= p.num_stages(); ++k)
      trunk[k].end_effector_position = ref[k].end_effector_position;
    OcpProblem other(config, subsystem);
    other.set_initial_state(q, v);
    other.set_reference(trunk);
    std::mt19937 same(31);
    add_admm(other, std::string(subsystem) == "arm", same);
    other.evaluate_values(x.data());
    EXPECT_GT(std::abs(other.term_costs()[t] - value), 1e-6 * value) << subsystem;
    const double err = term_gradient_error(p, t, x, grad);
    EXPECT_LT(err, 1e-6) << subsystem << ": gradient off by " << err << " (relative)";
  }
}

// The value-only evaluation (Ipopt's trial points) gives the full evaluation's cost and
// constraints, from scratch and after a full evaluation at another point.
TEST_P(OcpDerivatives, ValuesAloneMatchTheFullEvaluation) {
  const auto config = load(GetParam());
  OcpProblem full(config, GetParam().subsystem), values(config, GetParam().subsystem);
  VectorX q, v;
  standing_state(full, q, v);
  const auto ref = standing_reference(full, {0, 3}, 2, 9);
  std::mt19937 rng(23);
  for (OcpProblem* p : {&full, &values}) {
    p->set_initial_state(q, v);
    p->set_reference(ref);
    std::mt19937 same(29);
    add_admm(*p, GetParam().admm, same);
  }
  for (int trial = 0; trial < 3; ++trial) {
    const VectorX x = random_point(full, rng);
    full.evaluate(x.data());
    values.evaluate_values(x.data());
    const double scale = std::max(1.0, full.constraints().cwiseAbs().maxCoeff());
    EXPECT_NEAR(values.cost(), full.cost(), 1e-12 * std::max(1.0, std::abs(full.cost())));
    EXPECT_LT((values.constraints() - full.constraints()).cwiseAbs().maxCoeff() / scale, 1e-12);
    values.evaluate(x.data());  // and the derivatives after values at the same point
    EXPECT_EQ(values.jacobian_values(), full.jacobian_values());
    EXPECT_EQ(values.gradient(), full.gradient());
  }
}

// evaluate() recomputes only the stages whose variables changed since the last evaluation: after
// changing one stage's variables, every output equals that of a problem evaluated from scratch.
TEST_P(OcpDerivatives, ReevaluationMatchesAFreshEvaluation) {
  const auto config = load(GetParam());
  OcpProblem p(config, GetParam().subsystem);
  VectorX q, v;
  standing_state(p, q, v);
  const auto ref = standing_reference(p, {0, 3}, 2, 9);
  p.set_initial_state(q, v);
  p.set_reference(ref);
  std::mt19937 rng(5), admm_rng(7);
  add_admm(p, GetParam().admm, admm_rng);
  VectorX x = random_point(p, rng);
  p.evaluate(x.data());
  for (int k : {0, 4, p.num_stages()}) {  // first, middle and terminal stage
    x[p.idx_q(k) + 2] += 0.01;
    x[p.idx_v(k) + 7] -= 0.02;
    p.evaluate(x.data());
    OcpProblem fresh(config, GetParam().subsystem);
    fresh.set_initial_state(q, v);
    fresh.set_reference(ref);
    std::mt19937 fresh_rng(7);
    add_admm(fresh, GetParam().admm, fresh_rng);
    fresh.evaluate(x.data());
    EXPECT_EQ(p.cost(), fresh.cost()) << "stage " << k;
    EXPECT_EQ(p.gradient(), fresh.gradient()) << "stage " << k;
    EXPECT_EQ(p.constraints(), fresh.constraints()) << "stage " << k;
    EXPECT_EQ(p.jacobian_values(), fresh.jacobian_values()) << "stage " << k;
    EXPECT_EQ(p.hessian_values(), fresh.hessian_values()) << "stage " << k;
  }
}

// Each listed constraint term under both contact encodings: with kConstantStructure a row's kind
// (an equality, or an inequality with the same finite sides) does not depend on the contacts, so
// Ipopt's problem keeps its structure (the lean call needs that); with kBounds a swing foot's
// friction and no-slip rows are free. Two schedules: every foot in stance, and FL and RR swinging.
TEST_P(OcpDerivatives, ConstraintTermsKeepTheirKindUnderTheConstantEncoding) {
  const auto config = load(GetParam());
  OcpProblem p(config, GetParam().subsystem);
  VectorX q, v;
  standing_state(p, q, v);
  p.set_initial_state(q, v);
  for (const auto encoding : {ContactEncoding::kBounds, ContactEncoding::kConstantStructure}) {
    p.set_contact_encoding(encoding);
    std::vector<VectorX> lower, upper;
    for (const bool swing : {false, true}) {
      p.set_reference(
          standing_reference(p, swing ? std::vector<int>{0, 3} : std::vector<int>{}, 2, 9));
      VectorX xl(p.num_variables()), xu(p.num_variables()), gl(p.num_constraints()),
          gu(p.num_constraints());
      p.bounds(xl.data(), xu.data(), gl.data(), gu.data());
      lower.push_back(gl);
      upper.push_back(gu);
    }
    const auto kind = [](double l, double u) {
      return l == u ? 0 : 1 + (l > -1e19 ? 1 : 0) + (u < 1e19 ? 2 : 0);
    };
    for (int t = 0; t < p.num_constraint_terms(); ++t) {
      int changed = 0;
      for (int k = 0; k < p.num_stages(); ++k) {
        for (int r = 0; r < p.constraint_term(t).rows(p); ++r) {
          const int row = p.constraint_row(k, t) + r;
          changed += kind(lower[0][row], upper[0][row]) != kind(lower[1][row], upper[1][row]);
        }
      }
      const std::string name = p.constraint_term(t).name();
      if (encoding == ContactEncoding::kConstantStructure) {
        EXPECT_EQ(changed, 0) << name << ": rows change kind with the contacts";
      } else if (p.num_feet() > 0 && (name == "friction_cone" || name == "no_slip")) {
        EXPECT_GT(changed, 0) << name << ": a swing foot's rows should be free";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Subsystems, OcpDerivatives,
                         ::testing::Values(Case{"whole", false}, Case{"front", true},
                                           Case{"whole", false, "aliengo_z1.yaml"},
                                           Case{"arm", true, "aliengo_z1.yaml"},
                                           Case{"whole", false, "aliengo.yaml", true},
                                           Case{"front", true, "aliengo.yaml", true},
                                           // with the foot_height constraint's rows
                                           Case{"whole", false, "aliengo_two_foot.yaml", true},
                                           Case{"hind", true, "aliengo_two_foot.yaml", true}),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           const std::string file = param.param.config;
                           return file.substr(0, file.find('.')) + "_" + param.param.subsystem +
                                  (param.param.admm ? "_admm" : "") +
                                  (param.param.constant_structure ? "_constant_structure" : "");
                         });

// The paper's counts (x plus u); a subsystem with an interface has its wrench F (6) on top.
TEST(OcpSizes, StageSizesMatchThePaper) {
  const auto config = aliengo_config();
  EXPECT_EQ(OcpProblem(config, "whole").stage_size(), 61);
  EXPECT_FALSE(OcpProblem(config, "whole").has_interface());
  EXPECT_EQ(OcpProblem(config, "front").stage_size(), 37 + 6);
  EXPECT_EQ(OcpProblem(config, "hind").stage_size(), 37 + 6);
  const auto arm = config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo_z1.yaml");
  EXPECT_EQ(OcpProblem(arm, "whole").stage_size(), 79);
  EXPECT_EQ(OcpProblem(arm, "arm").stage_size(), 31 + 6);
  EXPECT_EQ(OcpProblem(arm, "front").stage_size(), 37 + 6);
}

}  // namespace
}  // namespace concord::solver
