# docs/motions.md: the quadruped with the Z1 arm trots at 0.3 m/s while its end-effector target
# moves on a circle of 0.10 m radius in the trunk's y-z plane around (0.45, 0, 0.30) m (trunk
# frame) at 0.25 Hz (the radius grows from 0 over the first second). Passes with an end-effector
# RMS error below 1 cm, scored by concord_log_report from 2 s after the last command.
config: ../aliengo_z1.yaml
mpc_rate: 100         # Hz
commands:
  - {t: 0}                                   # stand
  - {t: 1.0, forward: 0.3}                   # trot
  - {t: 2.0, end_effector: {target: [0.45, 0, 0.30], trajectory: circle, radius: 0.10, frequency: 0.25}}
command_limits: {linear_acceleration: 0.5, yaw_acceleration: 1.0}
