# The distributed MPC of the quadruped: front and hind halves, one solver each, consensus ADMM on
# the base twist. Stand for `stand` seconds, then trot at `speed` m/s.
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
  first_tick_ipopt_iterations: 10
  rho: 1
  sigma: 0.0
  eps_abs: 1.0e-4
  eps_rel: 1.0e-3
  adaptive_rho: false
  twist_weight: [1, 1, 1, 1, 1, 1]
