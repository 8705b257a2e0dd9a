# The pose holds (motions/quadruped_pose.yaml) under controllers/centralized.yaml with the joint-posture
# cost's target following the commanded stance (config/aliengo_pose.yaml; docs/motions.md).
include: [../motions/quadruped_pose.yaml, ../controllers/centralized.yaml]
config: ../aliengo_pose.yaml
