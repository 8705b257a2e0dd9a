# The motion motions/quadruped_push.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_push.yaml, ../controllers/quadruped_distributed.yaml]
