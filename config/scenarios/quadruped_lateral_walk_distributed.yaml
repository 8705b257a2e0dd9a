# The motion motions/quadruped_lateral_walk.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_lateral_walk.yaml, ../controllers/quadruped_distributed.yaml]
