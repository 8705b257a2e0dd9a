# aliengo_two_foot.yaml for the walk on the hind feet (motions/quadruped_two_foot_walk.yaml): a
# swing foot must reach at least half its reference's lift (ocp.swing_clearance, solver/ocp.hpp).
# With the swing height a cost alone the MPC kept each swing foot on the floor at zero force, and
# the plant dragged it (docs/motions.md, "On two feet").
include: aliengo_two_foot.yaml
ocp:
  swing_clearance: 0.5
