# The paper's Fig. 1 top, DESIGN.md section 8 (quadruped_two_foot_walk): stand 1 s, rear up onto
# the hind feet (the weight shift of quadruped_two_foot_stand.yaml, then the front feet up), balance,
# walk on the hind feet at 0.15 m/s for 4 s (two_foot_walk: they alternate), stop, come back down
# onto four feet, stand. Passes by section 8's conditions (concord_log_report's "two feet" lines).
# NOT REACHED YET: the rear-up, the balance and the come-down work under the centralized MPC
# (quadruped_two_foot_stand.yaml, test_launch_two_foot_stand); the walk leads in
# for a cycle and sways the trunk over the stance foot, and the swing clearance rows make a foot
# lift, but in this 40-degree stance one hind foot alone needs more than the thigh and calf motors
# give (test_two_foot_stance), and the robot falls about 1.1 s into the walk (docs/motions.md,
# "On two feet"). The come-down levels the trunk at 0.45 m first, as the stand's does.
duration: 13      # s, the run's length (tools/launch.sh's default)
config: ../aliengo_two_foot_walk.yaml
mpc_rate: 100
# DESIGN.md section 8: on two feet a fall is a link on the floor or roll beyond 45 degrees (the
# trunk may pitch far nose-up on purpose).
fall: {min_height: 0, max_roll: 45, max_pitch: 90}
gait: {type: stand}
command_limits: {height_rate: 0.1, angle_rate: 0.4, linear_acceleration: 0.3}
commands:
  - {t: 0}                                                                  # stand
  - {t: 1.0, gait: two_foot_stand, pitch: -0.7, trunk_height: 0.50}         # rear up, balance
  - {t: 5.0, gait: two_foot_walk, pitch: -0.7, trunk_height: 0.50, forward: 0.15}  # walk
  - {t: 9.0, gait: two_foot_stand, pitch: -0.7, trunk_height: 0.50}         # stop
  - {t: 9.4, gait: stand, pitch: 0, trunk_height: 0.45}                     # down onto four feet
  - {t: 10.9, gait: stand, pitch: 0, trunk_height: 0.375}                   # the trunk lowered
