// Ipopt's CPU-time functions as the solver library defines them (solver/ipopt_timers.cpp): the
// definitions must take the place of libipopt's inside the library's own code (which calls them
// through its PLT), or its timers keep making getrusage calls.
#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "solver/ipopt_solver.hpp"

namespace concord::solver {
namespace {

/// min (x - 1)^2 + (y - 2)^2 s.t. x + y <= 2, x, y in [0, 10].
class SmallQp : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 2;
    m = 1;
    nnz_jac = 2;
    nnz_h = 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    x_l[0] = x_l[1] = 0;
    x_u[0] = x_u[1] = 10;
    g_l[0] = -1e20;
    g_u[0] = 2;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    x[0] = x[1] = 0.5;
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    g[0] = 2 * (x[0] - 1);
    g[1] = 2 * (x[1] - 2);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = x[0] + x[1];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      rows[0] = rows[1] = 0;
      cols[0] = 0;
      cols[1] = 1;
    } else {
      values[0] = values[1] = 1;
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      rows[0] = cols[0] = 0;
      rows[1] = cols[1] = 1;
    } else {
      values[0] = values[1] = 2 * obj_factor;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x0 = x[0];
    x1 = x[1];
  }
  double x0 = 0, x1 = 0;
};

// Ipopt's statistics sum the CPU time its timed tasks measured, inside libipopt's code: zero when
// the library's calls of CpuTime() and SysTime() reach the definitions of solver/ipopt_timers.cpp.
TEST(IpoptTimers, IpoptsOwnTimersReadTheSolverLibrarysClock) {
  if (!ipopt_timers_free()) GTEST_SKIP() << "built with CONCORD_IPOPT_FREE_TIMERS=OFF";
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  ASSERT_EQ(app->Initialize(""), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<SmallQp> qp = new SmallQp;
  // Enough work that the process's real CPU time has advanced well past zero.
  volatile double sink = 0;
  for (int i = 0; i < 2000000; ++i) sink = sink + 1e-9 * i;
  ASSERT_EQ(app->OptimizeTNLP(qp), Ipopt::Solve_Succeeded);
  EXPECT_NEAR(qp->x0, 0.5, 1e-6);  // the projection of (1, 2) onto x + y <= 2
  EXPECT_NEAR(qp->x1, 1.5, 1e-6);
  ASSERT_TRUE(Ipopt::IsValid(app->Statistics()));
  EXPECT_EQ(app->Statistics()->TotalCpuTime(), 0.0);
  EXPECT_EQ(app->Statistics()->TotalSysTime(), 0.0);
  EXPECT_GT(app->Statistics()->TotalWallclockTime(), 0.0);  // Ipopt's own, untouched
}

}  // namespace
}  // namespace concord::solver
