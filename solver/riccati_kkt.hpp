#pragma once
// A Riccati recursion over the stages for Ipopt's KKT system, behind the same MA27 slot as the
// MUMPS cache (kkt_factor_cache.hpp), which falls back to MUMPS whenever this cannot factorize.
//
// Why: MUMPS runs these small KKT systems at 1-2 Gflop/s, most of its time going to per-row and
// per-front bookkeeping. The OCP is a chain of stages: eliminating each stage's next state with
// its transition rows (dynamics and integration, square and invertible in the next state) and then
// its controls leaves a dense value function on the state, passed backwards. Dense blocks of a few
// dozen rows run at BLAS-3 speed, and the work grows with the stage size, not the row count.
//
// The system is Ipopt's augmented one, rows [x (free variables), s (a slack per inequality row),
// y_c (equality rows), y_d (inequality rows)]:
//   [ W + D_x   0     J_c^T   J_d^T ]
//   [ 0         D_s   0       -I    ]
//   [ J_c       0     -d_c    0     ]
//   [ J_d       -I    0       -d_d  ]
// Each inequality row's (s, y_d) pair is eliminated first (a 2 x 2 block [D_s -1; -1 -d_d] of
// inertia (1, 1) whenever D_s d_d + 1 > 0, checked), adding sigma J_d^T J_d to W. Then, stage k
// from the last: the next state x_{k+1} and the transition multipliers (a block of inertia (n, n)
// when the transition Jacobian E is invertible), then the controls u_k (the reduced Hessian R,
// which must be positive definite) and the path-row multipliers (-D R^-1 D^T, negative definite
// when D has full row rank). When all three hold the inertia is exactly the one Ipopt asks for;
// when one fails, or d_c is not zero, factorize() returns false and the caller uses MUMPS, which
// finds the true inertia.

#include <Eigen/Dense>
#include <vector>

namespace concord::solver {

/// What each row of Ipopt's augmented system is, in stage terms (made from the problem's bounds
/// with Ipopt's rules: variables with equal bounds are removed, equal-bound rows are y_c).
struct KktStageLayout {
  int num_stages = 0;  ///< N: transitions 0..N-1, states 0..N
  int state_size = 0;  ///< nx, also the number of transition rows per stage
  /// Per free variable, in Ipopt's order: its stage, and its index in the state (-1: a control).
  std::vector<int> x_stage, x_state;
  /// Per equality row, in Ipopt's order: its stage, and its transition row index (-1: a path row).
  std::vector<int> c_stage, c_transition;
  /// Per inequality row, in Ipopt's order: its stage.
  std::vector<int> d_stage;

  bool operator==(const KktStageLayout& o) const {
    return num_stages == o.num_stages && state_size == o.state_size && x_stage == o.x_stage &&
           x_state == o.x_state && c_stage == o.c_stage && c_transition == o.c_transition &&
           d_stage == o.d_stage;
  }
  int size() const {
    return static_cast<int>(x_stage.size() + c_stage.size() + 2 * d_stage.size());
  }
};

class RiccatiKkt {
 public:
  /// Maps the pattern (1-based triplets, either triangle) onto the layout's stage blocks. Returns
  /// false, with the reason in why(), when the pattern has entries the recursion cannot place.
  bool analyse(const KktStageLayout& layout, int n, int nnz, const int* irn, const int* jcn);
  /// Factorizes the values (in the pattern's order). False when the recursion does not apply to
  /// these values (see the top of this file); the factors are then unusable.
  bool factorize(const double* values);
  /// Solves in place (Ipopt's row order) with the last successful factorization.
  void solve(double* rhs);
  /// Negative eigenvalues of the last successful factorization (equality plus inequality rows).
  int negative_eigenvalues() const { return nc_ + nd_; }
  const char* why() const { return why_; }

 private:
  using Matrix = Eigen::MatrixXd;
  using Vector = Eigen::VectorXd;
  // Stage k's local variables xi = [x_k (nxk), u_k (nuk), x_{k+1} (nx, k < N)].
  struct Stage {
    int nxk = 0, nuk = 0, np = 0;     // free states, free controls, path rows
    std::vector<int> x_rows, u_rows;  // Ipopt rows of x_k (by state index) and u_k
    std::vector<int> t_rows, p_rows;  // Ipopt rows of the transition (by index) and path rows
    Matrix Q;                         // Hessian over xi, with the inequality rows' sigma J^T J
    Matrix E, AB;                     // transition Jacobian in x_{k+1}, in (x_k, u_k)
    Matrix D;                         // path rows over xi
    bool cross_hessian = false;       // Hessian entries between (x_k, u_k) and x_{k+1}
    bool cross = false;               // Q has a (x_k, u_k)-x_{k+1} block in this factorization
    // Factors.
    // E = [M 0; X Dg] with Dg diagonal on its trailing `split` columns (integration rows in the
    // next configuration), found from the pattern: only M needs a factorization.
    int split = 0;                   // size of M
    Eigen::PartialPivLU<Matrix> lu;  // of M
    Matrix G;                        // x_{k+1} = c + G (x_k, u_k): G = -E^-1 [A B]
    Eigen::LLT<Matrix> Qpp_llt;      // of the x_{k+1} block of Q (with the value function)
    Matrix LG, QzpG;                 // products of the reduction
    Matrix Qz;                       // reduced Hessian over (x_k, u_k)
    Matrix Dz;                       // path rows over (x_k, u_k)
    Eigen::LLT<Matrix> R;            // of the control block of Qz
    Matrix Y, Dt, W;                 // L^-1 Qz_ux, L^-1 Dz_u^T, Dz_x - Dt^T Y
    Matrix Sm, V;                    // Dt^T Dt, LS^-1 W
    Eigen::LLT<Matrix> S;            // of Dt^T Dt
    Matrix P;                        // value function Hessian on x_k (after this stage)
    // Solve workspace (sized at the analysis): c = E^-1 r_T, the reduced right-hand sides, the
    // path rows' right-hand side and multipliers, the stage's (x_k, u_k), its state x_k, and the
    // transition multipliers.
    Vector c, rho_p, rho_z, alpha, beta, rho, dp, nu, z, xs, m;
  };
  struct Inequality {
    int stage = 0;
    std::vector<int> xi;       // local indices in the stage's xi of the row's entries
    std::vector<int> entries;  // triplet indices of the row's Jacobian entries (same order)
    // The (s, y_d) block [a o; o -c] (D_s, the coupling -1, d_d), and den = a c + o^2 > 0.
    double a = 0, o = 0, c = 0, den = 1;
    bool reaches_own = false, reaches_next = false;  // entries in (x_k, u_k), in x_{k+1}
    bool spans_next_state = false;                   // both
  };
  enum class Kind : unsigned char {
    kHessian,
    kTransition,
    kPath,
    kSlack,
    kSlackY,
    kIneqY,
    kIneqJ,
    kEqualityDiag,
    kZero
  };
  struct Destination {
    Kind kind;
    int stage, row, col;  // meaning by kind (row/col in xi or in the row's block)
  };

  /// y = E^-1 y (in place, a vector or the columns of a matrix) and y = E^-T y, for stage s.
  template <typename Dense>
  static void solve_transition(const Stage& s, Dense& y);
  static void solve_transition_transposed(const Stage& s, Vector& y);

  // analyse(), step by step. Each step returns false (with why()) where the pattern leaves the
  // stage form. Analysis: the layout and the index maps the steps build (riccati_kkt.cpp).
  struct Analysis;
  bool place_variables(Analysis& a);
  bool place_equality_rows(Analysis& a);
  bool place_inequality_rows(const KktStageLayout& layout);
  int xi_of(const Analysis& a, int i, int k) const;
  bool map_entries(Analysis& a, int n, int nnz, const int* irn, const int* jcn);
  bool map_hessian_entry(const Analysis& a, int r, int c, Destination& d);
  bool map_equality_entry(const Analysis& a, int r, int c, Destination& d);
  bool map_inequality_entry(const Analysis& a, int t, int r, int c, Destination& d);
  void find_transition_splits();
  void size_workspaces();

  // factorize(), step by step (false: the recursion does not apply, see the top of this file).
  void clear_blocks();
  bool scatter_values(const double* values);
  bool eliminate_inequalities();
  bool factorize_stage(int k);
  bool eliminate_next_state(Stage& s);
  void substitute_next_state(Stage& s);
  bool eliminate_controls(Stage& s);
  bool eliminate_path_rows(Stage& s);

  // solve(), step by step.
  int ipopt_row(int k, int i) const;  // Ipopt row of stage k's xi index i
  void fold_inequalities(const double* rhs);
  void backward_pass(const double* rhs);
  void forward_pass(double* rhs);
  void solve_controls(Stage& s);
  void solve_transition_multipliers(Stage& s, const Stage& next);
  void recover_inequalities(double* rhs) const;

  bool fail(const char* why) {
    why_ = why;
    return false;
  }

  int nfree_ = 0, nc_ = 0, nd_ = 0, N_ = 0, nx_ = 0, nnz_ = 0;  // nfree_: states and controls
  std::vector<Stage> stages_;
  std::vector<Inequality> ineq_;
  std::vector<Destination> dest_;
  Eigen::LLT<Matrix> P0_llt_;      // of P_0 when stage 0 has free states
  std::vector<double> jd_values_;  // the inequality rows' Jacobian values of the last factorization
  Vector rhs_x_;  // the variables' rows of the right-hand side, the inequality rows folded in
  const char* why_ = "";
};

}  // namespace concord::solver
