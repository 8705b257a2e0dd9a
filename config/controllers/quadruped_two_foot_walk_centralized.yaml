# The centralized MPC of controllers/centralized.yaml for the walk on the hind feet, with three
# Ipopt iterations per tick in place of one. With one (and with two) the stance foot's knee
# buckled within a few steps: the plan lagged the weight coming onto it (docs/motions.md, "On two
# feet"). The ticks cost about three times as much.
include: centralized.yaml
admm:
  ipopt_iterations: 3
