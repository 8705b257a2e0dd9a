# The distributed MPC of the quadruped: front and hind halves, one solver process each, coupled by
# the interface wrench and consensus ADMM on the base twist. Stand for `stand` seconds, then trot at
# `speed` m/s. Work in progress (docs/admm.md): one ADMM iteration per tick is only stable with a
# weak consensus, so the coupling is carried mostly by the wrench; it trots without falling but
# slower than commanded (0.19 m/s for 0.3 in concord_closed_loop --scenario, 10 s).
config: ../aliengo.yaml
solvers: [front, hind]
stand: 1.0
speed: 0.3
mpc_rate: 100
solver_timeout: 2.0
startup_timeout: 60
admm:
  max_iterations: 1               # steady state: one ADMM iteration (one Ipopt iteration) per tick
  first_tick_iterations: 20
  first_tick_ipopt_iterations: 5
  rho: 0.001                      # larger values (0.05 and up) make the one-iteration loop unstable
  sigma: 0.0
  eps_abs: 1.0e-5
  eps_rel: 1.0e-4
  adaptive_rho: false
  twist_weight: [1, 1, 1, 1, 1, 1]
