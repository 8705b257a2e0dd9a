# The Aliengo of aliengo.yaml with a 0.75 s horizon (3 x 10 ms then 24 x 30 ms) for the motions on
# its two hind feet (motions/quadruped_two_foot_walk.yaml): on two point feet the trunk balances
# like an inverted pendulum of about 0.25 s, and with aliengo.yaml's 0.39 s the MPC reared up but
# fell forward within 0.8 s; with 0.75 s it stood (docs/motions.md). Everything else as included.
include: aliengo.yaml
ocp:
  horizon:
    - {count: 3, dt: 0.01}
    - {count: 24, dt: 0.03}
  # aliengo.yaml's terms, but the swing feet are held in x and y too (a front foot coming down
  # flailed back and forth with only its height held).
  costs:
    - {term: base_position, weight: [50, 50, 500]}
    - {term: base_orientation, weight: 125}
    - {term: base_linear_velocity, weight: 20}
    - {term: base_angular_velocity, weight: 5}
    - {term: joint_posture, weight: 5}
    - {term: joint_velocity, weight: 0.05}
    - {term: swing_foot, weight: [200, 200, 2000]}
    - {term: torque, weight: 1.0e-3, stages: running}
    - {term: contact_force, weight: 1.0e-2, stages: running}
