# The motion motions/quadruped_pace.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_pace.yaml, ../controllers/quadruped_distributed.yaml]
