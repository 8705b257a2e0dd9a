# The motion motions/quadruped_two_foot_walk.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_two_foot_walk.yaml, ../controllers/centralized.yaml]
