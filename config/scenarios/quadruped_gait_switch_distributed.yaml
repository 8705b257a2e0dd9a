# The motion motions/quadruped_gait_switch.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_gait_switch.yaml, ../controllers/quadruped_distributed.yaml]
