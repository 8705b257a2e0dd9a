#!/usr/bin/env bash
# Centralized against distributed, quadruped and quadruped with arm, on the same scenario and
# duration, one after the other in one run (lockstep, each on its own private LCM port). Prints per
# configuration: tick time (median, p90), the critical path (per ADMM iteration the slowest
# subsystem's CPU time, plus the coordinator and the messaging: what a tick takes with one core per
# subsystem), ADMM iterations per tick, tracking errors (forward velocity and height RMS, end effector
# median), falls, where the time goes (the slowest subsystem's Ipopt call, evaluation, message
# handling, waiting for a core, coordinator, messaging and its transport part), and the ratios
# centralized/distributed, also with the measured transport as the messaging (without the waits of
# solvers that outnumber the cores); writes the solve-time histograms into the output directory.
# Each distributed scenario runs twice: with the coordinator's parallel dispatch (the real tick on
# this machine) and with its sequential dispatch (the same iterates, one solver at a time, so that
# each computes alone: its critical path is the one-core-per-subsystem figure without the solvers
# slowing each other down or waiting for a core).
# Usage: benchmark/bench_distributed.sh [--duration S] [--out DIR] [--linear-solver S] [--repeat N]
#                                       [--dispatch parallel|sequential|both] [--ipopt-call C]
#        (docs/benchmarks.md; --linear-solver: riccati, the default, mumps-cached or mumps;
#        --ipopt-call: lean or stock, every solver's Ipopt call (default: the solver's own);
#        --repeat: the runs N times in turn, the tables of the last, the ratios of each and their
#        medians; --dispatch: which distributed runs, default both)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
duration=6
linear_solver=riccati
ipopt_call=
repeat=1
dispatch=both
out=$root/runs/bench_distributed_$(date +%Y%m%d-%H%M%S)
while [[ $# -gt 0 ]]; do
  case $1 in
    --duration|--out|--linear-solver|--repeat|--dispatch|--ipopt-call)
      [[ $# -ge 2 ]] || { echo "bench_distributed: $1 needs a value (see --help)" >&2; exit 2; } ;;
  esac
  case $1 in
    --duration) duration=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --linear-solver) linear_solver=$2; shift 2 ;;
    --ipopt-call) ipopt_call=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --dispatch) dispatch=$2; shift 2 ;;
    --help|-h) sed -n 2,20p "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench_distributed: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $repeat =~ ^[1-9][0-9]*$ ]] || { echo "bench_distributed: --repeat $repeat: must be a count >= 1" >&2; exit 2; }
[[ $dispatch == parallel || $dispatch == sequential || $dispatch == both ]] || { echo "bench_distributed: --dispatch $dispatch: parallel, sequential or both" >&2; exit 2; }
mkdir -p "$out"
# Run names: the scenario, and for the sequential dispatch the scenario with _sequential appended.
runs=()
for robot in quadruped arm; do
  runs+=("${robot}_trot_centralized")
  [[ $dispatch == sequential ]] || runs+=("${robot}_trot_distributed")
  [[ $dispatch == parallel ]] || runs+=("${robot}_trot_distributed_sequential")
done
port=7801
for ((rep = 1; rep <= repeat; ++rep)); do
  for run in "${runs[@]}"; do
    scenario=${run%_sequential}
    mode=parallel
    [[ $run == *_sequential ]] && mode=sequential
    echo "bench_distributed: $scenario, $mode dispatch, $duration s (run $rep of $repeat) ..."
    "$root/tools/launch.sh" --scenario "$scenario" --duration "$duration" --clock lockstep --dispatch "$mode" \
      --linear-solver "$linear_solver" ${ipopt_call:+--ipopt-call "$ipopt_call"} --lcm-url "udpm://239.255.76.67:$port?ttl=0" --log-dir "$out/$run" >> "$out/$run.out" 2>&1 || \
      echo "bench_distributed: $run ended with status $? (see $out/$run.out)"
    port=$((port + 1))
  done
done
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, math, os, re, statistics, sys
out = sys.argv[1]
def run_dirs(s):
    return sorted(glob.glob(os.path.join(out, s, "*")))  # one per repetition, oldest first
def load(s, d=None):
    if d is None:
        dirs = run_dirs(s)
        d = dirs[-1] if dirs else None
    # A run that ended before its report (see its .out file) counts as missing.
    if not d or not all(os.path.exists(os.path.join(d, f)) for f in ("ticks.csv", "solves.csv", "summary.txt")):
        return None
    rows = list(csv.DictReader(open(os.path.join(d, "ticks.csv"))))[1:]  # the cold first tick apart
    f = lambda k: [float(r[k]) for r in rows if r.get(k) not in (None, "", "nan")]
    tick, crit, coord = f("tick_time"), f("critical_compute"), f("coordinator_time")
    cpu, rt = f("critical_cpu"), f("round_trip")
    # Critical path (one core per subsystem): the slowest subsystem's CPU time + coordinator +
    # messaging (the round trip minus the slowest solver's wall-clock busy time).
    msg = [max(0.0, r - c) for c, r in zip(crit, rt)]
    path = [c + co + m for c, co, m in zip(cpu, coord, msg)]
    # The same with the messaging measured as transport: per ADMM iteration the least-delayed
    # subsystem's iterate-to-receipt plus answer-to-logger time (solves.csv), summed over the tick's
    # iterations. Round trip minus the slowest solver's wall time (above) also holds the wait of a
    # solver that got its iterate while every core was busy, which one core per subsystem would not.
    best = {}
    for r in csv.DictReader(open(os.path.join(d, "solves.csv"))):
        if r.get("to_solver") in (None, "", "nan") or r.get("to_logger") in (None, "", "nan"):
            continue
        key = (int(r["tick"]), int(r["iteration"]))
        best[key] = min(best.get(key, float("inf")), float(r["to_solver"]) + float(r["to_logger"]))
    transport = {}
    for (tk, _), v in best.items():
        transport[tk] = transport.get(tk, 0.0) + v
    ticks_ = [int(r["tick"]) for r in rows]
    path_t = [c + co + transport.get(tk, float("nan")) for c, co, tk in zip(cpu, coord, ticks_)]
    path_t = [x for x in path_t if x == x]
    ee = f("ee_error")
    v, vr, z, zr = f("forward_velocity"), f("ref_forward_velocity"), f("base_z"), f("ref_height")
    moving = [(a - b) for a, b in zip(v, vr) if b > 0]
    # Steady trotting: from 3 s after the reference started moving (the acceleration left out).
    t = f("sim_time")
    start = next((tt for tt, b in zip(t, vr) if b > 0), float("inf")) + 3.0
    steady = [(a - b) for a, b, tt in zip(v, vr, t) if tt >= start]
    # Where the time goes, medians per tick: the slowest subsystem (largest median Ipopt call) split
    # into its Ipopt call (evaluation apart) and its message handling, from solves.csv.
    per = {}
    for r in list(csv.DictReader(open(os.path.join(d, "solves.csv")))):
        if r["tick"] != "0":
            per.setdefault(r["subsystem"], []).append(r)
    med = lambda xs: statistics.median(xs) if xs else float("nan")
    slowest = max(per, key=lambda k: med([float(r["solve_time"]) for r in per[k]])) if per else None
    sr = per.get(slowest, [])
    split = dict(slowest=slowest or "-", ipopt=med([float(r["solve_time"]) - float(r["eval_time"]) for r in sr]),
                 eval=med([float(r["eval_time"]) for r in sr]),
                 io=med([float(r["receive_to_send"]) - float(r["solve_time"]) for r in sr]),
                 cpu=med(cpu), wait=med([max(0.0, a - b) for a, b in zip(crit, cpu)]), coord=med(coord), msg=med(msg),
                 to_solver=med([float(r["to_solver"]) for r in sr if r.get("to_solver") not in (None, "", "nan")]),
                 back=med([float(r["to_logger"]) for r in sr if r.get("to_logger") not in (None, "", "nan")]))
    # The slowest subsystem's one-iteration Ipopt calls split by its solver process (at its exit):
    # evaluation, KKT factorization, back-solves and Ipopt's own work, means in ms.
    calls = None
    log = os.path.join(d, "solver_%s.log" % (slowest or "").lower())
    if os.path.exists(log):
        m = re.search(r"one-iteration calls, mean ([0-9.]+) ms = evaluation ([0-9.]+) ms \([0-9.]+ points\) \+ "
                      r"KKT factorization ([0-9.]+) \+ back-solves ([0-9.]+) \+ Ipopt's own work ([0-9.]+) ms", open(log).read())
        if m:
            calls = [float(x) for x in m.groups()]
    summ = open(os.path.join(d, "summary.txt")).read()
    fell = "falls       0" not in summ
    q = lambda xs, p: sorted(xs)[min(len(xs) - 1, int(p * (len(xs) - 1) + 0.5))] if xs else float("nan")
    return dict(ticks=len(rows), tick50=q(tick, .5), tick90=q(tick, .9), path50=q(path, .5), path90=q(path, .9),
                patht50=q(path_t, .5),
                iters=statistics.mean(f("admm_iterations")) if rows else float("nan"),
                vrms=math.sqrt(statistics.mean([e * e for e in moving])) if moving else float("nan"),
                vsteady=math.sqrt(statistics.mean([e * e for e in steady])) if steady else float("nan"),
                zrms=math.sqrt(statistics.mean([(a - b) ** 2 for a, b in zip(z, zr)])) if z else float("nan"),
                ee50=q(ee, .5), fell=fell, dir=d, split=split, calls=calls)
names = [r + s for r in ["quadruped_trot_", "arm_trot_"] for s in ["centralized", "distributed", "distributed_sequential"]]
res = {s: load(s) for s in names if run_dirs(s)}
print()
print("(_sequential: the coordinator's sequential dispatch; its tick is the sum of the solvers', its path the")
print("longest single solver's CPU time, coordinator and messaging: one core per subsystem)")
print("%-38s %6s %9s %9s %10s %10s %7s %9s %9s %8s %8s %s" % ("configuration", "ticks", "tick p50", "tick p90", "path p50", "path p90", "ADMM it", "v rms", "v steady", "z rms", "ee p50", "falls"))
for s, r in res.items():
    if r is None:
        print("%-38s (no log)" % s); continue
    ee = "%6.1fmm" % (1e3 * r["ee50"]) if r["ee50"] == r["ee50"] else "%8s" % "-"
    print("%-38s %6d %7.2fms %7.2fms %8.2fms %8.2fms %7.2f %7.3fm/s %7.3fm/s %6.3fm %s %s" % (s, r["ticks"], 1e3*r["tick50"], 1e3*r["tick90"],
          1e3*r["path50"], 1e3*r["path90"], r["iters"], r["vrms"], r["vsteady"], r["zrms"], ee, "FELL" if r["fell"] else "none"))
print()
print("where the time goes (medians per tick; the slowest subsystem's Ipopt call without the evaluation, its")
print("evaluation, its message decoding/encoding; its process CPU time; its wait for a core on this machine;")
print("the coordinator; the messaging = round trip - slowest solver's wall time, and of it the slowest solver's")
print("iterate from publication to receipt (to solver) and its answer from publication to the logger (back);")
print("on 2 cores these hold the wait for a process to run when solvers outnumber cores)")
print("%-38s %-8s %9s %9s %9s %9s %9s %9s %9s %9s %9s" % ("configuration", "slowest", "Ipopt", "eval", "msg io", "CPU", "waiting", "coord", "messaging", "to solver", "back"))
for s, r in res.items():
    if r is None:
        continue
    x = r["split"]
    print("%-38s %-8s %7.2fms %7.2fms %7.2fms %7.2fms %7.2fms %7.2fms %7.2fms %7.2fms %7.2fms" % (s, x["slowest"], 1e3*x["ipopt"], 1e3*x["eval"],
          1e3*x["io"], 1e3*x["cpu"], 1e3*x["wait"], 1e3*x["coord"], 1e3*x["msg"], 1e3*x["to_solver"], 1e3*x["back"]))
print()
print("the slowest subsystem's one-iteration Ipopt call, as its solver process split it (means, ms): the")
print("evaluation (model, derivatives), the KKT factorization and back-solves (linear algebra), and the rest")
print("(Ipopt's own per-call work: its vectors, matrices, line search, convergence checks, set-up)")
print("%-38s %-8s %9s %9s %9s %9s %9s" % ("configuration", "slowest", "call", "eval", "factor", "solves", "Ipopt own"))
for s, r in res.items():
    if r is None or not r["calls"]:
        continue
    print("%-38s %-8s %7.2fms %7.2fms %7.2fms %7.2fms %7.2fms" % ((s, r["split"]["slowest"]) + tuple(r["calls"])))
print()
for robot in ["quadruped", "arm"]:
    paper = "2x" if robot == "quadruped" else "4x"
    c, d, q = (res.get(robot + "_trot_" + s) for s in ["centralized", "distributed", "distributed_sequential"])
    if c and d:
        print("%-9s centralized/distributed: tick %.2fx, critical path %.2fx (paper: %s)" % (robot, c["tick50"] / d["tick50"],
              c["path50"] / d["path50"], paper))
        print("%-9s   with the least-delayed subsystem's transport as the messaging: %.2f against %.2f ms, %.2fx" % (
              "", 1e3 * c["patht50"], 1e3 * d["patht50"], c["patht50"] / d["patht50"]))
    if c and q:
        print("%-9s centralized/distributed, one core per subsystem (sequential dispatch): critical path %.2f against %.2f ms, %.2fx (paper: %s)" % (
              robot, 1e3 * c["path50"], 1e3 * q["path50"], c["path50"] / q["path50"], paper))
# With --repeat: the ratios of every repetition (centralized and distributed runs of the same turn)
# and their medians, the figure to quote on a noisy machine.
for robot in ["quadruped", "arm"]:
    cs, ds, qs = (run_dirs(robot + "_trot_" + s) for s in ["centralized", "distributed", "distributed_sequential"])
    if len(cs) < 2:
        continue
    path, trans, alone = [], [], []
    for cd, dd in zip(cs, ds):
        c, d = load(None, cd), load(None, dd)
        if c and d:
            path.append(c["path50"] / d["path50"])
            trans.append(c["patht50"] / d["patht50"])
    for cd, qd in zip(cs, qs):
        c, q = load(None, cd), load(None, qd)
        if c and q:
            alone.append(c["path50"] / q["path50"])
    fmt = lambda xs: "%.2fx median (%s)" % (statistics.median(xs), ", ".join("%.2f" % x for x in xs))
    if path:
        print("%-9s over %d runs: critical path %s, transport path %s" % (robot, len(path), fmt(path), fmt(trans)))
    if alone:
        print("%-9s over %d runs: one core per subsystem (sequential dispatch) %s" % (robot, len(alone), fmt(alone)))
PY
for robot in quadruped arm; do
  # (|| true: with one dispatch only, the other's directory does not exist)
  a=$(ls -d "$out/${robot}_trot_centralized"/*/ 2>/dev/null | tail -1 || true)
  b=$(ls -d "$out/${robot}_trot_distributed"/*/ 2>/dev/null | tail -1 || true)
  [[ -n "$b" ]] || b=$(ls -d "$out/${robot}_trot_distributed_sequential"/*/ 2>/dev/null | tail -1 || true)
  if [[ -n "$a" && -n "$b" ]]; then
    "$root/tools/plot_run.py" --compare "$a" "$b" --labels centralized distributed --out "$out/$robot" > /dev/null 2>&1 || true
  fi
done
echo "bench_distributed: runs and histograms in $out"
