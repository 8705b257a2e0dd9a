# The Aliengo quadruped with a Z1 arm on its trunk: robot, subsystems, optimal control problem and
# gait (docs/ocp.md explains every term); the quadruped's values, plus the arm and its end-effector task. Paths are relative to this file. Units: SI (m, s, rad, N, N m).
robot:
  urdf: ../models/aliengo_z1.urdf
  mjcf: ../models/aliengo_z1_scene.xml
  feet: [FL_foot, FR_foot, RL_foot, RR_foot]
  foot_radius: 0.0265                      # m; foot frames sit at the sphere centres
  nominal_joints:                          # rad; the standing posture, also the posture reference
    FL_hip_joint: 0.0
    FL_thigh_joint: 0.8
    FL_calf_joint: -1.6
    FR_hip_joint: 0.0
    FR_thigh_joint: 0.8
    FR_calf_joint: -1.6
    RL_hip_joint: 0.0
    RL_thigh_joint: 0.8
    RL_calf_joint: -1.6
    RR_hip_joint: 0.0
    RR_thigh_joint: 0.8
    RR_calf_joint: -1.6
    arm_joint1: 0.0                        # models/aliengo_z1_nominal.yaml: ee at the target
    arm_joint2: 1.80024712612
    arm_joint3: -0.43946578417
    arm_joint4: -1.36078134195
    arm_joint5: 0.0
    arm_joint6: 0.0
  end_effector:                            # the arm holds this frame at a target in the trunk frame
    frame: ee
    target: [0.45, 0.0, 0.30]              # m

# Each subsystem: its floating base (a share of the trunk) plus its own joints and feet.
subsystems:
  whole:
    joints: all
    feet: all
    base_share: 1.0
  front:
    joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint, FR_hip_joint, FR_thigh_joint, FR_calf_joint]
    feet: [FL_foot, FR_foot]
    base_share: 0.49
  hind:
    joints: [RL_hip_joint, RL_thigh_joint, RL_calf_joint, RR_hip_joint, RR_thigh_joint, RR_calf_joint]
    feet: [RL_foot, RR_foot]
    base_share: 0.49
  arm:
    joints: [arm_joint1, arm_joint2, arm_joint3, arm_joint4, arm_joint5, arm_joint6]
    feet: []
    base_share: 0.02                       # a small trunk share: without one, a base rotation about
                                           # joint 1's axis undone by joint 1 moves no mass, the arm's
                                           # mass matrix is singular, and its KKT systems need MUMPS
                                           # instead of the Riccati recursion (docs/ocp.md)

ocp:
  horizon:                                 # stage durations: 3 x 10 ms then 12 x 30 ms (0.39 s)
    - {count: 3, dt: 0.01}
    - {count: 12, dt: 0.03}
  friction_mu: 0.5                         # linear pyramid; the simulator has 0.8 on purpose
  max_normal_force: 400                    # N per foot
  terminal_factor: 5                       # terminal stage weight = 5 x the last stage's dt
  # The path constraints (solver/constraint_terms.hpp, docs/ocp.md), their rows in this order after
  # each stage's dynamics and integration rows; foot_height adds a row per foot (for
  # swing_clearance and touchdown_height).
  constraints: [friction_cone, no_slip]
  # The cost: a list of terms (solver/cost_terms.hpp, docs/ocp.md), each 1/2 w |r|^2 per stage
  # times the stage's dt; `weight` is one number or one per component ([x, y, z]); `stages` is
  # all (default), running (k < N) or terminal (k = N). Base terms scale with the base_share.
  costs:
    - {term: base_position, weight: [50, 50, 500]}       # toward the reference (m)
    - {term: base_orientation, weight: 125}              # Log(R_ref^T R) (rad)
    - {term: base_linear_velocity, weight: 20}           # base frame (m/s)
    - {term: base_angular_velocity, weight: 5}           # base frame (rad/s)
    - {term: joint_posture, weight: 5}                   # toward robot.nominal_joints (rad)
    - {term: joint_velocity, weight: 0.05}               # toward 0 (rad/s)
    - {term: swing_foot, weight: [0, 0, 2000]}           # swing feet toward their trajectory (m)
    - {term: end_effector, weight: 1000}                 # in the trunk frame, toward its target (m)
    - {term: torque, weight: 1.0e-3, stages: running}   # toward 0 (N m)
    - {term: contact_force, weight: 5.0e-3, stages: running}  # toward m g / n_stance (N): the
      # arm puts the centre of mass 3 cm ahead, so the front feet carry about 9 N more than that
      # each; pulled toward equal shares at the quadruped's 1e-2 (or 7e-3), the centralized
      # stand leaned sideways and fell (docs/motions.md, "Why the centralized arm robot could
      # not stand"); lower, the distributed trot slows (0.254 m/s at 3e-3 for 0.3)

gait:
  type: trot                               # a gait of docs/config.md
  frequency: 1.4                           # Hz
  duty: 0.65                               # stance fraction of a cycle
  step_height: 0.08                        # m, peak of the swing bump
  base_height: 0.375                       # m, trunk reference
  raibert_gain: 0.03                       # s, foothold correction per m/s of velocity error

control:                                   # joint PD on top of the feed-forward torque:
  kp: 20                                   # N m/rad   tau = tau_ff + kp (q_des - q) + kd (v_des - v)
  kd: 3                                    # N m s/rad

# The simulator's safe stop (docs/faults.md), when the commands stop or the controller gives up: PD
# to the standing posture for stand_time, then down to the rest posture over lower_time, held: the
# hips splayed out, the legs folded, the trunk on its belly. Joints not listed keep their standing
# angle.
safe_stop:
  rest_joints:
    FL_hip_joint: 0.55
    FL_thigh_joint: 1.3
    FL_calf_joint: -2.7
    FR_hip_joint: -0.55
    FR_thigh_joint: 1.3
    FR_calf_joint: -2.7
    RL_hip_joint: 0.55
    RL_thigh_joint: 1.3
    RL_calf_joint: -2.7
    RR_hip_joint: -0.55
    RR_thigh_joint: 1.3
    RR_calf_joint: -2.7
  stand_time: 0.3                          # s
  lower_time: 1.5                          # s
  kp: 100                                  # N m/rad
  kd: 5                                    # N m s/rad
