#include "coordinator/gait.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "common/control/smoothstep.hpp"
#include "common/control/triangular_spiral.hpp"
#include "common/rbd/algorithms.hpp"

namespace concord::coordinator {
namespace {
constexpr double kPi = 3.14159265358979323846;
using control::Gait;
using control::smoothstep;

double gait_offset(Gait type, const std::string& foot) {
  const std::string leg = foot.substr(0, 2);
  const std::vector<std::string> legs = {"FL", "FR", "RL", "RR"};
  double trot[] = {0.0, 0.5, 0.5, 0.0}, pace[] = {0.0, 0.5, 0.0, 0.5},
         crawl[] = {0.0, 0.5, 0.75, 0.25}, bound[] = {0.0, 0.0, 0.5, 0.5},
         two_foot_walk[] = {0.0, 0.0, 0.0, 0.5};
  for (int i = 0; i < 4; ++i) {
    if (legs[i] != leg) continue;
    switch (type) {
      case Gait::kTrot:
        return trot[i];
      case Gait::kPace:
        return pace[i];
      case Gait::kCrawl:
        return crawl[i];
      case Gait::kBound:
        return bound[i];
      case Gait::kTwoFootWalk:
        return two_foot_walk[i];
      case Gait::kStand:
      case Gait::kTwoFootStand:
        return 0.0;
    }
    return 0.0;
  }
  throw std::runtime_error("gait: cannot place foot '" + foot +
                           "' (expected a name starting FL, FR, RL or RR)");
}

/// v rotated by q, never inlined. Where make() built the references in one function, its size
/// kept GCC from inlining Eigen's quaternion-vector product at these three places, and the
/// inlined product rounds differently (FMA contraction); called out of line, the references
/// stay bit-identical to those of make() before the split into update() and references().
[[gnu::noinline]] Vector3 rotate(const Eigen::Quaterniond& q, const Vector3& v) { return q * v; }

Eigen::Quaterniond yaw_rotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vector3::UnitZ()));
}

/// The trunk's heading (rad): the yaw of the trunk axis that the commanded roll and pitch turn
/// into the heading direction, at the measured attitude (the trunk's x axis when they are zero).
/// The x axis itself will not do far pitched: on two feet at 80 degrees it points nearly straight
/// up, and its yaw swings with every small sideways tilt (by 45 degrees for a tilt of 5).
double heading_of(const VectorX& q, double roll, double pitch) {
  const Eigen::Quaterniond r = rbd::base_orientation(q);
  const Eigen::Quaterniond tilt =
      Eigen::AngleAxisd(pitch, Vector3::UnitY()) * Eigen::AngleAxisd(roll, Vector3::UnitX());
  const Vector3 forward = rotate(r.normalized(), tilt.conjugate() * Vector3::UnitX());
  return std::atan2(forward.y(), forward.x());
}
}  // namespace

ContactScheduler::ContactScheduler(const config::GaitConfig& gait,
                                   const std::vector<std::string>& feet)
    : duty_(gait.type == Gait::kCrawl ? std::max(gait.duty, 0.75) : gait.duty),
      frequency_(gait.frequency),
      stand_(gait.type == Gait::kStand || gait.type == Gait::kTwoFootStand) {
  for (const auto& f : feet) {
    offset_.push_back(gait_offset(gait.type, f));
    off_.push_back(control::on_two_feet(gait.type) && f.front() == 'F');
  }
}

double ContactScheduler::phase(int foot, double t) const {
  const double p = frequency_ * (t - t_start_) + offset_[foot];
  return p - std::floor(p);
}

bool ContactScheduler::holds_a_foot_up() const {
  return std::find(off_.begin(), off_.end(), true) != off_.end();
}

bool ContactScheduler::stance(int foot, double t) const {
  if (off(foot, t)) return false;
  if (stand_ || t < t_start_) return true;
  return phase(foot, t) < duty_;
}

double ContactScheduler::swing_phase(int foot, double t) const {
  if (stance(foot, t) || off(foot, t)) return 0.0;
  return (phase(foot, t) - duty_) / (1.0 - duty_);
}

double ContactScheduler::next_touchdown(int foot, double t) const {
  if (stance(foot, t)) return t;
  return t + (1.0 - phase(foot, t)) / frequency_;
}

ReferenceGenerator::ReferenceGenerator(const config::Config& config, const rbd::Model& robot)
    : config_(config),
      robot_(robot),
      gait_(config.gait),
      scheduler_(config.gait, config.robot.feet),
      gravity_(-robot.gravity[2]),
      height_(config.gait.base_height) {
  rbd::Data data(robot);
  VectorX q = robot.neutral();
  const auto names = robot.joint_names();
  for (std::size_t j = 0; j < names.size(); ++j)
    q[rbd::kBaseCoordinates + j] = config.robot.nominal_joints.at(names[j]);
  rbd::forward_kinematics(robot, data, q);
  for (const auto& foot : config.robot.feet) {
    foot_frames_.push_back(robot.frame_id(foot));
    rbd::Matrix3 R;
    Vector3 p;
    rbd::frame_placement(robot, data, foot_frames_.back(), R, p);
    nominal_foot_base_.push_back(p);
  }
  liftoff_.assign(foot_frames_.size(), Vector3::Zero());
  landing_start_.assign(foot_frames_.size(), -1e9);
  was_stance_.assign(foot_frames_.size(), true);
  weight_ = robot.total_mass() * gravity_;
}

void ReferenceGenerator::set_gait(Gait type, double t) {
  if (type == gait_.type) return;
  const ContactScheduler before = scheduler_;
  gait_.type = type;
  scheduler_ = ContactScheduler(gait_, config_.robot.feet);
  // From four feet onto fewer, the weight shifts first; between four-foot gaits nothing waits.
  // Onto the hind feet walking, the trunk's sway builds up for a lead-in before the first lift,
  // the front feet staying up.
  const bool lifts = scheduler_.holds_a_foot_up() && !before.holds_a_foot_up();
  const bool walks_on_two = type == Gait::kTwoFootWalk;
  scheduler_.start(
      t, lifts ? kWeightShiftTime : (walks_on_two ? kSwayLeadCycles / gait_.frequency : 0.0));
  if (!lifts && before.holds_a_foot_up()) scheduler_.hold_from(t);
  sway_start_ = lifts ? t + kWeightShiftTime : t;
  // A foot held up comes down onto the floor first, before the new gait has it.
  for (int i = 0; i < scheduler_.num_feet(); ++i) {
    if (before.off(i, t) && !scheduler_.off(i, t)) landing_start_[i] = t;
  }
}

double ReferenceGenerator::lateral_sway(double t, double& rate) const {
  rate = 0;
  if (gait_.type != Gait::kTwoFootWalk) return 0;
  // The first foot walking: its swing is centred at phase (1 + duty) / 2, the centre of mass then
  // over the other foot (on the side opposite to it).
  int foot = 0;
  while (foot < scheduler_.num_feet() && scheduler_.holds_up(foot)) ++foot;
  if (foot == scheduler_.num_feet()) return 0;
  const double half_width = std::abs(nominal_foot_base_[foot].y());
  const double omega = 2 * kPi * scheduler_.frequency();
  // A sinusoid y = A cos(omega t) of the centre of mass puts the pendulum's centre of pressure
  // at y - y'' h / g = A (1 + omega^2 h / g) cos(omega t): at the stance foot when that is the
  // feet's half width.
  const double amplitude = half_width / (1 + omega * omega * height_ / gravity_);
  const double lead = kSwayLeadCycles / scheduler_.frequency();
  const double grow = std::clamp((t - sway_start_) / lead, 0.0, 1.0);
  const double g = smoothstep(grow), dg = control::smoothstep_slope(grow) / lead;
  const double side = nominal_foot_base_[foot].y() > 0 ? -1.0 : 1.0;  // away from the foot
  const double angle = 2 * kPi * (scheduler_.phase(foot, t) - 0.5 * (1 + scheduler_.duty()));
  rate = side * amplitude * (dg * std::cos(angle) - g * omega * std::sin(angle));
  return side * amplitude * g * std::cos(angle);
}

bool ReferenceGenerator::landing(int foot, double t) const {
  const double t0 = landing_start_[foot];
  return t >= t0 && t < t0 + kLandingTime;
}

std::vector<Vector3> ReferenceGenerator::foot_positions(const VectorX& q) const {
  rbd::Data data(robot_);
  VectorX qn = q;
  rbd::base_quaternion(qn).normalize();
  rbd::forward_kinematics(robot_, data, qn);
  std::vector<Vector3> out;
  for (int f : foot_frames_) {
    rbd::Matrix3 R;
    Vector3 p;
    rbd::frame_placement(robot_, data, f, R, p);
    out.push_back(p);
  }
  return out;
}

void ReferenceGenerator::set_end_effector(const control::MotionCommand& c, double t) {
  if (c.same_end_effector(end_effector_)) return;
  end_effector_ = c;
  end_effector_start_ = t;
  spiral_from_.reset();
  spiral_base_.reset();
  spiral_anchor_.reset();
}

void ReferenceGenerator::end_effector_at(double t, const Vector3& trunk_p,
                                         const rbd::Matrix3& trunk_R,
                                         control::StageReference& s) const {
  namespace spiral = control::triangular_spiral;
  const control::MotionCommand& e = end_effector_;
  const bool set = e.end_effector[0] != 0 || e.end_effector[1] != 0 || e.end_effector[2] != 0;
  const auto& target = set ? e.end_effector : config_.robot.end_effector_target;
  Vector3 p(target[0], target[1], target[2]);
  s.end_effector_frame = control::EndEffectorFrame::kTrunk;
  if (e.end_effector_trajectory == control::EndEffectorTrajectory::kCircle) {
    const double tau = std::max(0.0, t - end_effector_start_);
    const double r = e.end_effector_radius * std::min(1.0, tau);  // grows over the first 1 s
    const double phase = 2 * kPi * e.end_effector_frequency * tau;
    p += r * Vector3(0, std::sin(phase), std::cos(phase));
  } else if (e.end_effector_trajectory == control::EndEffectorTrajectory::kTriangularSpiral) {
    // Approach (1 s, from the target as it was at the command to p(0)), the spiral, the way back
    // (1 s, from p(12) to the target as the trunk is now), each blended with a smoothstep; then
    // the target in the trunk frame again.
    const double tau = t - (end_effector_start_ + spiral::kApproach);
    const Vector3 c = spiral::centre(spiral_anchor_ ? *spiral_anchor_ : trunk_p);
    if (tau <= spiral::kDuration + spiral::kReturn) {
      s.end_effector_frame = control::EndEffectorFrame::kWorld;
      if (tau < 0) {
        const Vector3 from = spiral_from_ ? *spiral_from_ : Vector3(trunk_p + trunk_R * p);
        const double b = smoothstep(1 + tau / spiral::kApproach);
        p = (1 - b) * from + b * spiral::position(c, 0);
      } else if (tau <= spiral::kDuration) {
        p = spiral::position(c, tau);
      } else {
        const double b = smoothstep((tau - spiral::kDuration) / spiral::kReturn);
        p = (1 - b) * spiral::position(c, spiral::kDuration) + b * (trunk_p + trunk_R * p);
      }
    }
  }
  s.end_effector_position = p;
}

void ReferenceGenerator::update(double t, const VectorX& q) {
  const Vector3 p0 = q.head<3>();
  if (end_effector_.end_effector_trajectory == control::EndEffectorTrajectory::kTriangularSpiral) {
    // Where the approach starts, and the anchor at t_s (the first tick at or after it: a tick's
    // time may miss t_s by rounding, never by a microsecond).
    const std::array<double, 3>& d = end_effector_.end_effector != std::array<double, 3>{0, 0, 0}
                                         ? end_effector_.end_effector
                                         : config_.robot.end_effector_target;
    if (!spiral_from_) {
      const Eigen::Quaterniond r = rbd::base_orientation(q);
      const rbd::Matrix3 R0 = r.normalized().toRotationMatrix();
      spiral_from_ = p0 + R0 * Vector3(d[0], d[1], d[2]);
      spiral_base_ = p0;
    }
    namespace spiral = control::triangular_spiral;
    if (!spiral_anchor_ && t >= end_effector_start_ + spiral::kApproach - 1e-6) spiral_anchor_ = p0;
  }
  const std::vector<Vector3> feet_now = foot_positions(q);
  for (int i = 0; i < static_cast<int>(foot_frames_.size()); ++i) {
    const bool s = scheduler_.stance(i, t) && !landing(i, t);
    // The last position on the ground, or where a foot held up is.
    if (s || was_stance_[i] || scheduler_.off(i, t)) liftoff_[i] = feet_now[i];
    was_stance_[i] = s;
  }
}

std::vector<control::StageReference> ReferenceGenerator::references(double t, const VectorX& q,
                                                                    const VectorX& v) const {
  const auto& dt = config_.ocp.stage_dt;
  const int N = static_cast<int>(dt.size());
  const int nf = static_cast<int>(foot_frames_.size());
  const double radius = config_.robot.foot_radius;
  const double yaw0 = heading_of(q, roll_, pitch_);
  const Vector3 p0 = q.head<3>();
  const Vector3 v_cmd(command_.forward, command_.lateral, 0);
  // Measured velocity in the heading frame, for the Raibert correction.
  const Eigen::Quaterniond r = rbd::base_orientation(q);
  const Vector3 v_world = rotate(r.normalized(), v.head<3>());
  const Vector3 v_heading = rotate(yaw_rotation(yaw0).conjugate(), v_world);

  const std::vector<Vector3> feet_now = foot_positions(q);
  const rbd::Matrix3 R0 = r.normalized().toRotationMatrix();
  Vector3 base_origin = p0;  // where the base position reference starts
  if (end_effector_.end_effector_trajectory == control::EndEffectorTrajectory::kTriangularSpiral) {
    namespace spiral = control::triangular_spiral;
    // Without it, the world-frame target pulls the trunk along (the position reference restarts
    // from the measured trunk each tick), and the centralized MPC walked it off its feet.
    const bool world_target =
        t <= end_effector_start_ + spiral::kApproach + spiral::kDuration + spiral::kReturn;
    if (world_target && spiral_base_ && command_.forward == 0 && command_.lateral == 0 &&
        command_.yaw_rate == 0) {
      base_origin.head<2>() = spiral_base_->head<2>();
    }
  }
  // On the hind feet alone the centre of mass must stay over them: standing, the trunk's (x, y)
  // reference is their midpoint; walking, the footholds are under the trunk, not the hips.
  const bool on_two_feet = control::on_two_feet(gait_.type);
  // The centre of the feet the gait keeps down (at `points`: measured, or last on the ground).
  auto centre_of_feet_down = [&](const std::vector<Vector3>& points) {
    Vector3 centre = Vector3::Zero();
    int n = 0;
    for (int i = 0; i < nf; ++i) {
      if (scheduler_.holds_up(i)) continue;
      centre += points[i];
      ++n;
    }
    return n > 0 ? Vector3(centre / n) : p0;
  };
  if (gait_.type == Gait::kTwoFootStand && v_cmd.isZero()) {
    base_origin.head<2>() = centre_of_feet_down(feet_now).head<2>();
  }
  // Walking on them, the trunk sways about the centre of the hind feet (laterally; forward it
  // follows the command from where it is).
  if (gait_.type == Gait::kTwoFootWalk) {
    const Vector3 lateral_axis = yaw_rotation(yaw0) * Vector3::UnitY();
    base_origin += lateral_axis * lateral_axis.dot(centre_of_feet_down(liftoff_) - p0);
  }

  // Feet coming down from being held up: the trunk moves over the stance they land into, so
  // that the feet already down end under their hips (from two feet, the trunk is over the hind
  // feet: without this the front ones land under it, half a stance short, and the hind hips sink).
  double landing_end = t;
  Vector3 landing_target = p0;
  {
    Vector3 centre = Vector3::Zero(), nominal = Vector3::Zero();
    int down = 0;
    for (int i = 0; i < nf; ++i) {
      if (landing(i, t)) {
        landing_end = std::max(landing_end, landing_start_[i] + kLandingTime);
        continue;
      }
      centre += feet_now[i];
      nominal += nominal_foot_base_[i];
      ++down;
    }
    if (landing_end > t && down > 0) {
      landing_target = (centre - yaw_rotation(yaw0) * nominal) / down;
    } else {
      landing_end = t;
    }
  }
  // The trunk's reference at time tk, `sway` (m) to its left (the footholds: none).
  auto base_at = [&](double tk, double sway, Vector3& p, double& yaw) {
    const double h = tk - t;
    yaw = yaw0 + command_.yaw_rate * h;
    p = base_origin + yaw_rotation(yaw0 + 0.5 * command_.yaw_rate * h) * v_cmd * h +
        yaw_rotation(yaw) * Vector3(0, sway, 0);
    if (landing_end > t) {
      p.head<2>() += smoothstep(h / (landing_end - t)) * (landing_target - p0).head<2>();
    }
    p.z() = height_;
  };

  std::vector<control::StageReference> ref(N + 1);
  double tk = t;
  for (int k = 0; k <= N; ++k) {
    control::StageReference& s = ref[k];
    double yaw, sway_rate;
    const double sway = lateral_sway(tk, sway_rate);
    base_at(tk, sway, s.base_position, yaw);
    s.base_orientation = yaw_rotation(yaw);
    if (roll_ != 0 || pitch_ != 0) {
      s.base_orientation = s.base_orientation * Eigen::AngleAxisd(pitch_, Vector3::UnitY()) *
                           Eigen::AngleAxisd(roll_, Vector3::UnitX());
    }
    // The velocities are in the base frame: with a pitched or rolled trunk, the heading frame's
    // velocity turned into it.
    const Eigen::Quaterniond tilt = yaw_rotation(yaw).conjugate() * s.base_orientation;
    s.base_linear_velocity = tilt.conjugate() * (v_cmd + Vector3(0, sway_rate, 0));
    s.base_angular_velocity = tilt.conjugate() * Vector3(0, 0, command_.yaw_rate);
    s.contact.resize(nf);
    s.held_up.assign(nf, false);
    s.foot_position.resize(nf);
    int stance = 0;
    for (int i = 0; i < nf; ++i) {
      s.contact[i] = scheduler_.stance(i, tk) && !landing(i, tk);
      stance += s.contact[i];
      if (s.contact[i]) {
        s.foot_position[i] = feet_now[i];
        continue;
      }
      // Held up: the joint posture holds the leg to the trunk, without a target in the world
      // (one that rode with the trunk's reference pulled the front legs about whenever the trunk
      // lagged it, and far pitched they splayed out; docs/motions.md). The position logged is
      // where the nominal posture puts the foot on the trunk's reference.
      if (scheduler_.off(i, tk)) {
        s.held_up[i] = true;
        s.foot_position[i] = s.base_position + s.base_orientation * nominal_foot_base_[i];
        continue;
      }
      // Raibert foothold: under the hip at touchdown (on two feet: under the trunk), ahead by
      // half a stance of travel.
      const double td =
          landing(i, tk) ? landing_start_[i] + kLandingTime : scheduler_.next_touchdown(i, tk);
      Vector3 p_td;
      double yaw_td;
      base_at(td, 0.0, p_td, yaw_td);
      Vector3 under = nominal_foot_base_[i];
      if (on_two_feet) under.x() = 0;
      Vector3 foothold =
          p_td + yaw_rotation(yaw_td) * (under + 0.5 * scheduler_.stance_duration() * v_cmd +
                                         config_.gait.raibert_gain * (v_heading - v_cmd));
      if (landing(i, tk)) {  // from where it is held straight down onto its foothold
        const double f = smoothstep((tk - landing_start_[i]) / kLandingTime);
        foothold.z() = radius;
        s.foot_position[i] = liftoff_[i] + f * (foothold - liftoff_[i]);
        continue;
      }
      const double s_phase = scheduler_.swing_phase(i, tk);
      s.foot_position[i] = liftoff_[i] + smoothstep(s_phase) * (foothold - liftoff_[i]);
      s.foot_position[i].z() =
          radius + config_.gait.step_height * 0.5 * (1 - std::cos(2 * kPi * s_phase));
    }
    s.nominal_force = weight_ / std::max(1, stance);
    end_effector_at(tk, p0, R0, s);
    if (k < N) tk += dt[k];
  }
  return ref;
}

}  // namespace concord::coordinator
