# The motion motions/quadruped_two_foot_stand.yaml under the controller
# controllers/quadruped_two_foot_distributed.yaml.
include: [../motions/quadruped_two_foot_stand.yaml, ../controllers/quadruped_two_foot_distributed.yaml]
