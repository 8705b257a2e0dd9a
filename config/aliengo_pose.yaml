# aliengo.yaml with the joint-posture cost's target following the commanded stance
# (ocp.posture_follows_stance, solver/ocp.hpp), for the pose holds
# (scenarios/quadruped_pose_posture_*.yaml). Measured (docs/motions.md): under the centralized
# MPC the four holds end within 1 mm and 0.2 degrees (3-4 cm and 4-5 degrees with aliengo.yaml);
# under the distributed one the heights too, but the pitch holds miss by 5.7 and 9.1 degrees;
# the trots run 5-6 % slower with it. So it is not in aliengo.yaml yet.
include: aliengo.yaml
ocp:
  posture_follows_stance: true
