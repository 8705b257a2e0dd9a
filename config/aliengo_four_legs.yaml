# The Aliengo of aliengo.yaml split per leg (issue 31's finer split, docs/admm.md, "A split per
# leg"): four subsystems, each the floating base with a quarter of the trunk plus one leg and its
# foot. A swing leg is a subsystem without contact, the two-foot front half's case in small.
include: aliengo.yaml
subsystems:
  FL: {joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint], feet: [FL_foot], base_share: 0.25}
  FR: {joints: [FR_hip_joint, FR_thigh_joint, FR_calf_joint], feet: [FR_foot], base_share: 0.25}
  RL: {joints: [RL_hip_joint, RL_thigh_joint, RL_calf_joint], feet: [RL_foot], base_share: 0.25}
  RR: {joints: [RR_hip_joint, RR_thigh_joint, RR_calf_joint], feet: [RR_foot], base_share: 0.25}
