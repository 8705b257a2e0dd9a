# The main job's scenario (quadruped_trot_distributed) at a 200 Hz control rate: the same horizon,
# one ADMM iteration and one Ipopt iteration per tick, twice as often (issue 17's real-time
# variant; docs/benchmarks.md). In real time each tick has 5 ms.
include: [quadruped_trot_distributed.yaml]
mpc_rate: 200         # Hz
