# The motion motions/arm_circle.yaml under the controller controllers/centralized.yaml.
include: [../motions/arm_circle.yaml, ../controllers/centralized.yaml]
