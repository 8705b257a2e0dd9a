#include "solver/constraint_terms.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

#include "solver/ocp.hpp"

namespace concord::solver {
namespace {

/// The constant-structure encoding: every foot keeps its stance rows (solver/ocp.hpp).
bool constant_structure(const OcpProblem& p) {
  return p.contact_encoding() == ContactEncoding::kConstantStructure;
}

/// Friction pyramid of each foot, 4 rows: +-lambda_x - mu lambda_z <= 0, +-lambda_y - mu lambda_z
/// <= 0 (mu = ocp.friction_mu). A swing foot's rows are free with the bounds encoding; with the
/// constant one every foot keeps the stance rows (its placeholder force lies inside the pyramid).
class FrictionCone final : public ConstraintTerm {
 public:
  std::string name() const override { return "friction_cone"; }
  int rows(const OcpProblem& p) const override { return 4 * p.num_feet(); }
  int rows_per_foot() const override { return 4; }
  StageVariables reads() const override { return {false, false, true, false, false}; }
  void bounds(const OcpProblem& p, int k, double* lower, double* upper) const override {
    for (int i = 0; i < p.num_feet(); ++i) {
      const bool stance = p.stance(k, i) || constant_structure(p);
      for (int r = 0; r < 4; ++r) {
        lower[4 * i + r] = -kInfinity;
        upper[4 * i + r] = stance ? 0.0 : kInfinity;
      }
    }
  }
  void values(const ConstraintPoint& s, double* g) const override {
    const double mu = s.problem.config().ocp.friction_mu;
    for (int i = 0; i < s.problem.num_feet(); ++i) {
      const Eigen::Map<const rbd::Vector3> l(s.x + s.problem.idx_lambda(s.k) + 3 * i);
      g[4 * i + 0] = l.x() - mu * l.z();
      g[4 * i + 1] = -l.x() - mu * l.z();
      g[4 * i + 2] = l.y() - mu * l.z();
      g[4 * i + 3] = -l.y() - mu * l.z();
    }
  }
  void jacobian(const ConstraintPoint& s, int first_row, TripletWriter& w) const override {
    const double mu = s.problem.config().ocp.friction_mu;
    for (int i = 0; i < s.problem.num_feet(); ++i) {
      const int il = s.problem.idx_lambda(s.k) + 3 * i;
      for (int r = 0; r < 4; ++r) {
        w.add(first_row + 4 * i + r, il + r / 2, (r % 2 == 0) ? 1.0 : -1.0);
        w.add(first_row + 4 * i + r, il + 2, -mu);
      }
    }
  }
};

/// No slip, 3 rows per foot: a stance foot's velocity at (q_k, v_{k+1}) is zero (m/s, world);
/// a swing foot's rows are free with the bounds encoding. With the constant encoding the rows also
/// have entries on the foot's force, and a swing foot's rows hold its placeholder instead (force -
/// placeholder_force = 0, the velocity entries then zero): equalities whatever the contacts.
class NoSlip final : public ConstraintTerm {
 public:
  std::string name() const override { return "no_slip"; }
  int rows(const OcpProblem& p) const override { return 3 * p.num_feet(); }
  int rows_per_foot() const override { return 3; }
  StageVariables reads() const override { return {false, true, true, true, false}; }
  void bounds(const OcpProblem& p, int k, double* lower, double* upper) const override {
    for (int i = 0; i < p.num_feet(); ++i) {
      const bool stance = p.stance(k, i) || constant_structure(p);
      for (int r = 0; r < 3; ++r) {
        lower[3 * i + r] = stance ? 0.0 : -kInfinity;
        upper[3 * i + r] = stance ? 0.0 : kInfinity;
      }
    }
  }
  void values(const ConstraintPoint& s, double* g) const override {
    const OcpProblem& p = s.problem;
    for (int i = 0; i < p.num_feet(); ++i) {
      const Eigen::Map<const rbd::Vector3> l(s.x + p.idx_lambda(s.k) + 3 * i);
      Eigen::Map<rbd::Vector3>(g + 3 * i) =
          p.placeholder(s.k, i) ? rbd::Vector3(l - p.placeholder_force(s.k)) : s.stage.slip[i];
    }
  }
  void jacobian(const ConstraintPoint& s, int first_row, TripletWriter& w) const override {
    const OcpProblem& p = s.problem;
    const bool constant = constant_structure(p);
    const int iq = p.idx_q(s.k), ivn = p.idx_v(s.k + 1), nq = p.model().nq, nv = p.model().nv;
    for (int i = 0; i < p.num_feet(); ++i) {
      const double moving = p.placeholder(s.k, i) ? 0.0 : 1.0;
      for (int d = 0; d < 3; ++d) {
        const int row = first_row + 3 * i + d;
        for (int col = 0; col < nq; ++col) {
          if (p.foot_reads_coordinate(i, col))
            w.add(row, iq + col, moving * s.stage.slip_qc[i](d, col));
        }
        for (int col = 0; col < nv; ++col) {
          if (p.foot_reads_tangent(i, col)) w.add(row, ivn + col, moving * s.stage.Jc[i](d, col));
        }
        if (constant) w.add(row, p.idx_lambda(s.k) + 3 * i + d, 1.0 - moving);
      }
    }
  }
};

/// Foot height, 1 row per foot: the foot frame's height at q_{k+1} (m), between swing_floor and
/// foot_ceiling. The end of the stage, not its start: the start of a swing's first stage is where
/// the stance left the foot, on the floor. For ocp.swing_clearance and ocp.touchdown_height.
class FootHeight final : public ConstraintTerm {
 public:
  std::string name() const override { return "foot_height"; }
  int rows(const OcpProblem& p) const override { return p.num_feet(); }
  int rows_per_foot() const override { return 1; }
  StageVariables reads() const override { return {false, false, false, false, true}; }
  void bounds(const OcpProblem& p, int k, double* lower, double* upper) const override {
    for (int i = 0; i < p.num_feet(); ++i) {
      lower[i] = swing_floor(p, k, i);
      upper[i] = foot_ceiling(p, k, i);
    }
  }
  void values(const ConstraintPoint& s, double* g) const override {
    for (int i = 0; i < s.problem.num_feet(); ++i) g[i] = s.next.foot_pos[i].z();
  }
  void jacobian(const ConstraintPoint& s, int first_row, TripletWriter& w) const override {
    const OcpProblem& p = s.problem;
    const int iqn = p.idx_q(s.k + 1), nq = p.model().nq;
    for (int i = 0; i < p.num_feet(); ++i) {
      for (int col = 0; col < nq; ++col) {
        if (p.foot_reads_coordinate(i, col))
          w.add(first_row + i, iqn + col, s.next.foot_pos_qc[i](2, col));
      }
    }
  }
};

using Factory = std::function<std::unique_ptr<ConstraintTerm>()>;

template <typename T>
Factory make() {
  return [] { return std::make_unique<T>(); };
}

const std::map<std::string, Factory>& registry() {
  static const std::map<std::string, Factory> r = {
      {"friction_cone", make<FrictionCone>()},
      {"no_slip", make<NoSlip>()},
      {"foot_height", make<FootHeight>()},
  };
  return r;
}

}  // namespace

std::vector<std::string> known_constraint_terms() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::vector<std::unique_ptr<ConstraintTerm>> make_constraint_terms(const OcpProblem& p) {
  const config::Config& config = p.config();
  const std::vector<std::string>& listed = config.ocp.constraints;
  std::vector<std::unique_ptr<ConstraintTerm>> terms;
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const std::string where = config.source + ": ocp.constraints[" + std::to_string(i) + "]";
    const auto it = registry().find(listed[i]);
    if (it == registry().end()) {
      std::string known;
      for (const auto& name : known_constraint_terms()) known += (known.empty() ? "" : ", ") + name;
      throw std::runtime_error(where + ": unknown constraint '" + listed[i] + "' (known: " + known +
                               ")");
    }
    if (std::count(listed.begin(), listed.begin() + static_cast<long>(i), listed[i]) > 0) {
      throw std::runtime_error(where + ": '" + listed[i] + "' is listed twice");
    }
    terms.push_back(it->second());
  }
  const bool heights = std::find(listed.begin(), listed.end(), "foot_height") != listed.end();
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"swing_clearance", config.ocp.swing_clearance},
        {"touchdown_height", config.ocp.touchdown_height}}) {
    if (value > 0 && !heights) {
      throw std::runtime_error(config.source + ": ocp." + key +
                               " bounds a foot's height: list foot_height in ocp.constraints");
    }
  }
  return terms;
}

double swing_floor(const OcpProblem& p, int k, int i) {
  const config::Config& config = p.config();
  const double radius = config.robot.foot_radius;  // the frame is the sphere's centre
  const double lift = p.reference()[k + 1].foot_position[p.robot_foot(i)].z() - radius;
  // A gait's swing lifts the foot by at most gait.step_height; a foot held up (the two-foot gaits'
  // front feet, held by the joint posture) or coming down from there is far higher: no floor.
  // The lift decides, not StageReference::held_up: as the front feet leave the floor their
  // reference is still low, and the floor row keeps them off it (without it the centralized
  // two-foot walk fell at 14.3 s in one process).
  if (p.stance(k, i) || lift <= 0 || lift > config.gait.step_height + 1e-9) return radius - 1.0;
  return radius + config.ocp.swing_clearance * lift;
}

double foot_ceiling(const OcpProblem& p, int k, int i) {
  const config::Config& config = p.config();
  const double h = config.ocp.touchdown_height;
  if (h <= 0) return kInfinity;
  // Stage k touches down: the foot's first stance stage after a swing (stage 0's contact is as
  // measured, its touchdown past). Every other stage's bound is far overhead but finite, so that
  // the row's kind never changes (the constant encoding).
  const bool touchdown = k > 0 && p.stance(k, i) && !p.stance(k - 1, i);
  return config.robot.foot_radius + (touchdown ? h : 10.0);
}

}  // namespace concord::solver
