#include "solver/lean_ipopt.hpp"

#include "solver/ipopt_solver.hpp"

// The algorithm-level headers of the installed Ipopt (fetched by tools/setup.sh).
#include <IpAlgBuilder.hpp>
#include <IpAugRestoSystemSolver.hpp>
#include <IpBacktrackingLineSearch.hpp>
#include <IpDefaultIterateInitializer.hpp>
#include <IpExactHessianUpdater.hpp>
#include <IpFilterLSAcceptor.hpp>
#include <IpIpoptAlg.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpLeastSquareMults.hpp>
#include <IpMa27TSolverInterface.hpp>
#include <IpMonotoneMuUpdate.hpp>
#include <IpOptErrorConvCheck.hpp>
#include <IpOrigIpoptNLP.hpp>
#include <IpOrigIterationOutput.hpp>
#include <IpPDFullSpaceSolver.hpp>
#include <IpPDPerturbationHandler.hpp>
#include <IpPDSearchDirCalc.hpp>
#include <IpRestoFilterConvCheck.hpp>
#include <IpRestoIterateInitializer.hpp>
#include <IpRestoIterationOutput.hpp>
#include <IpRestoMinC_1Nrm.hpp>
#include <IpRestoRestoPhase.hpp>
#include <IpStdAugSystemSolver.hpp>
#include <IpTNLPAdapter.hpp>
#include <IpTSymLinearSolver.hpp>
#include <IpWarmStartIterateInitializer.hpp>
#include <new>
#include <stdexcept>
#include <string>

namespace concord::solver {

using namespace Ipopt;

bool lean_ipopt_available() { return true; }

namespace {

/// The restoration phase, initialized when a call first enters it rather than with the line
/// search: its initialization (a copy of the whole options list, the restoration algorithm's
/// strategies) is most of BacktrackingLineSearch::Initialize, and one-iteration calls almost never
/// need it.
class LazyRestorationPhase : public RestorationPhase {
 public:
  explicit LazyRestorationPhase(const SmartPtr<RestorationPhase>& phase) : phase_(phase) {}
  bool InitializeImpl(const OptionsList& options, const std::string& prefix) override {
    options_ = &options;
    prefix_ = prefix;
    initialized_ = false;
    return true;
  }
  bool PerformRestoration() override {
    if (!initialized_) {
      if (!phase_->Initialize(Jnlst(), IpNLP(), IpData(), IpCq(), *options_, prefix_)) {
        return false;
      }
      initialized_ = true;
    }
    return phase_->PerformRestoration();
  }

 private:
  SmartPtr<RestorationPhase> phase_;
  const OptionsList* options_ = nullptr;
  std::string prefix_;
  bool initialized_ = false;
};

/// Throws unless option `name` has `value` (the object graph below is the builder's for it).
void require(const OptionsList& options, const std::string& name, const std::string& value,
             const std::string& prefix = "") {
  std::string v;
  options.GetStringValue(name, v, prefix);
  if (v != value) {
    throw std::invalid_argument("the lean Ipopt call needs the Ipopt option " + prefix + name +
                                " = " + value + ", not " + v);
  }
}

ApplicationReturnStatus application_status(SolverReturn s) {
  switch (s) {  // as IpoptApplication::call_optimize maps them
    case SUCCESS:
      return Solve_Succeeded;
    case MAXITER_EXCEEDED:
      return Maximum_Iterations_Exceeded;
    case CPUTIME_EXCEEDED:
      return Maximum_CpuTime_Exceeded;
    case STOP_AT_TINY_STEP:
      return Search_Direction_Becomes_Too_Small;
    case STOP_AT_ACCEPTABLE_POINT:
      return Solved_To_Acceptable_Level;
    case FEASIBLE_POINT_FOUND:
      return Feasible_Point_Found;
    case DIVERGING_ITERATES:
      return Diverging_Iterates;
    case RESTORATION_FAILURE:
      return Restoration_Failed;
    case ERROR_IN_STEP_COMPUTATION:
      return Error_In_Step_Computation;
    case LOCAL_INFEASIBILITY:
      return Infeasible_Problem_Detected;
    case USER_REQUESTED_STOP:
      return User_Requested_Stop;
    case INVALID_NUMBER_DETECTED:
      return Invalid_Number_Detected;
    case TOO_FEW_DEGREES_OF_FREEDOM:
      return Not_Enough_Degrees_Of_Freedom;
    default:
      return Internal_Error;
  }
}

}  // namespace

struct LeanIpopt::Objects {
  SmartPtr<IpoptApplication> app;
  SmartPtr<Journalist> jnlst;
  SmartPtr<OptionsList> options;
  SmartPtr<NLP> nlp;
  SmartPtr<IpoptNLP> ip_nlp;
  SmartPtr<IpoptData> ip_data;
  SmartPtr<IpoptCalculatedQuantities> ip_cq;
  SmartPtr<IpoptAlgorithm> alg;
  // The strategies whose state each call must start from fresh (see optimize()).
  SmartPtr<MuUpdate> mu_update;
  SmartPtr<SearchDirectionCalculator> search_direction;
  SmartPtr<PDPerturbationHandler> perturbation;
  SmartPtr<LineSearch> line_search;
  SmartPtr<ConvergenceCheck> conv_check;
  int mode = 0;                 // of the last full initialization: 1 cold, 2 warm, 0 none
  bool have_structure = false;  // a call has run on the problem's structure

  void build();
  SolverReturn run(bool warm, bool linear_solver_changed, long& full, long& lean);
  void finalize(SolverReturn status);
};

// The object graph AlgorithmBuilder::BuildBasicAlgorithm makes for the options require()d in the
// constructor (Ipopt 3.11.9), with the restoration phase behind LazyRestorationPhase.
void LeanIpopt::Objects::build() {
  AlgorithmBuilder builder;
  builder.BuildIpoptObjects(*jnlst, *options, "", nlp, ip_nlp, ip_data, ip_cq);

  SmartPtr<ConvergenceCheck> conv = new OptimalityErrorConvergenceCheck();
  SmartPtr<SparseSymLinearSolverInterface> interface = new Ma27TSolverInterface();
  SmartPtr<SymLinearSolver> linear = new TSymLinearSolver(interface, nullptr);
  SmartPtr<AugSystemSolver> aug = new StdAugSystemSolver(*linear);
  perturbation = new PDPerturbationHandler();
  SmartPtr<PDSystemSolver> pd = new PDFullSpaceSolver(*aug, *perturbation);
  SmartPtr<EqMultiplierCalculator> eq_mult = new LeastSquareMultipliers(*aug);
  SmartPtr<IterateInitializer> warm_init = new WarmStartIterateInitializer();
  SmartPtr<IterateInitializer> init = new DefaultIterateInitializer(eq_mult, warm_init, aug);

  // The restoration phase: its own algorithm over the same linear solver.
  SmartPtr<AugSystemSolver> resto_aug = new AugRestoSystemSolver(*aug);
  SmartPtr<PDPerturbationHandler> resto_perturbation = new PDPerturbationHandler();
  SmartPtr<PDSystemSolver> resto_pd = new PDFullSpaceSolver(*resto_aug, *resto_perturbation);
  SmartPtr<RestoFilterConvergenceCheck> resto_conv = new RestoFilterConvergenceCheck();
  SmartPtr<RestoRestorationPhase> resto_resto = new RestoRestorationPhase();
  SmartPtr<BacktrackingLSAcceptor> resto_acceptor = new FilterLSAcceptor(GetRawPtr(resto_pd));
  SmartPtr<LineSearch> resto_line_search =
      new BacktrackingLineSearch(resto_acceptor, GetRawPtr(resto_resto), GetRawPtr(resto_conv));
  SmartPtr<MuUpdate> resto_mu = new MonotoneMuUpdate(GetRawPtr(resto_line_search));
  SmartPtr<EqMultiplierCalculator> resto_eq_mult = new LeastSquareMultipliers(*resto_aug);
  SmartPtr<IterateInitializer> resto_init = new RestoIterateInitializer(resto_eq_mult);
  SmartPtr<IterationOutput> resto_output = new RestoIterationOutput(nullptr);
  SmartPtr<HessianUpdater> resto_hessian = new ExactHessianUpdater();
  SmartPtr<SearchDirectionCalculator> resto_search = new PDSearchDirCalculator(GetRawPtr(resto_pd));
  SmartPtr<IpoptAlgorithm> resto_alg = new IpoptAlgorithm(
      resto_search, GetRawPtr(resto_line_search), GetRawPtr(resto_mu), GetRawPtr(resto_conv),
      resto_init, resto_output, resto_hessian, resto_eq_mult);
  SmartPtr<RestorationPhase> resto =
      new LazyRestorationPhase(new MinC_1NrmRestorationPhase(*resto_alg, eq_mult));

  SmartPtr<BacktrackingLSAcceptor> acceptor = new FilterLSAcceptor(GetRawPtr(pd));
  line_search = new BacktrackingLineSearch(acceptor, GetRawPtr(resto), conv);
  resto_conv->SetOrigLSAcceptor(*acceptor);
  mu_update = new MonotoneMuUpdate(GetRawPtr(line_search));
  search_direction = new PDSearchDirCalculator(GetRawPtr(pd));
  conv_check = conv;
  alg = new IpoptAlgorithm(search_direction, line_search, mu_update, conv_check, init,
                           new OrigIterationOutput(), new ExactHessianUpdater(), eq_mult);
}

SolverReturn LeanIpopt::Objects::run(bool warm, bool linear_solver_changed, long& full,
                                     long& lean) {
  const int want = warm ? 2 : 1;
  OptionsList& opt = *options;
  if (want != mode || !have_structure) {
    // As ReOptimizeTNLP: everything initialized; the structure kept once it exists.
    opt.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    opt.SetStringValue("warm_start_same_structure", have_structure ? "yes" : "no");
    mode = 0;
    alg->Initialize(*jnlst, *ip_nlp, *ip_data, *ip_cq, opt, "");
    mode = want;
    ++full;
  } else {
    // Only what holds per-call state, in IpoptAlgorithm::InitializeImpl's order: the iteration
    // counter, barrier parameter and flags (data, then the barrier update, which sets mu_init),
    // the caches' adjustment counters, the perturbation handler (its degeneracy tests and last
    // perturbations), the filter and the line search's flags, the convergence check's counters
    // and max_iter. The linear solver's state is its structure, kept, and its pivot tolerance,
    // which only an inaccurate solve raises: then the search direction's whole chain (system
    // solver, augmented system, linear solver) is re-initialized, as ReOptimizeTNLP does every
    // time. The problem's structure, the iterate initializer, the output and the Hessian updater
    // hold no per-call state.
    ip_data->Initialize(*jnlst, opt, "");
    ip_cq->Initialize(*jnlst, opt, "");
    mu_update->Initialize(*jnlst, *ip_nlp, *ip_data, *ip_cq, opt, "");
    if (linear_solver_changed) {
      search_direction->Initialize(*jnlst, *ip_nlp, *ip_data, *ip_cq, opt, "");
    } else {
      perturbation->Initialize(*jnlst, *ip_nlp, *ip_data, *ip_cq, opt, "");
    }
    line_search->Initialize(*jnlst, *ip_nlp, *ip_data, *ip_cq, opt, "");
    conv_check->Initialize(*jnlst, *ip_nlp, *ip_data, *ip_cq, opt, "");
    ++lean;
  }
  const SolverReturn status = alg->Optimize();
  have_structure = true;
  return status;
}

// What IpoptApplication::call_optimize hands the NLP after Optimize.
void LeanIpopt::Objects::finalize(SolverReturn status) {
  const IpoptData& d = *ip_data;
  if (!IsValid(d.curr()) || !IsValid(d.curr()->x())) return;
  switch (status) {
    case SUCCESS:
    case MAXITER_EXCEEDED:
    case STOP_AT_TINY_STEP:
    case STOP_AT_ACCEPTABLE_POINT:
    case LOCAL_INFEASIBILITY:
    case USER_REQUESTED_STOP:
    case FEASIBLE_POINT_FOUND:
    case DIVERGING_ITERATES:
    case RESTORATION_FAILURE:
    case ERROR_IN_STEP_COMPUTATION:
      ip_nlp->FinalizeSolution(status, *d.curr()->x(), *d.curr()->z_L(), *d.curr()->z_U(),
                               *ip_cq->curr_c(), *ip_cq->curr_d(), *d.curr()->y_c(),
                               *d.curr()->y_d(), ip_cq->curr_f(), GetRawPtr(ip_data),
                               GetRawPtr(ip_cq));
      return;
    default: {
      SmartPtr<Vector> c = d.curr()->y_c()->MakeNew(), dd = d.curr()->y_d()->MakeNew();
      SmartPtr<Vector> zl = d.curr()->z_L()->MakeNew(), zu = d.curr()->z_U()->MakeNew();
      c->Set(0.);
      dd->Set(0.);
      zl->Set(0.);
      zu->Set(0.);
      ip_nlp->FinalizeSolution(status, *d.curr()->x(), *zl, *zu, *c, *dd, *c, *dd, 0.,
                               GetRawPtr(ip_data), GetRawPtr(ip_cq));
    }
  }
}

LeanIpopt::LeanIpopt(const SmartPtr<IpoptApplication>& app, const SmartPtr<TNLP>& tnlp)
    : o_(std::make_unique<Objects>()) {
  o_->app = app;
  o_->jnlst = app->Jnlst();
  o_->options = app->Options();
  const OptionsList& opt = *o_->options;
  require(opt, "linear_solver", "ma27");
  require(opt, "linear_system_scaling", "none");
  require(opt, "mu_strategy", "monotone");
  require(opt, "mu_strategy", "monotone", "resto.");
  require(opt, "line_search_method", "filter");
  require(opt, "line_search_method", "filter", "resto.");
  require(opt, "hessian_approximation", "exact");
  require(opt, "mehrotra_algorithm", "no");
  require(opt, "replace_bounds", "no");
  o_->nlp = new TNLPAdapter(GetRawPtr(tnlp), ConstPtr(o_->jnlst));
  o_->build();
}

LeanIpopt::~LeanIpopt() = default;

ApplicationReturnStatus LeanIpopt::optimize(bool warm, bool linear_solver_changed) {
  SolverReturn status = INTERNAL_ERROR;
  try {
    status = o_->run(warm, linear_solver_changed, full_, lean_);
    o_->finalize(status);
  } catch (TOO_FEW_DOF& e) {
    e.ReportException(*o_->jnlst, J_MOREDETAILED);
    o_->mode = 0;
    return Not_Enough_Degrees_Of_Freedom;
  } catch (IpoptException& e) {
    e.ReportException(*o_->jnlst, J_ERROR);
    o_->mode = 0;  // the next call initializes everything again
    o_->have_structure = false;
    return Unrecoverable_Exception;
  } catch (std::bad_alloc&) {
    o_->mode = 0;
    o_->have_structure = false;
    return Insufficient_Memory;
  } catch (...) {  // as IpoptApplication without rethrow_nonipoptexception
    o_->mode = 0;
    o_->have_structure = false;
    return NonIpopt_Exception_Thrown;
  }
  if (status != SUCCESS && status != MAXITER_EXCEEDED && status != USER_REQUESTED_STOP &&
      status != STOP_AT_ACCEPTABLE_POINT) {
    o_->mode = 0;  // after a failure, the next call starts as ReOptimizeTNLP would
  }
  return application_status(status);
}

}  // namespace concord::solver
