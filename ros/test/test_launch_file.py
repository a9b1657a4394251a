#!/usr/bin/python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""exploration.launch in the build tree's ROS package layout, without a master: roslaunch finds
the built node (the nodelet with manager:=, the voxel baseline with voxel_baseline:=), and sets every parameter the node reads
under the node's private name, in the namespace given by ns:=, only when its argument is
given (so that the node's own defaults, FrontierDefaults', hold otherwise). sim_exploration.launch
runs the built sim robot, node and move_base client on simulated time, with the scenario, seed,
world, pose_drift and rate_factor given to the robot and the node on the robot's scans."""
import os
import shutil
import subprocess
import sys
import tempfile

# The parameters pcl_frontier_node reads (doc/ros.md's table).
PARAMETERS = {"input", "map_cloud_mode", "map_frame", "robot_frame", "mpd", "radius", "threshold",
              "filter", "min_cluster_size", "standoff", "blacklist_radius", "map_publish_period",
              "threads"}
# Values, other than the node's defaults, that the arguments of the numeric parameters are given.
SETTINGS = {"mpd": 0.2, "radius": 0.7, "threshold": 0.3, "filter": "count", "min_cluster_size": 7,
            "standoff": 2.5, "blacklist_radius": 1.5, "map_publish_period": 4.0, "threads": 2,
            "input": "map", "map_cloud_mode": "new"}


def roslaunch(env, *args):
    result = subprocess.run(["roslaunch"] + list(args), env=env, capture_output=True, text=True,
                            timeout=60)
    return result.returncode, result.stdout + result.stderr


def main():
    node, prefix = sys.argv[1], sys.argv[2]
    home = tempfile.mkdtemp(prefix="pcl_frontier_launch_test_")
    env = dict(os.environ, ROS_PACKAGE_PATH=os.path.join(prefix, "share"), CMAKE_PREFIX_PATH=prefix,
               ROS_HOME=home, ROS_LOG_DIR=os.path.join(home, "log"))
    try:
        return 1 if check(env, node) else 0
    finally:
        shutil.rmtree(home, ignore_errors=True)


def check(env, node):
    failures = 0
    code, out = roslaunch(env, "--args", "/robot1/pcl_frontier", "pcl_frontier",
                          "exploration.launch", "ns:=robot1", "scan:=/os_cloud_node/points")
    ok = code == 0 and os.path.realpath(out.split()[-4]) == os.path.realpath(node) and \
        "scan:=/os_cloud_node/points" in out
    print(("ok    " if ok else "FAIL  ") + "roslaunch runs %s with the scan remapped" % node)
    failures += not ok
    code, out = roslaunch(env, "--args", "/pcl_frontier", "pcl_frontier", "exploration.launch",
                          "manager:=/lidar_manager")
    ok = code == 0 and "load pcl_frontier/FrontierNodelet /lidar_manager" in out
    print(("ok    " if ok else "FAIL  ") + "manager:= loads the nodelet into that manager")
    failures += not ok
    code, out = roslaunch(env, "--args", "/voxel/pcl_frontier_voxel", "pcl_frontier",
                          "exploration.launch", "voxel_baseline:=true")
    ok = code == 0 and "pcl_frontier_voxel_node" in out
    print(("ok    " if ok else "FAIL  ") + "voxel_baseline:=true runs pcl_frontier_voxel_node")
    failures += not ok
    code, out = roslaunch(env, "--dump-params", "pcl_frontier", "exploration.launch", "ns:=robot1")
    values = dumped(out, "/robot1/pcl_frontier/")
    ok = code == 0 and values == {}
    print(("ok    " if ok else "FAIL  ") + "by default the launch file sets no parameter (the "
          "node's own defaults hold): " + ", ".join(sorted(values)))
    failures += not ok
    given = {name: SETTINGS.get(name, name + "_value") for name in PARAMETERS}
    code, out = roslaunch(env, "--dump-params", "pcl_frontier", "exploration.launch", "ns:=robot1",
                          *("%s:=%s" % item for item in given.items()))
    values = dumped(out, "/robot1/pcl_frontier/")
    ok = code == 0 and values == {name: str(value) for name, value in given.items()}
    print(("ok    " if ok else "FAIL  ") + "each argument sets its parameter under "
          "/robot1/pcl_frontier: " + ", ".join(sorted(values)))
    failures += not ok
    return failures + check_sim(env, node)


def check_sim(env, node):
    """sim_exploration.launch: the three programs from the build, and their parameters."""
    failures = 0
    programs = os.path.dirname(os.path.realpath(node))
    for name, program in (("/pcl_frontier_sim_robot", "pcl_frontier_sim_robot"),
                          ("/pcl_frontier", "pcl_frontier_node"),
                          ("/explore", "pcl_frontier_explore")):
        code, out = roslaunch(env, "--args", name, "pcl_frontier", "sim_exploration.launch",
                              "rviz:=false")
        words = out.split()
        ok = code == 0 and any(os.path.realpath(w) == os.path.join(programs, program)
                               for w in words) and "__name:=" + name[1:] in words
        print(("ok    " if ok else "FAIL  ") + "sim_exploration.launch runs %s as %s" %
              (program, name))
        failures += not ok
    code, out = roslaunch(env, "--nodes", "pcl_frontier", "sim_exploration.launch", "rviz:=false")
    ok = code == 0 and sorted(out.split()) == ["/explore", "/pcl_frontier",
                                               "/pcl_frontier_sim_robot"]
    print(("ok    " if ok else "FAIL  ") + "rviz:=false runs no RViz: " + " ".join(out.split()))
    failures += not ok
    code, out = roslaunch(env, "--nodes", "pcl_frontier", "sim_exploration.launch")
    ok = code == 0 and "/pcl_frontier_rviz" in out.split()
    print(("ok    " if ok else "FAIL  ") + "by default sim_exploration.launch runs RViz")
    failures += not ok
    code, out = roslaunch(env, "--dump-params", "pcl_frontier", "sim_exploration.launch",
                          "scenario:=mine", "seed:=7", "world:=/tmp/w.ply", "start:=1,2,1",
                          "pose_drift:=0.05", "rate_factor:=20")
    robot = dumped(out, "/pcl_frontier_sim_robot/")
    node_values = dumped(out, "/pcl_frontier/")
    expected = {"scenario": "mine", "seed": "7", "world": "/tmp/w.ply", "start": "1,2,1",
                "pose_drift": "0.05", "rate_factor": "20"}
    ok = code == 0 and all(robot.get(k) == v for k, v in expected.items()) and \
        "/use_sim_time: true" in out and node_values.get("input") == "scan"
    print(("ok    " if ok else "FAIL  ") + "the arguments set the robot's parameters, "
          "use_sim_time and the node's scan input: " +
          ", ".join("%s=%s" % item for item in sorted(robot.items())))
    failures += not ok
    return failures


def dumped(out, prefix):
    """The parameters of roslaunch --dump-params under prefix, name -> value as text."""
    values = {}
    for line in out.splitlines():
        if line.startswith(prefix):
            name, value = line[len(prefix):].split(":", 1)
            values[name] = value.strip().strip("'")
    return values


if __name__ == "__main__":
    sys.exit(main())
