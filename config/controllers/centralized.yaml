# The centralized whole-body MPC: one solver for the whole robot, one Ipopt iteration per tick
# (the first tick starts cold and converges). Any robot config has the `whole` subsystem.
solvers: [whole]
solver_timeout: 2.0   # s per ADMM iteration before the fallback (after the first tick)
startup_timeout: 60   # s for the first tick (solver processes starting)
admm:
  max_iterations: 1              # the centralized problem needs no consensus: one call per tick
  first_tick_iterations: 1
  first_tick_ipopt_iterations: 50
  rho: 0
  sigma: 0
