# The trot (motions/quadruped_trot.yaml) under the distributed MPC of
# controllers/quadruped_distributed.yaml split per leg (aliengo_four_legs.yaml): four solvers, and
# three ADMM iterations per tick, since with one or two the trot fell (3.1 s and 6.7 s, in one
# process; docs/admm.md, "A split per leg").
include: [../motions/quadruped_trot.yaml, ../controllers/quadruped_distributed.yaml]
config: ../aliengo_four_legs.yaml
solvers: [FL, FR, RL, RR]
admm:
  max_iterations: 3
