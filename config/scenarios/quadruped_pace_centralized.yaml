# The motion motions/quadruped_pace.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_pace.yaml, ../controllers/centralized.yaml]
