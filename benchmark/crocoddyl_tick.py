#!/usr/bin/env python3
"""Crocoddyl's warm-started one-iteration trot MPC tick on concord's Aliengo (docs/benchmarks.md).

The peer a user would pick instead of concord for a centralized whole-body MPC: FDDP on crocoddyl's
own trotting problem (SimpleQuadrupedalGaitProblem.createTrottingProblem: step length 0.1 m, step
height 0.1 m, knots of 0.02 s, 8 step knots, 2 support knots: 20 running knots and 2 impact nodes),
on models/aliengo.urdf standing in config/aliengo.yaml's nominal posture. After a cold solve, each
tick moves the horizon on by one knot (ticks() says how) and runs one FDDP iteration from the
shifted last solution. Prints per thread count (problem.nthreads) the tick's median and p90 over
the ticks, blocks of the thread counts interleaved.

Runs in the virtual environment of benchmark/bench_crocoddyl.sh (which installs the pinned PyPI
versions); never part of the tests.
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np
import pinocchio
import crocoddyl
from crocoddyl.utils.quadruped import SimpleQuadrupedalGaitProblem

NOMINAL = {"hip": 0.0, "thigh": 0.8, "calf": -1.6}  # rad, config/aliengo.yaml's nominal_joints
FEET = ("FL_foot", "FR_foot", "RL_foot", "RR_foot")


def standing_model(urdf):
    model = pinocchio.buildModelFromUrdf(urdf, pinocchio.JointModelFreeFlyer())
    q = pinocchio.neutral(model)
    for j in range(2, model.njoints):  # 0: universe, 1: the floating base
        name = model.names[j]
        kind = next(k for k in NOMINAL if name.endswith(k + "_joint"))
        q[model.joints[j].idx_q] = NOMINAL[kind]
    data = model.createData()
    pinocchio.framesForwardKinematics(model, data, q)
    lowest = min(data.oMf[model.getFrameId(f)].translation[2] for f in FEET)
    q[2] -= lowest  # the feet's frames on the floor, as crocoddyl's contacts expect
    model.referenceConfigurations["standing"] = q
    return model


def ticks(solver, problem, count):
    """count receding-horizon ticks of one FDDP iteration each; their wall times (s).

    Crocoddyl's own MPC pattern: the gait's first knot moves to the end (circularAppend), the
    initial state becomes the last solution's second state, and the warm start is that solution
    shifted by one knot (an impact node's empty control stays empty). Without the shift, the
    unshifted warm start of a fixed gait makes every line search fail down to its smallest step
    (measured: step 0.002, 5.4-6.5 ms a tick, against step 1.0 with it).
    """
    times = []
    for _ in range(count):
        xs, us = list(solver.xs), list(solver.us)
        problem.circularAppend(problem.runningModels[0], problem.runningDatas[0])
        problem.x0 = xs[1].copy()
        xs = xs[1:] + [xs[-1]]
        us = [next_control(us, k, m.nu) for k, m in enumerate(problem.runningModels)]
        t = time.perf_counter()
        solver.solve(xs, us, 1, False)
        times.append(time.perf_counter() - t)
    return times


def next_control(us, k, nu):
    """The warm start's control of knot k after the shift: the next knot's, else one that fits."""
    for u in (us[k + 1] if k + 1 < len(us) else None, us[k], us[0]):
        if u is not None and u.size == nu:
            return u
    return np.zeros(nu)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--urdf", default=os.path.join(root, "models", "aliengo.urdf"))
    ap.add_argument("--ticks", type=int, default=200, help="ticks per block (default 200)")
    ap.add_argument("--blocks", type=int, default=3, help="blocks per thread count (default 3)")
    ap.add_argument("--threads", type=int, nargs="+", default=[2, 1],
                    help="thread counts, interleaved block by block (default 2 1)")
    a = ap.parse_args()
    if a.ticks < 1 or a.blocks < 1 or any(t < 1 for t in a.threads):
        ap.error("--ticks, --blocks and --threads must be >= 1")

    model = standing_model(a.urdf)
    gait = SimpleQuadrupedalGaitProblem(model, *FEET)
    x0 = model.defaultState.copy()
    problem = gait.createTrottingProblem(x0, 0.1, 0.1, 0.02, 8, 2)
    solver = crocoddyl.SolverFDDP(problem)
    t = time.perf_counter()
    solver.solve([x0] * (problem.T + 1), problem.quasiStatic([x0] * problem.T), 100, False)
    cold = time.perf_counter() - t
    print(f"crocoddyl {crocoddyl.__version__}, pinocchio {pinocchio.__version__}: "
          f"{problem.T} running knots, nq {model.nq}, nv {model.nv}; cold solve {1e3 * cold:.1f} ms, "
          f"{solver.iter} iterations, cost {solver.cost:.4g}")
    times = {n: [] for n in a.threads}
    for _ in range(a.blocks):
        for n in a.threads:
            problem.nthreads = n
            times[n] += ticks(solver, problem, a.ticks)
    for n in a.threads:
        s = sorted(times[n])
        print(f"crocoddyl tick, {n} thread(s): median {1e3 * statistics.median(s):.3f} ms, "
              f"p90 {1e3 * s[int(0.9 * (len(s) - 1))]:.3f} ms ({len(s)} ticks)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
