# The distributed MPC of controllers/quadruped_distributed.yaml for the motions on two feet: eight
# ADMM iterations per tick and a consensus penalty of 5. With one iteration per tick the rear-up
# falls within about 2 s of the front feet leaving the floor: on two feet ADMM converges far more
# slowly than on four (test_admm_equivalence, AdmmEquivalenceOnTwoFeet; docs/motions.md, "On two
# feet").
include: quadruped_distributed.yaml
admm:
  max_iterations: 8
  rho: 5
