# The motion motions/quadruped_bound.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_bound.yaml, ../controllers/quadruped_distributed.yaml]
