# The Aliengo of aliengo.yaml for the motions on its two hind feet (motions/quadruped_two_foot_*.yaml).
# A 1.17 s horizon (3 x 10 ms then 38 x 30 ms): on two point feet the trunk balances like an
# inverted pendulum of about 0.25 s. With aliengo.yaml's 0.39 s the MPC reared up but fell forward
# within 0.8 s. With 0.75 s the pitch crept and the front legs began to swing after about 2.5 s
# on two feet, and runs fell 3 to 3.5 s after rearing up; with 1.17 s it stood still for 9 s,
# until the scenario ended (docs/motions.md, "On two feet"). Everything else as included.
include: aliengo.yaml
ocp:
  horizon:
    - {count: 3, dt: 0.01}
    - {count: 38, dt: 0.03}
  # A front foot coming down must reach the floor (within 1 cm) at the stage its contact starts;
  # without it the MPC planned the contact where the foot was, in the air, and fell coming down.
  # The bound is a row of the foot_height constraint, listed after aliengo.yaml's two.
  touchdown_height: 0.01
  constraints: [friction_cone, no_slip, foot_height]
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
# The whole trunk goes with the hind half, the one that keeps its feet down (base_share 0 and 1;
# the split stays exact, docs/admm.md): on two feet the front half has no contact, and the less
# it weighs the less of the robot hangs on the interface wrench that ADMM must agree on. With the
# halves' shares (0.5 each) the distributed rear-up fell at 3.1 s in one process, and still fell
# with 8 ADMM iterations per tick (4.06 s); with these it balances (docs/motions.md).
subsystems:
  front: {base_share: 0.0}
  hind: {base_share: 1.0}
