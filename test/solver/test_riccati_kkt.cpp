// The Riccati recursion on a small synthetic chain in Ipopt's augmented-system layout, against a
// dense solve and a dense eigenvalue count: every block kind it handles (transition rows with a
// trailing diagonal block, path rows, inequality rows on the controls and rows spanning two stages
// with a nonzero slack weight, duplicate triplets, explicit zeros), and the cases it must refuse.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <vector>

#include "solver/riccati_kkt.hpp"

namespace concord::solver {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// N = 3 stages, state of 3 (2 "velocities" with a mass matrix, 1 "configuration" integrated), 2
// controls per stage k < N, x_0 fixed (removed). Per stage k < N: 3 transition rows, 1 path row
// on (x_k, u_k, x_{k+1}), 2 inequality rows: one on u_k, one spanning u_k / x_k and x_{k+1}.
struct Chain {
  static constexpr int N = 3, nx = 3, nu = 2;
  KktStageLayout layout;
  std::vector<std::vector<int>> x_of, u_of;  // Ipopt rows of each stage's states and controls
  int nxt = 0, nc = 0, nd = 0, n = 0;
  MatrixXd K;
  std::vector<int> irn, jcn;
  std::vector<double> values;

  explicit Chain(unsigned seed, double slack_weight_of_spanning_rows = 0.3,
                 double control_curvature = 1.0, int path_rows = 1) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    layout.num_stages = N;
    layout.state_size = nx;
    x_of.resize(N + 1);
    u_of.resize(N + 1);
    for (int k = 0; k <= N; ++k) {
      if (k > 0) {
        for (int i = 0; i < nx; ++i) {
          x_of[k].push_back(nxt++);
          layout.x_stage.push_back(k);
          layout.x_state.push_back(i);
        }
      }
      if (k < N) {
        for (int i = 0; i < nu; ++i) {
          u_of[k].push_back(nxt++);
          layout.x_stage.push_back(k);
          layout.x_state.push_back(-1);
        }
      }
    }
    for (int k = 0; k < N; ++k) {
      for (int t = 0; t < nx; ++t) {
        layout.c_stage.push_back(k);
        layout.c_transition.push_back(t);
      }
      for (int p = 0; p < path_rows; ++p) {
        layout.c_stage.push_back(k);
        layout.c_transition.push_back(-1);
      }
      layout.d_stage.push_back(k);
      layout.d_stage.push_back(k);
    }
    nc = static_cast<int>(layout.c_stage.size());
    nd = static_cast<int>(layout.d_stage.size());
    n = nxt + nc + 2 * nd;
    K.setZero(n, n);
    const int off_s = nxt, off_c = nxt + nd, off_d = nxt + nd + nc;
    auto sym = [&](int r, int c, double v) {
      K(r, c) += v;
      if (r != c) K(c, r) += v;
    };
    // Hessian: a dense positive semidefinite block per stage plus a positive diagonal (D_x).
    for (int k = 0; k <= N; ++k) {
      std::vector<int> vars = x_of[k];
      vars.insert(vars.end(), u_of[k].begin(), u_of[k].end());
      const int m = static_cast<int>(vars.size());
      MatrixXd R = MatrixXd::NullaryExpr(m, m, [&] { return u(rng); });
      const MatrixXd H = R * R.transpose();
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j <= i; ++j) sym(vars[i], vars[j], H(i, j));
        const bool control = i >= static_cast<int>(x_of[k].size());
        sym(vars[i], vars[i], control ? control_curvature : 0.5);  // D_x (a duplicate entry)
      }
    }
    int c = 0, d = 0;
    for (int k = 0; k < N; ++k) {
      // Transition rows: E = [M 0; X 1] in x_{k+1}, dense in x_k and u_k.
      MatrixXd Mr = MatrixXd::NullaryExpr(2, 2, [&] { return u(rng); });
      const MatrixXd M = Mr * Mr.transpose() + MatrixXd::Identity(2, 2);
      for (int t = 0; t < nx; ++t, ++c) {
        const int row = off_c + c;
        for (int j = 0; j < nx; ++j) {
          double e = 0;
          if (t < 2 && j < 2) e = M(t, j);
          if (t == 2 && j < 2) e = u(rng);
          if (t == 2 && j == 2) e = 1.0;
          if (e != 0) sym(row, x_of[k + 1][j], e);
        }
        for (int j : x_of[k]) sym(row, j, u(rng));
        for (int j : u_of[k]) sym(row, j, u(rng));
      }
      // Path rows on x_k, u_k and x_{k+1}.
      for (int p = 0; p < path_rows; ++p) {
        const int row = off_c + c++;
        for (int j : x_of[k]) sym(row, j, u(rng));
        sym(row, u_of[k][0], 1.0 + u(rng) * 0.5);
        sym(row, x_of[k + 1][0], u(rng));
      }
      // Inequality rows: [D_s -1; -1 -delta_d] with their Jacobian rows.
      for (int r = 0; r < 2; ++r, ++d) {
        const int srow = off_s + d, yrow = off_d + d;
        const double ds = (r == 0) ? 2.0 + u(rng) : slack_weight_of_spanning_rows;
        sym(srow, srow, ds);
        sym(yrow, srow, -1.0);
        sym(yrow, yrow, r == 0 ? -1e-8 : 0.0);
        if (r == 0) {
          for (int j : u_of[k]) sym(yrow, j, u(rng));
        } else {
          sym(yrow, x_of[k].empty() ? u_of[k][1] : x_of[k][1], u(rng));
          sym(yrow, x_of[k + 1][2], u(rng));
        }
      }
    }
    // Triplets of the lower triangle (1-based), with the diagonal of x split in two entries (as
    // Ipopt passes W and D_x), and an explicit zero for each equality row's diagonal (delta_c).
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        const bool eq_diag = i == j && i >= off_c && i < off_d;
        if (K(i, j) == 0 && !eq_diag) continue;
        if (i == j && i < nxt) {
          add(i, j, 0.25 * K(i, j));
          add(i, j, 0.75 * K(i, j));
        } else {
          add(i, j, K(i, j));
        }
      }
    }
  }
  void add(int i, int j, double v) {
    irn.push_back(i + 1);
    jcn.push_back(j + 1);
    values.push_back(v);
  }
  int nz() const { return static_cast<int>(values.size()); }
  int negative_eigenvalues() const {
    const VectorXd ev = Eigen::SelfAdjointEigenSolver<MatrixXd>(K).eigenvalues();
    return static_cast<int>((ev.array() < 0).count());
  }
};

TEST(RiccatiKktSynthetic, SolvesTheChainAndCountsItsInertia) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Chain ch(seed);
    RiccatiKkt r;
    ASSERT_TRUE(r.analyse(ch.layout, ch.n, ch.nz(), ch.irn.data(), ch.jcn.data())) << r.why();
    ASSERT_TRUE(r.factorize(ch.values.data())) << r.why();
    EXPECT_EQ(r.negative_eigenvalues(), ch.nc + ch.nd);
    EXPECT_EQ(r.negative_eigenvalues(), ch.negative_eigenvalues());
    std::mt19937 rng(100 + seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int rep = 0; rep < 3; ++rep) {  // several right-hand sides on one factorization
      const VectorXd b = VectorXd::NullaryExpr(ch.n, [&] { return u(rng); });
      VectorXd x = b;
      r.solve(x.data());
      const VectorXd reference = ch.K.fullPivLu().solve(b);
      EXPECT_LT((x - reference).norm() / reference.norm(), 1e-10) << "seed " << seed;
      EXPECT_LT((ch.K * x - b).norm() / b.norm(), 1e-10) << "seed " << seed;
    }
  }
}

TEST(RiccatiKktSynthetic, SpanningRowsWithoutSlackWeightLeaveNoCrossBlock) {
  Chain ch(7, 0.0);  // the spanning rows are free rows (D_s = 0, no regularization)
  RiccatiKkt r;
  ASSERT_TRUE(r.analyse(ch.layout, ch.n, ch.nz(), ch.irn.data(), ch.jcn.data())) << r.why();
  ASSERT_TRUE(r.factorize(ch.values.data())) << r.why();
  EXPECT_EQ(r.negative_eigenvalues(), ch.negative_eigenvalues());
  const VectorXd b = VectorXd::LinSpaced(ch.n, -1.0, 2.0);
  VectorXd x = b;
  r.solve(x.data());
  EXPECT_LT((ch.K * x - b).norm() / b.norm(), 1e-10);
}

TEST(RiccatiKktSynthetic, RefusesAnIndefiniteReducedHessian) {
  Chain ch(3, 0.3, -50.0);  // strongly negative control curvature: wrong inertia for Ipopt
  ASSERT_GT(ch.negative_eigenvalues(), ch.nc + ch.nd);
  RiccatiKkt r;
  ASSERT_TRUE(r.analyse(ch.layout, ch.n, ch.nz(), ch.irn.data(), ch.jcn.data()));
  EXPECT_FALSE(r.factorize(ch.values.data()));
  EXPECT_STREQ(r.why(), "a reduced Hessian that is not positive definite");
}

// More path rows than controls: their control block cannot have full row rank, so the recursion
// cannot eliminate them (they constrain the state), whatever the matrix's inertia: MUMPS decides.
TEST(RiccatiKktSynthetic, RefusesMorePathRowsThanControls) {
  Chain ch(6, 0.3, 1.0, 3);
  RiccatiKkt r;
  ASSERT_TRUE(r.analyse(ch.layout, ch.n, ch.nz(), ch.irn.data(), ch.jcn.data())) << r.why();
  EXPECT_FALSE(r.factorize(ch.values.data()));
  EXPECT_STREQ(r.why(), "path rows that are (nearly) dependent");
}

TEST(RiccatiKktSynthetic, RefusesRegularizedEqualityRowsAndNonFiniteValues) {
  Chain ch(4);
  RiccatiKkt r;
  ASSERT_TRUE(r.analyse(ch.layout, ch.n, ch.nz(), ch.irn.data(), ch.jcn.data()));
  std::vector<double> v = ch.values;
  const int off_c = ch.nxt + ch.nd;
  for (int t = 0; t < ch.nz(); ++t) {
    if (ch.irn[t] == ch.jcn[t] && ch.irn[t] - 1 == off_c) v[t] = -1e-8;  // -delta_c on one row
  }
  EXPECT_FALSE(r.factorize(v.data()));
  EXPECT_STREQ(r.why(), "regularized equality rows");
  v = ch.values;
  v[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(r.factorize(v.data()));
  EXPECT_TRUE(r.factorize(ch.values.data()));  // and recovers on good values
  // A NaN in a free inequality row's Jacobian (D_s = 0, so the row adds nothing to the Hessian).
  Chain free_rows(4, 0.0);
  ASSERT_TRUE(r.analyse(free_rows.layout, free_rows.n, free_rows.nz(), free_rows.irn.data(),
                        free_rows.jcn.data()));
  v = free_rows.values;
  const int off_d = free_rows.nxt + free_rows.nd + free_rows.nc;
  bool poisoned = false;
  for (int t = 0; t < free_rows.nz() && !poisoned; ++t) {
    const int row = free_rows.irn[t] - 1, col = free_rows.jcn[t] - 1;
    if (row == off_d + 1 && col < free_rows.nxt) {  // stage 0's spanning row, a variable entry
      v[t] = std::numeric_limits<double>::infinity();
      poisoned = true;
    }
  }
  ASSERT_TRUE(poisoned);
  EXPECT_FALSE(r.factorize(v.data()));
  EXPECT_STREQ(r.why(), "non-finite values");
}

TEST(RiccatiKktSynthetic, RefusesPatternsOutsideTheStageForm) {
  Chain ch(5);
  RiccatiKkt r;
  // A Hessian entry between stage 1's first state and stage 3's: two stages apart.
  std::vector<int> irn = ch.irn, jcn = ch.jcn;
  irn.push_back(ch.x_of[3][0] + 1);
  jcn.push_back(ch.x_of[1][0] + 1);
  EXPECT_FALSE(r.analyse(ch.layout, ch.n, ch.nz() + 1, irn.data(), jcn.data()));
  EXPECT_STREQ(r.why(), "a Hessian entry between distant stages");
  // A layout whose size is not the matrix's.
  EXPECT_FALSE(r.analyse(ch.layout, ch.n + 1, ch.nz(), ch.irn.data(), ch.jcn.data()));
  // A stage with a missing transition row.
  KktStageLayout broken = ch.layout;
  broken.c_transition[1] = -1;
  EXPECT_FALSE(r.analyse(broken, ch.n, ch.nz(), ch.irn.data(), ch.jcn.data()));
}

}  // namespace
}  // namespace concord::solver
