# The motion motions/arm_trot.yaml under the controller controllers/centralized.yaml: the motion is
# written once and every controller's scenario includes it (a key here would override theirs).
include: [../motions/arm_trot.yaml, ../controllers/centralized.yaml]
