# The default scenario (until the distributed MPC lands: the centralized one). See quadruped_trot_centralized.yaml.
# Stand for `stand` seconds, then trot at `speed` m/s (tools/launch.sh --duration sets the end).
config: ../aliengo.yaml
solvers: [whole]
stand: 1.0            # s
speed: 0.3            # m/s
mpc_rate: 100         # Hz
solver_timeout: 2.0   # s per ADMM iteration before the fallback (after the first tick)
startup_timeout: 60   # s for the first tick (solver processes starting)
admm:
  max_iterations: 1              # the centralized problem needs no consensus: one call per tick
  first_tick_iterations: 1
  first_tick_ipopt_iterations: 50
  rho: 0
  sigma: 0
