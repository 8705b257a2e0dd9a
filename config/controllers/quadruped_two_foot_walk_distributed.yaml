# The distributed MPC of controllers/quadruped_two_foot_distributed.yaml for the walk on the hind
# feet, with 16 ADMM iterations per tick in place of 8. With 8 (and with 8 and three Ipopt
# iterations per ADMM iteration) the upright stance's pitch swung from 55 to 86 degrees and the
# trunk tipped over backward at 7.1 s; with 16 it rises, stands and walks, but about 50 % faster
# than commanded, and falls at the stop (docs/motions.md, "On two feet"). A tick costs about six
# times the centralized walk's.
include: quadruped_two_foot_distributed.yaml
admm:
  max_iterations: 16
