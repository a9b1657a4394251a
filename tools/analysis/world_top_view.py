#!/usr/bin/python3
"""Top view of a world mesh (PLY from pcl_frontier_explore_sim --save-world): the floor's
footprint coloured by height, with the start marked.

usage: world_top_view.py WORLD.ply OUT.png TITLE [START_X START_Y]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_ply_vertices(path):
    """x y z float vertices of a binary little-endian or ASCII PLY."""
    with open(path, "rb") as f:
        header = []
        while True:
            line = f.readline().decode("ascii", "replace").strip()
            header.append(line)
            if line == "end_header":
                break
        count = next(int(h.split()[2]) for h in header if h.startswith("element vertex"))
        if any("binary_little_endian" in h for h in header):
            return np.frombuffer(f.read(12 * count), dtype="<f4").reshape(count, 3)
        return np.loadtxt(f, max_rows=count, usecols=(0, 1, 2))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    v = read_ply_vertices(sys.argv[1])
    # Floor vertices: the lowest metre and a half above the local floor, found on a 0.5 m grid.
    cells = np.floor(v[:, :2] / 0.5).astype(np.int64)
    key = cells[:, 0] * 1000003 + cells[:, 1]
    order = np.argsort(key, kind="stable")
    _, first = np.unique(key[order], return_index=True)
    floor = np.minimum.reduceat(v[order, 2], first)
    local = np.empty(len(v))
    local[order] = np.repeat(floor, np.diff(np.append(first, len(v))))
    low = v[v[:, 2] < local + 0.4]
    fig, ax = plt.subplots(figsize=(6, 5), dpi=90)
    sc = ax.scatter(low[:, 0], low[:, 1], c=low[:, 2], s=0.05, cmap="viridis", rasterized=True)
    if len(sys.argv) >= 6:
        ax.plot(float(sys.argv[4]), float(sys.argv[5]), "r*", markersize=12, label="start")
        ax.legend(loc="upper right")
    fig.colorbar(sc, ax=ax, label="floor height (m)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(sys.argv[3])
    fig.tight_layout()
    fig.savefig(sys.argv[2])


if __name__ == "__main__":
    main()
