# The motion motions/quadruped_trot_fast.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_trot_fast.yaml, ../controllers/centralized.yaml]
