# The motion motions/quadruped_gait_switch.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_gait_switch.yaml, ../controllers/centralized.yaml]
