# The motion motions/arm_triangular_spiral.yaml under the controller controllers/arm_distributed.yaml.
include: [../motions/arm_triangular_spiral.yaml, ../controllers/arm_distributed.yaml]
