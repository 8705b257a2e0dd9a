# The quadruped stands 1 s, then bounds (front pair, then hind pair) at 0.3 m/s.
# docs/motions.md: mean forward speed within 15 % of the command (concord_log_summary's
# tracking line: the mean over its window).
config: ../aliengo.yaml
stand: 1.0            # s: the gait starts here
mpc_rate: 100         # Hz
gait: {type: bound}
commands:
  - {t: 0.0}
  - {t: 1.0, forward: 0.3}
command_limits: {linear_acceleration: 0.5, yaw_acceleration: 1.0}
