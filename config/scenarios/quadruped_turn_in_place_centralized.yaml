# The motion motions/quadruped_turn_in_place.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_turn_in_place.yaml, ../controllers/centralized.yaml]
