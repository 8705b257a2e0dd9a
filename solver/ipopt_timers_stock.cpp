// CONCORD_IPOPT_FREE_TIMERS off: Ipopt keeps its own CPU-time functions (ipopt_timers.cpp).
#include "solver/ipopt_solver.hpp"

namespace concord::solver {
bool ipopt_timers_free() { return false; }
}  // namespace concord::solver
