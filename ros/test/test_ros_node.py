#!/usr/bin/python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""pcl_frontier_node and its nodelet against a real roscore, on scans the simulator wrote.

Starts roscore on a free loopback port (ROS_MASTER_URI, ROS_HOME and ROS_LOG_DIR set for this
test only, in a temporary folder), pcl_frontier_node in namespace a, the nodelet in namespace
b and the voxel baseline in v, replays the bag of pcl_frontier_explore_sim --bag scan by scan, and checks:
- pcl_frontier_voxel_node (namespace v) publishes exactly the simulator's OctoMap frontier voxels;
- the published frontiers are the simulator's (the same chain: VoxelGrid, PointCloudMap,
  IncrementalFrontiers with the count filter; the points one to one, to float rounding of the
  pose through tf), and the nodelet's are the node's, bit for bit;
- the goals come out ranked (utility = size - distance from base_link, non-increasing), and
  `goal` is the first;
- a blacklisted goal disappears, and comes back after ~clear_blacklist;
- ~stop halts publishing (b still publishes), ~start resumes it;
- a scan without tf is skipped with a warning, and the node lives on;
- a closed box ends with exploration_done true, the open tunnel with false;
- a bad parameter ends the node with exit code 1 and an error naming it and its value;
- --bag into a folder that does not exist fails with one error line.
Every process it started is stopped at the end, also on failure.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

from ros_harness import (Check, free_port, private_ros_env, start,  # noqa: E402,F401
                         start_master, stop_all)



def read_pcd_xyz(path):
    """The x y z columns of a PCD file (binary or ascii) as an (N, 3) float32 array."""
    with open(path, "rb") as f:
        header = {}
        while True:
            line = f.readline().decode().strip()
            if not line or line.startswith("#"):
                continue
            key, _, value = line.partition(" ")
            header[key] = value.split()
            if key == "DATA":
                break
        data = f.read()
    fields, sizes, types, counts = (header[k] for k in ("FIELDS", "SIZE", "TYPE", "COUNT"))
    n = int(header["POINTS"][0])
    dtype = np.dtype([(name if name != "_" else "_%d" % i,
                       {"F": "f", "U": "u", "I": "i"}[t] + s, (int(c),))
                      for i, (name, s, t, c) in enumerate(zip(fields, sizes, types, counts))])
    if header["DATA"][0] == "binary":
        rows = np.frombuffer(data, dtype=dtype, count=n)
        return np.stack([rows["x"][:, 0], rows["y"][:, 0], rows["z"][:, 0]], axis=1)
    table = np.loadtxt(data.decode().splitlines(), ndmin=2)
    return table[:, [fields.index("x"), fields.index("y"), fields.index("z")]].astype(np.float32)


class Topics:
    """The latest messages and message counts of a node's outputs in one namespace."""

    def __init__(self, ns):
        import rospy
        from geometry_msgs.msg import PoseArray, PoseStamped
        from sensor_msgs.msg import PointCloud2
        from std_msgs.msg import Bool
        from visualization_msgs.msg import MarkerArray
        self.lock = threading.Condition()
        self.latest = {}
        self.count = {}
        self.subscribers = [
            rospy.Subscriber("/%s/%s" % (ns, name), kind, self.callback, name)
            for name, kind in (("frontiers", PointCloud2), ("goals", PoseArray),
                               ("goal", PoseStamped), ("goal_markers", MarkerArray),
                               ("exploration_done", Bool), ("map_cloud", PointCloud2))]

    def callback(self, msg, name):
        with self.lock:
            self.latest[name] = msg
            self.count[name] = self.count.get(name, 0) + 1
            self.lock.notify_all()

    def n(self, name):
        with self.lock:
            return self.count.get(name, 0)

    def wait(self, predicate, timeout=60.0):
        deadline = time.time() + timeout
        with self.lock:
            while not predicate(self):
                left = deadline - time.time()
                if left <= 0:
                    return False
                self.lock.wait(left)
            return True

    def get(self, name):
        with self.lock:
            return self.latest.get(name)


def frontier_rows(msg):
    """(N, 7) float32: x y z score direction_x direction_y direction_z."""
    names = [f.name for f in msg.fields]
    assert names == ["x", "y", "z", "score", "direction_x", "direction_y", "direction_z"], names
    return np.frombuffer(bytes(msg.data), dtype=np.float32).reshape(-1, 7)


def as_set(xyz):
    return {tuple(row) for row in np.asarray(xyz, dtype=np.float32).tolist()}


def nearest(points, reference):
    """For each point, the distance to its nearest reference point and that point's index."""
    gaps, partners = np.empty(len(points)), np.empty(len(points), dtype=int)
    for i, p in enumerate(points):
        d = np.linalg.norm(reference - p, axis=1)
        partners[i] = int(np.argmin(d))
        gaps[i] = d[partners[i]]
    return gaps, partners


def goal_list(topics):
    poses = topics.get("goals").poses
    return [(p.position.x, p.position.y, p.position.z) for p in poses]


def wait_for_connections(publishers, timeout=10.0):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if all(p.get_num_connections() >= need for p, need in publishers):
            return True
        time.sleep(0.05)
    return False


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--node", required=True)
    parser.add_argument("--nodelet", required=True, help="/usr/lib/nodelet/nodelet")
    parser.add_argument("--voxel-node", required=True, help="pcl_frontier_voxel_node")
    parser.add_argument("--sim", required=True, help="pcl_frontier_explore_sim")
    parser.add_argument("--share", required=True, help="folder holding share/pcl_frontier")
    parser.add_argument("--prefix", required=True, help="folder holding lib/ of the nodelet")
    args = parser.parse_args()

    work = tempfile.mkdtemp(prefix="pcl_frontier_ros_test_")
    env = private_ros_env(work, {"ROS_PACKAGE_PATH": args.share, "CMAKE_PREFIX_PATH": args.prefix})
    try:
        run(args, work, env)
    finally:
        stop_all()
        shutil.rmtree(work, ignore_errors=True)
    print("%d failed checks" % Check.failures)
    return 1 if Check.failures else 0


def simulate(args, work, env):
    """The tunnel's first scans as a bag, with the simulator's own frontiers."""
    bag = os.path.join(work, "tunnel.bag")
    out = os.path.join(work, "sim")
    result = subprocess.run([args.sim, "--scenario", "tunnel", "--lidar", "vlp-16", "--max-scans",
                             "4", "--out", out, "--bag", bag], env=env, capture_output=True,
                            text=True, timeout=120)
    if not Check.that(result.returncode == 0 and os.path.exists(bag),
                      "pcl_frontier_explore_sim --bag wrote %s" % bag):
        print(result.stdout, result.stderr)
        return None, None, None
    unwritable = os.path.join(work, "no_such_folder", "x.bag")
    result = subprocess.run([args.sim, "--scenario", "tunnel", "--lidar", "vlp-16", "--max-scans",
                             "1", "--out", os.path.join(work, "sim_bad"), "--bag", unwritable],
                            env=env, capture_output=True, text=True, timeout=120)
    Check.that(result.returncode == 1 and result.stderr.count("\n") == 1 and
               "--bag" in result.stderr and not os.path.exists(os.path.dirname(unwritable)),
               "--bag into a missing folder: exit 1, one error line (%s)" % result.stderr.strip())
    return (bag, read_pcd_xyz(os.path.join(out, "frontiers_point_cloud.pcd")),
            read_pcd_xyz(os.path.join(out, "frontiers_voxel.pcd")))


def start_master_and_nodes(args, work, env):
    start_master(env, work)
    common = ["_filter:=count", "_map_publish_period:=0"]
    logs = {ns: os.path.join(work, "%s.log" % ns) for ns in ("a", "b", "box", "bad", "v")}
    nodes = {
        "a": start([args.node, "__ns:=a"] + common, env, logs["a"]),
        "b": start([args.nodelet, "standalone", "pcl_frontier/FrontierNodelet",
                    "__name:=pcl_frontier", "__ns:=b"] + common, env, logs["b"]),
        "box": start([args.node, "__ns:=box", "_filter:=plane_projection"], env, logs["box"]),
        "bad": start([args.node, "__ns:=bad", "_mpd:=-0.5"], env, logs["bad"]),
        "v": start([args.voxel_node, "__ns:=v"], env, logs["v"]),
    }
    return nodes, logs


def replay(bag_path, publishers, topics, names):
    """Publish the bag's /tf and /scan, one scan at a time, each once every node answered it."""
    import rosbag
    last_tf = None
    scans = 0
    for topic, msg, _ in rosbag.Bag(bag_path).read_messages():
        if topic == "/tf":
            publishers["tf"].publish(msg)
            last_tf = msg
            continue
        time.sleep(0.1)  # the listeners' threads take the pose in
        stamp = msg.header.stamp
        for ns in names:
            publishers[ns].publish(msg)
        for ns in names:
            ok = topics[ns].wait(lambda t: t.get("frontiers") is not None and
                                 t.get("frontiers").header.stamp == stamp)
            Check.that(ok, "/%s/frontiers answered scan %d (stamp %.1f s)"
                       % (ns, scans, stamp.to_sec()))
        scans += 1
    return last_tf, msg


def check_goals(topics, robot):
    goals = topics.get("goals")
    markers = topics.get("goal_markers")
    sizes = [int(m.text.split(": ")[1].split()[0]) for m in markers.markers
             if m.ns == "sizes"]
    Check.that(len(goals.poses) >= 2 and len(sizes) == len(goals.poses),
               "%d goals, one size label each" % len(goals.poses))
    utilities = [size - math.dist((p.position.x, p.position.y, p.position.z), robot)
                 for size, p in zip(sizes, goals.poses)]
    Check.that(all(u1 >= u2 - 1e-3 for u1, u2 in zip(utilities, utilities[1:])),
               "goals ranked by size - distance: %s" % ", ".join("%.1f" % u for u in utilities))
    best = topics.get("goal")
    Check.that(best is not None and best.pose == goals.poses[0] and
               best.header.frame_id == "map", "goal is the first of goals, in frame map")
    for p in goals.poses:
        q = p.orientation
        if abs(math.hypot(q.w, q.z) - 1.0) > 1e-6 or q.x != 0.0 or q.y != 0.0:
            Check.that(False, "goal orientation is a pure heading")
            break


def check_blacklist(topics, publisher, service_prefix):
    import rospy
    from geometry_msgs.msg import PointStamped
    from std_srvs.srv import Trigger
    before = goal_list(topics)
    target = before[0]
    point = PointStamped()
    point.header.frame_id = "map"
    point.point.x, point.point.y, point.point.z = target
    near = [g for g in before if math.dist(g, target) <= 1.0]  # ~blacklist_radius 1 m
    count = topics.n("goals")
    publisher.publish(point)
    Check.that(topics.wait(lambda t: t.n("goals") > count),
               "goals republished after blacklist_point")
    after = goal_list(topics)
    Check.that(after == [g for g in before if g not in near],
               "the blacklisted goal is gone, the others keep their rank (%d -> %d goals)"
               % (len(before), len(after)))
    rospy.wait_for_service(service_prefix + "/clear_blacklist", timeout=10)
    response = rospy.ServiceProxy(service_prefix + "/clear_blacklist", Trigger)()
    Check.that(response.success, "%s/clear_blacklist: %s" % (service_prefix, response.message))
    Check.that(goal_list(topics) == before or
               (topics.wait(lambda t: goal_list(t) == before, 5.0)),
               "after clear_blacklist the goals are back as they were")


def check_stop_start(topics, publishers, tf, scan):
    """Stop a; a scan (with its tf, 1 s later) reaches b but nothing comes from a; start a."""
    import rospy
    from std_srvs.srv import Trigger
    rospy.wait_for_service("/a/pcl_frontier/stop", timeout=10)
    Check.that(rospy.ServiceProxy("/a/pcl_frontier/stop", Trigger)().success, "/a/pcl_frontier/stop")
    counts = {name: topics["a"].n(name) for name in ("frontiers", "goals", "map_cloud")}
    for t in tf.transforms:
        t.header.stamp += rospy.Duration(1.0)
    scan.header.stamp += rospy.Duration(1.0)
    publishers["tf"].publish(tf)
    time.sleep(0.1)
    publishers["a"].publish(scan)
    publishers["b"].publish(scan)
    Check.that(topics["b"].wait(lambda t: t.get("frontiers").header.stamp == scan.header.stamp),
               "/b/frontiers answered the scan while a was stopped")
    time.sleep(1.0)
    Check.that(all(topics["a"].n(name) == c for name, c in counts.items()),
               "a stopped: no frontiers, goals or map published")
    Check.that(rospy.ServiceProxy("/a/pcl_frontier/start", Trigger)().success,
               "/a/pcl_frontier/start")
    Check.that(topics["a"].wait(lambda t: t.n("frontiers") > counts["frontiers"] and
                                t.get("frontiers").header.stamp == scan.header.stamp),
               "a started: publishing resumed with the scan it mapped while stopped")


def check_missing_tf(topics, publishers, scan, log_path):
    count = topics["a"].n("frontiers")
    scan.header.frame_id = "frame_without_tf"
    publishers["a"].publish(scan)
    time.sleep(1.0)
    with open(log_path) as f:
        log = f.read()
    Check.that("no transform map -> frame_without_tf" in log and topics["a"].n("frontiers") == count,
               "a scan without tf: skipped with a warning, nothing published")


def box_scan():
    """A closed 4 x 3 x 2 m box, all six faces sampled at 0.05 m, in frame box_sensor."""
    from sensor_msgs.msg import PointCloud2, PointField
    import rospy
    h, size = 0.05, np.array([4.0, 3.0, 2.0])
    faces = []
    for axis in range(3):
        u_axis, v_axis = [a for a in range(3) if a != axis]
        u, v = np.meshgrid(np.arange(h / 2, size[u_axis], h), np.arange(h / 2, size[v_axis], h))
        for side in (0.0, size[axis]):
            p = np.zeros((u.size, 3), dtype=np.float32)
            p[:, u_axis], p[:, v_axis], p[:, axis] = u.ravel(), v.ravel(), side
            faces.append(p - size / 2)  # the sensor at the box's centre
    points = np.vstack(faces).astype(np.float32)
    msg = PointCloud2()
    msg.header.frame_id = "box_sensor"
    msg.header.stamp = rospy.Time(50.0)
    msg.height, msg.width = 1, len(points)
    msg.fields = [PointField(name, 4 * i, PointField.FLOAT32, 1) for i, name in enumerate("xyz")]
    msg.point_step, msg.row_step, msg.is_dense = 12, 12 * len(points), True
    msg.data = points.tobytes()
    return msg


def check_box(topics, publishers):
    import rospy
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    scan = box_scan()
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = scan.header.stamp, "map", "box_sensor"
    t.transform.translation.x = 20.0
    t.transform.rotation.w = 1.0
    publishers["tf"].publish(TFMessage([t]))
    time.sleep(0.1)
    publishers["box"].publish(scan)
    # goals and exploration_done travel on separate connections: wait for both.
    ok = topics["box"].wait(
        lambda t: t.get("exploration_done") is not None and t.get("goals") is not None)
    Check.that(ok and topics["box"].get("exploration_done").data and
               len(topics["box"].get("goals").poses) == 0,
               "closed box: exploration_done true, no goal")
    Check.that(topics["a"].get("exploration_done") is not None and
               not topics["a"].get("exploration_done").data,
               "open tunnel: exploration_done false")


def run(args, work, env):
    bag, sim_frontiers, sim_voxels = simulate(args, work, env)
    if bag is None:
        return
    nodes, logs = start_master_and_nodes(args, work, env)
    import rospy
    from geometry_msgs.msg import PointStamped
    from sensor_msgs.msg import PointCloud2
    from tf2_msgs.msg import TFMessage
    rospy.init_node("pcl_frontier_test", disable_signals=True)
    names = ("a", "b", "box", "v")
    topics = {ns: Topics(ns) for ns in names}
    publishers = {ns: rospy.Publisher("/%s/scan" % ns, PointCloud2, queue_size=10)
                  for ns in names}
    publishers["tf"] = rospy.Publisher("/tf", TFMessage, queue_size=100)
    blacklist = rospy.Publisher("/a/blacklist_point", PointStamped, queue_size=1)
    Check.that(wait_for_connections([(publishers[ns], 1) for ns in names] +
                                    [(publishers["tf"], 4), (blacklist, 1)], 30.0),
               "nodes a, b (nodelet), box and v (voxel) subscribed scan, tf and blacklist_point")

    Check.that(nodes["bad"].wait(timeout=20) == 1, "bad parameter: the node exits with 1")
    with open(logs["bad"]) as f:
        Check.that("/bad/pcl_frontier/mpd = -0.5" in f.read(),
                   "bad parameter: the error names /bad/pcl_frontier/mpd and its value -0.5")

    tf, scan = replay(bag, publishers, topics, ("a", "b", "v"))
    voxels = np.frombuffer(bytes(topics["v"].get("frontiers").data), dtype=np.float32)
    voxels = voxels.reshape(-1, topics["v"].get("frontiers").point_step // 4)[:, :3]
    common = len(as_set(voxels) & as_set(sim_voxels))
    Check.that(len(sim_voxels) > 100 and common == len(sim_voxels) == len(voxels),
               "/v/frontiers (voxel node): the simulator's %d OctoMap frontier voxels (node: %d, "
               "%d in common)" % (len(sim_voxels), len(voxels), common))
    rows = {ns: frontier_rows(topics[ns].get("frontiers")) for ns in ("a", "b")}
    # The node's sensor pose went through tf's quaternion (double) and back to float, the
    # simulator's did not: map points agree to float rounding, one to one.
    node_xyz = rows["a"][:, :3].astype(np.float64)
    gaps, partners = nearest(node_xyz, sim_frontiers.astype(np.float64))
    Check.that(len(sim_frontiers) > 100 and len(node_xyz) == len(sim_frontiers) and
               len(set(partners)) == len(partners) and float(gaps.max()) < 1e-5,
               "/a/frontiers: the simulator's %d frontier points, one to one, within %.1g m "
               "(node: %d)" % (len(sim_frontiers), float(gaps.max()), len(node_xyz)))
    Check.that(np.array_equal(rows["a"], rows["b"]), "/b/frontiers (nodelet) equal /a/frontiers")
    norms = np.linalg.norm(rows["a"][:, 4:7], axis=1)
    Check.that(bool(np.all(rows["a"][:, 3] > 0.22)) and bool(np.all(np.abs(norms - 1) < 1e-4)),
               "every frontier's score > T = 0.22 and its direction is a unit vector")
    Check.that(topics["a"].get("map_cloud").header.frame_id == "map",
               "map_cloud published in frame map")
    robot = next((t.transform.translation for t in tf.transforms if t.child_frame_id == "base_link"))
    check_goals(topics["a"], (robot.x, robot.y, robot.z))
    check_blacklist(topics["a"], blacklist, "/a/pcl_frontier")
    check_stop_start(topics, publishers, tf, scan)
    check_missing_tf(topics, publishers, scan, logs["a"])
    check_box(topics, publishers)
    Check.that(all(nodes[ns].poll() is None for ns in names), "nodes a, b, box and v still running")
    rospy.signal_shutdown("done")


if __name__ == "__main__":
    sys.exit(main())
