# docs/motions.md#pushes: trotting at 0.3 m/s, the trunk is pushed sideways (world +y) by 50 N for
# 0.2 s at t = 4 s and by 100 N at t = 8 s. concord_log_summary reports each push's largest
# lateral drift and its recovery time (from the push's end until the one-cycle mean lateral
# velocity stays within 0.05 m/s of zero). Run it for 12 s.
config: ../aliengo.yaml
stand: 1.0            # s
speed: 0.3            # m/s
mpc_rate: 100         # Hz
pushes:
  - {t: 4.0, force: [0, 50, 0], duration: 0.2}
  - {t: 8.0, force: [0, 100, 0], duration: 0.2}
