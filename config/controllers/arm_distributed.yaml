# The distributed MPC of the quadruped with the Z1 arm: front, hind and arm solvers, one process
# each, coupled by consensus ADMM on the base twist and sharing ADMM on the interface wrenches
# (docs/admm.md).
solvers: [front, hind, arm]
solver_timeout: 2.0   # s per ADMM iteration before the fallback (after the first tick)
startup_timeout: 60   # s for the first tick (solver processes starting)
admm:
  coupling: sharing               # each subsystem's interface wrench is its variable; sum F = 0 by ADMM
  wrench_weight: 1.0e-3           # rho_F: pull of F_i toward F_i - mean F - u (docs/admm.md)
  subsystem_wrench_weight:        # the light arm's base follows the trunk almost freely: with
    arm: 1.0e-5                   #   1e-3 its end effector is off by 15-18 mm, with 1e-5 by 1.3 mm
  # ... because the arm then sees a hundredth of the halves' price of its wrench: a biased fixed
  # point (docs/admm.md, "The sharing dual"). With one multiplier for all (sharing_dual: common)
  # the arm trot fell at 1.7 s with 1e-5; the best weight found, 1e-2, left the triangular spiral
  # at 29.6 mm RMS (2026-12-25).
  sharing_dual: scaled
  max_iterations: 1
  first_tick_iterations: 20
  first_tick_ipopt_iterations: 5
  rho: 5                          # consensus penalty on the base twists (10 swings the arm more)
  sigma: 0.0
  eps_abs: 1.0e-5
  eps_rel: 1.0e-4
  shift_consensus_with_reference: true  # z follows each change of the twist reference (docs/admm.md)
