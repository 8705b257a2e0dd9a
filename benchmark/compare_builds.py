#!/usr/bin/env python3
"""bench_ocp of two build trees, interleaved: medians and ratios in one run (docs/benchmarks.md).

Usage: benchmark/compare_builds.py [--repeat N] [--pair VARIANT_A VARIANT_B] BUILD_A BUILD_B
                                  [-- bench_ocp arguments...]

Runs BUILD_A/benchmark/bench_ocp and BUILD_B/benchmark/bench_ocp alternately, A B B A A B ...,
N times each (default 6), with the same arguments (e.g. --only quadruped/front --calls 200), and
prints for every problem and variant the median over the runs of each run's median call and of
Ipopt's own work, for A and for B, and the ratio B / A with its per-pair values: a build option
(-march=native, Ipopt's CPU timers) measured under the same machine load. --pair compares A's
variant VARIANT_A with B's VARIANT_B (e.g. stock/bounds/riccati of a build without the lean call
against lean/constant/riccati): all levers together.
"""
import re
import statistics
import subprocess
import sys


def parse(text):
    """{(problem, variant): {"call": ms, "own": ms}} from one bench_ocp output."""
    out, problem, variant = {}, None, None
    for line in text.splitlines():
        m = re.match(r"^(\w+): \d+ stages", line)
        if m:
            problem = m.group(1)
            continue
        m = re.match(r"^  one-iteration warm call, (\S+): median ([\d.]+) ms", line)
        if m and problem:
            variant = m.group(1)
            out[(problem, variant)] = {"call": float(m.group(2))}
            continue
        m = re.match(r"^    Ipopt's own work \(the rest\): ([\d.]+) ms", line)
        if m and variant:
            out[(problem, variant)]["own"] = float(m.group(1))
    return out


def main(argv):
    repeat, pair = 6, None
    while argv and argv[0] in ("--repeat", "--pair"):
        if argv[0] == "--repeat":
            repeat = int(argv[1])
            argv = argv[2:]
        else:
            pair = (argv[1], argv[2])
            argv = argv[3:]
    if len(argv) < 2 or argv[0].startswith("-"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    builds, args = argv[:2], argv[3:] if len(argv) > 2 and argv[2] == "--" else argv[2:]
    runs = {0: [], 1: []}
    order = [0, 1, 1, 0] * ((repeat + 1) // 2)
    for i in order[: 2 * repeat]:
        exe = builds[i] + "/benchmark/bench_ocp"
        text = subprocess.run([exe] + args, check=True, capture_output=True, text=True).stdout
        runs[i].append(parse(text))
        print(f"  run {len(runs[i])} of {builds[i]} done", file=sys.stderr)
    print(f"bench_ocp {' '.join(args)}: {repeat} interleaved runs each of")
    print(f"  A = {builds[0]}\n  B = {builds[1]}")
    keys = [(k, k) for k in runs[0][0]]
    if pair:
        keys = [(k, (k[0], pair[1])) for k in runs[0][0] if k[1] == pair[0]]
    for key, key_b in keys:
        for what in ("call", "own"):
            a = [r[key][what] for r in runs[0] if what in r.get(key, {})]
            b = [r[key_b][what] for r in runs[1] if what in r.get(key_b, {})]
            if not a or not b:
                continue
            pairs = ", ".join(f"{y / x:.2f}" for x, y in zip(a, b))
            name = key[1] if key == key_b else f"{key[1]} -> {key_b[1]}"
            print(f"{key[0]} {name} {what:4s}: A median {statistics.median(a):.3f} ms, "
                  f"B median {statistics.median(b):.3f} ms, B/A {statistics.median(b) / statistics.median(a):.2f} "
                  f"(pairs {pairs})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
