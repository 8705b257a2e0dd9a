# docs/motions.md, the paper's Fig. 1 bottom: the quadruped with the Z1 arm stands; its end
# effector leaves the default target at 1 s, reaches the spiral's start at t_s = 2 s and follows the
# triangular spiral (common/control/triangular_spiral.hpp: world frame, anchored at the trunk's
# position at t_s, three 4 s laps of an equilateral triangle in the world's y-z plane, the radius
# growing from 0.04 to 0.12 m) until 14 s, then comes back to the default target over 1 s. The
# robot starts trotting in place at 14 s; at 15.5 s the same spiral starts again (t_s = 16.5 s,
# re-anchored at the trunk's position then; a pause of 2.5 s) and runs until 28.5 s. Passes when
# the world-frame end-effector error over each 12 s spiral has an RMS below 5 mm standing and 1 cm
# trotting, a maximum below 2 cm, and nothing falls (concord_log_report's spiral lines, the
# end_effector_spiral* keys of summary.json).
duration: 28.6      # s, the run's length (tools/launch.sh's default)
config: ../aliengo_z1.yaml
mpc_rate: 100         # Hz
gait: {type: stand}   # until the timeline switches to the trot
commands:
  - {t: 0}                                                   # stand
  - {t: 1.0, end_effector: {trajectory: triangular_spiral}}  # approach; the spiral from 2 s
  - {t: 14.0, gait: trot}                                    # trot in place (zero velocity)
  - {t: 15.0, end_effector: {}}                              # hold the default target
  - {t: 15.5, end_effector: {trajectory: triangular_spiral}} # again, t_s = 16.5 s, re-anchored
