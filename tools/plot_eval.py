#!/usr/bin/env python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""Plots of the shape study written by pcl_frontier_eval.

Usage: plot_eval.py DIR

Reads DIR/thresholds.csv, DIR/roc/*.csv and DIR/classified/*.csv (all written by
pcl_frontier_eval) and writes into DIR:
  roc_plain.png, roc_projected.png        ROC curves per shape, one per r, best point marked
                                          (the method's figures 3.3 and 3.9)
  classified_plain.png,                   the shapes classified at r = 3.5, T = 0.22 with
  classified_projected.png                TP / FP / TN / FN colours (figures 3.2 and 3.10)
  cube_ratios.png                         the cube classified at every r, T = 0.22 (figure 3.1)
  thresholds.png                          best threshold against r, ours and published
Needs python3-matplotlib (Debian 12); computes nothing itself.
"""
import csv
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SHAPES = ["plane", "cube", "sphere", "tunnel"]
METHODS = ["plain", "projected"]
CLASS_COLOURS = {"TP": "#2ca02c", "FP": "#d62728", "FN": "#1f77b4", "TN": "#c8c8c8"}
CLASS_ORDER = ["TN", "FN", "FP", "TP"]  # drawn last on top
PUBLISHED = {
    "plain": {
        "plane": [0.23, 0.18, 0.17, 0.20, 0.23],
        "cube": [0.33, 0.25, 0.24, 0.24, 0.25],
        "sphere": [0.23, 0.18, 0.21, 0.23, 0.26],
        "tunnel": [0.24, 0.20, 0.19, 0.21, 0.24],
        "mean": [0.26, 0.21, 0.20, 0.22, 0.25],
    },
    "projected": {
        "cube": [0.24, 0.19, 0.19, 0.20, 0.20],
        "tunnel": [0.21, 0.19, 0.19, 0.19, 0.21],
    },
}
PUBLISHED_RATIOS = [1.5, 2.12, 2.75, 3.38, 4.0]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def roc_files(out, method):
    """{shape: [(r, path)]} sorted by r."""
    found = {}
    for path in glob.glob(os.path.join(out, "roc", "*_%s.csv" % method)):
        m = re.match(r"(\w+)_r([0-9.]+)_%s\.csv$" % method, os.path.basename(path))
        if m:
            found.setdefault(m.group(1), []).append((float(m.group(2)), path))
    return {shape: sorted(v) for shape, v in found.items()}


def plot_roc(out, method):
    files = roc_files(out, method)
    if not files:
        return None
    fig, axes = plt.subplots(2, 2, figsize=(10, 9))
    colours = plt.get_cmap("viridis")
    for ax, shape in zip(axes.flat, SHAPES):
        curves = files.get(shape, [])
        for k, (r, path) in enumerate(curves):
            rows = read_csv(path)
            fpr = [float(x["fpr"]) for x in rows]
            tpr = [float(x["tpr"]) for x in rows]
            colour = colours(k / max(1, len(curves) - 1))
            best = next((x for x in rows if x["best"] == "1"), None)
            label = "r = %g" % r
            if best:
                label += ", T* = %.2f" % float(best["threshold"])
            ax.plot(fpr, tpr, color=colour, lw=1.4, label=label)
            if best:
                ax.plot(float(best["fpr"]), float(best["tpr"]), "o", color=colour, ms=7,
                        mec="black")
        ax.plot([0, 1], [0, 1], ":", color="grey", lw=0.8)
        ax.set_title(shape)
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.01)
        ax.set_xlabel("false positive rate")
        ax.set_ylabel("true positive rate")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
    fig.suptitle("ROC of the %s score (dots: best threshold by Youden's J)" % method)
    fig.tight_layout()
    path = os.path.join(out, "roc_%s.png" % method)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def scatter_classified(ax, rows, title, size=3):
    for name in CLASS_ORDER:
        pts = [x for x in rows if x["class"] == name]
        if not pts:
            continue
        ax.scatter([float(p["x"]) for p in pts], [float(p["y"]) for p in pts],
                   [float(p["z"]) for p in pts], s=size if name == "TN" else size * 2,
                   c=CLASS_COLOURS[name], label="%s %d" % (name, len(pts)), depthshade=False)
    ax.set_title(title, fontsize=10)
    ax.set_box_aspect((1, 1, 1))
    xs = [float(p["x"]) for p in rows]
    ys = [float(p["y"]) for p in rows]
    zs = [float(p["z"]) for p in rows]
    centre = [(max(v) + min(v)) / 2 for v in (xs, ys, zs)]
    half = max(max(v) - min(v) for v in (xs, ys, zs)) / 2
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.tick_params(labelsize=6)
    ax.legend(loc="upper left", fontsize=7, markerscale=2)


def classified_file(out, shape, ratio, method):
    path = os.path.join(out, "classified", "%s_r%s_T0.22_%s.csv" % (shape, ratio, method))
    return path if os.path.exists(path) else None


VIEWS = {"plane": (60, -60), "cube": (25, -130), "sphere": (25, -60), "tunnel": (25, -50)}


def plot_classified(out, method):
    fig = plt.figure(figsize=(11, 10))
    drawn = 0
    for k, shape in enumerate(SHAPES):
        path = classified_file(out, shape, "3.5", method)
        if not path:
            continue
        ax = fig.add_subplot(2, 2, k + 1, projection="3d")
        ax.view_init(*VIEWS[shape])
        scatter_classified(ax, read_csv(path), shape)
        drawn += 1
    if not drawn:
        plt.close(fig)
        return None
    fig.suptitle("%s score, r = 3.5, T = 0.22: TP green, FP red, FN blue, TN grey" % method)
    fig.tight_layout()
    path = os.path.join(out, "classified_%s.png" % method)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_cube_ratios(out):
    found = []
    for path in glob.glob(os.path.join(out, "classified", "cube_r*_T0.22_plain.csv")):
        m = re.match(r"cube_r([0-9.]+)_T0\.22_plain\.csv$", os.path.basename(path))
        if m and m.group(1) != "3.5":
            found.append((float(m.group(1)), path))
    if not found:
        return None
    found.sort()
    fig = plt.figure(figsize=(4 * len(found), 4.6))
    for k, (r, path) in enumerate(found):
        ax = fig.add_subplot(1, len(found), k + 1, projection="3d")
        ax.view_init(*VIEWS["cube"])
        scatter_classified(ax, read_csv(path), "r = %g" % r, size=2)
    fig.suptitle("cube, plain score, T = 0.22, for several r = LNR / MPD")
    fig.tight_layout()
    path = os.path.join(out, "cube_ratios.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_thresholds(out):
    rows = read_csv(os.path.join(out, "thresholds.csv"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    colours = dict(zip(SHAPES + ["mean"], ["C0", "C1", "C2", "C3", "black"]))
    for ax, method in zip(axes, METHODS):
        for shape in SHAPES + ["mean"]:
            pts = sorted((float(x["r"]), float(x["best_threshold"])) for x in rows
                         if x["shape"] == shape and x["method"] == method)
            if not pts:
                continue
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=colours[shape],
                    lw=2.2 if shape == "mean" else 1.2, label="%s (ours)" % shape)
            published = PUBLISHED[method].get(shape)
            if published:
                ax.plot(PUBLISHED_RATIOS, published, "x--", color=colours[shape], lw=0.9,
                        alpha=0.8, label="%s (published)" % shape)
        ax.set_title("%s score" % method)
        ax.set_xlabel("r = LNR / MPD")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    axes[0].set_ylabel("best threshold (Youden's J)")
    fig.tight_layout()
    path = os.path.join(out, "thresholds.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot_eval.py DIR (the --out folder of pcl_frontier_eval)\n")
        return 2
    out = sys.argv[1]
    if not os.path.exists(os.path.join(out, "thresholds.csv")):
        sys.stderr.write("Error: %s/thresholds.csv not found: run pcl_frontier_eval first.\n"
                         % out)
        return 1
    written = [plot_thresholds(out)]
    for method in METHODS:
        written.append(plot_roc(out, method))
        written.append(plot_classified(out, method))
    written.append(plot_cube_ratios(out))
    for path in written:
        if path:
            print("  wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
