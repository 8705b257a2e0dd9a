# The distributed MPC of controllers/quadruped_distributed.yaml for the motions on two feet: eight
# ADMM iterations per tick and a consensus penalty of 5. With one iteration per tick the rear-up
# falls within about 2 s of the front feet leaving the floor: on two feet ADMM converges far more
# slowly than on four (test_admm_equivalence, AdmmEquivalenceOnTwoFeet; docs/motions.md, "On two
# feet"). The margin in rho is narrow: in one process rho 5 and 6 balanced until the come-down,
# rho 3, 4 and 8 fell 2-3 s after the rear-up.
include: quadruped_distributed.yaml
admm:
  max_iterations: 8
  rho: 5
