#pragma once
// The robot: a MuJoCo 2.2 model stepped at its timestep with the joint command's PD law applied at
// every step. Knows nothing of LCM (the simulator process wires it). State and command use the
// controller's conventions (docs/conventions.md): q = [p, quat (w,x,y,z), joints], v = [base
// linear velocity in the base frame, angular velocity in the base frame, joint rates]; the
// conversion from MuJoCo's free joint happens here and nowhere else.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/control/robot_state.hpp"

struct mjModel_;
struct mjData_;

namespace concord::simulator {

/// The plant's state and command are the controller's (common/control/robot_state.hpp); the
/// command's torque is clamped to the actuator limits, per joint in the controller's joint order.
using JointCommand = control::JointCommand;
using PlantState = control::RobotState;

/// How the plant differs from the scene it was loaded from (the controller's model), to measure
/// the controller's margin (tools/margin_table.sh): made on the plant's side only.
struct PlantMismatch {
  double trunk_mass_scale = 1.0;  ///< the trunk's mass and inertia times this
  double payload_mass = 0;        ///< kg: a point mass fixed to the trunk ...
  Eigen::Vector3d payload_position = Eigen::Vector3d::Zero();  ///< ... here, trunk frame (m)
  double friction = 0;  ///< the floor's and the feet's sliding friction; 0: the scene's
  bool any() const { return trunk_mass_scale != 1.0 || payload_mass != 0 || friction != 0; }
};

class MujocoPlant {
 public:
  /// Loads the MJCF scene; joints are looked up by name in the controller's order, feet by body
  /// name. Throws std::runtime_error naming the file or the missing element.
  MujocoPlant(const std::string& mjcf, const std::vector<std::string>& joints,
              const std::vector<std::string>& feet);
  ~MujocoPlant();
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  /// Changes the model (see PlantMismatch); throws std::invalid_argument on a scale or mass that
  /// is not positive, a negative friction or a non-finite value, and on a second mismatch (one
  /// per plant: the changes would compound). Takes effect from the next reset.
  void apply_mismatch(const PlantMismatch& mismatch);
  /// Moves the current state by seeded random offsets (uniform: joints within +-joint_rad, the
  /// trunk's height within +-height_m, its roll and pitch within +-angle_rad), keeping the
  /// velocities zero; the posture hold follows the new joints.
  void perturb(unsigned seed, double joint_rad, double height_m, double angle_rad);
  /// The robot's total mass (kg), the mismatch included.
  double total_mass() const;
  /// Resets to a keyframe of the scene (e.g. "stand"), or to the model's default if empty, and
  /// holds its posture (PD with the hold gains, by default kp 20, kd 3) until the next command. An
  /// unknown keyframe throws std::runtime_error and leaves the plant as it was. MuJoCo's time
  /// restarts at 0.
  void reset(const std::string& keyframe = "stand");
  /// Gains of the posture hold applied by reset() (N m/rad, N m s/rad, every joint), from the next
  /// reset on. With no feed-forward, kp 20 does not carry the Aliengo: the trunk sinks from 0.376
  /// to 0.20 m in 0.5 s; kp 200, kd 5 holds it at 0.36 m.
  void set_hold_gains(double kp, double kd);
  /// Sets the command applied from now on; throws std::invalid_argument on a wrong size or NaN.
  void set_command(const JointCommand& command);
  /// Advances n timesteps.
  void step(int n = 1);
  /// An external force on the trunk (world frame, at its centre of mass) for `duration` s.
  void push(const Eigen::Vector3d& force, double duration);
  PlantState state() const;
  double time() const;
  double timestep() const;
  int num_joints() const { return static_cast<int>(qpos_adr_.size()); }
  /// N m s/rad: the largest damping the plant applies to joint i (config order), M_ii / timestep
  /// with M_ii the joint's mass-matrix diagonal of the last step; a commanded kd above it is
  /// capped.
  double damping_limit(int i) const;
  const mjModel_* model() const { return m_; }
  /// MuJoCo's data (read-only, e.g. for a viewer); valid as long as the plant.
  const mjData_* data() const { return d_; }
  /// MuJoCo body id of the trunk (the body of the free joint).
  int trunk_body() const { return trunk_; }
  /// The robot's geoms other than the feet that touch the floor now (MuJoCo geom ids, ascending):
  /// empty while it walks; the trunk's belly once it lies down; anything else is a fall.
  const std::vector<int>& floor_contacts() const { return floor_contacts_; }
  /// A geom's name in the scene ("trunk_geom", "FL_calf_geom", ...).
  std::string geom_name(int geom) const;
  /// Whether a geom belongs to the trunk body.
  bool is_trunk_geom(int geom) const;

 private:
  void apply_control();
  /// The trunk's mass, centre of mass and inertia with the mismatch's scale and payload.
  void set_trunk_inertia(const PlantMismatch& mismatch);
  void find_floor_contacts();
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::vector<int> qpos_adr_, dof_adr_, actuator_, foot_geom_;
  std::vector<int> floor_contacts_;
  int trunk_ = -1, free_qpos_ = 0, free_dof_ = 0, floor_geom_ = -1;
  JointCommand command_;
  double hold_kp_ = 20, hold_kd_ = 3;
  double push_until_ = -1;
  bool mismatched_ = false;  ///< apply_mismatch changed the model
  Eigen::Vector3d push_force_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd last_tau_;
};

}  // namespace concord::simulator
