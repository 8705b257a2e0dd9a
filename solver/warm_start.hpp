#pragma once
// Where each Ipopt call starts (docs/ocp.md): the solver side's policy, apart from the problem.

#include <vector>

#include "solver/ocp.hpp"

namespace concord::solver {

/// A feasible-looking start: every stage at the measured state, stance forces at their share,
/// the interface wrench (if any) at its target `wrench` (N entries, or empty: zero).
VectorX initial_guess(const OcpProblem& p, const std::vector<Vector6>& wrench);

/// Subsystem `sub`'s variables taken out of those of `whole` (a problem over the whole robot with
/// the same horizon and reference), e.g. to start a subsystem from the centralized solution; the
/// interface wrench at `wrench` (or zero); whole's placeholder forces (kConstantStructure) as zero.
VectorX restrict_from(const OcpProblem& sub, const OcpProblem& whole, const VectorX& x_whole,
                      const std::vector<Vector6>& wrench);

/// The receding-horizon warm start: keep the last solution unshifted, overwrite the initial
/// state, give feet that became stance a nominal force (and zero their multipliers), clip into
/// the bounds. With ContactEncoding::kConstantStructure, every swing foot's force is set to its
/// placeholder (which its rows then hold exactly), and a foot that just became a swing foot gets
/// its force rows' multipliers zeroed (they belonged to the stance rows). Holds its buffers, so
/// that a call allocates nothing.
class WarmStart {
 public:
  explicit WarmStart(const OcpProblem& p);
  /// x: n, z_l/z_u: n bound multipliers, lambda: m constraint multipliers.
  void prepare(VectorX& x, VectorX& z_l, VectorX& z_u, VectorX& lambda);

 private:
  const OcpProblem& p_;
  VectorX lower_, upper_, g_lower_, g_upper_;
  std::vector<char> was_stance_;  ///< per (stage, foot) at the last prepare(); empty before
};

}  // namespace concord::solver
