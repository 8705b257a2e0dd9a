#include "solver/ipopt_solver.hpp"

#include "solver/warm_start.hpp"

#include <IpTNLP.hpp>
#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "common/clock/clock.hpp"

namespace concord::solver {
namespace {
using Clock = clock::Steady;
using clock::seconds_since;
}  // namespace

/// The TNLP: sparsity once, values per point, evaluation once per new x.
class IpoptTnlp : public Ipopt::TNLP {
 public:
  IpoptTnlp(OcpProblem& p, bool value_only_trials) : p_(p), value_only_(value_only_trials) {
    x_.setZero(p.num_variables());
    z_l_.setZero(p.num_variables());
    z_u_.setZero(p.num_variables());
    lambda_.setZero(p.num_constraints());
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.num_variables();
    m = p_.num_constraints();
    nnz_jac = p_.nnz_jacobian();
    nnz_h = p_.nnz_hessian();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    p_.bounds(x_l, x_u, g_l, g_u);
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (init_x) std::copy(x_.data(), x_.data() + n, x);
    if (init_z) {
      std::copy(z_l_.data(), z_l_.data() + n, z_l);
      std::copy(z_u_.data(), z_u_.data() + n, z_u);
    }
    if (init_lambda) std::copy(lambda_.data(), lambda_.data() + m, lambda);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override {
    update(x, new_x, false);
    f = p_.cost();
    return std::isfinite(f);
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* g) override {
    update(x, new_x, true);
    std::copy(p_.gradient().data(), p_.gradient().data() + n, g);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override {
    update(x, new_x, false);
    std::copy(p_.constraints().data(), p_.constraints().data() + m, g);
    return p_.constraints().allFinite();
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index, Ipopt::Index nele,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      p_.jacobian_structure(rows, cols);
      return true;
    }
    update(x, new_x, true);
    std::copy(p_.jacobian_values().data(), p_.jacobian_values().data() + nele, values);
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index nele, Ipopt::Index* rows,
              Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      p_.hessian_structure(rows, cols);
      return true;
    }
    update(x, new_x, true);
    // Gauss-Newton: the cost's J^T W J, without the constraints' curvature.
    const auto& h = p_.hessian_values();
    for (Ipopt::Index i = 0; i < nele; ++i) values[i] = obj_factor * h[i];
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return !(budget_ > 0 && seconds_since(call_start_) > budget_);
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_l, const Ipopt::Number* z_u, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    const Eigen::Map<const VectorX> xs(x, n), ls(lambda, m);
    finite_ = xs.allFinite() && ls.allFinite();
    if (!finite_) return;  // keep the previous iterate
    x_ = xs;
    z_l_ = Eigen::Map<const VectorX>(z_l, n);
    z_u_ = Eigen::Map<const VectorX>(z_u, n);
    lambda_ = ls;
    cost_ = obj;
    has_solution_ = true;
  }

  void begin_call(double budget) {
    call_start_ = Clock::now();
    budget_ = budget;
    eval_time_ = 0;
    evaluations_ = 0;
    iterations_ = 0;
    finite_ = false;
    level_ = 0;  // the problem's inputs may have changed since the last call
  }
  /// The problem's caches hold the full evaluation at x (the last point Ipopt asked for).
  bool evaluated_at(const VectorX& x) const { return level_ == 2 && x == last_x_; }

  OcpProblem& p_;
  VectorX x_, z_l_, z_u_, lambda_;
  double cost_ = 0, budget_ = 0, eval_time_ = 0;
  int iterations_ = 0, evaluations_ = 0;
  bool finite_ = false, has_solution_ = false;
  Clock::time_point call_start_;

 private:
  /// Evaluates at x what Ipopt asks for: the values alone (eval_f, eval_g: a line-search trial
  /// point needs no more), or with the derivatives (an accepted point).
  void update(const Ipopt::Number* x, bool new_x, bool derivatives) {
    if (new_x || level_ == 0) {
      level_ = 0;
      last_x_ = Eigen::Map<const VectorX>(x, p_.num_variables());
      ++evaluations_;
    }
    const int need = derivatives || !value_only_ ? 2 : 1;
    if (level_ >= need) return;
    const auto t0 = Clock::now();
    if (need == 2) {
      p_.evaluate(x);
    } else {
      p_.evaluate_values(x);
    }
    level_ = need;
    eval_time_ += seconds_since(t0);
  }
  bool value_only_;
  int level_ = 0;  // at last_x_: 0 nothing, 1 values, 2 values and derivatives
  VectorX last_x_;
};

SolverOptions resolved(SolverOptions o) {
  if (o.ipopt_call.empty()) {
    o.ipopt_call = lean_ipopt_available() && o.linear_solver != "mumps" ? "lean" : "stock";
  }
  if (o.ipopt_call != "lean" && o.ipopt_call != "stock") {
    throw std::invalid_argument("unknown ipopt_call '" + o.ipopt_call + "' (lean or stock)");
  }
  if (o.contact_encoding.empty())
    o.contact_encoding = o.ipopt_call == "lean" ? "constant" : "bounds";
  if (o.contact_encoding != "constant" && o.contact_encoding != "bounds") {
    throw std::invalid_argument("unknown contact_encoding '" + o.contact_encoding +
                                "' (constant or bounds)");
  }
  if (o.ipopt_call == "lean") {
    if (!lean_ipopt_available()) {
      throw std::invalid_argument(
          "ipopt_call lean: this build has no lean Ipopt call (no Ipopt algorithm headers at "
          "configure time: tools/setup.sh fetches them)");
    }
    if (o.contact_encoding != "constant") {
      throw std::invalid_argument("ipopt_call lean needs contact_encoding constant");
    }
    if (o.linear_solver == "mumps") {
      throw std::invalid_argument("ipopt_call lean needs linear_solver riccati or mumps-cached");
    }
  }
  return o;
}

SubsystemSolver::SubsystemSolver(OcpProblem& problem, const SolverOptions& options)
    : problem_(problem),
      admm_(add_admm_terms(problem)),
      warm_start_(problem),
      options_(resolved(options)),
      app_(IpoptApplicationFactory()),
      tnlp_(new IpoptTnlp(problem, options.value_only_trials)),
      kkt_cache_(options.kkt_cache_capacity, options.mumps_icntl,
                 options.linear_solver == "riccati") {
  problem_.set_contact_encoding(options_.contact_encoding == "constant"
                                    ? ContactEncoding::kConstantStructure
                                    : ContactEncoding::kBounds);
  // Links solver/ipopt_timers.cpp into every executable that runs Ipopt through this class.
  static_cast<void>(ipopt_timers_free());
  auto o = app_->Options();
  o->SetStringValue("sb", "yes");  // no banner
  o->SetIntegerValue("print_level", options.print_level);
  if (options.linear_solver == "mumps-cached" || options.linear_solver == "riccati") {
    // Our KKT solve through Ipopt's MA27 slot: the Riccati recursion (riccati_kkt.hpp) and/or MUMPS
    // with its analysis reused per pattern (kkt_factor_cache.hpp). The pivot tolerances are those
    // of Ipopt's MUMPS interface (mumps_pivtol, mumps_pivtolmax).
    KktFactorCache::register_with_ipopt();
    o->SetStringValue("linear_solver", "ma27");
    o->SetStringValue("linear_system_scaling", "none");
    o->SetNumericValue("ma27_pivtol", KktFactorCache::kInitialPivotTolerance);
    o->SetNumericValue("ma27_pivtolmax", 0.1);
  } else if (options.linear_solver == "mumps") {
    o->SetStringValue("linear_solver", "mumps");
    // MC64 permutation and scaling of the KKT matrix redone on every call cost about 40 % of a
    // one-iteration call on these problems and buy nothing at this conditioning.
    o->SetIntegerValue("mumps_permuting_scaling", 0);
    o->SetIntegerValue("mumps_scaling", 0);
  } else {
    throw std::runtime_error("unknown linear_solver '" + options.linear_solver +
                             "' (riccati, mumps-cached or mumps)");
  }
  // Ipopt's default of one forced iterative-refinement step costs a second MUMPS back-solve (about
  // 10 % of a one-iteration call). Refinement still runs whenever the KKT residual ratio exceeds
  // residual_ratio_max; after 40 warm one-iteration calls with a rolling trot the iterate moved by
  // at most 1e-11 (whole) / 2e-7 (front half), same costs (bench_ocp --ipopt ... to compare).
  o->SetIntegerValue("min_refinement_steps", 0);
  o->SetStringValue("hessian_approximation", "exact");  // our eval_h is the Gauss-Newton matrix
  o->SetStringValue("nlp_scaling_method", "none");
  o->SetStringValue("mu_strategy", options.mu_strategy);
  o->SetNumericValue("mu_init", options.mu_init);
  o->SetNumericValue("tol", options.tolerance);
  o->SetIntegerValue("max_iter", options.max_iterations);
  o->SetNumericValue("warm_start_bound_push", options.warm_start_push);
  o->SetNumericValue("warm_start_bound_frac", options.warm_start_push);
  o->SetNumericValue("warm_start_slack_bound_push", options.warm_start_push);
  o->SetNumericValue("warm_start_slack_bound_frac", options.warm_start_push);
  o->SetNumericValue("warm_start_mult_bound_push", options.warm_start_push);
  for (const auto& [name, value] : options.extra) {
    char* end = nullptr;
    const long i = std::strtol(value.c_str(), &end, 10);
    if (*end == '\0' && o->SetIntegerValue(name, static_cast<Ipopt::Index>(i))) continue;
    const double d = std::strtod(value.c_str(), &end);
    if (*end == '\0' && o->SetNumericValue(name, d)) continue;
    if (!o->SetStringValue(name, value)) {
      throw std::runtime_error("Ipopt rejected the option " + name + " = " + value);
    }
  }
  // An ipopt.opt in the working directory would silently override all of this.
  if (app_->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("Ipopt failed to initialize");
  }
  if (options_.ipopt_call == "lean") lean_ = std::make_unique<LeanIpopt>(app_, tnlp_);
}

SubsystemSolver::~SubsystemSolver() = default;

void SubsystemSolver::set_max_iterations(int n) {
  options_.max_iterations = n;
  app_->Options()->SetIntegerValue("max_iter", n);
}

void SubsystemSolver::set_time_budget(double seconds) { options_.time_budget = seconds; }

void SubsystemSolver::reset() { tnlp_->has_solution_ = false; }

void SubsystemSolver::warm_start_from(const VectorX& x) {
  tnlp_->x_ = x;
  tnlp_->z_l_.setZero();
  tnlp_->z_u_.setZero();
  tnlp_->lambda_.setZero();
  tnlp_->has_solution_ = true;
}

void SubsystemSolver::warm_start_from(const SubsystemSolver& other) {
  const IpoptTnlp& o = *other.tnlp_;
  if (o.x_.size() != tnlp_->x_.size() || o.lambda_.size() != tnlp_->lambda_.size()) {
    throw std::invalid_argument("warm_start_from: the other solver's problem has another layout");
  }
  tnlp_->x_ = o.x_;
  tnlp_->z_l_ = o.z_l_;
  tnlp_->z_u_ = o.z_u_;
  tnlp_->lambda_ = o.lambda_;
  tnlp_->has_solution_ = o.has_solution_;
}

const VectorX& SubsystemSolver::x() const { return tnlp_->x_; }
VectorX& SubsystemSolver::mutable_x() { return tnlp_->x_; }
const VectorX& SubsystemSolver::constraint_multipliers() const { return tnlp_->lambda_; }
bool SubsystemSolver::has_solution() const { return tnlp_->has_solution_; }

SolveResult SubsystemSolver::solve() {
  IpoptTnlp& t = *tnlp_;
  const bool cold = !t.has_solution_;
  if (cold) {
    t.x_ = initial_guess(problem_, admm_.wrench);
    t.z_l_.setZero();
    t.z_u_.setZero();
    t.lambda_.setZero();
  }
  warm_start_.prepare(t.x_, t.z_l_, t.z_u_, t.lambda_);
  t.begin_call(options_.time_budget);
  const auto t0 = Clock::now();
  const KktFactorCache::Activation active_cache(kkt_cache_);
  if (kkt_cache_.uses_riccati()) {
    // With the constant-structure encoding the layout never changes (only x_0's values do).
    const bool constant = problem_.contact_encoding() == ContactEncoding::kConstantStructure;
    if (!constant || first_call_) kkt_layout_ = kkt_stage_layout(problem_);
    kkt_cache_.set_stage_layout(&kkt_layout_);
  }
  Ipopt::ApplicationReturnStatus status;
  const long raised_before = kkt_cache_.stats().raised_pivot_tolerance;
  if (lean_) {
    status = lean_->optimize(!cold, last_call_raised_pivot_tolerance_);
  } else {
    app_->Options()->SetStringValue("warm_start_init_point", cold ? "no" : "yes");
    status = first_call_ ? app_->OptimizeTNLP(tnlp_) : app_->ReOptimizeTNLP(tnlp_);
  }
  first_call_ = false;
  last_call_raised_pivot_tolerance_ = kkt_cache_.stats().raised_pivot_tolerance != raised_before;
  SolveResult r;
  r.wall_time = seconds_since(t0);
  r.status = status;
  r.status_text = status_name(status);
  r.iterations = t.iterations_;
  r.eval_time = t.eval_time_;
  r.evaluations = t.evaluations_;
  r.cost = t.cost_;
  // A fixed-iteration call ends in Maximum_Iterations_Exceeded (or User_Requested_Stop on the
  // time budget) by design: its iterate is what ADMM and the MPC use.
  const bool expected =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level ||
      status == Ipopt::Maximum_Iterations_Exceeded || status == Ipopt::User_Requested_Stop ||
      status == Ipopt::Maximum_CpuTime_Exceeded;
  r.usable = expected && t.finite_;
  // The returned iterate is usually Ipopt's last trial point, already evaluated: the caches (and
  // so interface_terms) are at it. Evaluate only when it is not.
  if (!t.evaluated_at(t.x_)) problem_.evaluate(t.x_.data());
  r.max_dynamics_residual = problem_.max_dynamics_residual();
  return r;
}

KktStageLayout kkt_stage_layout(const OcpProblem& problem) {
  const int n = problem.num_variables(), m = problem.num_constraints();
  std::vector<double> x_l(n), x_u(n), g_l(m), g_u(m);
  problem.bounds(x_l.data(), x_u.data(), g_l.data(), g_u.data());
  const OcpLayout& layout = problem.layout();
  KktStageLayout l;
  l.num_stages = layout.N;
  l.state_size = layout.num_transition_rows();
  for (int i = 0; i < n; ++i) {
    if (x_l[i] == x_u[i]) continue;  // fixed: Ipopt makes it a parameter
    const int k = layout.stage_of_variable(i), local = i - layout.idx_v(k);
    l.x_stage.push_back(k);
    l.x_state.push_back(local < l.state_size ? local : -1);
  }
  for (int j = 0; j < m; ++j) {
    const int k = layout.stage_of_row(j), local = j - layout.constraint_offset(k);
    if (g_l[j] == g_u[j]) {
      l.c_stage.push_back(k);
      l.c_transition.push_back(local < l.state_size ? local : -1);
    } else {
      l.d_stage.push_back(k);
    }
  }
  return l;
}

std::string status_name(int status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "Ipopt_status_" + std::to_string(status);
  }
}

}  // namespace concord::solver
