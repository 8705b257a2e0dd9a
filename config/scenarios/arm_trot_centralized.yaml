# The centralized whole-body MPC of the quadruped with the Z1 arm: one solver for the whole robot;
# the arm holds its end effector at robot.end_effector.target (trunk frame) while the robot trots.
config: ../aliengo_z1.yaml
solvers: [whole]
stand: 1.0
speed: 0.3
mpc_rate: 100
solver_timeout: 2.0
startup_timeout: 60
admm:
  max_iterations: 1
  first_tick_iterations: 1
  first_tick_ipopt_iterations: 50
  rho: 0
  sigma: 0
