#!/usr/bin/python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""Wall-clock latency of pcl_frontier_node as a robot meets it: from publishing a scan to
receiving its frontiers (transport, VoxelGrid, map, frontiers, goals, publishing), scan by scan
on the simulator's tunnel (OS1-64, --max-scans N), against a private roscore. Not a test: it
prints the figures of doc/ros.md.

Usage: measure_latency.py BUILD_DIR [SCANS] [FILTER]
"""
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_ros_node as harness  # noqa: E402


def main():
    build = os.path.abspath(sys.argv[1])
    scans = sys.argv[2] if len(sys.argv) > 2 else "20"
    filter_name = sys.argv[3] if len(sys.argv) > 3 else "plane_projection"
    work = tempfile.mkdtemp(prefix="pcl_frontier_latency_")
    port = harness.free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_HOSTNAME="127.0.0.1",
               ROS_HOME=os.path.join(work, "home"), ROS_LOG_DIR=os.path.join(work, "log"))
    os.environ.update({k: env[k] for k in ("ROS_MASTER_URI", "ROS_HOSTNAME", "ROS_HOME",
                                           "ROS_LOG_DIR")})
    bag = os.path.join(work, "tunnel.bag")
    subprocess.run([os.path.join(build, "tools", "pcl_frontier_explore_sim"), "--scenario",
                    "tunnel", "--max-scans", scans, "--out", os.path.join(work, "sim"), "--bag",
                    bag], env=env, capture_output=True, check=True)
    try:
        measure(build, env, port, work, bag, filter_name)
    finally:
        harness.stop_all()
        subprocess.run(["rm", "-rf", work])


def measure(build, env, port, work, bag, filter_name):
    import rosbag
    import rosgraph
    import rospy
    from sensor_msgs.msg import PointCloud2
    from tf2_msgs.msg import TFMessage
    harness.start(["roscore", "-p", str(port)], env, os.path.join(work, "roscore.log"))
    master = rosgraph.Master("/latency", master_uri=env["ROS_MASTER_URI"])
    while True:
        try:
            master.getPid()
            break
        except Exception:
            time.sleep(0.2)
    harness.start([os.path.join(build, "ros", "lib", "pcl_frontier", "pcl_frontier_node"),
                   "__ns:=a", "_filter:=" + filter_name, "_map_publish_period:=0"], env, os.path.join(work, "a.log"))
    rospy.init_node("latency", disable_signals=True)
    topics = harness.Topics("a")
    scan_publisher = rospy.Publisher("/a/scan", PointCloud2, queue_size=10)
    tf_publisher = rospy.Publisher("/tf", TFMessage, queue_size=10)
    harness.wait_for_connections([(scan_publisher, 1), (tf_publisher, 1)], 30)
    latencies = []
    for topic, msg, _ in rosbag.Bag(bag).read_messages():
        if topic == "/tf":
            tf_publisher.publish(msg)
            continue
        time.sleep(0.1)
        start = time.time()
        scan_publisher.publish(msg)
        topics.wait(lambda t: t.get("frontiers") is not None and
                    t.get("frontiers").header.stamp == msg.header.stamp, 120)
        latencies.append(time.time() - start)
    ordered = sorted(latencies)
    print("%d scans of %d points; map %d points, %d frontiers, %d goals (filter %s)"
          % (len(latencies), msg.width, topics.get("map_cloud").width,
             topics.get("frontiers").width, len(topics.get("goals").poses), filter_name))
    print("latency, s: first %.3f, median %.3f, max %.3f, last %.3f"
          % (latencies[0], ordered[len(ordered) // 2], ordered[-1], latencies[-1]))
    print("load average: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
