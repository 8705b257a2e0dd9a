# The motion motions/quadruped_turn_in_place.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_turn_in_place.yaml, ../controllers/quadruped_distributed.yaml]
