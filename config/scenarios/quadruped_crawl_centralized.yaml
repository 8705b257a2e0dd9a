# The motion motions/quadruped_crawl.yaml under the controller controllers/centralized.yaml.
include: [../motions/quadruped_crawl.yaml, ../controllers/centralized.yaml]
