# The motion motions/quadruped_lateral_walk.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_lateral_walk.yaml, ../controllers/centralized.yaml]
