# The quadruped trots at 0.3 m/s, switches to a crawl (one foot at a time) at 4 s while moving,
# and back to the trot at 8 s. docs/motions.md: no fall, and after each switch the mean
# forward speed within 15 % of the command (integration_log_probe LOG forward-speed T0 T1).
duration: 16      # s, the run's length (tools/launch.sh's default)
config: ../aliengo.yaml
stand: 1.0
mpc_rate: 100
commands:
  - {t: 0.0}
  - {t: 1.0, forward: 0.3}
  - {t: 4.0, gait: crawl}
  - {t: 8.0, gait: trot}
command_limits: {linear_acceleration: 0.5, yaw_acceleration: 1.0}
