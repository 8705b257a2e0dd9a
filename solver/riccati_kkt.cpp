#include "solver/riccati_kkt.hpp"

#include <algorithm>
#include <cmath>

namespace concord::solver {

namespace {

// A Cholesky pivot (squared) this small against its own diagonal entry means the block is
// (numerically) not positive definite, or singular: MUMPS decides instead. Per pivot, so that a
// barrier term of 1e10 on one variable does not make a small weight on another look singular.
constexpr double kCholeskyPivotRatio = 1e-12;
// Smallest |pivot| of the LU of E's mass-matrix block, against the largest, for it to count as
// invertible.
constexpr double kLuPivotRatio = 1e-12;

template <typename Block>
bool positive_definite(const Eigen::LLT<Eigen::MatrixXd>& llt, const Block& block) {
  if (llt.info() != Eigen::Success) return false;
  if (block.rows() == 0) return true;
  const auto pivots = llt.matrixLLT().diagonal();
  const auto diagonal = block.diagonal();
  if (!diagonal.allFinite() || !pivots.allFinite()) return false;  // NaN never passes
  for (Eigen::Index i = 0; i < pivots.size(); ++i) {
    if (!(pivots[i] * pivots[i] > kCholeskyPivotRatio * std::abs(diagonal[i]))) return false;
  }
  return true;
}

void copy_lower_to_upper(Eigen::MatrixXd& m) {
  for (Eigen::Index j = 1; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < j; ++i) m(i, j) = m(j, i);
  }
}

void symmetrize(Eigen::MatrixXd& m) {
  for (Eigen::Index j = 1; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < j; ++i) m(i, j) = m(j, i) = 0.5 * (m(i, j) + m(j, i));
  }
}

// L^-1 B or L^-T B in place; nothing for an empty B (Eigen's triangular solve binds a reference to
// its data, null for an empty matrix).
template <typename Triangle, typename Dense>
void solve_in_place(const Triangle& t, Dense&& b) {
  if (b.size() > 0) t.solveInPlace(b);
}

}  // namespace

template <typename Dense>
void RiccatiKkt::solve_transition(const Stage& s, Dense& y) {
  const int r = s.split, nq = static_cast<int>(s.E.rows()) - r;
  y.topRows(r) = s.lu.solve(y.topRows(r));
  if (nq == 0) return;
  y.bottomRows(nq).noalias() -= s.E.bottomLeftCorner(nq, r) * y.topRows(r);
  y.bottomRows(nq) = s.E.diagonal().tail(nq).cwiseInverse().asDiagonal() * y.bottomRows(nq);
}

void RiccatiKkt::solve_transition_transposed(const Stage& s, Vector& y) {
  const int r = s.split, nq = static_cast<int>(s.E.rows()) - r;
  if (nq > 0) {
    y.tail(nq) = y.tail(nq).cwiseQuotient(s.E.diagonal().tail(nq));
    y.head(r).noalias() -= s.E.bottomLeftCorner(nq, r).transpose() * y.tail(nq);
  }
  y.head(r) = s.lu.transpose().solve(y.head(r));
}

// ---- analyse(): the pattern onto the stage blocks -----------------------------------------------

// What the analysis' steps share, dropped when it returns: factorize() and solve() need none of it.
struct RiccatiKkt::Analysis {
  const KktStageLayout& layout;
  std::vector<int> local;       // per free variable: its index in its own stage's (x_k, u_k)
  std::vector<int> path_index;  // per equality row: its index among its stage's path rows, or -1
  int off_s, off_c, off_d;      // the first rows of the slacks, of y_c and of y_d
};

bool RiccatiKkt::analyse(const KktStageLayout& layout, int n, int nnz, const int* irn,
                         const int* jcn) {
  if (layout.size() != n) return fail("the layout's size is not the matrix's");
  N_ = layout.num_stages;
  nx_ = layout.state_size;
  nfree_ = static_cast<int>(layout.x_stage.size());
  nc_ = static_cast<int>(layout.c_stage.size());
  nd_ = static_cast<int>(layout.d_stage.size());
  nnz_ = nnz;
  if (N_ < 1 || nx_ < 1) return fail("no stages");
  stages_.assign(N_ + 1, Stage{});
  const int off_s = nfree_, off_c = off_s + nd_, off_d = off_c + nc_;
  Analysis a{layout, std::vector<int>(nfree_, -1), std::vector<int>(nc_, -1), off_s, off_c, off_d};
  if (!place_variables(a) || !place_equality_rows(a) || !place_inequality_rows(layout)) {
    return false;
  }
  if (!map_entries(a, n, nnz, irn, jcn)) return false;
  find_transition_splits();
  size_workspaces();
  return true;
}

// Stage blocks: each stage's free states (all or none, by state index) and controls.
bool RiccatiKkt::place_variables(Analysis& a) {
  const KktStageLayout& layout = a.layout;
  for (auto& s : stages_) s.x_rows.assign(nx_, -1);
  for (int i = 0; i < nfree_; ++i) {
    const int k = layout.x_stage[i], si = layout.x_state[i];
    if (k < 0 || k > N_ || si >= nx_) return fail("a variable outside the stages");
    Stage& s = stages_[k];
    if (si >= 0) {
      if (s.x_rows[si] >= 0) return fail("a state index twice in one stage");
      s.x_rows[si] = i;
    } else {
      if (k == N_) return fail("a control at the terminal stage");
      s.u_rows.push_back(i);
    }
  }
  for (int k = 0; k <= N_; ++k) {
    Stage& s = stages_[k];
    const int present = static_cast<int>(
        std::count_if(s.x_rows.begin(), s.x_rows.end(), [](int r) { return r >= 0; }));
    if (present == 0 && k == 0) {
      s.x_rows.clear();
    } else if (present != nx_) {
      return fail("a stage whose state is partly fixed");
    }
    s.nxk = static_cast<int>(s.x_rows.size());
    s.nuk = static_cast<int>(s.u_rows.size());
  }
  for (int k = 0; k <= N_; ++k) {
    Stage& s = stages_[k];
    for (std::size_t j = 0; j < s.x_rows.size(); ++j) a.local[s.x_rows[j]] = static_cast<int>(j);
    for (std::size_t j = 0; j < s.u_rows.size(); ++j) {
      a.local[s.u_rows[j]] = s.nxk + static_cast<int>(j);
    }
  }
  return true;
}

// Equality rows: nx transition rows per stage k < N, the rest path rows.
bool RiccatiKkt::place_equality_rows(Analysis& a) {
  const KktStageLayout& layout = a.layout;
  for (auto& s : stages_) s.t_rows.assign(nx_, -1);
  for (int e = 0; e < nc_; ++e) {
    const int k = layout.c_stage[e], t = layout.c_transition[e];
    if (k < 0 || k >= N_ || t >= nx_) return fail("an equality row outside the stages");
    Stage& s = stages_[k];
    if (t >= 0) {
      if (s.t_rows[t] >= 0) return fail("a transition row twice");
      s.t_rows[t] = a.off_c + e;
    } else {
      a.path_index[e] = s.np++;
      s.p_rows.push_back(a.off_c + e);
    }
  }
  for (int k = 0; k < N_; ++k) {
    for (int r : stages_[k].t_rows) {
      if (r < 0) return fail("a stage without all its transition rows");
    }
  }
  stages_[N_].t_rows.clear();
  return true;
}

// Inequality rows: each in a stage k < N (their Jacobian entries are found with the pattern's).
bool RiccatiKkt::place_inequality_rows(const KktStageLayout& layout) {
  ineq_.assign(nd_, Inequality{});
  for (int e = 0; e < nd_; ++e) {
    ineq_[e].stage = layout.d_stage[e];
    if (ineq_[e].stage < 0 || ineq_[e].stage >= N_) return fail("an inequality outside the stages");
  }
  return true;
}

// The local index of variable row i in stage k's xi = [x_k, u_k, x_{k+1}], or -1.
int RiccatiKkt::xi_of(const Analysis& a, int i, int k) const {
  const int vk = a.layout.x_stage[i];
  if (vk == k) return a.local[i];
  if (vk == k + 1 && k < N_ && a.layout.x_state[i] >= 0) {
    return stages_[k].nxk + stages_[k].nuk + a.layout.x_state[i];
  }
  return -1;
}

// Each triplet's destination, by the block of its row (the lower triangle's: r >= c): what
// factorize() adds its value to.
bool RiccatiKkt::map_entries(Analysis& a, int n, int nnz, const int* irn, const int* jcn) {
  dest_.assign(nnz, Destination{Kind::kZero, 0, 0, 0});
  for (int t = 0; t < nnz; ++t) {
    const int row = irn[t] - 1, col = jcn[t] - 1;
    if (row < 0 || col < 0 || row >= n || col >= n) return fail("an index outside the matrix");
    const int r = std::max(row, col), c = std::min(row, col);
    Destination& d = dest_[t];
    if (r < a.off_s) {  // x-x: the Hessian (with D_x and the primal regularization)
      if (!map_hessian_entry(a, r, c, d)) return false;
    } else if (r < a.off_c) {  // s-s
      if (c != r) return fail("an off-diagonal slack entry");
      d = {Kind::kSlack, 0, r - a.off_s, 0};
    } else if (r < a.off_d) {  // y_c with x (the equality Jacobian) or itself (-delta_c)
      if (!map_equality_entry(a, r, c, d)) return false;
    } else {  // y_d with x (the inequality Jacobian), its slack, or itself (-delta_d)
      if (!map_inequality_entry(a, t, r, c, d)) return false;
    }
  }
  return true;
}

// In the stage of the earlier variable; marks the stages whose Hessian couples (x_k, u_k) with
// x_{k+1} (their reduction needs the cross terms).
bool RiccatiKkt::map_hessian_entry(const Analysis& a, int r, int c, Destination& d) {
  const int k = std::min(a.layout.x_stage[r], a.layout.x_stage[c]);
  const int i = xi_of(a, r, k), j = xi_of(a, c, k);
  if (i < 0 || j < 0) return fail("a Hessian entry between distant stages");
  d = {Kind::kHessian, k, i, j};
  Stage& hs = stages_[k];
  const int nzk = hs.nxk + hs.nuk;
  if ((i < nzk) != (j < nzk)) hs.cross_hessian = true;
  return true;
}

// A transition row's entry goes to E or [A B], a path row's to D; the diagonal (-delta_c) only to
// factorize()'s check that it is zero.
bool RiccatiKkt::map_equality_entry(const Analysis& a, int r, int c, Destination& d) {
  const int e = r - a.off_c;
  if (c == r) {
    d = {Kind::kEqualityDiag, 0, e, 0};
    return true;
  }
  if (c >= a.off_s) return fail("an equality row coupled to a slack or another row");
  const int k = a.layout.c_stage[e];
  const int i = xi_of(a, c, k);
  if (i < 0) return fail("an equality row on a variable outside its stage");
  const int tr = a.layout.c_transition[e];
  if (tr >= 0) {
    d = {Kind::kTransition, k, tr, i};
  } else {
    d = {Kind::kPath, k, a.path_index[e], i};
  }
  return true;
}

// The (s, y_d) block's entries, and the Jacobian entries, kept per row with their place in xi
// (sigma J^T J is added entry by entry).
bool RiccatiKkt::map_inequality_entry(const Analysis& a, int t, int r, int c, Destination& d) {
  const int e = r - a.off_d;
  if (c == r) {
    d = {Kind::kIneqY, 0, e, 0};
  } else if (c >= a.off_s && c < a.off_c) {
    if (c - a.off_s != e) return fail("an inequality row coupled to another row's slack");
    d = {Kind::kSlackY, 0, e, 0};
  } else if (c < a.off_s) {
    Inequality& q = ineq_[e];
    const int i = xi_of(a, c, q.stage);
    if (i < 0) return fail("an inequality row on a variable outside its stage");
    d = {Kind::kIneqJ, 0, e, static_cast<int>(q.xi.size())};
    q.xi.push_back(i);
    q.entries.push_back(t);
    const Stage& qs = stages_[q.stage];
    if (i >= qs.nxk + qs.nuk)
      q.reaches_next = true;
    else
      q.reaches_own = true;
    q.spans_next_state = q.reaches_next && q.reaches_own;
  } else {
    return fail("an inequality row coupled to an equality row");
  }
  return true;
}

// E's trailing columns whose only entry is their diagonal one (the integration rows): only the
// leading split x split block needs an LU.
void RiccatiKkt::find_transition_splits() {
  std::vector<std::vector<int>> column_rows(static_cast<std::size_t>(N_) * nx_);
  for (const Destination& d : dest_) {
    if (d.kind != Kind::kTransition) continue;
    const Stage& s = stages_[d.stage];
    const int col = d.col - s.nxk - s.nuk;
    if (col >= 0) column_rows[static_cast<std::size_t>(d.stage) * nx_ + col].push_back(d.row);
  }
  for (int k = 0; k < N_; ++k) {
    int split = nx_;
    while (split > 0) {
      const auto& rows = column_rows[static_cast<std::size_t>(k) * nx_ + split - 1];
      const bool diagonal_only =
          !rows.empty() &&
          std::all_of(rows.begin(), rows.end(), [&](int row) { return row == split - 1; });
      if (!diagonal_only) break;
      --split;
    }
    stages_[k].split = split;
  }
}

// The blocks and the solve workspace sized once, here: factorize() and solve() only write into
// them (no allocation per Ipopt iteration).
void RiccatiKkt::size_workspaces() {
  for (int k = 0; k <= N_; ++k) {
    Stage& s = stages_[k];
    const int nzk = s.nxk + s.nuk, nxi = nzk + (k < N_ ? nx_ : 0);
    s.Q.setZero(nxi, nxi);
    s.xs.setZero(s.nxk);
    s.rho.setZero(s.nxk);
    if (k < N_) {
      s.E.setZero(nx_, nx_);
      s.AB.setZero(nx_, nzk);
      s.D.setZero(s.np, nxi);
      s.c.setZero(nx_);
      s.m.setZero(nx_);
      s.rho_p.setZero(nx_);
      s.rho_z.setZero(nzk);
      s.z.setZero(nzk);
      s.dp.setZero(s.np);
      s.beta.setZero(s.np);
      s.nu.setZero(s.np);
    }
  }
  jd_values_.assign(nnz_, 0.0);
  rhs_x_.setZero(nfree_);
}

// ---- factorize(): the backward recursion --------------------------------------------------------

bool RiccatiKkt::factorize(const double* values) {
  clear_blocks();
  if (!scatter_values(values) || !eliminate_inequalities()) return false;
  // Backward recursion: the terminal value function is the last stage's Hessian; each stage
  // eliminates x_{k+1}, u_k and its path rows, leaving the value function on x_k.
  {
    Stage& last = stages_[N_];
    last.P = last.Q;
    symmetrize(last.P);
  }
  for (int k = N_ - 1; k >= 0; --k) {
    if (!factorize_stage(k)) return false;
  }
  if (stages_[0].nxk > 0) {
    P0_llt_.compute(stages_[0].P);
    if (!positive_definite(P0_llt_, stages_[0].P)) return fail("an initial state block");
  }
  return true;
}

// The blocks the values are summed into, zeroed (their sizes stay the analysis').
void RiccatiKkt::clear_blocks() {
  for (int k = 0; k <= N_; ++k) {
    Stage& s = stages_[k];
    s.Q.setZero();
    if (k < N_) {
      s.E.setZero();
      s.AB.setZero();
      s.D.setZero();
    }
  }
  for (auto& q : ineq_) q.a = q.o = q.c = 0;
}

// The values added into the stage blocks the analysis mapped them to (duplicates sum, in the
// pattern's order).
bool RiccatiKkt::scatter_values(const double* values) {
  bool regularized_equalities = false, finite = true;
  for (int t = 0; t < nnz_; ++t) {
    const double v = values[t];
    const Destination& d = dest_[t];
    switch (d.kind) {
      case Kind::kHessian: {
        Matrix& Q = stages_[d.stage].Q;
        Q(d.row, d.col) += v;
        if (d.row != d.col) Q(d.col, d.row) += v;
        break;
      }
      case Kind::kTransition: {
        Stage& s = stages_[d.stage];
        const int nzk = s.nxk + s.nuk;
        if (d.col < nzk) {
          s.AB(d.row, d.col) += v;
        } else {
          s.E(d.row, d.col - nzk) += v;
        }
        break;
      }
      case Kind::kPath:
        stages_[d.stage].D(d.row, d.col) += v;
        break;
      case Kind::kSlack:
        ineq_[d.row].a += v;
        break;
      case Kind::kSlackY:
        ineq_[d.row].o += v;
        break;
      case Kind::kIneqY:
        ineq_[d.row].c -= v;
        break;
      case Kind::kIneqJ:
        jd_values_[t] = v;
        finite &= std::isfinite(v);  // unused when its row's sigma is 0: checked here
        break;
      case Kind::kEqualityDiag:
        regularized_equalities |= (v != 0.0);
        break;
      case Kind::kZero:
        break;
    }
  }
  // Ipopt regularizes the equality rows only when it judged the Jacobian rank deficient: MUMPS.
  if (regularized_equalities) return fail("regularized equality rows");
  if (!finite) return fail("non-finite values");
  return true;
}

// Each inequality row's (s, y_d) pair: sigma J^T J into its stage's Hessian.
bool RiccatiKkt::eliminate_inequalities() {
  for (auto& q : ineq_) {
    q.den = q.a * q.c + q.o * q.o;
    if (!(q.den > 0) || !std::isfinite(q.den)) return fail("a singular inequality block");
  }
  for (auto& st : stages_) st.cross = st.cross_hessian;
  for (auto& q : ineq_) {
    const double sigma = q.a / q.den;
    if (sigma == 0) continue;
    stages_[q.stage].cross |= q.spans_next_state;
    Matrix& Q = stages_[q.stage].Q;
    for (std::size_t i = 0; i < q.xi.size(); ++i) {
      const double vi = sigma * jd_values_[q.entries[i]];
      for (std::size_t j = 0; j < q.xi.size(); ++j) {
        Q(q.xi[i], q.xi[j]) += vi * jd_values_[q.entries[j]];
      }
    }
  }
  return true;
}

// Stage k of the backward recursion, the next value function P_{k+1} known: its Hessian on
// x_{k+1} takes P_{k+1}, then x_{k+1}, u_k and the path rows are eliminated in turn.
bool RiccatiKkt::factorize_stage(int k) {
  Stage& s = stages_[k];
  s.Q.bottomRightCorner(nx_, nx_) += stages_[k + 1].P;
  if (!eliminate_next_state(s)) return false;
  substitute_next_state(s);
  if (!eliminate_controls(s) || !eliminate_path_rows(s)) return false;
  symmetrize(s.P);
  if (!s.P.allFinite()) return fail("non-finite values");
  return true;
}

// x_{k+1} = c + G (x_k, u_k) from the transition rows: the LU of E's mass-matrix block (its
// integration block is diagonal), both checked invertible, and G = -E^-1 [A B].
bool RiccatiKkt::eliminate_next_state(Stage& s) {
  const int r = s.split, nq = nx_ - r;
  s.lu.compute(s.E.topLeftCorner(r, r));
  {
    const auto pivots = s.lu.matrixLU().diagonal().cwiseAbs();
    if (r > 0 &&
        (!pivots.allFinite() || !(pivots.minCoeff() > kLuPivotRatio * pivots.maxCoeff()))) {
      return fail("a singular transition Jacobian");
    }
    if (nq > 0 && !(s.E.diagonal().tail(nq).cwiseAbs().minCoeff() > 0))
      return fail("a singular transition Jacobian");
  }
  s.G = -s.AB;
  solve_transition(s, s.G);
  if (!s.G.allFinite()) return fail("non-finite values");
  return true;
}

// Qz = Qzz + Qzp G + G^T Qpz + G^T Qpp G, the reduced Hessian over (x_k, u_k). With Qpp = L L^T
// (it is the next value function plus this stage's terms, positive definite in practice) the last
// term is a symmetric rank update with L^T G, half the work of the general product. The path rows
// likewise: Dz = D_z + D_p G.
void RiccatiKkt::substitute_next_state(Stage& s) {
  const int nzk = s.nxk + s.nuk;
  s.Qz = s.Q.topLeftCorner(nzk, nzk);
  if (s.cross) {
    s.QzpG.noalias() = s.Q.topRightCorner(nzk, nx_) * s.G;
    s.Qz += s.QzpG + s.QzpG.transpose();
  }
  s.Qpp_llt.compute(s.Q.bottomRightCorner(nx_, nx_));
  if (s.Qpp_llt.info() == Eigen::Success) {
    s.LG.noalias() = s.Qpp_llt.matrixU() * s.G;
    s.Qz.selfadjointView<Eigen::Lower>().rankUpdate(s.LG.transpose());
    copy_lower_to_upper(s.Qz);
  } else {
    s.LG.noalias() = s.Q.bottomRightCorner(nx_, nx_) * s.G;
    s.Qz.noalias() += s.G.transpose() * s.LG;
  }
  s.Dz = s.D.leftCols(nzk);
  s.Dz.noalias() += s.D.rightCols(nx_) * s.G;
}

// The controls: R = L L^T must be positive definite (Ipopt's inertia); P = Qz_xx - Y^T Y with
// Y = L^-1 Qz_ux, and Dt = L^-1 Dz_u^T for the path rows.
bool RiccatiKkt::eliminate_controls(Stage& s) {
  const int nxk = s.nxk, nuk = s.nuk;
  const auto Ruu = s.Qz.bottomRightCorner(nuk, nuk);
  s.R.compute(Ruu);
  if (!positive_definite(s.R, Ruu)) return fail("a reduced Hessian that is not positive definite");
  s.Y = s.Qz.bottomLeftCorner(nuk, nxk);
  solve_in_place(s.R.matrixL(), s.Y);
  s.Dt = s.Dz.rightCols(nuk).transpose();
  solve_in_place(s.R.matrixL(), s.Dt);
  s.P = s.Qz.topLeftCorner(nxk, nxk);
  s.P.noalias() -= s.Y.transpose() * s.Y;
  return true;
}

// The path rows' multipliers: their Schur complement Dt^T Dt = LS LS^T must be positive definite
// (full row rank); P += V^T V with V = LS^-1 W, W = Dz_x - Dt^T Y.
bool RiccatiKkt::eliminate_path_rows(Stage& s) {
  const int nxk = s.nxk;
  if (s.np > 0) {
    s.Sm.noalias() = s.Dt.transpose() * s.Dt;
    s.S.compute(s.Sm);
    if (!positive_definite(s.S, s.Sm)) return fail("path rows that are (nearly) dependent");
    s.W = s.Dz.leftCols(nxk);
    s.W.noalias() -= s.Dt.transpose() * s.Y;
    s.V = s.W;
    solve_in_place(s.S.matrixL(), s.V);
    s.P.noalias() += s.V.transpose() * s.V;
  } else {
    s.W.resize(0, nxk);
  }
  return true;
}

// ---- solve(): the backward and forward passes ---------------------------------------------------

void RiccatiKkt::solve(double* rhs) {
  fold_inequalities(rhs);
  backward_pass(rhs);
  forward_pass(rhs);
  recover_inequalities(rhs);
}

int RiccatiKkt::ipopt_row(int k, int i) const {
  const Stage& s = stages_[k];
  if (i < s.nxk) return s.x_rows[i];
  if (i < s.nxk + s.nuk) return s.u_rows[i - s.nxk];
  return stages_[k + 1].x_rows[i - s.nxk - s.nuk];
}

// The inequality rows' (s, y_d) right-hand sides folded into the variables' rows.
void RiccatiKkt::fold_inequalities(const double* rhs) {
  const int off_s = nfree_, off_d = off_s + nd_ + nc_;
  Eigen::Map<const Vector> bx(rhs, nfree_);
  rhs_x_ = bx;
  for (int e = 0; e < nd_; ++e) {
    const Inequality& q = ineq_[e];
    const double f = (q.o * rhs[off_s + e] - q.a * rhs[off_d + e]) / q.den;
    if (f == 0) continue;
    for (std::size_t i = 0; i < q.xi.size(); ++i) {
      rhs_x_[ipopt_row(q.stage, q.xi[i])] -= jd_values_[q.entries[i]] * f;
    }
  }
}

// Backward pass: the value function's gradient rho, from the last stage to the first, keeping
// each stage's reduced right-hand sides (c, alpha, beta) for the forward pass.
void RiccatiKkt::backward_pass(const double* rhs) {
  {
    Stage& last = stages_[N_];
    for (int i = 0; i < nx_; ++i) last.rho[i] = rhs_x_[last.x_rows[i]];
  }
  for (int k = N_ - 1; k >= 0; --k) {
    Stage& s = stages_[k];
    const int nxk = s.nxk, nuk = s.nuk, np = s.np;
    for (int i = 0; i < nx_; ++i) s.c[i] = rhs[s.t_rows[i]];
    solve_transition(s, s.c);
    s.rho_p = stages_[k + 1].rho;
    s.rho_p.noalias() -= s.Q.bottomRightCorner(nx_, nx_) * s.c;
    for (int i = 0; i < nxk; ++i) s.rho_z[i] = rhs_x_[s.x_rows[i]];
    for (int i = 0; i < nuk; ++i) s.rho_z[nxk + i] = rhs_x_[s.u_rows[i]];
    if (s.cross) s.rho_z.noalias() -= s.Q.topRightCorner(s.nxk + nuk, nx_) * s.c;
    s.rho_z.noalias() += s.G.transpose() * s.rho_p;
    s.alpha = s.rho_z.tail(nuk);
    solve_in_place(s.R.matrixL(), s.alpha);
    s.rho = s.rho_z.head(nxk);
    s.rho.noalias() -= s.Y.transpose() * s.alpha;
    if (np > 0) {
      for (int i = 0; i < np; ++i) s.dp[i] = rhs[s.p_rows[i]];
      s.dp.noalias() -= s.D.rightCols(nx_) * s.c;
      s.beta.noalias() = s.Dt.transpose() * s.alpha;
      s.beta -= s.dp;
      solve_in_place(s.S.matrixL(), s.beta);
      s.nu = s.beta;
      solve_in_place(s.S.matrixU(), s.nu);
      s.rho.noalias() -= s.W.transpose() * s.nu;
    }
  }
}

// Forward pass: states, controls and multipliers, written over the right-hand side.
void RiccatiKkt::forward_pass(double* rhs) {
  {
    Stage& first = stages_[0];
    first.xs = first.rho;
    if (first.nxk > 0) P0_llt_.solveInPlace(first.xs);
    for (int i = 0; i < first.nxk; ++i) rhs[first.x_rows[i]] = first.xs[i];
  }
  for (int k = 0; k < N_; ++k) {
    Stage& s = stages_[k];
    Stage& next = stages_[k + 1];
    solve_controls(s);
    next.xs = s.c;
    next.xs.noalias() += s.G * s.z;
    solve_transition_multipliers(s, next);
    for (int i = 0; i < s.nuk; ++i) rhs[s.u_rows[i]] = s.z[s.nxk + i];
    for (int i = 0; i < s.np; ++i) rhs[s.p_rows[i]] = s.nu[i];
    for (int i = 0; i < nx_; ++i) rhs[s.t_rows[i]] = s.m[i];
    for (int i = 0; i < nx_; ++i) rhs[next.x_rows[i]] = next.xs[i];
  }
}

// The stage's path multipliers and controls from its state x, into z = (x, u):
// nu = S^-1 (D' R^-1 rho'_u - d' + W x), u = R^-1 (rho'_u - Qz_ux x - D'_u^T nu).
void RiccatiKkt::solve_controls(Stage& s) {
  const Vector& x = s.xs;
  auto u = s.z.tail(s.nuk);
  u = s.alpha;
  u.noalias() -= s.Y * x;
  if (s.np > 0) {
    s.nu.noalias() = s.W * x;
    solve_in_place(s.S.matrixL(), s.nu);
    s.nu += s.beta;
    solve_in_place(s.S.matrixU(), s.nu);
    u.noalias() -= s.Dt * s.nu;
  }
  solve_in_place(s.R.matrixU(), u);
  s.z.head(s.nxk) = x;
}

// Transition multipliers from the next state's rows: E^T mu = rho_{k+1} - Q_pz z - Q_pp x+
// - D_p^T nu.
void RiccatiKkt::solve_transition_multipliers(Stage& s, const Stage& next) {
  const int nzk = s.nxk + s.nuk;
  s.m = next.rho;
  if (s.cross) s.m.noalias() -= s.Q.bottomLeftCorner(nx_, nzk) * s.z;
  s.m.noalias() -= s.Q.bottomRightCorner(nx_, nx_) * next.xs;
  if (s.np > 0) s.m.noalias() -= s.D.rightCols(nx_).transpose() * s.nu;
  solve_transition_transposed(s, s.m);
}

// The inequality rows' slacks and multipliers from the variables.
void RiccatiKkt::recover_inequalities(double* rhs) const {
  const int off_s = nfree_, off_d = off_s + nd_ + nc_;
  for (int e = 0; e < nd_; ++e) {
    const Inequality& q = ineq_[e];
    double jw = 0;
    for (std::size_t i = 0; i < q.xi.size(); ++i) {
      jw += jd_values_[q.entries[i]] * rhs[ipopt_row(q.stage, q.xi[i])];
    }
    const double bs = rhs[off_s + e], bd = rhs[off_d + e];
    rhs[off_d + e] = (q.o * bs - q.a * bd + q.a * jw) / q.den;
    rhs[off_s + e] = (q.c * bs + q.o * (bd - jw)) / q.den;
  }
}

}  // namespace concord::solver
