#include "coordinator/plan_fallback.hpp"

#include <algorithm>

namespace concord::coordinator {

bool command_from_plan(const control::SubsystemSolution& plan, const std::vector<double>& stage_dt,
                       double age, double hold, control::JointCommand& command) {
  const std::size_t N = stage_dt.size();
  if (N == 0 || plan.q_plan.size() != N + 1 || plan.v_plan.size() != N + 1 ||
      plan.tau_plan.size() != N || age < 0)
    return false;
  const double at = age + stage_dt[0];
  if (at > hold) return false;
  // The interval k that holds t (from its start on), and where in it t lies (s in [0, 1)); false
  // beyond the horizon.
  auto locate = [&](double t, std::size_t& k, double& s) {
    double start = 0;
    for (k = 0; k < N; ++k) {
      if (t < start + stage_dt[k] - 1e-12) {
        s = std::clamp((t - start) / stage_dt[k], 0.0, 1.0);
        return true;
      }
      start += stage_dt[k];
    }
    return false;
  };
  std::size_t k_tau = 0, k = 0;
  double s_tau = 0, s = 0;
  if (!locate(at, k, s) || !locate(age, k_tau, s_tau)) return false;
  const int nj = static_cast<int>(command.q_des.size());
  for (std::size_t j = 0; j < plan.joint_index.size(); ++j) {
    const int to = plan.joint_index[j];
    if (to < 0 || to >= nj) continue;  // not a joint of this robot: never applied
    const auto jj = static_cast<Eigen::Index>(j);
    command.tau_ff[to] = plan.tau_plan[k_tau][jj];
    command.q_des[to] = (1 - s) * plan.q_plan[k][jj] + s * plan.q_plan[k + 1][jj];
    command.v_des[to] = (1 - s) * plan.v_plan[k][jj] + s * plan.v_plan[k + 1][jj];
  }
  return true;
}

}  // namespace concord::coordinator
