# The quadruped stands for `stand` seconds, then trots at `speed` m/s (tools/launch.sh --duration
# sets the end). A motion: the robot and what it is asked to do; the controller comes from
# config/controllers/ (config/scenarios/ pairs the two).
config: ../aliengo.yaml
stand: 1.0            # s
speed: 0.3            # m/s
mpc_rate: 100         # Hz
