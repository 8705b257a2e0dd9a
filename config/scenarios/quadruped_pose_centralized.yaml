# The motion motions/quadruped_pose.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_pose.yaml, ../controllers/centralized.yaml]
