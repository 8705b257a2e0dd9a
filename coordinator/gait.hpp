#pragma once
// Gait and references: which feet are in stance when, where the base should be, and where the
// swing feet go (a smooth bump of step_height, toward Raibert-style footholds).

#include <optional>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/rbd/model.hpp"
#include "common/control/motion_command.hpp"
#include "common/control/stage_reference.hpp"

namespace concord::coordinator {

using rbd::Vector3;
using rbd::VectorX;

/// Periodic contact schedule: foot i is in stance when frac(f (t - t_start) + offset_i) < duty.
class ContactScheduler {
 public:
  /// Offsets by foot name prefix (FL, FR, RL, RR): trot pairs diagonals, pace pairs sides, crawl
  /// moves one foot at a time; stand keeps every foot down. The two-foot gaits keep the front
  /// feet up (off: never in contact, no swing) on the hind ones: two_foot_stand keeps both hind
  /// feet down, two_foot_walk alternates them. Throws on a foot it cannot place.
  ContactScheduler(const config::GaitConfig& gait, const std::vector<std::string>& feet);
  /// The gait starts at t_start + delay (the time to shift the weight onto the feet it keeps
  /// down); before that every foot is in stance, and a foot the gait holds up is held up from
  /// then on.
  void start(double t_start, double delay = 0) { t_start_ = hold_from_ = t_start + delay; }
  /// Holds the feet the gait holds up from time t on, before its start too (a switch between
  /// two gaits that both hold them up: they stay up through the new gait's lead-in).
  void hold_from(double t) { hold_from_ = t; }
  bool stance(int foot, double t) const;
  /// Whether the foot is held up, out of the gait, at time t.
  bool off(int foot, double t) const { return off_[foot] && t >= hold_from_; }
  double frequency() const { return frequency_; }
  double duty() const { return duty_; }
  /// Phase in [0, 1) of foot i's cycle at time t (stance while below duty()).
  double phase(int foot, double t) const;
  /// Whether the gait holds this foot up (from lift_delay after its start), or any foot.
  bool holds_up(int foot) const { return off_[foot]; }
  bool holds_a_foot_up() const;
  /// Progress through the current swing in [0, 1) (0 when in stance).
  double swing_phase(int foot, double t) const;
  /// Time of the next touchdown of a swinging foot (t itself when in stance).
  double next_touchdown(int foot, double t) const;
  double stance_duration() const { return duty_ / frequency_; }
  int num_feet() const { return static_cast<int>(offset_.size()); }

 private:
  std::vector<double> offset_;
  std::vector<bool> off_;
  double duty_, frequency_, t_start_ = 0, hold_from_ = 0;
  bool stand_;
};

/// Velocity command in the base's heading frame.
struct VelocityCommand {
  double forward = 0;   ///< m/s
  double lateral = 0;   ///< m/s
  double yaw_rate = 0;  ///< rad/s
};

/// s: how long a foot held up takes to come down onto the floor when a gait switch puts it back;
/// its contact starts then. Short enough for the horizon to see the touchdown from the switch on
/// (ocp.touchdown_height puts the foot on the floor there): with 1.5 s the robot kept balancing on
/// its hind feet with the front ones still coming down, and fell (docs/motions.md).
inline constexpr double kLandingTime = 0.8;
/// s: on a switch from four feet to two, how long the front feet stay down while the trunk
/// shifts its weight back over the hind feet (and the horizon sees the lift coming).
inline constexpr double kWeightShiftTime = 1.0;
/// Cycles of a two-foot walk before its first lift, both hind feet down, while the trunk's
/// lateral sway (ReferenceGenerator::lateral_sway) builds up.
inline constexpr double kSwayLeadCycles = 1.0;

/// Builds the N + 1 stage references of the OCP from the measured state of the whole robot.
class ReferenceGenerator {
 public:
  /// robot: the whole robot's model (to place the feet under the hips and weigh the robot).
  ReferenceGenerator(const config::Config& config, const rbd::Model& robot);
  ContactScheduler& scheduler() { return scheduler_; }
  /// Switches to gait `type` with its phase starting at time t; the gait in use already: nothing
  /// changes.
  void set_gait(control::Gait type, double t);
  control::Gait gait() const { return gait_.type; }
  void set_command(const VelocityCommand& c) { command_ = c; }
  /// The trunk's height (m) and its roll and pitch offsets (rad) in the references.
  void set_pose(double height, double roll, double pitch) {
    height_ = height;
    roll_ = roll;
    pitch_ = pitch;
  }
  const VelocityCommand& command() const { return command_; }
  /// The end-effector part of command c (control::MotionCommand), in force from time t; the
  /// same request as before keeps its start time (a circle goes on). A triangular spiral
  /// (common/control/triangular_spiral.hpp) starts at t_s = t + kApproach: update() anchors it
  /// at the measured trunk position of its first call at or after t_s. While its target is in the
  /// world (approach, spiral, way back) and no velocity is commanded, the base position
  /// reference holds the trunk's position of the command's start (x, y) instead of following
  /// the measured one: the world-frame task must not walk the trunk away.
  void set_end_effector(const control::MotionCommand& c, double t);
  /// One tick's step of what the references remember, at time t with the whole robot measured
  /// at q: where each foot last left the ground (a swing starts from there), and a triangular
  /// spiral's start, held trunk position and anchor (set once each). Call once per tick, before
  /// references(); the only call besides the setters that changes the generator.
  void update(double t, const VectorX& q);
  /// References for stages starting at t, t + dt_0, ... (q, v: the whole robot, measured) from
  /// what update() left; changes nothing, so it may be called again with the same result.
  std::vector<control::StageReference> references(double t, const VectorX& q,
                                                  const VectorX& v) const;
  /// One tick's references: update(t, q), then references(t, q, v).
  std::vector<control::StageReference> make(double t, const VectorX& q, const VectorX& v) {
    update(t, q);
    return references(t, q, v);
  }
  /// World positions of the feet at q (robot foot order).
  std::vector<Vector3> foot_positions(const VectorX& q) const;

 private:
  config::Config config_;
  const rbd::Model& robot_;
  config::GaitConfig gait_;  ///< the gait in use
  ContactScheduler scheduler_;
  VelocityCommand command_;
  std::vector<int> foot_frames_;
  std::vector<Vector3>
      nominal_foot_base_;                ///< foot under its hip, base frame, at the nominal posture
  std::vector<Vector3> liftoff_;         ///< where each foot last left the ground (update())
  control::MotionCommand end_effector_;  ///< its end-effector fields, from end_effector_start_
  double end_effector_start_ = 0;
  // A triangular spiral's: where its approach starts (world, the target at the command's first
  // update()), the trunk origin then (world: the base position reference holds it), and the
  // trunk origin at t_s (world); unset until then (update() sets them).
  std::optional<Vector3> spiral_from_, spiral_base_, spiral_anchor_;
  /// The end-effector target of a stage at time t, and its frame, with the trunk measured at
  /// (trunk_p, trunk_R) (world): a trunk-frame target, or a spiral's world-frame one (before
  /// its anchor, centred on the trunk as measured now).
  void end_effector_at(double t, const Vector3& trunk_p, const rbd::Matrix3& trunk_R,
                       control::StageReference& s) const;
  std::vector<bool> was_stance_;  ///< each foot's contact at the last update()
  /// s: when each foot held up (ContactScheduler::off) started coming down, on a gait switch.
  std::vector<double> landing_start_;
  bool landing(int foot, double t) const;
  /// On the hind feet walking: the trunk's lateral offset (m, heading frame, left positive) from
  /// the centre of its feet at time t and its rate (m/s), a sinusoid that puts the centre of
  /// mass toward the foot in stance while the other swings; its amplitude is that of the linear
  /// inverted pendulum whose centre of pressure reaches the stance foot (docs/motions.md), grown
  /// over the lead-in. Zero in any other gait.
  double lateral_sway(double t, double& rate) const;
  double sway_start_ = 0;  ///< s: when the two-foot walk was switched to
  double gravity_;         ///< m/s^2, the model's (rbd::Model::gravity), as a magnitude
  double weight_;          ///< N
  double height_, roll_ = 0, pitch_ = 0;
};

}  // namespace concord::coordinator
