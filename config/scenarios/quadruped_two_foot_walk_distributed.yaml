# The motion motions/quadruped_two_foot_walk.yaml under the controller
# controllers/quadruped_two_foot_walk_distributed.yaml (16 ADMM iterations per tick).
include: [../motions/quadruped_two_foot_walk.yaml, ../controllers/quadruped_two_foot_walk_distributed.yaml]
