# The motion motions/arm_trot.yaml under the controller controllers/arm_distributed.yaml: the motion is
# written once and every controller's scenario includes it (a key here would override theirs).
include: [../motions/arm_trot.yaml, ../controllers/arm_distributed.yaml]
