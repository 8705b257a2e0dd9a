# aliengo_two_foot.yaml for the walk on the hind feet (motions/quadruped_two_foot_walk.yaml), in
# the upright stance it walks in (trunk pitched 75 degrees, 0.72 m up, the hind knees nearly
# straight: one hind foot can carry the robot there, test_two_foot_stance; docs/motions.md).
include: aliengo_two_foot.yaml
ocp:
  # A swing foot must reach at least half its reference's lift (solver/ocp.hpp). With the swing
  # height a cost alone the MPC kept each swing foot on the floor at zero force.
  swing_clearance: 0.5
  # aliengo_two_foot.yaml's terms, but the trunk held 4 times harder over its feet (x, y) and the
  # joints' rates 20 times harder: far pitched up with the former weights the trunk drifted
  # backward while the front legs swung out, and it fell within 1.5 s of reaching the stance.
  costs:
    - {term: base_position, weight: [200, 200, 500]}
    - {term: base_orientation, weight: 125}
    - {term: base_linear_velocity, weight: 20}
    - {term: base_angular_velocity, weight: 5}
    - {term: joint_posture, weight: 5}
    - {term: joint_velocity, weight: 1.0}
    - {term: swing_foot, weight: [200, 200, 2000]}
    - {term: torque, weight: 1.0e-3, stages: running}
    - {term: contact_force, weight: 1.0e-2, stages: running}
# Short, low steps (a swing of 0.14 s, 4 cm up): each takes the weight off a foot only briefly.
gait: {duty: 0.8, step_height: 0.04}
