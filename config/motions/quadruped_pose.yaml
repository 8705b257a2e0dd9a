# The quadruped stands and changes its pose: trunk height 0.30 m, then 0.42 m, then pitch +15 and
# -15 degrees, each commanded for 3 s. docs/motions.md: largest error over the last second of
# each hold below 1 cm or 2 degrees (concord_log_summary's hold lines).
duration: 15      # s, the run's length (tools/launch.sh's default)
config: ../aliengo.yaml
stand: 1.0
mpc_rate: 100
gait: {type: stand}
commands:
  - {t: 0.0}
  - {t: 1.0, trunk_height: 0.30}
  - {t: 4.0, trunk_height: 0.42}
  - {t: 7.0, trunk_height: 0.375, pitch: 0.2618}
  - {t: 10.0, pitch: -0.2618}
  - {t: 13.0, pitch: 0.0}
command_limits: {height_rate: 0.2, angle_rate: 0.5}
