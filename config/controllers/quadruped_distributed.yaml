# The distributed MPC of the quadruped: front and hind halves, one solver process each, coupled by
# consensus ADMM on the base twist and sharing ADMM on the interface wrenches (docs/admm.md), one
# Ipopt iteration per ADMM iteration and one ADMM iteration per tick.
solvers: [front, hind]
solver_timeout: 2.0   # s per ADMM iteration before the fallback (after the first tick)
startup_timeout: 60   # s for the first tick (solver processes starting)
admm:
  coupling: sharing               # each subsystem's interface wrench is its variable; sum F = 0 by ADMM
  wrench_weight: 1.0e-3           # rho_F: pull of F_i toward F_i - mean F - u (docs/admm.md)
  max_iterations: 1               # steady state: one ADMM iteration (one Ipopt iteration) per tick
  first_tick_iterations: 20
  first_tick_ipopt_iterations: 5
  rho: 10                         # consensus penalty on the base twists
  sigma: 0.0
  eps_abs: 1.0e-5
  eps_rel: 1.0e-4
  adaptive_rho: false
  shift_consensus_with_reference: true  # z follows each change of the twist reference (docs/admm.md)
  over_relaxation: 1.0            # Boyd 3.4.3; 1.5-1.8 measured, no gain
  twist_weight: [1, 1, 1, 1, 1, 1]
