# The quadruped with the Z1 arm stands for `stand` seconds, then trots at `speed` m/s; the arm
# holds its end effector at robot.end_effector_target (trunk frame).
config: ../aliengo_z1.yaml
stand: 1.0            # s
speed: 0.3            # m/s
mpc_rate: 100         # Hz
