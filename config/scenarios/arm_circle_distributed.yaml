# The motion motions/arm_circle.yaml under the controller controllers/arm_distributed.yaml.
include: [../motions/arm_circle.yaml, ../controllers/arm_distributed.yaml]
