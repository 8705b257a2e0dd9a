# The quadruped stands 1 s, then walks sideways (left) at 0.2 m/s.
# docs/motions.md: lateral-velocity RMS error below 0.05 m/s, scored from 2 s after the command
# (concord_log_summary's tracking line); the references follow the step within command_limits.
config: ../aliengo.yaml
stand: 1.0            # s: the gait starts here
mpc_rate: 100         # Hz
commands:
  - {t: 0.0}
  - {t: 1.0, lateral: 0.2}
command_limits: {linear_acceleration: 0.5, yaw_acceleration: 1.0}
