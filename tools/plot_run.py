#!/usr/bin/python3
"""Plots of one concord run from the CSV files concord_log_report writes (issue 6).

    tools/plot_run.py DIR [--title T]
        reads DIR/ticks.csv, DIR/residuals.csv, DIR/solves.csv and writes into DIR:
        solve_time_hist.png        histograms of the tick time and of each solver's solve time
                                   (the paper's Fig. 2)
        residual_vs_iteration.png  primal residual against ADMM iteration, for the ticks with
                                   several iterations (the paper's Fig. 3 left)
        residual_over_time.png     last primal (and dual) residual of each tick over time, and
                                   the end-of-horizon base position disagreement of the
                                   subsystems (the paper's Fig. 3 right)
        tracking.png               forward velocity and height against their references, and
                                   the end-effector error (robots with an arm, report --config)
        compute_per_process.png    per-process compute time per tick over time
        end_effector_spiral.png    with DIR/end_effector_spiral.csv (a triangular spiral, report
                                   --config): per spiral, the reference (blue) and the actual
                                   end-effector path (green) in 3-D, world frame (the paper's
                                   Fig. 1, bottom), and the error over the spiral

    tools/plot_run.py --compare DIR_A DIR_B [...] --labels A B [...] --out OUTDIR [--title T]
        writes OUTDIR/solve_time_compare.png: the tick time and the critical-path compute per tick
        of the runs, as overlaid histograms (the distributed-versus-centralized benchmark).

Uses Debian's python3-matplotlib and python3-numpy (hence /usr/bin/python3), Agg backend.
Exit status: 0 every plot written, 1 a CSV file is missing or a plot failed, 2 bad usage.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ME = "plot_run.py"
DPI = 110


class CsvTable:
    """A CSV file as columns: numbers as float arrays (nan where missing), text as lists."""

    def __init__(self, path):
        self.path = path
        with open(path, newline="") as f:
            reader = csv.reader(f)
            try:
                self.header = next(reader)
            except StopIteration:
                raise ValueError(f"{path} is empty (no header)") from None
            rows = [r for r in reader if r]
        self.rows = len(rows)
        self.columns = {}
        for i, name in enumerate(self.header):
            values = [r[i] if i < len(r) else "" for r in rows]
            try:
                self.columns[name] = np.array(
                    [float(v) if v not in ("", "nan") else math.nan for v in values], dtype=float
                )
            except ValueError:
                self.columns[name] = values

    def __contains__(self, name):
        return name in self.columns

    def __getitem__(self, name):
        return self.columns[name]

    def prefixed(self, prefix):
        """The column names that start with prefix, in file order, without the prefix."""
        return [h[len(prefix):] for h in self.header if h.startswith(prefix)]


def load_run(directory):
    spiral = os.path.join(directory, "end_effector_spiral.csv")
    return {
        "ticks": CsvTable(os.path.join(directory, "ticks.csv")),
        "residuals": CsvTable(os.path.join(directory, "residuals.csv")),
        "solves": CsvTable(os.path.join(directory, "solves.csv")),
        "spiral": CsvTable(spiral) if os.path.exists(spiral) else None,  # only with a spiral
    }


def finite(a):
    a = np.asarray(a, dtype=float)
    return a[np.isfinite(a)]


def budget_of(ticks):
    """s: 1 / mpc rate, the rate from the median sim-time step (as concord_log_report)."""
    t = finite(ticks["sim_time"]) if "sim_time" in ticks else np.array([])
    steps = np.diff(t)
    steps = steps[steps > 0]
    if steps.size == 0:
        return 0.01
    rate = round(10.0 / float(np.median(steps))) / 10.0
    return 1.0 / rate if rate > 0 else 0.01


def no_data(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, fontsize=10,
            color="0.35", wrap=True)


def hist_range(samples, budget_ms=None):
    """Common bins for several samples (ms): up to 1.5 x the 99th percentile, so that a few slow
    ticks (the first, cold one) do not squeeze the distribution into one bin; the budget shown
    when it is near."""
    allv = np.concatenate([s for s in samples if s.size] or [np.array([0.0])])
    top, p99 = float(np.max(allv)), float(np.percentile(allv, 99))
    hi = 1.05 * top if top <= 1.5 * p99 else 1.5 * p99
    if budget_ms is not None and budget_ms < 3 * hi:
        hi = max(hi, 1.1 * budget_ms)
    hi = max(hi, 1e-3)
    return np.linspace(0.0, hi, 50), hi


def beyond_note(samples, labels, hi):
    notes = []
    for s, label in zip(samples, labels):
        n = int(np.sum(s > hi))
        if n:
            notes.append(f"{label}: {n} beyond {hi:.1f} ms (max {np.max(s):.1f} ms)")
    return "\n".join(notes)


def stats_label(label, s):
    if s.size == 0:
        return f"{label} (none)"
    return f"{label}: median {np.median(s):.2f} ms, p90 {np.percentile(s, 90):.2f} ms (n={s.size})"


def overlay_hist(ax, samples, labels, xlabel, budget_ms=None):
    samples = [finite(s) for s in samples]
    if not any(s.size for s in samples):
        no_data(ax, "nothing logged")
        ax.set_xlabel(xlabel)
        return
    bins, hi = hist_range(samples, budget_ms)
    for s, label in zip(samples, labels):
        if s.size == 0:
            continue
        ax.hist(s[s <= hi], bins=bins, alpha=0.55, label=stats_label(label, s),
                histtype="stepfilled", edgecolor="black", linewidth=0.6)
    if budget_ms is not None and budget_ms <= hi:
        ax.axvline(budget_ms, color="red", linestyle="--", linewidth=1,
                   label=f"budget {budget_ms:.1f} ms")
    note = beyond_note(samples, labels, hi)
    if note:
        ax.text(0.98, 0.62, note, ha="right", va="top", transform=ax.transAxes, fontsize=7,
                color="0.3")
    ax.set_xlim(0, hi)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("count")
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def plot_solve_time_hist(run, out, title):
    ticks, solves = run["ticks"], run["solves"]
    budget_ms = 1e3 * budget_of(ticks)
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    overlay_hist(a, [1e3 * ticks["tick_time"]], ["tick time"], "tick time per MPC tick [ms]",
                 budget_ms)
    a.set_title("tick time (MPC_TIMING.tick_time)")
    names = sorted(set(solves["subsystem"])) if solves.rows else []
    samples = [1e3 * solves["solve_time"][[s == n for s in solves["subsystem"]]] for n in names]
    overlay_hist(b, samples, names, "solve time per Ipopt call [ms]", budget_ms)
    b.set_title("solve time per solver (SUBSYSTEM_SOLUTION_*.solve_time)")
    fig.suptitle(f"{title}: solve time")
    save(fig, os.path.join(out, "solve_time_hist.png"))


def subsystems(run):
    """The run's subsystems (solver names), from solves.csv, else ticks.csv's solve_time_ columns."""
    solves = run["solves"]
    if solves.rows and "subsystem" in solves:
        return sorted(set(solves["subsystem"]))
    return sorted(run["ticks"].prefixed("solve_time_"))


def subsystems_text(names):
    if not names:
        return "no subsystem logged"
    return f"{len(names)} subsystem{'s' if len(names) != 1 else ''}: {', '.join(names)}"


CENTRALIZED = "centralized ({}): no consensus residual\n(a single subsystem has nothing to agree on)"


def positive(x, y):
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y) & (y > 0)
    return x[keep], y[keep]


def plot_residual_vs_iteration(run, out, title, max_ticks=8):
    r = run["residuals"]
    names = subsystems(run)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    if len(names) == 1:
        no_data(ax, CENTRALIZED.format(subsystems_text(names)))
    elif r.rows == 0:
        no_data(ax, "no ADMM iteration logged (no ADMM_STATUS)")
    else:
        tick, it, primal, dual = r["tick"], r["iteration"], r["primal"], r["dual"]
        ticks, counts = np.unique(tick, return_counts=True)
        several = ticks[counts > 1]
        chosen = several if several.size else ticks[:1]
        if chosen.size > max_ticks:  # the first ticks with several iterations, and some later
            idx = np.unique(np.r_[np.arange(max_ticks // 2),
                                  np.linspace(max_ticks // 2, chosen.size - 1,
                                              max_ticks - max_ticks // 2).astype(int)])
            chosen = chosen[idx]
        drawn = 0
        for i, t in enumerate(chosen):
            sel = tick == t
            x, y = positive(it[sel], primal[sel])
            if x.size:
                ax.semilogy(x, y, marker="o", markersize=3, label=f"tick {int(t)} primal")
                drawn += 1
            if i == 0:
                x, y = positive(it[sel], dual[sel])
                if x.size:
                    ax.semilogy(x, y, linestyle="--", color="0.4", marker="x", markersize=3,
                                label=f"tick {int(t)} dual")
                    drawn += 1
        if drawn == 0:
            no_data(ax, "every residual is zero\n(a single subsystem has nothing to agree on)")
        else:
            ax.legend(fontsize=7)
        if not several.size:
            ax.set_title("no tick with several ADMM iterations: the first tick", fontsize=9)
        ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("ADMM iteration")
    ax.set_ylabel("residual (weighted)")
    ax.grid(alpha=0.3, which="both")
    fig.suptitle(f"{title}: residual against ADMM iteration\n({subsystems_text(names)})",
                 fontsize=10)
    save(fig, os.path.join(out, "residual_vs_iteration.png"))


def gaps(y):
    """y with the values a log scale cannot show (not positive, not finite) as nan: gaps."""
    y = np.array(y, dtype=float)
    y[~(np.isfinite(y) & (y > 0))] = math.nan
    return y


def plot_residual_over_time(run, out, title):
    t = run["ticks"]
    names = subsystems(run)
    fig, (ax, hx) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    drawn = 0
    if t.rows and len(names) != 1:
        for column, width, label in (("primal_last", 0.9, "primal"), ("dual_last", 0.7, "dual")):
            y = gaps(t[column])
            if np.isfinite(y).any():
                ax.semilogy(t["sim_time"], y, linewidth=width,
                            label=f"{label} (last iteration of the tick)")
                drawn += 1
    if len(names) == 1:
        no_data(ax, CENTRALIZED.format(subsystems_text(names)))
    elif drawn == 0:
        no_data(ax, f"no positive residual logged ({subsystems_text(names)})")
    else:
        ax.legend(fontsize=8)
    ax.set_ylabel("residual (weighted)")
    ax.grid(alpha=0.3, which="both")
    # End-of-horizon base position disagreement (older ticks.csv files have no such column).
    h = t["horizon_disagreement"] if t.rows and "horizon_disagreement" in t else None
    if h is not None and np.isfinite(h[1:]).any():
        s = t["sim_time"]
        hx.plot(s[1:], 1e3 * h[1:], linewidth=0.9, label="largest pairwise distance")
        med = float(np.nanmedian(h[1:]))
        hx.axhline(5.0, color="red", linestyle="--", linewidth=1, label="5 mm")
        hx.set_title(f"end-of-horizon base position disagreement of the subsystems, last ADMM "
                     f"iteration (median {1e3 * med:.2f} mm, first tick left out)", fontsize=9)
        hx.legend(fontsize=8)
    elif len(names) == 1:
        no_data(hx, f"no end-of-horizon disagreement: one subsystem ({names[0]})")
    else:
        no_data(hx, f"no end-of-horizon disagreement logged ({subsystems_text(names)}: no tick "
                "with two usable answers, or a ticks.csv without the column)")
    hx.set_xlabel("sim time [s]")
    hx.set_ylabel("disagreement [mm]")
    hx.grid(alpha=0.3)
    fig.suptitle(f"{title}: residual over time ({subsystems_text(names)})", fontsize=10)
    save(fig, os.path.join(out, "residual_over_time.png"))


def rms(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    keep = np.isfinite(a) & np.isfinite(b)
    return float(np.sqrt(np.mean((a[keep] - b[keep]) ** 2))) if keep.any() else math.nan


def plot_tracking(run, out, title):
    t = run["ticks"]
    ee = t["ee_error"] if t.rows and "ee_error" in t else None
    with_ee = ee is not None and np.isfinite(ee).any()
    if with_ee:
        fig, (a, b, c) = plt.subplots(3, 1, figsize=(10, 8.5), sharex=True)
        c.plot(t["sim_time"], 1e3 * ee, linewidth=0.9)
        c.set_title(f"end-effector distance to its target, in its frame (median "
                    f"{1e3 * float(np.nanmedian(ee)):.1f} mm over every tick)", fontsize=9)
        c.set_ylabel("end-effector error [mm]")
        c.grid(alpha=0.3)
    else:
        fig, (a, b) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
        c = b
    if t.rows:
        s = t["sim_time"]
        a.plot(s, t["forward_velocity"], linewidth=0.9, label="measured")
        a.plot(s, t["ref_forward_velocity"], linewidth=1.2, linestyle="--", color="black",
               label="reference (stage 0)")
        a.set_title(f"forward velocity, heading frame (RMS error "
                    f"{rms(t['forward_velocity'], t['ref_forward_velocity']):.3f} m/s)",
                    fontsize=9)
        b.plot(s, t["base_z"], linewidth=0.9, label="measured")
        b.plot(s, t["ref_height"], linewidth=1.2, linestyle="--", color="black",
               label="reference (stage 0)")
        b.set_title(f"base height (RMS error {rms(t['base_z'], t['ref_height']):.4f} m)",
                    fontsize=9)
        a.legend(fontsize=8)
        b.legend(fontsize=8)
    else:
        no_data(a, "no tick logged")
        no_data(b, "no tick logged")
    a.set_ylabel("forward velocity [m/s]")
    b.set_ylabel("height [m]")
    c.set_xlabel("sim time [s]")
    a.grid(alpha=0.3)
    b.grid(alpha=0.3)
    fig.suptitle(f"{title}: tracking")
    save(fig, os.path.join(out, "tracking.png"))


def plot_compute_per_process(run, out, title):
    t = run["ticks"]
    fig, ax = plt.subplots(figsize=(10, 4.5))
    if t.rows:
        s = t["sim_time"]
        ax.plot(s, 1e3 * t["tick_time"], color="0.6", linewidth=0.8, label="tick time (total)")
        for name in t.prefixed("busy_time_"):
            ax.plot(s, 1e3 * t["busy_time_" + name], linewidth=0.9,
                    label=f"solver {name} (receive to send)")
        ax.plot(s, 1e3 * (t["reference_time"] + t["coordinator_time"]), linewidth=0.9,
                label="coordinator (references + ADMM)")
        ax.axhline(1e3 * budget_of(t), color="red", linestyle="--", linewidth=1,
                   label=f"budget {1e3 * budget_of(t):.1f} ms")
        ax.set_yscale("log")
        ax.legend(fontsize=7, loc="upper right")
    else:
        no_data(ax, "no tick logged")
    ax.set_xlabel("sim time [s]")
    ax.set_ylabel("compute per tick [ms]")
    ax.grid(alpha=0.3, which="both")
    fig.suptitle(f"{title}: compute per process and tick")
    save(fig, os.path.join(out, "compute_per_process.png"))


def plot_end_effector_spiral(run, out, title):
    """The triangular spirals (docs/motions.md): reference blue, actual green, as in Fig. 1."""
    s = run["spiral"]
    if s is None:
        return  # no spiral in this run: no plot
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401,E402 (registers the 3-D projection)

    spirals = [int(i) for i in np.unique(finite(s["spiral"]))] if s.rows else []
    n = max(1, len(spirals))
    fig = plt.figure(figsize=(6.5 * n, 9))
    for col, index in enumerate(spirals or [0]):
        ax = fig.add_subplot(2, n, col + 1, projection="3d")
        ex = fig.add_subplot(2, n, n + col + 1)
        if not spirals:
            no_data(ex, "no robot state in a spiral's window")
            continue
        sel = s["spiral"] == index
        ref = np.stack([s["ref_x"][sel], s["ref_y"][sel], s["ref_z"][sel]])
        act = np.stack([s["ee_x"][sel], s["ee_y"][sel], s["ee_z"][sel]])
        err = s["error"][sel]
        ax.plot(*ref, color="blue", linewidth=1.2, label="reference")
        ax.plot(*act, color="green", linewidth=0.9, label="actual")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        # Equal scales, so that the triangle looks like one (the path is flat in x).
        centre = 0.5 * (np.nanmax(ref, axis=1) + np.nanmin(ref, axis=1))
        half = 0.55 * float(np.nanmax(np.nanmax(ref, axis=1) - np.nanmin(ref, axis=1)))
        for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
            setter(c - half, c + half)
        ax.view_init(elev=15, azim=-20)
        start = float(s["sim_time"][sel][0] - s["tau"][sel][0])
        ax.set_title(f"spiral {index} (t_s {start:.2f} s): RMS "
                     f"{1e3 * float(np.sqrt(np.nanmean(err ** 2))):.2f} mm, max "
                     f"{1e3 * float(np.nanmax(err)):.2f} mm", fontsize=9)
        ax.legend(fontsize=8)
        ex.plot(s["tau"][sel], 1e3 * err, color="green", linewidth=0.9)
        ex.set_xlabel("tau = t - t_s [s]")
        ex.set_ylabel("world-frame error [mm]")
        ex.grid(alpha=0.3)
    fig.suptitle(f"{title}: end effector on the triangular spiral (world frame)")
    save(fig, os.path.join(out, "end_effector_spiral.png"))


PLOTS = [
    ("solve_time_hist.png", plot_solve_time_hist),
    ("residual_vs_iteration.png", plot_residual_vs_iteration),
    ("residual_over_time.png", plot_residual_over_time),
    ("tracking.png", plot_tracking),
    ("compute_per_process.png", plot_compute_per_process),
    ("end_effector_spiral.png", plot_end_effector_spiral),
]


def plot_one(directory, title):
    try:
        run = load_run(directory)
    except (OSError, ValueError) as e:
        print(f"{ME}: {e}", file=sys.stderr)
        return 1
    failed = 0
    for name, fn in PLOTS:
        try:
            fn(run, directory, title)
        except Exception as e:  # one broken plot must not cost the others
            print(f"{ME}: {name} failed: {type(e).__name__}: {e}", file=sys.stderr)
            plt.close("all")
            failed += 1
    return 1 if failed else 0


def plot_compare(directories, labels, out, title):
    runs = []
    for d in directories:
        try:
            runs.append(load_run(d))
        except (OSError, ValueError) as e:
            print(f"{ME}: {e}", file=sys.stderr)
            return 1
    os.makedirs(out, exist_ok=True)
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    budget_ms = 1e3 * budget_of(runs[0]["ticks"])
    overlay_hist(a, [1e3 * r["ticks"]["tick_time"] for r in runs], labels,
                 "tick time per MPC tick [ms]", budget_ms)
    a.set_title("tick time (MPC_TIMING.tick_time)")
    # CPU time when logged: with more solvers than cores, wall time includes waiting for a core.
    crit = "critical_cpu" if all("critical_cpu" in r["ticks"] for r in runs) else "critical_compute"
    overlay_hist(b, [1e3 * r["ticks"][crit] for r in runs], labels,
                 "critical-path compute per tick [ms]", budget_ms)
    b.set_title("slowest subsystem's " + ("CPU time" if crit == "critical_cpu" else "compute") +
                ", summed over ADMM iterations")
    fig.suptitle(f"{title}: solve time" if title else "solve time")
    path = os.path.join(out, "solve_time_compare.png")
    save(fig, path)
    for r, label in zip(runs, labels):
        tt = finite(1e3 * r["ticks"]["tick_time"])
        cc = finite(1e3 * r["ticks"][crit])
        if tt.size:
            print(f"{label}: tick time median {np.median(tt):.2f} ms, p90 "
                  f"{np.percentile(tt, 90):.2f} ms; critical path median {np.median(cc):.2f} ms "
                  f"({tt.size} ticks)")
    print(f"{ME}: wrote {path}")
    return 0


def main(argv):
    p = argparse.ArgumentParser(
        prog="tools/plot_run.py",
        description="Plots of a concord run from concord_log_report's CSV files (see the module "
        "docstring: solve_time_hist, residual_vs_iteration, residual_over_time, tracking, "
        "compute_per_process, end_effector_spiral).")
    p.add_argument("dir", nargs="?", help="the report directory (ticks.csv, residuals.csv, "
                   "solves.csv); the PNG files go there too")
    p.add_argument("--title", help="title prefix of every plot (default: the directory's name)")
    p.add_argument("--compare", nargs="+", metavar="DIR",
                   help="compare runs: overlaid solve-time histograms into --out")
    p.add_argument("--labels", nargs="+", help="with --compare: one label per directory")
    p.add_argument("--out", help="with --compare: the output directory")
    args = p.parse_args(argv)

    if args.compare:
        if args.dir:
            p.error("give either DIR or --compare DIR_A DIR_B ..., not both")
        if len(args.compare) < 2:
            p.error("--compare needs at least two directories")
        labels = args.labels or [os.path.basename(os.path.normpath(d)) for d in args.compare]
        if len(labels) != len(args.compare):
            p.error(f"--labels: {len(labels)} labels for {len(args.compare)} directories")
        if not args.out:
            p.error("--compare needs --out OUTDIR")
        return plot_compare(args.compare, labels, args.out, args.title or "")
    if args.labels or args.out:
        p.error("--labels and --out go with --compare")
    if not args.dir:
        p.error("no directory given")
    title = args.title or os.path.basename(os.path.normpath(os.path.abspath(args.dir)))
    return plot_one(args.dir, title)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
