// Ipopt's two CPU-time functions, defined here so that the executable's definitions take the
// place of libipopt's (CONCORD_IPOPT_FREE_TIMERS, on by default; docs/ocp.md).
//
// Why: every timed section of Ipopt 3.11.9 (TimedTask::Start and End, around each step of every
// iteration) reads Ipopt::CpuTime() and Ipopt::SysTime(), each a getrusage system call, and they
// cannot be switched off in 3.11: about 130 system calls per one-iteration call of a half's
// problem, 10-13 % of the call. libipopt calls both through its PLT, so a definition in the
// executable interposes (test_ipopt_timers checks that Ipopt's own CPU-time statistics read these,
// and test_ipopt_timers_linked.sh that every executable linking Ipopt exports them). Consequence:
// Ipopt's max_cpu_time can never trigger; SolverOptions::time_budget (wall clock, checked in
// intermediate_callback) is the budget that works. Ipopt's WallclockTime() stays Ipopt's.
#include <IpUtils.hpp>

#include "solver/ipopt_solver.hpp"

namespace Ipopt {
Number CpuTime() { return 0.0; }
Number SysTime() { return 0.0; }
}  // namespace Ipopt

namespace concord::solver {
bool ipopt_timers_free() { return true; }
}  // namespace concord::solver
