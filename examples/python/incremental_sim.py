#!/usr/bin/env python3
"""An incremental map fed with the simulator's lidar scans (pcl_frontier.sim, built with
pcl_frontier_sim): each scan is inserted at its pose, update() rescores only the neighbourhood
of the new points and says which points became or stopped being frontiers.

    python3 examples/python/incremental_sim.py [--scenario tunnel] [--scans 8] [--output top.png]
"""

import argparse

import matplotlib
import numpy as np

import pcl_frontier


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="tunnel", help="tunnel, cave or urban")
    parser.add_argument("--lidar", default="vlp-16", help="os1-64 or vlp-16 (default)")
    parser.add_argument("--scans", type=int, default=8, help="number of scans (default 8)")
    parser.add_argument("--output", help="write the figure to this file instead of showing it")
    args = parser.parse_args()
    if args.output:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    simulator = pcl_frontier.sim.Simulator(args.scenario, lidar=args.lidar)
    frontier_map = pcl_frontier.FrontierMap(mpd=0.1, radius=0.35, filters="count")
    poses = simulator.poses[: args.scans]
    for k, pose in enumerate(poses):
        scan = simulator.scan(pose)  # (N, 3) in the sensor frame
        added = frontier_map.insert(scan, pose)
        changes = frontier_map.update()
        print("scan %d: %d points, %d added, %d rescored, +%d / -%d frontier points, %d in all"
              % (k, len(scan), len(added), len(changes.rescored), len(changes.became_frontier),
                 len(changes.stopped_frontier), len(frontier_map.frontiers)))

    points = frontier_map.points  # a view of the map; no insert while it lives
    frontiers = frontier_map.frontiers
    print("%d frontier points of %d map points after %d scans"
          % (len(frontiers), len(points), len(poses)))
    figure, axes = plt.subplots(figsize=(10, 6))
    axes.scatter(points[:, 0], points[:, 1], s=0.2, c="0.6", label="map")
    axes.scatter(points[frontiers, 0], points[frontiers, 1], s=1, c="red", label="frontier")
    path = np.array([pose[:2, 3] for pose in poses])
    axes.plot(path[:, 0], path[:, 1], "b.-", label="sensor")
    axes.set_aspect("equal")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.legend(loc="upper right")
    if args.output:
        figure.savefig(args.output, dpi=100)
    else:
        plt.show()


if __name__ == "__main__":
    main()
