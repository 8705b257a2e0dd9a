# The motion motions/quadruped_push.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_push.yaml, ../controllers/centralized.yaml]
