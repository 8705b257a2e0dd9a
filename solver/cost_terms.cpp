#include "solver/cost_terms.hpp"

#include <functional>
#include <map>
#include <stdexcept>

#include "common/rbd/lie.hpp"
#include "solver/ocp.hpp"

namespace concord::solver {

bool StagePoint::terminal() const { return k == problem.num_stages(); }

ConfiguredTerm::ConfiguredTerm(const config::CostTermConfig& c, bool scales_with_base_share)
    : config_(c), share_(scales_with_base_share) {}

int ConfiguredTerm::dimension(const OcpProblem& p, int k) const {
  const bool terminal = k == p.num_stages();
  using config::CostStages;
  if ((config_.stages == CostStages::kRunning && terminal) ||
      (config_.stages == CostStages::kTerminal && !terminal)) {
    return 0;
  }
  return components(p, k);
}

double ConfiguredTerm::weight(const OcpProblem& p, int k, int i) const {
  const double w = config_.weight[static_cast<std::size_t>(i) % config_.weight.size()];
  return w * p.stage_weight(k) * (share_ ? p.subsystem().base_share : 1.0);
}

namespace {

/// Fills a selection residual: component i is x[first + i] - target(i).
template <typename Target>
void select(const StagePoint& s, int first, int count, Residual& out, bool derivatives,
            Target&& target) {
  for (int i = 0; i < count; ++i) {
    out.r[i] = s.x[first + i] - target(i);
    if (derivatives) out.index[i] = first + i;
  }
}

// --- The trunk (base terms, scaled by the subsystem's base share) ---

/// q_k's position toward the reference (m, world).
class BasePosition final : public ConfiguredTerm {
 public:
  explicit BasePosition(const config::CostTermConfig& c) : ConfiguredTerm(c, true) {}
  bool selection() const override { return true; }
  int components(const OcpProblem&, int) const override { return 3; }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    select(s, s.problem.idx_q(s.k), 3, out, derivatives,
           [&](int i) { return s.reference.base_position[i]; });
  }
};

/// The rotation error Log(R_ref^T R) (rad, body frame), valid at any attitude; its Jacobian in
/// the quaternion's coordinates is Jr^-1(r) times the tangent chain rule.
class BaseOrientation final : public ConfiguredTerm {
 public:
  explicit BaseOrientation(const config::CostTermConfig& c) : ConfiguredTerm(c, true) {}
  bool selection() const override { return false; }
  int components(const OcpProblem&, int) const override { return 3; }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    const Eigen::Quaterniond qk = rbd::base_orientation(s.q);
    out.r = rbd::log_quaternion(s.reference.base_orientation.conjugate() * qk);
    if (!derivatives) return;
    out.dq.setZero();
    out.dq.block<3, 4>(0, 3) =
        rbd::right_jacobian_inverse_so3(out.r.head<3>()) * s.T.block<3, 4>(3, 3);
  }
};

/// The base twist's linear (offset 0) or angular (offset 3) part toward the reference.
class BaseVelocity final : public ConfiguredTerm {
 public:
  BaseVelocity(const config::CostTermConfig& c, int offset)
      : ConfiguredTerm(c, true), offset_(offset) {}
  bool selection() const override { return true; }
  int components(const OcpProblem&, int) const override { return 3; }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    const auto& ref =
        offset_ == 0 ? s.reference.base_linear_velocity : s.reference.base_angular_velocity;
    select(s, s.problem.idx_v(s.k) + offset_, 3, out, derivatives, [&](int i) { return ref[i]; });
  }

 private:
  int offset_;
};

// --- The subsystem's own joints ---

/// Joint angles toward robot.nominal_joints (rad).
class JointPosture final : public ConfiguredTerm {
 public:
  explicit JointPosture(const config::CostTermConfig& c) : ConfiguredTerm(c, false) {}
  bool selection() const override { return true; }
  int components(const OcpProblem& p, int) const override { return p.model().num_joints(); }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    select(s, s.problem.idx_joint_q(s.k, 0), static_cast<int>(out.r.size()), out, derivatives,
           [&](int j) { return s.problem.posture_target(s.k, j); });
  }
};

/// Joint rates toward zero (rad/s).
class JointVelocity final : public ConfiguredTerm {
 public:
  explicit JointVelocity(const config::CostTermConfig& c) : ConfiguredTerm(c, false) {}
  bool selection() const override { return true; }
  int components(const OcpProblem& p, int) const override { return p.model().num_joints(); }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    select(s, s.problem.idx_joint_v(s.k, 0), static_cast<int>(out.r.size()), out, derivatives,
           [](int) { return 0.0; });
  }
};

/// Joint torques toward zero (N m); stages k < N.
class Torque final : public ConfiguredTerm {
 public:
  explicit Torque(const config::CostTermConfig& c) : ConfiguredTerm(c, false) {}
  bool selection() const override { return true; }
  int components(const OcpProblem& p, int k) const override {
    return k < p.num_stages() ? p.model().num_joints() : 0;
  }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    select(s, s.problem.idx_tau(s.k), static_cast<int>(out.r.size()), out, derivatives,
           [](int) { return 0.0; });
  }
};

// --- Feet and end effector ---

/// Each stance foot's force toward (0, 0, m g / n_stance), each swing foot's toward 0 (N); k < N.
/// A swing foot's placeholder (ContactEncoding::kConstantStructure) toward its own value, where
/// its no-slip rows hold it: it costs nothing, as the fixed zero force of the bounds encoding.
class ContactForce final : public ConfiguredTerm {
 public:
  explicit ContactForce(const config::CostTermConfig& c) : ConfiguredTerm(c, false) {}
  bool selection() const override { return true; }
  int components(const OcpProblem& p, int k) const override {
    return k < p.num_stages() ? 3 * p.num_feet() : 0;
  }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    select(s, s.problem.idx_lambda(s.k), 3 * s.problem.num_feet(), out, derivatives, [&](int i) {
      if (s.problem.placeholder(s.k, i / 3)) return s.problem.placeholder_force(s.k)[i % 3];
      const bool stance = s.reference.contact[s.problem.robot_foot(i / 3)];
      return (stance && i % 3 == 2) ? s.reference.nominal_force : 0.0;
    });
  }
};

/// Each swing foot's position toward its trajectory (m, world); zero for stance feet and for
/// feet the gait holds up (StageReference::held_up: the joint posture holds their legs).
class SwingFoot final : public ConfiguredTerm {
 public:
  explicit SwingFoot(const config::CostTermConfig& c) : ConfiguredTerm(c, false) {}
  bool selection() const override { return false; }
  int components(const OcpProblem& p, int) const override { return 3 * p.num_feet(); }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    if (derivatives) out.dq.setZero();
    for (int i = 0; i < s.problem.num_feet(); ++i) {
      const int foot = s.problem.robot_foot(i);
      if (s.contact.contact[foot] || s.reference.held_up_at(foot)) {
        out.r.segment<3>(3 * i).setZero();
        continue;
      }
      out.r.segment<3>(3 * i) = s.foot_position[i] - s.reference.foot_position[foot];
      if (derivatives) out.dq.middleRows<3>(3 * i) = s.foot_position_q[i];
    }
  }
};

/// The end effector toward the reference (m), in the reference's frame; in the subsystem that
/// owns the arm. Trunk frame: r = R^T (p_ee - p_base), whose dr/dq (tangent) is R^T J_ee - [I 0 ..]
/// on the base's linear part, + [r]x on its angular part (both base tangent parts are in the base
/// frame). World frame: r = p_ee - target, dr/dq (tangent) the linear rows of the world-aligned
/// frame Jacobian.
class EndEffector final : public ConfiguredTerm {
 public:
  explicit EndEffector(const config::CostTermConfig& c) : ConfiguredTerm(c, false) {}
  bool selection() const override { return false; }
  int components(const OcpProblem& p, int) const override {
    return p.end_effector_frame() >= 0 ? 3 : 0;
  }
  void residual(const StagePoint& s, Residual& out, bool derivatives) const override {
    const rbd::Model& m = s.problem.model();
    const int frame = s.problem.end_effector_frame();
    if (s.reference.end_effector_frame == control::EndEffectorFrame::kWorld) {
      rbd::Matrix3 R;
      rbd::Vector3 p;
      rbd::frame_placement(m, s.data, frame, R, p);
      out.r = p - s.reference.end_effector_position;
      if (!derivatives) return;
      rbd::frame_jacobian(m, s.data, frame, rbd::ReferenceFrame::kLocalWorldAligned, out.scratch);
      out.dq.noalias() = out.scratch.topRows<3>() * s.T;
      return;
    }
    const rbd::Vector3 rel = rbd::frame_position_in_base(m, s.data, frame);
    out.r = rel - s.reference.end_effector_position;
    if (!derivatives) return;
    rbd::frame_jacobian(m, s.data, frame, rbd::ReferenceFrame::kLocalWorldAligned, out.scratch);
    out.tangent.noalias() = s.data.R[0].transpose() * out.scratch.topRows<3>();
    out.tangent.block<3, 3>(0, 0) -= rbd::Matrix3::Identity();
    out.tangent.block<3, 3>(0, 3) += rbd::skew(rel);
    out.dq.noalias() = out.tangent * s.T;
  }
};

using Factory = std::function<std::unique_ptr<CostTerm>(const config::CostTermConfig&)>;

template <typename Term>
Factory make() {
  return [](const config::CostTermConfig& c) { return std::make_unique<Term>(c); };
}

/// Every term ocp.costs may name, with the length its weight list may have besides 1.
const std::map<std::string, std::pair<Factory, std::size_t>>& registry() {
  static const std::map<std::string, std::pair<Factory, std::size_t>> terms = {
      {"base_position", {make<BasePosition>(), 3}},
      {"base_orientation", {make<BaseOrientation>(), 3}},
      {"base_linear_velocity",
       {[](const config::CostTermConfig& c) { return std::make_unique<BaseVelocity>(c, 0); }, 3}},
      {"base_angular_velocity",
       {[](const config::CostTermConfig& c) { return std::make_unique<BaseVelocity>(c, 3); }, 3}},
      {"joint_posture", {make<JointPosture>(), 1}},
      {"joint_velocity", {make<JointVelocity>(), 1}},
      {"torque", {make<Torque>(), 1}},
      {"contact_force", {make<ContactForce>(), 3}},
      {"swing_foot", {make<SwingFoot>(), 3}},
      {"end_effector", {make<EndEffector>(), 3}},
  };
  return terms;
}

}  // namespace

std::vector<std::string> known_cost_terms() {
  std::vector<std::string> names;
  for (const auto& kv : registry()) names.push_back(kv.first);
  return names;
}

std::vector<std::unique_ptr<CostTerm>> make_cost_terms(const OcpProblem& p) {
  const config::Config& config = p.config();
  std::vector<std::unique_ptr<CostTerm>> terms;
  for (const auto& c : config.ocp.costs) {
    const auto it = registry().find(c.term);
    if (it == registry().end()) {
      std::string known;
      for (const auto& name : known_cost_terms()) known += (known.empty() ? "" : ", ") + name;
      throw std::runtime_error(config.source + ": " + c.where + ".term: unknown cost term '" +
                               c.term + "' (known: " + known + ")");
    }
    const std::size_t period = it->second.second;
    if (c.weight.size() != 1 && c.weight.size() != period) {
      throw std::runtime_error(config.source + ": " + c.where + ".weight: " + c.term +
                               " takes one weight or " + std::to_string(period) + ", got " +
                               std::to_string(c.weight.size()));
    }
    terms.push_back(it->second.first(c));
  }
  return terms;
}

}  // namespace concord::solver
