#!/usr/bin/python3
"""Tables and figures of doc/exploration.md from the runs of
scripts/run_exploration_experiments.sh.

usage: exploration_report.py OUT_DIR FIGURE_DIR

OUT_DIR/<world>/<method>[_drift_<sigma>]/ holds each run's exploration.csv,
exploration_summary.csv and paths.csv. Writes FIGURE_DIR/<world>_coverage.png (observed surface
against path length, one curve per method), FIGURE_DIR/<world>_summary.csv and
FIGURE_DIR/<world>_cycles.csv (every run's rows, with a run column), and FIGURE_DIR/tables.md
(summary, wasted distance, targets, drift).
"""
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# passageLength (centre_line) of each world at seed 1 (doc/underground.md).
PASSAGES = {"tunnel": 171.4, "cave": 104.1, "urban": 112.3, "mine": 182.3, "labyrinth": 209.7}
WORLDS = ["tunnel", "cave", "urban", "mine", "labyrinth"]


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


CYCLE = re.compile(r"^(\w+) drift ([0-9.e+-]+): cycle (\d+): path ([0-9.]+) m, observed ([0-9.]+) %, "
                   r"(\d+) goals left, (\d+) scans, ([0-9.]+) ms")


def partial_run(path):
    """The progress lines of a run stopped before it wrote its CSVs (stderr.txt): the cycle
    rows and a summary marked finished = "stopped" (no precision, no paths)."""
    cycles = []
    with open(path) as f:
        for line in f:
            m = CYCLE.match(line)
            if m:
                cycles.append(dict(method=m.group(1), cycle=m.group(3), path_length=m.group(4),
                                   observed_fraction=str(float(m.group(5)) / 100.0),
                                   goals_left=m.group(6), cpu_ms=m.group(8),
                                   pose_drift=m.group(2), scans=m.group(7)))
    if not cycles:
        return None
    last = cycles[-1]
    summary = dict(method=last["method"], cycles=str(len(cycles)),
                   path_length=last["path_length"], observed_fraction=last["observed_fraction"],
                   finished="stopped",
                   cpu_s=str(sum(float(c["cpu_ms"]) for c in cycles) / 1000.0),
                   pose_drift=last["pose_drift"], precision="nan", frontier_points="",
                   scans=str(sum(int(c["scans"]) for c in cycles)))
    return [summary], cycles


def revisit_distance(paths, cell=1.0, gap=6.0, step=0.25):
    """Metres driven over 1 m cells already driven through more than `gap` metres of path
    earlier (turning back out of a dead end, driving a passage twice)."""
    pts = [(float(r["x"]), float(r["y"])) for r in paths]
    first_seen = {}
    driven = 0.0
    revisit = 0.0
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        n = max(1, int(math.ceil(length / step)))
        for k in range(n):
            t = (k + 0.5) / n
            key = (math.floor((x0 + t * (x1 - x0)) / cell), math.floor((y0 + t * (y1 - y0)) / cell))
            at = driven + t * length
            if key in first_seen and at - first_seen[key] > gap:
                revisit += length / n
            first_seen.setdefault(key, at)
        driven += length
    return revisit


def waste(cycles, summary):
    """Where the distance went: revisits come from paths.csv; from the cycle rows, goals given
    up without driving (unreachable: blacklisted), cycles that drove without adding 0.1 % of
    the surface (shadow goals and goals behind seen surface), and the distance driven after the
    run came within 1 % of its final coverage."""
    previous_path, previous_obs = 0.0, 0.0
    unreachable, idle, idle_m = 0, 0, 0.0
    final = float(summary["observed_fraction"])
    tail_from = None
    for c in cycles:
        path, obs = float(c["path_length"]), float(c["observed_fraction"])
        driven = path - previous_path
        if driven < 0.05:
            unreachable += 1
        elif obs - previous_obs < 0.001:
            idle += 1
            idle_m += driven
        if tail_from is None and obs >= final - 0.01:
            tail_from = path
        previous_path, previous_obs = path, obs
    total = float(summary["path_length"])
    return unreachable, idle, idle_m, total - (tail_from if tail_from is not None else total)


def pc_observed_at(world_runs, distance):
    """The point_cloud run's observed fraction after `distance` metres (its last cycle within)."""
    for name, method, drift, row, cyc, pth in world_runs:
        if method == "point_cloud" and drift == 0:
            best = 0.0
            for c in cyc:
                if float(c["path_length"]) <= distance + 1e-9:
                    best = float(c["observed_fraction"])
            return best
    return float("nan")


def fmt(x, digits=1):
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{digits}f}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, fig = sys.argv[1], sys.argv[2]
    os.makedirs(fig, exist_ok=True)
    runs = {}  # world -> list of (run name, method, drift, summary row, cycles, paths)
    for world in WORLDS:
        wdir = os.path.join(out, world)
        if not os.path.isdir(wdir):
            continue
        for name in sorted(os.listdir(wdir)):
            d = os.path.join(wdir, name)
            try:
                s = read(os.path.join(d, "exploration_summary.csv"))
                c = read(os.path.join(d, "exploration.csv"))
                p = read(os.path.join(d, "paths.csv"))
            except OSError:
                partial = None
                if os.path.exists(os.path.join(d, "stderr.txt")):
                    partial = partial_run(os.path.join(d, "stderr.txt"))
                if partial is None:
                    continue
                (s, c), p = partial, []
            for row in s:
                drift = float(row.get("pose_drift", 0) or 0)
                cyc = [r for r in c if r["method"] == row["method"] and
                       float(r.get("pose_drift", 0) or 0) == drift]
                pth = [r for r in p if r["method"] == row["method"] and
                       float(r.get("pose_drift", 0) or 0) == drift]
                runs.setdefault(world, []).append((name, row["method"], drift, row, cyc, pth))

    lines = []
    lines.append("| world | method | cycles | scans | path (m) | path / passages | observed | "
                 "finished | precision | CPU per cycle (ms) | CPU total (s) |")
    lines.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    waste_lines = ["| world | method | path (m) | revisits (m) | unreachable goals | "
                   "cycles without gain (m driven) | driven after final - 1 % (m) |",
                   "|---|---|---:|---:|---:|---:|---:|"]
    target_lines = ["| world | finished within 3 x passages (pc) | pc observed / voxel observed "
                    "| pc path / voxel path | voxel / pc CPU per cycle |",
                    "|---|---|---:|---:|---:|"]
    drift_lines = ["| world | method | drift (m, deg per m) | path (m) | observed | finished | "
                   "precision | cycles |", "|---|---|---:|---:|---:|---:|---:|---:|"]
    for world in WORLDS:
        if world not in runs:
            continue
        passages = PASSAGES[world]
        with open(os.path.join(fig, f"{world}_summary.csv"), "w", newline="") as f:
            w = None
            for name, method, drift, row, cyc, pth in runs[world]:
                if w is None:
                    w = csv.DictWriter(f, ["run"] + list(row.keys()))
                    w.writeheader()
                w.writerow(dict(run=name, **row))
        with open(os.path.join(fig, f"{world}_cycles.csv"), "w", newline="") as f:
            w = None
            for name, method, drift, row, cyc, pth in runs[world]:
                for r in cyc:
                    if w is None:
                        w = csv.DictWriter(f, ["run"] + list(r.keys()), extrasaction="ignore")
                        w.writeheader()
                    w.writerow(dict(run=name, **r))
        plt.figure(figsize=(5.5, 3.6), dpi=80)
        by_method = {}
        for name, method, drift, row, cyc, pth in runs[world]:
            cycles, scans = int(row["cycles"]), int(row["scans"])
            path, obs = float(row["path_length"]), float(row["observed_fraction"])
            cpu = float(row["cpu_s"])
            per_cycle = 1000.0 * cpu / max(cycles, 1)
            if drift > 0:
                drift_lines.append(f"| {world} | {method} | {drift:g} | {path:.0f} | "
                                   f"{100 * obs:.1f} % | {row['finished']} | "
                                   f"{fmt(float(row['precision']), 2)} | {cycles} |")
                continue
            by_method[method] = (path, obs, per_cycle, row["finished"] == "1", row["finished"])
            lines.append(f"| {world} | {method} | {cycles} | {scans} | {path:.0f} | "
                         f"{path / passages:.2f} | {100 * obs:.1f} % | {row['finished']} | "
                         f"{fmt(float(row['precision']), 2)} | {per_cycle:.0f} | {cpu:.1f} |")
            unreachable, idle, idle_m, tail = waste(cyc, row)
            revisits = f"{revisit_distance(pth):.0f}" if pth else "n/a"
            waste_lines.append(f"| {world} | {method} | {path:.0f} | "
                               f"{revisits} | {unreachable} | "
                               f"{idle} ({idle_m:.0f}) | {tail:.0f} |")
            xs = [0.0] + [float(r["path_length"]) for r in cyc]
            ys = [0.0] + [100 * float(r["observed_fraction"]) for r in cyc]
            plt.plot(xs, ys, marker=".", markersize=3, label=method)
        plt.axvline(3 * passages, color="grey", linestyle="--", linewidth=0.8,
                    label="3 x passages")
        plt.xlabel("path length (m)")
        plt.ylabel("observed surface (%)")
        plt.ylim(0, 100)
        plt.title(f"{world}: coverage against distance driven")
        plt.grid(alpha=0.3)
        plt.legend(loc="lower right", fontsize=8)
        plt.tight_layout()
        plt.savefig(os.path.join(fig, f"{world}_coverage.png"))
        plt.close()
        pc, vx = by_method.get("point_cloud"), by_method.get("voxel")
        fin = "n/a"
        if pc:
            fin = ("met" if pc[3] and pc[0] <= 3 * passages else "not met") + \
                  f" ({'finished' if pc[3] else 'budget spent'}, {pc[0]:.0f} of " \
                  f"{3 * passages:.0f} m, {100 * pc[1]:.1f} % observed)"
        if pc and vx:
            stopped = vx[4] == "stopped"
            ratio_cpu = vx[2] / pc[2] if pc[2] > 0 else float("nan")
            cpu = f"{ratio_cpu:.1f} x ({'met' if ratio_cpu >= 10 else 'not met'})"
            if stopped:
                # The voxel run was stopped before its end: compare at the distance it reached.
                at = pc_observed_at(runs[world], vx[0])
                obs = (f"at {vx[0]:.0f} m: {100 * at:.1f} % / {100 * vx[1]:.1f} % = "
                       f"{at / vx[1]:.2f} (voxel run stopped)")
                path = "n/a (voxel run stopped)"
            else:
                ratio_obs = pc[1] / vx[1] if vx[1] > 0 else float("nan")
                obs = f"{ratio_obs:.3f} ({'met' if ratio_obs >= 0.95 else 'not met'})"
                if vx[0] > 0:
                    ratio_path = pc[0] / vx[0]
                    path = f"{ratio_path:.2f} ({'met' if ratio_path <= 1.0 else 'not met'})"
                else:
                    path = "voxel drove 0 m"
            target_lines.append(f"| {world} | {fin} | {obs} | {path} | {cpu} |")
        else:
            target_lines.append(f"| {world} | {fin} | n/a | n/a | n/a |")
    with open(os.path.join(fig, "tables.md"), "w") as f:
        f.write("\n".join(lines) + "\n\n" + "\n".join(waste_lines) + "\n\n" +
                "\n".join(target_lines) + "\n\n" + "\n".join(drift_lines) + "\n")
    print(open(os.path.join(fig, "tables.md")).read())


if __name__ == "__main__":
    main()
