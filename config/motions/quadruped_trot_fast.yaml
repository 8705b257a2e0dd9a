# The quadruped stands 1 s, then trots at 0.5 m/s.
# docs/motions.md: forward-velocity RMS error below 0.05 m/s, scored from 2 s after the command
# (concord_log_summary's tracking line); the references follow the step within command_limits.
config: ../aliengo.yaml
stand: 1.0            # s: the gait starts here
mpc_rate: 100         # Hz
commands:
  - {t: 0.0}
  - {t: 1.0, forward: 0.5}
command_limits: {linear_acceleration: 0.5, yaw_acceleration: 1.0}
