# The distributed MPC of the quadruped with the Z1 arm: front, hind and arm solvers (docs/admm.md:
# work in progress, the same weak-consensus settings as quadruped_trot_distributed).
config: ../aliengo_z1.yaml
solvers: [front, hind, arm]
stand: 1.0
speed: 0.3
mpc_rate: 100
solver_timeout: 2.0
startup_timeout: 60
admm:
  max_iterations: 1
  first_tick_iterations: 20
  first_tick_ipopt_iterations: 5
  rho: 0.001
  sigma: 0.0
  eps_abs: 1.0e-5
  eps_rel: 1.0e-4
