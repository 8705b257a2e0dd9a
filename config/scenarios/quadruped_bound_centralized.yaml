# The motion motions/quadruped_bound.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_bound.yaml, ../controllers/centralized.yaml]
