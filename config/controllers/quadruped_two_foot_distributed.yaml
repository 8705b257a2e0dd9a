# The distributed MPC of controllers/quadruped_distributed.yaml for the motions on two feet: eight
# ADMM iterations per tick, a consensus penalty of 5, and the hind half's interface wrench held
# three times harder to its target than the front half's (rho_F 3e-3 against 1e-3). On two feet
# the front half has no contact: its base follows the trunk through its interface wrench alone,
# and with the same rho_F for both the hind half leaned on a wrench the front half could only
# make by swinging its legs. The front legs then swung apart whenever the commanded pitch changed,
# and the robot fell coming down from the stand (8.35 s) and at the walk's stop (13.9 s, even with
# 16 or 24 iterations per tick); with 3e-3 the stand and the walk pass launched (docs/motions.md,
# "On two feet"; in one process the stand came down with 1e-2 too, not with 1e-1). With one
# iteration per tick the rear-up falls within about 2 s of the front feet leaving the floor, with
# four the stand falls (7.9 s): on two feet ADMM converges far more slowly than on four
# (test_admm_equivalence, AdmmEquivalenceOnTwoFeet).
# The margin in rho is narrow: in one process rho 5 and 6 balanced until the come-down, rho 3, 4
# and 8 fell 2-3 s after the rear-up (with rho_F 1e-3 for both halves).
include: quadruped_distributed.yaml
admm:
  max_iterations: 8
  rho: 5
  subsystem_wrench_weight: {hind: 3.0e-3}   # rho_F of the hind half (wrench_weight: the front's)
  # The front half plans with a third of the hind half's price of the wrench: a biased fixed point
  # (docs/admm.md, "The sharing dual"). With one multiplier for both (sharing_dual: common) the
  # launched walk fell at 7.8 s (2026-12-25).
  sharing_dual: scaled
