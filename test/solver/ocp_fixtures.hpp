#pragma once
// Shared set-up of the OCP tests: the Aliengo config, a standing initial state and references.
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "solver/ocp.hpp"

namespace concord::solver::testing {

inline config::Config aliengo_config() {
  return config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
}

inline config::Config aliengo_z1_config() {
  return config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo_z1.yaml");
}

/// The nominal standing state of a subsystem: trunk at 0.3748 m (feet on the ground), at rest.
inline void standing_state(const OcpProblem& p, VectorX& q, VectorX& v) {
  q = p.model().neutral();
  q[2] = 0.3748;
  const auto names = p.model().joint_names();
  for (std::size_t j = 0; j < names.size(); ++j)
    q[7 + j] = p.config().robot.nominal_joints.at(names[j]);
  v = VectorX::Zero(p.model().nv);
}

/// N + 1 references at the standing pose; feet in `swing` (robot foot indices) swing at stages
/// [swing_from, swing_to) with a 5 cm target height.
inline std::vector<StageReference> standing_reference(const OcpProblem& p,
                                                      std::vector<int> swing = {},
                                                      int swing_from = 0, int swing_to = 0) {
  const auto& feet = p.config().robot.feet;
  std::vector<StageReference> ref(p.num_stages() + 1);
  const double mass = 24.937;
  for (int k = 0; k <= p.num_stages(); ++k) {
    auto& r = ref[k];
    r.base_position = Vector3(0, 0, 0.375);
    r.contact.assign(feet.size(), true);
    r.foot_position.assign(feet.size(), Vector3(0, 0, 0.0265));
    for (int f : swing) {
      if (k >= swing_from && k < swing_to) {
        r.contact[f] = false;
        r.foot_position[f].z() = 0.0765;
      }
    }
    int stance = 0;
    for (bool c : r.contact) stance += c;
    r.nominal_force = mass * 9.81 / std::max(1, stance);
    const auto& ee = p.config().robot.end_effector_target;
    r.end_effector_position = Vector3(ee[0], ee[1], ee[2]);
  }
  return ref;
}

}  // namespace concord::solver::testing
