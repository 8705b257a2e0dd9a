# The motion motions/quadruped_two_foot_stand.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_two_foot_stand.yaml, ../controllers/centralized.yaml]
