# The motion motions/quadruped_pose.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_pose.yaml, ../controllers/quadruped_distributed.yaml]
