# The motion motions/quadruped_crawl.yaml under the controller controllers/quadruped_distributed.yaml.
include: [../motions/quadruped_crawl.yaml, ../controllers/quadruped_distributed.yaml]
