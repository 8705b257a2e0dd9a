# The pose holds (motions/quadruped_pose.yaml) under controllers/quadruped_distributed.yaml with the joint-posture
# cost's target following the commanded stance (config/aliengo_pose.yaml; docs/motions.md).
include: [../motions/quadruped_pose.yaml, ../controllers/quadruped_distributed.yaml]
config: ../aliengo_pose.yaml
