# The paper's Fig. 1 top, docs/motions.md#the-two-foot-walk: stand 1 s, rear up onto
# the hind feet (the weight shift of quadruped_two_foot_stand.yaml, then the front feet up, 40
# degrees), rise in steps to the upright stance the walk needs (75 degrees, trunk 0.72 m: one hind
# foot carries the robot there, in the 40-degree stance it cannot), walk on the hind feet at
# 0.10 m/s for 4 s (two_foot_walk: they alternate), step in place for 1 s, stop and lower at once
# to 40 degrees in steps, come back down onto four feet, stand. Passes by those conditions
# (concord_log_report's "two feet" lines) under the centralized and the distributed MPC
# (docs/motions.md, "On two feet"). Rising straight to 75 degrees at 0.4 rad/s overshot to 88
# degrees and fell; in steps of 0.2 rad it does not overshoot. Stopping from the walk at once onto
# both feet fell forward (the robot still moving, nothing stepped to stop it): it steps in place
# first. The commands carry their fields, so the stop says forward 0. The stop lowers the trunk at
# once: held upright after it, the distributed MPC drifted backward until a hind knee folded
# (15.3 s). The come-down levels the trunk at 0.50 m first (0.45 in the stand's): from the walk's
# stance, at 0.45 m a hind thigh of the distributed MPC's grazed the floor.
duration: 21      # s, the run's length (tools/launch.sh's default)
config: ../aliengo_two_foot_walk.yaml
mpc_rate: 100
# docs/motions.md: on two feet a fall is a link on the floor or roll beyond 45 degrees (the
# trunk may pitch far nose-up on purpose).
fall: {min_height: 0, max_roll: 45, max_pitch: 90}
gait: {type: stand}
command_limits: {height_rate: 0.1, angle_rate: 0.4, linear_acceleration: 0.3}
commands:
  - {t: 0}                                                                  # stand
  - {t: 1.0, gait: two_foot_stand, pitch: -0.7, trunk_height: 0.50}         # rear up, balance
  - {t: 3.5, gait: two_foot_stand, pitch: -0.9, trunk_height: 0.56}         # rise, in steps
  - {t: 4.5, gait: two_foot_stand, pitch: -1.1, trunk_height: 0.62}
  - {t: 5.5, gait: two_foot_stand, pitch: -1.31, trunk_height: 0.72}        # upright
  - {t: 8.0, gait: two_foot_walk, pitch: -1.31, trunk_height: 0.72, forward: 0.10}  # walk
  - {t: 12.0, gait: two_foot_walk, pitch: -1.31, trunk_height: 0.72, forward: 0}    # in place
  - {t: 13.0, gait: two_foot_stand, pitch: -1.1, trunk_height: 0.62}        # stop, lower in steps
  - {t: 14.0, gait: two_foot_stand, pitch: -0.9, trunk_height: 0.56}
  - {t: 15.0, gait: two_foot_stand, pitch: -0.7, trunk_height: 0.50}
  - {t: 17.5, gait: stand, pitch: 0, trunk_height: 0.50}                    # down onto four feet
  - {t: 19.0, gait: stand, pitch: 0, trunk_height: 0.375}                   # the trunk lowered
