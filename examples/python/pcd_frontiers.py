#!/usr/bin/env python3
"""The frontiers of a PCD map: read by Open3D, detected by pcl_frontier, shown with matplotlib.

    python3 examples/python/pcd_frontiers.py map.pcd [--filters CHAIN] [--output top.png]

Prints the number of frontier points and the ranked goals; draws a top view of the map with the
frontier points in red and each goal as an arrow along its outward direction. Without --output
the figure opens in a window.
"""

import argparse

import matplotlib
import numpy as np
import open3d as o3d

import pcl_frontier


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("map", help="a PCD file (any file Open3D reads)")
    parser.add_argument("--filters", help="none, count, plane_distance, plane_projection, or a "
                        "comma-separated chain (default: pcl_frontier.detect's, none)")
    parser.add_argument("--mpd", type=float, help="minimal point distance, m (default: detect's)")
    parser.add_argument("--radius", type=float, help="neighbourhood radius, m (default: detect's)")
    parser.add_argument("--output", help="write the figure to this file instead of showing it")
    args = parser.parse_args()
    if args.output:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Open3D keeps NaN rows only when asked; pcl_frontier takes them and never marks them.
    cloud = o3d.io.read_point_cloud(args.map, remove_nan_points=False)
    points = np.asarray(cloud.points)  # (N, 3) float64, a view of Open3D's memory
    options = {name: value for name, value in
               (("mpd", args.mpd), ("radius", args.radius), ("filters", args.filters))
               if value is not None}
    indices, scores = pcl_frontier.detect(points, **options)
    goals = pcl_frontier.goals(points, indices, scores)
    print("%d frontier points of %d" % (len(indices), len(points)))
    for goal in goals:
        print("goal %d: %d points at (%.2f, %.2f, %.2f), heading %.1f deg, utility %.1f"
              % (goal.rank, goal.size, *goal.goal, np.degrees(goal.heading), goal.utility))

    # Back to Open3D: the frontier points painted red, e.g. for o3d.visualization.
    colours = np.full((len(points), 3), 0.6)
    colours[indices] = (1.0, 0.0, 0.0)
    cloud.colors = o3d.utility.Vector3dVector(colours)

    figure, axes = plt.subplots(figsize=(8, 8))
    axes.scatter(points[:, 0], points[:, 1], s=0.5, c="0.6", label="map")
    axes.scatter(points[indices, 0], points[indices, 1], s=2, c="red", label="frontier")
    for goal in goals:
        axes.annotate("", xy=goal.goal[:2], xytext=goal.centroid[:2],
                      arrowprops=dict(arrowstyle="->", color="blue"))
    axes.set_aspect("equal")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.legend(loc="upper right")
    axes.set_title("%d frontier points, %d goals" % (len(indices), len(goals)))
    if args.output:
        figure.savefig(args.output, dpi=100)
    else:
        plt.show()


if __name__ == "__main__":
    main()
