# The motion motions/quadruped_two_foot_walk.yaml under the controller
# controllers/quadruped_two_foot_distributed.yaml (8 ADMM iterations per tick, the one distributed
# controller of the motions on two feet).
include: [../motions/quadruped_two_foot_walk.yaml, ../controllers/quadruped_two_foot_distributed.yaml]
