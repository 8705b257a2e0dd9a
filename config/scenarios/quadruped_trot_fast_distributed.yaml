# The motion motions/quadruped_trot_fast.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_trot_fast.yaml, ../controllers/quadruped_distributed.yaml]
