// Built without the algorithm-level headers of Ipopt (cmake/ConcordIpoptAlgorithm.cmake): there is
// no lean call, and resolved() (ipopt_solver.hpp) refuses ipopt_call "lean" before one is made.
#include <stdexcept>

#include "solver/ipopt_solver.hpp"
#include "solver/lean_ipopt.hpp"

namespace concord::solver {

bool lean_ipopt_available() { return false; }

struct LeanIpopt::Objects {};

LeanIpopt::LeanIpopt(const Ipopt::SmartPtr<Ipopt::IpoptApplication>&,
                     const Ipopt::SmartPtr<Ipopt::TNLP>&) {
  throw std::logic_error("this build has no lean Ipopt call");
}

LeanIpopt::~LeanIpopt() = default;

Ipopt::ApplicationReturnStatus LeanIpopt::optimize(bool, bool) {
  throw std::logic_error("this build has no lean Ipopt call");
}

}  // namespace concord::solver
