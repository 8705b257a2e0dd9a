# The first half of the paper's Fig. 1 top, without the walk (docs/motions.md): from the four-foot
# stand the quadruped shifts its weight back over its hind feet (1 s, the front feet still down),
# rears up onto them (trunk pitched 0.7 rad nose-up, its origin 0.50 m high), balances on them
# for 5.5 s and comes back down onto four feet (the front feet over kLandingTime, 0.8 s, while the
# trunk levels at 0.4 rad/s at 0.45 m; lowered to 0.375 m only after that: commanded at once, the
# trunk dipped to 0.338 m still pitched and the hind calves touched the floor). Scored by
# docs/motions.md's definitions of the two-foot walk (concord_log_report's "two feet" lines,
# the two_foot_* keys of summary.json): a two-foot window of at least 5 s with nothing but the
# hind feet down, nothing but the feet ever on the floor, all four down over the last 0.5 s with
# the trunk within 3 cm of 0.3748 m.
duration: 12      # s, the run's length (tools/launch.sh's default)
config: ../aliengo_two_foot.yaml
mpc_rate: 100
# docs/motions.md: on two feet a fall is a link on the floor or roll beyond 45 degrees (the
# trunk may pitch far nose-up on purpose).
fall: {min_height: 0, max_roll: 45, max_pitch: 90}
gait: {type: stand}
command_limits: {height_rate: 0.1, angle_rate: 0.4}
commands:
  - {t: 0}                                                           # stand
  - {t: 1.0, gait: two_foot_stand, pitch: -0.7, trunk_height: 0.50}  # front feet up from 2 s
  - {t: 7.5, gait: stand, pitch: 0, trunk_height: 0.45}               # down onto four feet
  - {t: 9.0, gait: stand, pitch: 0, trunk_height: 0.375}              # the trunk lowered
