# The motion motions/arm_triangular_spiral.yaml under the controller controllers/centralized.yaml.
include: [../motions/arm_triangular_spiral.yaml, ../controllers/centralized.yaml]
