# The motion motions/quadruped_two_foot_walk.yaml under the controller
# controllers/quadruped_two_foot_walk_centralized.yaml (centralized, three Ipopt iterations a tick).
include: [../motions/quadruped_two_foot_walk.yaml, ../controllers/quadruped_two_foot_walk_centralized.yaml]
