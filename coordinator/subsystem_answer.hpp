#pragma once
// A subsystem's ADMM answer straight from its problem (no messages): for in-process tools and
// tests.

#include "coordinator/admm.hpp"
#include "solver/ocp.hpp"

namespace concord::coordinator {

/// The answer of subsystem problem p at its point x: base twists, free twists, mobilities,
/// wrenches. Evaluates p at x first.
inline SubsystemAnswer answer_from(solver::OcpProblem& p, const solver::VectorX& x) {
  p.evaluate(x.data());
  SubsystemAnswer a;
  a.usable = true;
  for (int k = 0; k <= p.num_stages(); ++k) a.base_twist.push_back(x.segment<6>(p.idx_v(k)));
  for (int k = 0; k < p.num_stages(); ++k) {
    Vector6 w;
    Matrix6 A;
    p.interface_terms(x.data(), k, w, A);
    a.free_twist.push_back(w);
    a.mobility.push_back(A);
    a.wrench.push_back(p.has_interface() ? Vector6(x.segment<6>(p.idx_wrench(k)))
                                         : Vector6::Zero());
  }
  return a;
}

}  // namespace concord::coordinator
