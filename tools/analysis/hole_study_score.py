#!/usr/bin/python3
"""Score hole_study's CSV files as SurfaceGroundTruth does: precision (a kept candidate within
0.35 m of a true frontier sample), recall (true samples within 0.35 m of a kept candidate) and
openings found (a kept candidate within 1 m of an opening's sample), for each label column.

    hole_study_score.py PREFIX ...   (the PREFIX given to hole_study)
"""
import sys
from collections import defaultdict

import numpy as np


def within(points, targets, radius):
    """For each point, the indices of the targets within radius (a cell hash of that size)."""
    cells = defaultdict(list)
    for i, key in enumerate(map(tuple, np.floor(targets / radius).astype(np.int64))):
        cells[key].append(i)
    result = []
    for p, key in zip(points, np.floor(points / radius).astype(np.int64)):
        near = [j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
                for j in cells.get((key[0] + dx, key[1] + dy, key[2] + dz), [])]
        near = np.array(near, dtype=np.int64)
        if len(near):
            near = near[np.linalg.norm(targets[near] - p, axis=1) <= radius]
        result.append(near)
    return result


def score(prefix):
    with open(prefix + "_candidates.csv") as f:
        head = f.readline().strip().split(",")
    table = np.loadtxt(prefix + "_candidates.csv", delimiter=",", skiprows=1, ndmin=2)
    column = {name: table[:, k] for k, name in enumerate(head)}
    truth = np.loadtxt(prefix + "_truth.csv", delimiter=",", ndmin=2).reshape(-1, 3)
    openings = np.loadtxt(prefix + "_openings.csv", delimiter=",", ndmin=2).reshape(-1, 4)
    points = np.stack([column["x"], column["y"], column["z"]], 1)
    covers = within(points, truth, 0.35)
    finds = within(points, openings[:, 1:], 1.0)
    opening_id = openings[:, 0].astype(int)
    total = opening_id.max() + 1 if len(opening_id) else 0
    correct = np.array([len(c) > 0 for c in covers])
    labels = head[head.index("count"):]
    for name in labels:
        kept = np.nonzero(column[name] > 0)[0]
        covered = np.zeros(len(truth), bool)
        found = np.zeros(total, bool)
        for i in kept:
            covered[covers[i]] = True
            found[opening_id[finds[i]]] = True
        print("%s %s: %d points, precision %.3f, recall %.3f, openings %d of %d" %
              (prefix, name, len(kept), correct[kept].mean(), covered.mean(), found.sum(), total))


if __name__ == "__main__":
    for argument in sys.argv[1:]:
        score(argument)
