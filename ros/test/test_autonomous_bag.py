#!/usr/bin/python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""pcl_frontier_explore_sim --autonomous --bag, read back with rosbag (no roscore needed).

One short run of both methods on the tunnel scenario, with pose drift, and checks:
- the bag holds the point_cloud run's scans only: as many /scan and /tf messages as that run's
  `scans` in exploration_summary.csv (the voxel run's scans are not in it);
- message k's map -> base_link translation is the true sensor position of scan k in paths.csv
  (the sensor's pose, not the drifted one the mapper used), the first one the --start position;
- stamps are 1 s + k * 0.1 s on both topics, frames map -> base_link -> os_sensor, the scan in
  os_sensor with every point within the lidar's range;
- the same command into a folder that does not exist exits 1 with one error line naming --bag,
  and leaves no bag.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

START = (0.0, 0.0, 1.0)
RANGE = 30.0  # the OS1-64 model's maximum range, metres


def failures_of(args, work):
    import rosbag
    import sensor_msgs.point_cloud2 as pc2

    failures = []

    def check(ok, what):
        print("%s: %s" % ("ok" if ok else "FAILED", what))
        if not ok:
            failures.append(what)

    bag_path = os.path.join(work, "run.bag")
    out = os.path.join(work, "out")
    command = [args.sim, "--scenario", "tunnel", "--autonomous", "--start",
               "%g,%g,%g" % START, "--max-cycles", "1", "--methods", "point_cloud,voxel",
               "--pose-drift", "0.02", "--rings", "32", "--columns", "512", "--threads", "2"]
    result = subprocess.run(command + ["--out", out, "--bag", bag_path], capture_output=True,
                            text=True, timeout=300)
    check(result.returncode == 0 and os.path.exists(bag_path),
          "the run exits 0 and writes the bag (%s)" % result.stderr.strip().splitlines()[-1:])
    if failures:
        return failures

    with open(os.path.join(out, "exploration_summary.csv")) as f:
        summary = {row["method"]: row for row in csv.DictReader(f)}
    with open(os.path.join(out, "paths.csv")) as f:
        path = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in csv.DictReader(f)
                if r["method"] == "point_cloud"]
    scans = int(summary["point_cloud"]["scans"])
    check(scans >= 2 and len(path) == scans and int(summary["voxel"]["scans"]) >= 1,
          "the point_cloud run took %d scans, paths.csv has %d of them" % (scans, len(path)))

    clouds, transforms = [], []
    for topic, msg, _ in rosbag.Bag(bag_path).read_messages():
        (clouds if topic == "/scan" else transforms).append(msg)
    check(len(clouds) == scans and len(transforms) == scans,
          "%d /scan and %d /tf messages for %d scans of the point_cloud run"
          % (len(clouds), len(transforms), scans))

    worst_position, worst_stamp, worst_range, frames_ok = 0.0, 0.0, 0.0, True
    for k, (cloud, tf) in enumerate(zip(clouds, transforms)):
        expected_stamp = 1.0 + 0.1 * k
        worst_stamp = max(worst_stamp, abs(cloud.header.stamp.to_sec() - expected_stamp))
        by_child = {t.child_frame_id: t for t in tf.transforms}
        base, sensor = by_child.get("base_link"), by_child.get("os_sensor")
        frames_ok &= (cloud.header.frame_id == "os_sensor" and base is not None and
                      sensor is not None and base.header.frame_id == "map" and
                      sensor.header.frame_id == "base_link")
        if base is None:
            continue
        worst_stamp = max(worst_stamp, abs(base.header.stamp.to_sec() - expected_stamp))
        t = base.transform.translation
        worst_position = max(worst_position, math.dist((t.x, t.y, t.z), path[k]))
        xyz = np.array(list(pc2.read_points(cloud, field_names=("x", "y", "z"),
                                            skip_nans=True)))
        if len(xyz) == 0:
            worst_range = math.inf
        else:
            worst_range = max(worst_range, float(np.linalg.norm(xyz, axis=1).max()))
    check(frames_ok, "frames: /scan in os_sensor, /tf map -> base_link -> os_sensor")
    check(worst_stamp < 1e-6, "stamps 1 s + k * 0.1 s (worst error %.2g s)" % worst_stamp)
    # paths.csv prints six significant digits; the bag holds floats.
    check(worst_position < 1e-3,
          "/tf positions are paths.csv's true positions (worst %.2g m)" % worst_position)
    if transforms:
        t = transforms[0].transforms[0].transform.translation
        check(math.dist((t.x, t.y, t.z), START) < 1e-5, "the first scan is taken at --start")
    check(0.0 < worst_range <= RANGE + 0.1,
          "every scan holds points, all within %.0f m of the sensor (farthest %.2f m)"
          % (RANGE, worst_range))

    missing = os.path.join(work, "no_such_folder", "run.bag")
    result = subprocess.run(command + ["--out", os.path.join(work, "bad"), "--bag", missing],
                            capture_output=True, text=True, timeout=120)
    check(result.returncode == 1 and result.stderr.count("\n") == 1 and
          "--bag" in result.stderr and not os.path.exists(os.path.dirname(missing)),
          "--bag into a missing folder: exit 1, one error line (%s)" % result.stderr.strip())
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim", required=True, help="pcl_frontier_explore_sim")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="pcl_frontier_autonomous_bag_")
    try:
        failures = failures_of(args, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("%d failed checks" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
