#!/usr/bin/python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""pcl_frontier_sim_robot against a real roscore, in a small room with a rock in it.

Starts roscore on a free loopback port (ROS_MASTER_URI, ROS_HOME and ROS_LOG_DIR set for this
test only, in a temporary folder), writes the room as a PLY mesh, starts the robot in it and
checks:
- /clock advances in whole control periods, at most ~rate_factor times the wall clock, the scans come every scan period (stamps), in the
  sensor frame, and tf holds map -> odom -> base_link (/tf) and base_link -> os_sensor
  (/tf_static);
- a move_base goal to a free point of the room succeeds, with feedback on the way, and ends with
  map -> base_link within a cell's diagonal (0.43 m) of the goal; goals in odom and in base_link
  succeed the same way;
- a goal into the rock and a goal outside the room abort, and the robot does not move;
- move_base/make_plan (nav_msgs/GetPlan) gives a path from the robot to a free point that ends
  at the point, no shorter than the straight line, an empty plan into the rock or outside the
  room (a path into the rock with a tolerance), and no answer for an unknown frame;
- a second goal preempts the first one, and the robot reaches the second;
- ~stall keeps the robot still with its goal active, and it arrives once un-stalled;
- with ~goal_tolerance a goal beyond a wall ends on the nearest reachable floor;
- with ~pose_drift the odometry (odom -> base_link) leaves the truth (map -> base_link) while
  the scans, placed by map -> os_sensor, still lie on the room's walls, floor and ceiling;
- with ~scan_on_arrival a reached goal brings one scan besides those of the scan period;
- a bad parameter ends the node with exit code 1 and an error naming it and its value.
With --measure SCENARIO it measures instead: the robot explores the scenario with
pcl_frontier_node's best goal (sent to move_base whenever the robot is idle) for --seconds of
wall time, and prints the simulated seconds per wall second.
Every process it started is stopped at the end, also on failure.
"""
import argparse
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

from ros_harness import (PROCESSES, Check, finish, private_ros_env, start,  # noqa: E402
                         start_master)

ROOM = (-2.0, 10.0, -4.0, 4.0, 3.0)  # x min, x max, y min, y max, height (m)
ROCK = (5.0, 6.5, -0.75, 0.75, 1.5)  # the same for the rock, a box standing on the floor
# The robot stops on the stand position of the goal's 0.3 m grid cell: within its diagonal.
TOLERANCE = 0.3 * math.sqrt(2) + 0.01


def box_faces(x0, x1, y0, y1, z0, z1, vertices, faces):
    """The six faces of an axis-aligned box, two triangles each."""
    base = len(vertices)
    vertices += [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    for a, b, c, d in quads:
        faces += [(base + a, base + b, base + c), (base + a, base + c, base + d)]


def write_room(path):
    vertices, faces = [], []
    box_faces(ROOM[0], ROOM[1], ROOM[2], ROOM[3], 0.0, ROOM[4], vertices, faces)
    box_faces(ROCK[0], ROCK[1], ROCK[2], ROCK[3], 0.0, ROCK[4], vertices, faces)
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
                "end_header\n" % (len(vertices), len(faces)))
        f.writelines("%g %g %g\n" % v for v in vertices)
        f.writelines("3 %d %d %d\n" % t for t in faces)


class Robot:
    """The latest /clock, tf, scan and feedback of the robot, with counts."""

    def __init__(self):
        import rospy
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import PointCloud2
        from tf2_msgs.msg import TFMessage
        self.lock = threading.Condition()
        self.clocks = []
        self.scan_stamps = []
        self.scan = None
        self.tf = {}
        self.history = {}
        self.static = {}
        self.subscribers = [rospy.Subscriber("/clock", Clock, self.on_clock, queue_size=1000),
                            rospy.Subscriber("/scan", PointCloud2, self.on_scan, queue_size=20),
                            rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=1000),
                            rospy.Subscriber("/tf_static", TFMessage, self.on_static)]

    def on_clock(self, msg):
        with self.lock:
            self.clocks.append(msg.clock.to_nsec())
            del self.clocks[:-2000]
            self.lock.notify_all()

    def on_scan(self, msg):
        with self.lock:
            self.scan = msg
            self.scan_stamps.append(msg.header.stamp.to_nsec())
            self.lock.notify_all()

    def on_tf(self, msg):
        with self.lock:
            for t in msg.transforms:
                self.tf[(t.header.frame_id, t.child_frame_id)] = t
                self.history[(t.header.frame_id, t.child_frame_id, t.header.stamp.to_nsec())] = t
            if len(self.history) > 4000:
                for key in sorted(self.history, key=lambda k: k[2])[:2000]:
                    del self.history[key]
            self.lock.notify_all()

    def on_static(self, msg):
        with self.lock:
            for t in msg.transforms:
                self.static[(t.header.frame_id, t.child_frame_id)] = t
            self.lock.notify_all()

    def wait(self, predicate, timeout=60.0):
        deadline = time.time() + timeout
        with self.lock:
            while not predicate():
                left = deadline - time.time()
                if left <= 0:
                    return False
                self.lock.wait(left)
            return True

    def now(self):
        with self.lock:
            return self.clocks[-1] * 1e-9 if self.clocks else 0.0

    def wait_sim(self, seconds, timeout=60.0):
        """Wait until /clock advanced by \a seconds."""
        end = self.now() + seconds
        return self.wait(lambda: bool(self.clocks) and self.clocks[-1] * 1e-9 >= end, timeout)

    def pose(self, parent, child):
        """(x, y, z, yaw) of parent -> child from /tf."""
        with self.lock:
            t = self.tf[(parent, child)].transform
        q = t.rotation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        return np.array([t.translation.x, t.translation.y, t.translation.z, yaw])

    def base_in_map(self):
        """map -> base_link, composed from map -> odom and odom -> base_link."""
        a, b = self.pose("map", "odom"), self.pose("odom", "base_link")
        c, s = math.cos(a[3]), math.sin(a[3])
        return np.array([a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2],
                         a[3] + b[3]])


def goal_at(x, y, frame="map", yaw=0.0):
    from move_base_msgs.msg import MoveBaseGoal
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = frame
    goal.target_pose.pose.position.x = x
    goal.target_pose.pose.position.y = y
    goal.target_pose.pose.orientation.z = math.sin(yaw / 2)
    goal.target_pose.pose.orientation.w = math.cos(yaw / 2)
    return goal


def send(client, goal, robot, sim_timeout=60.0):
    """Send \a goal and wait for its end, at most \a sim_timeout simulated seconds; the final
    state and the feedback count."""
    feedback = []
    client.send_goal(goal, feedback_cb=feedback.append)
    end = robot.now() + sim_timeout
    while robot.now() < end and not client.wait_for_result(timeout=__import__("rospy").Duration(0.1)):
        pass
    robot.wait_sim(0.5)  # the result and tf come on different topics: let tf catch up
    return client.get_state(), len(feedback)


def check_rate(robot, factor):
    wall0, sim0 = time.time(), robot.now()
    time.sleep(3.0)
    rate = (robot.now() - sim0) / (time.time() - wall0)
    Check.that(0 < rate <= factor * 1.05,
               "~rate_factor %g: simulated time runs %.1f times the wall clock" % (factor, rate))


def check_clock_tf_scans(robot, control, scan_period):
    Check.that(robot.wait(lambda: len(robot.scan_stamps) >= 4, 60),
               "the robot publishes scans (%d)" % len(robot.scan_stamps))
    with robot.lock:
        clocks = list(robot.clocks)
        stamps = list(robot.scan_stamps)
        msg = robot.scan
    steps = np.diff(clocks)
    Check.that(len(clocks) > 10 and bool(np.all(steps > 0)) and
               bool(np.all(steps % int(round(control * 1e9)) == 0)),
               "/clock advances in whole control periods of %g s (%d messages)" %
               (control, len(clocks)))
    gaps = np.diff(stamps)
    Check.that(bool(np.all(gaps == int(round(scan_period * 1e9)))),
               "the scans are %g s of simulated time apart (%s)" %
               (scan_period, sorted(set((gaps * 1e-9).round(3).tolist()))))
    Check.that(msg.header.frame_id == "os_sensor" and msg.width * msg.height > 1000,
               "a scan is a PointCloud2 in os_sensor with %d points" % (msg.width * msg.height))
    Check.that(robot.wait(lambda: ("map", "odom") in robot.tf and ("odom", "base_link") in robot.tf
                          and ("base_link", "os_sensor") in robot.static, 10),
               "tf: map -> odom and odom -> base_link on /tf, base_link -> os_sensor on /tf_static")
    mount = robot.static[("base_link", "os_sensor")].transform.translation
    Check.that(abs(mount.z - 0.6) < 1e-6 and mount.x == 0 and mount.y == 0,
               "the sensor sits 0.6 m above base_link (%.3f)" % mount.z)


def check_make_plan(robot):
    import rospy
    from nav_msgs.srv import GetPlan, GetPlanRequest
    rospy.wait_for_service("move_base/make_plan", 10)
    make_plan = rospy.ServiceProxy("move_base/make_plan", GetPlan)

    def plan(x, y, frame="map", tolerance=0.0):
        request = GetPlanRequest()
        request.goal = goal_at(x, y, frame).target_pose
        request.tolerance = tolerance
        return [(p.pose.position.x, p.pose.position.y) for p in make_plan(request).plan.poses]
    base = robot.base_in_map()
    path = plan(3.0, 2.5)
    length = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(path, path[1:]))
    straight = math.hypot(3.0 - base[0], 2.5 - base[1])
    Check.that(len(path) > 1 and math.hypot(path[0][0] - base[0], path[0][1] - base[1]) < TOLERANCE
               and math.hypot(path[-1][0] - 3.0, path[-1][1] - 2.5) < TOLERANCE and
               length >= straight - 2 * TOLERANCE,
               "make_plan to (3, 2.5): %d poses from the robot to the goal, %.2f m (straight "
               "%.2f m)" % (len(path), length, straight))
    Check.that(not plan(5.75, 0.0) and not plan(20.0, 0.0),
               "make_plan into the rock and outside the room: an empty plan")
    Check.that(len(plan(5.75, 0.0, tolerance=1.5)) > 1,
               "make_plan into the rock with a tolerance of 1.5 m: a path")
    try:
        plan(3.0, 0.0, "base_frame")
        answered = True
    except rospy.ServiceException:
        answered = False
    Check.that(not answered, "make_plan in an unknown frame: no answer (a service error)")


def check_goals(robot, client):
    import actionlib
    from actionlib_msgs.msg import GoalStatus
    state, feedback = send(client, goal_at(3.0, 2.5, yaw=1.0), robot)
    pose = robot.base_in_map()
    gap = math.hypot(pose[0] - 3.0, pose[1] - 2.5)
    Check.that(state == GoalStatus.SUCCEEDED and feedback > 5 and gap < TOLERANCE and
               abs(pose[3] - 1.0) < 1e-3,
               "a goal at (3, 2.5) in map succeeds (state %d, %d feedbacks), base_link %.2f m "
               "from it, heading the goal's yaw" % (state, feedback, gap))
    state, _ = send(client, goal_at(-1.0, -2.5, "odom"), robot)
    pose = robot.base_in_map()
    gap = math.hypot(pose[0] + 1.0, pose[1] + 2.5)
    Check.that(state == GoalStatus.SUCCEEDED and gap < TOLERANCE,
               "a goal at (-1, -2.5) in odom succeeds, base_link %.2f m from it" % gap)
    before = robot.base_in_map()
    for name, x, y in (("into the rock", 5.75, 0.0), ("outside the room", 20.0, 0.0)):
        state, _ = send(client, goal_at(x, y), robot)
        Check.that(state == GoalStatus.ABORTED and "no path" in client.get_goal_status_text(),
                   "a goal %s aborts (state %d: %s)" % (name, state,
                                                         client.get_goal_status_text()))
    Check.that(np.allclose(before, robot.base_in_map()), "the aborted goals left the robot still")
    state, _ = send(client, goal_at(3.0, 0.0, "base_frame"), robot)
    Check.that(state == GoalStatus.ABORTED and "frame" in client.get_goal_status_text(),
               "a goal in an unknown frame aborts (%s)" % client.get_goal_status_text())
    # Preemption: a second client's goal replaces the first one's.
    other = actionlib.SimpleActionClient("move_base", type(client.action_client.ActionSpec()))
    other.wait_for_server(__import__("rospy").Duration(10))
    client.send_goal(goal_at(8.5, -2.5))
    robot.wait_sim(1.0)
    state, _ = send(other, goal_at(1.0, 2.5), robot)
    pose = robot.base_in_map()
    Check.that(client.get_state() == GoalStatus.PREEMPTED and state == GoalStatus.SUCCEEDED and
               math.hypot(pose[0] - 1.0, pose[1] - 2.5) < TOLERANCE,
               "a new goal preempts the active one (state %d) and is reached (state %d)" %
               (client.get_state(), state))
    start_pose = robot.base_in_map()
    c, s = math.cos(start_pose[3]), math.sin(start_pose[3])
    want = (start_pose[0] - 2.0 * c, start_pose[1] - 2.0 * s)
    state, _ = send(client, goal_at(-2.0, 0.0, "base_link"), robot)
    pose = robot.base_in_map()
    Check.that(state == GoalStatus.SUCCEEDED and
               math.hypot(pose[0] - want[0], pose[1] - want[1]) < TOLERANCE,
               "a goal 2 m behind the robot in base_link is reached at (%.2f, %.2f) (state %d)" %
               (pose[0], pose[1], state))
    client.send_goal(goal_at(8.5, -2.5))
    robot.wait_sim(1.0)
    client.cancel_goal()
    robot.wait_sim(1.0)
    moved = robot.base_in_map()
    robot.wait_sim(2.0)
    Check.that(client.get_state() == GoalStatus.PREEMPTED and
               np.allclose(moved, robot.base_in_map()),
               "a cancelled goal is preempted and the robot stops (state %d)" % client.get_state())


def check_stall(robot, client):
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from std_srvs.srv import SetBool
    rospy.wait_for_service("/pcl_frontier_sim_robot/stall", timeout=10)
    stall = rospy.ServiceProxy("/pcl_frontier_sim_robot/stall", SetBool)
    client.send_goal(goal_at(8.5, -2.5))
    robot.wait_sim(1.0)
    Check.that(stall(True).success, "~stall true answers success")
    robot.wait_sim(0.5)
    still = robot.base_in_map()
    robot.wait_sim(5.0)
    Check.that(client.get_state() == GoalStatus.ACTIVE and np.allclose(still, robot.base_in_map()),
               "stalled: 5 simulated seconds later the robot has not moved and its goal is active")
    stall(False)
    end = robot.now() + 60
    while robot.now() < end and not client.wait_for_result(rospy.Duration(0.1)):
        pass
    robot.wait_sim(0.5)
    pose = robot.base_in_map()
    Check.that(client.get_state() == GoalStatus.SUCCEEDED and
               math.hypot(pose[0] - 8.5, pose[1] + 2.5) < TOLERANCE,
               "un-stalled, the robot drives round the rock to (8.5, -2.5) (state %d, at %.2f, "
               "%.2f)" % (client.get_state(), pose[0], pose[1]))


def cloud_xyz(msg):
    rows = np.frombuffer(bytes(msg.data), dtype=np.uint8).reshape(-1, msg.point_step)
    offsets = {f.name: f.offset for f in msg.fields}
    return np.stack([rows[:, offsets[k]:offsets[k] + 4].copy().view(np.float32)[:, 0]
                     for k in "xyz"], axis=1).astype(np.float64)


def place(points, pose, lift):
    """Points of the sensor frame into the parent frame of \a pose (x, y, z, yaw) + lift."""
    c, s = math.cos(pose[3]), math.sin(pose[3])
    return np.stack([pose[0] + c * points[:, 0] - s * points[:, 1],
                     pose[1] + s * points[:, 0] + c * points[:, 1],
                     pose[2] + lift + points[:, 2]], axis=1)


def surface_gap(points):
    """Each point's distance to the nearest face of the room or the rock."""
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    room = np.min(np.abs(np.stack([x - ROOM[0], x - ROOM[1], y - ROOM[2], y - ROOM[3], z,
                                   z - ROOM[4]])), axis=0)
    inside = lambda v, lo, hi: np.maximum(np.maximum(lo - v, v - hi), 0)
    rock = np.sqrt(np.square(inside(x, ROCK[0], ROCK[1])) + np.square(inside(y, ROCK[2], ROCK[3]))
                   + np.square(inside(z, 0.0, ROCK[4])))
    return np.minimum(room, rock)


def check_drift(robot, client):
    from actionlib_msgs.msg import GoalStatus
    states = [send(client, goal_at(x, y), robot)[0] for x, y in ((3, 3), (-1, -3), (3, -3))]
    truth, odom = robot.base_in_map(), robot.pose("odom", "base_link")
    apart = math.hypot(truth[0] - odom[0], truth[1] - odom[1])
    Check.that(all(s == GoalStatus.SUCCEEDED for s in states) and apart > 0.02,
               "with ~pose_drift the goals succeed and odom -> base_link is %.3f m off the truth"
               % apart)
    state, _ = send(client, goal_at(11.5, 3.0), robot)
    pose = robot.base_in_map()
    gap = math.hypot(pose[0] - 11.5, pose[1] - 3.0)
    Check.that(state == GoalStatus.SUCCEEDED and pose[0] < ROOM[1] and gap < 3.0 + TOLERANCE,
               "with ~goal_tolerance 3 a goal 1.5 m beyond the wall succeeds on the nearest "
               "reachable floor, %.2f m from it" % gap)
    state, _ = send(client, goal_at(20.0, 0.0), robot)
    Check.that(state == GoalStatus.ABORTED, "a goal 10 m beyond the wall still aborts")
    count = len(robot.scan_stamps)
    robot.wait(lambda: len(robot.scan_stamps) > count + 1, 30)
    with robot.lock:
        msg = robot.scan
    stamp = msg.header.stamp.to_nsec()
    keys = [("map", "odom"), ("odom", "base_link")]
    by_stamp = robot.wait(lambda: all(k + (stamp,) in robot.history for k in keys), 10)
    with robot.lock:
        latest = dict(robot.tf)
        robot.tf.update({k: robot.history[k + (stamp,)] for k in keys if k + (stamp,) in robot.history})
        truth, odom = robot.base_in_map(), robot.pose("odom", "base_link")
        robot.tf.update(latest)
    points = cloud_xyz(msg)
    gap_truth = np.percentile(surface_gap(place(points, truth, 0.6)), 95)
    gap_odom = np.percentile(surface_gap(place(points, odom, 0.6)), 95)
    Check.that(by_stamp and gap_truth < 0.08 and gap_odom > gap_truth,
               "a scan placed by map -> os_sensor lies on the room (95th percentile %.3f m off "
               "it; by odom alone %.3f m)" % (gap_truth, gap_odom))


def check_bad_parameter(args, env, work):
    log = os.path.join(work, "bad.log")
    bad = start([args.robot, "__name:=bad_robot", "_speed:=-1"], env, log)
    Check.that(bad.wait(timeout=30) == 1, "bad parameter: the node exits with 1")
    with open(log) as f:
        Check.that("/bad_robot/speed = -1" in f.read(),
                   "bad parameter: the error names /bad_robot/speed and its value -1")


def run_robot(args, env, work, room, extra):
    return start([args.robot, "_world:=" + room, "_start:=[0.0, 0.0, 1.0]", "_rate_factor:=20",
                  "_scan_period:=0.5", "_threads:=1"] + extra, env,
                 os.path.join(work, "robot%d.log" % len(PROCESSES)))


def run(args, work, env):
    import actionlib
    import rospy
    from move_base_msgs.msg import MoveBaseAction
    if not Check.that(start_master(env, work), "roscore answers"):
        return
    check_bad_parameter(args, env, work)
    room = os.path.join(work, "room.ply")
    write_room(room)
    rospy.init_node("pcl_frontier_sim_robot_test", disable_signals=True)
    node = run_robot(args, env, work, room, [])
    robot = Robot()
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    if not Check.that(client.wait_for_server(rospy.Duration(30)), "the move_base server is up"):
        return
    check_clock_tf_scans(robot, 0.05, 0.5)
    check_rate(robot, 20.0)
    check_goals(robot, client)
    check_stall(robot, client)
    check_make_plan(robot)
    Check.that(node.poll() is None, "the robot still runs")
    os.killpg(node.pid, signal.SIGINT)
    node.wait(timeout=20)
    robot.tf.clear()
    drifting = run_robot(args, env, work, room, ["_pose_drift:=0.05", "_seed:=3",
                                                  "_goal_tolerance:=3.0"])
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    client.wait_for_server(rospy.Duration(30))
    robot.wait(lambda: ("map", "odom") in robot.tf, 30)
    check_drift(robot, client)
    Check.that(drifting.poll() is None, "the drifting robot still runs")
    os.killpg(drifting.pid, signal.SIGINT)
    drifting.wait(timeout=20)
    check_scan_on_arrival(args, env, work, room, robot)
    rospy.signal_shutdown("done")


def check_scan_on_arrival(args, env, work, room, robot):
    """With ~scan_on_arrival a reached goal brings one scan, apart from the scan period."""
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from move_base_msgs.msg import MoveBaseAction
    robot.tf.clear()
    with robot.lock:
        robot.scan_stamps.clear()
    node = run_robot(args, env, work, room, ["_scan_on_arrival:=true", "_scan_period:=1000"])
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    client.wait_for_server(rospy.Duration(30))
    # The first scan, at the start, maps the floor the goal needs (it may come before this
    # subscriber is connected: scans are not latched).
    robot.wait(lambda: ("map", "odom") in robot.tf, 30)
    robot.wait_sim(1.0)
    before = len(robot.scan_stamps)
    state, _ = send(client, goal_at(3.0, 0.0), robot)
    # The scan may reach this subscriber after the action's result does.
    robot.wait(lambda: len(robot.scan_stamps) > before, 10)
    robot.wait_sim(1.0)
    with robot.lock:
        stamps = list(robot.scan_stamps)
    Check.that(state == GoalStatus.SUCCEEDED and len(stamps) == before + 1,
               "~scan_on_arrival: a reached goal brings one scan (state %d; %d scans before, %d "
               "after, ~scan_period 1000 s)" % (state, before, len(stamps)))
    Check.that(node.poll() is None, "the robot with ~scan_on_arrival still runs")


def measure(args, work, env):
    """Explore the scenario with pcl_frontier_node's goals; simulated seconds per wall second."""
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from geometry_msgs.msg import PoseStamped
    from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
    if not start_master(env, work):
        return
    subprocess.run(["rosparam", "set", "/use_sim_time", "true"], env=env, check=True)
    start([args.node, "__name:=pcl_frontier"], env, os.path.join(work, "frontier.log"))
    node = start([args.robot, "_scenario:=" + args.measure, "_rate_factor:=0",
                  "_goal_tolerance:=2"], env, os.path.join(work, "robot.log"))

    def cpu():
        with open("/proc/%d/stat" % node.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    rospy.init_node("pcl_frontier_sim_robot_measure", disable_signals=True)
    robot = Robot()
    latest = {}
    rospy.Subscriber("/goal", PoseStamped, lambda m: latest.update(goal=m))
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    client.wait_for_server(rospy.Duration(60))
    robot.wait(lambda: len(robot.scan_stamps) > 0, 120)
    wall0, sim0, cpu0, scans0, goals = time.time(), robot.now(), cpu(), len(robot.scan_stamps), 0
    while time.time() - wall0 < args.seconds:
        if client.get_state() not in (GoalStatus.ACTIVE, GoalStatus.PENDING) and "goal" in latest:
            goal = MoveBaseGoal()
            goal.target_pose = latest.pop("goal")
            client.send_goal(goal)
            goals += 1
        time.sleep(0.05)
    wall, sim, used = time.time() - wall0, robot.now() - sim0, cpu() - cpu0
    scans = len(robot.scan_stamps) - scans0
    print("%s: %.1f simulated s in %.1f wall s: %.1fx real time; the robot used %.1f s of CPU "
          "(%.0f ms per scan, %.1f simulated s per CPU s); %d scans, %d goals sent" %
          (args.measure, sim, wall, sim / wall, used, 1000 * used / max(scans, 1),
           sim / max(used, 1e-9), scans, goals))
    rospy.signal_shutdown("done")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--robot", required=True, help="pcl_frontier_sim_robot")
    parser.add_argument("--measure", help="a scenario: measure the speed there instead")
    parser.add_argument("--node", help="pcl_frontier_node (with --measure)")
    parser.add_argument("--seconds", type=float, default=120.0, help="wall time (--measure)")
    args = parser.parse_args()

    work = tempfile.mkdtemp(prefix="pcl_frontier_sim_robot_test_")
    env = private_ros_env(work)
    try:
        (measure if args.measure else run)(args, work, env)
    finally:
        rc = finish(work)
    return rc


if __name__ == "__main__":
    sys.exit(main())
