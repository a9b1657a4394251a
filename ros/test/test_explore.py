#!/usr/bin/python3
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""pcl_frontier_explore and the latched outputs of pcl_frontier_node against a real roscore.

Starts roscore on a free loopback port (ROS_MASTER_URI, ROS_HOME and ROS_LOG_DIR set for this
test only, in a temporary folder), pcl_frontier_node in namespace e with ~input:=map, fed a map of
two open tubes (each open end is one goal, so the goals are known: four, one per tube end), and
pcl_frontier_explore in e. This process plays the robot: a scripted move_base action server
(actionlib's SimpleActionServer, /e/move_base) that aborts, stalls (accepts and never moves) or
drives the robot, as each step says, and the robot's tf map -> base_link. It checks:
(e) a subscriber that connects after the last map still receives the latest frontiers, goals,
    goal and goal_markers (latched), and they belong to the last map;
(b) a goal whose action aborts is blacklisted (it leaves the node's goals) and the next goal is
    sent within one planning period;
(c) a robot that does not move has its goal blacklisted after progress_timeout (not before, and
    within one planning period after), and the next goal is sent;
    a robot that moves towards its goal keeps it past progress_timeout;
(d) ~stop cancels the active goal and no goal is sent while stopped; ~start sends one within a
    planning period;
a goal reached max_visits (2) times whose frontier stays (the map is static) is given up at the
next plan; once every goal is reached or blacklisted, the node says exploration_done and the
client logs that exploration is done and sends nothing more; after both ~clear_blacklist,
~start resumes.
Then, with a scripted goals list in namespace s (a second client, on simulated time from a
/clock this process publishes): a best goal better than the current one by less than
~goal_switch_margin does not replace it, one better by more does within a planning period;
progress_timeout counts simulated seconds; the given-up goal goes out on blacklist_point, and
again when the node lists it alone after that (a blacklist_point the node did not get);
exploration_done cancels the active goal.
With ~ranking nearest (namespace n, a scripted node and a scripted make_plan): the goal with the
shortest planned path is sent, not the node's best nor the nearest in a straight line; a goal
whose plan is empty waits while another has a path; the current goal is kept while it is listed,
and the shortest path's goal is sent once it leaves; a goal without a path that is the only one
left is held back (neither given up nor sent), is sent once make_plan finds a path to it (the map
changed), and is given up only after the robot has had no goal for progress_timeout. Every
process it started is stopped at the end, also on failure.
"""
import math
import os
import shutil
import sys
import tempfile
import threading
import time

import numpy as np

from ros_harness import (Check, private_ros_env, start, start_master, stop_all,  # noqa: E402
                         wait_until)

PLANNER_FREQUENCY = 2.0  # Hz: one planning period is 0.5 s
PROGRESS_TIMEOUT = 2.0  # s
BLACKLIST_RADIUS = 1.0  # m, the node's and the client's default


def tube(y, x0=2.0, x1=8.0, radius=1.5, spacing=0.05):
    """An open tube along x at height 0 and lateral offset y, its wall sampled at spacing."""
    angles = np.arange(0.0, 2.0 * math.pi, spacing / radius)
    xs = np.arange(x0, x1 + 1e-9, spacing)
    a, x = np.meshgrid(angles, xs)
    return np.stack([x.ravel(), y + radius * np.cos(a.ravel()), radius * np.sin(a.ravel())],
                    axis=1).astype(np.float32)


def cloud_message(points, stamp):
    from sensor_msgs.msg import PointCloud2, PointField
    msg = PointCloud2()
    msg.header.frame_id = "map"
    msg.header.stamp = stamp
    msg.height, msg.width = 1, len(points)
    msg.fields = [PointField(name, 4 * i, PointField.FLOAT32, 1) for i, name in enumerate("xyz")]
    msg.point_step, msg.row_step, msg.is_dense = 12, 12 * len(points), True
    msg.data = points.tobytes()
    return msg


class Robot:
    """The robot's pose (map -> base_link on /tf at 20 Hz) and a scripted move_base server.

    Each new goal takes the next behaviour of `script` ("stall" once it is empty):
    abort: aborted at once; stall: accepted, the robot never moves; move SPEED: the robot drives
    straight to the goal at SPEED m/s and the goal succeeds there."""

    def __init__(self, action_name, frame="base_link"):
        import actionlib
        import rospy
        from move_base_msgs.msg import MoveBaseAction
        from tf2_msgs.msg import TFMessage
        self.lock = threading.Condition()
        self.position = np.zeros(3)
        self.frame = frame
        self.script = []
        self.goals = []  # (receipt time, position, behaviour, the goal's stamp)
        self.ends = []  # (time, goal number, how it ended: aborted, succeeded, cancelled, replaced)
        self.tf = rospy.Publisher("/tf", TFMessage, queue_size=10)
        # When each goal reached the action's goal topic: the server's execute thread takes a
        # new goal up to 0.1 s later.
        from move_base_msgs.msg import MoveBaseActionGoal
        self.arrivals = []
        self.arrivals_subscriber = rospy.Subscriber(action_name + "/goal", MoveBaseActionGoal,
                                                    self.arrived)
        self.running = True
        self.tf_thread = threading.Thread(target=self.publish_tf, daemon=True)
        self.tf_thread.start()
        self.server = actionlib.SimpleActionServer(action_name, MoveBaseAction,
                                                   execute_cb=self.execute, auto_start=False)
        self.server.start()

    def arrived(self, msg):
        p = msg.goal.target_pose.pose.position
        with self.lock:
            self.arrivals.append((time.time(), np.array([p.x, p.y, p.z])))

    def sent_time(self, n):
        """When goal n (1-based) reached the goal topic (its execution start if not seen)."""
        with self.lock:
            start, target = self.goals[n - 1][:2]
            times = [t for t, p in self.arrivals if t <= start and np.allclose(p, target)]
            return times[-1] if times else start

    def publish_tf(self):
        import rospy
        from geometry_msgs.msg import TransformStamped
        from tf2_msgs.msg import TFMessage
        while self.running and not rospy.is_shutdown():
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id, t.child_frame_id = "map", self.frame
            with self.lock:
                t.transform.translation.x, t.transform.translation.y, \
                    t.transform.translation.z = self.position.tolist()
            t.transform.rotation.w = 1.0
            self.tf.publish(TFMessage([t]))
            time.sleep(0.05)

    def end(self, number, how):
        with self.lock:
            self.ends.append((time.time(), number, how))
            self.lock.notify_all()

    def execute(self, goal):
        p = goal.target_pose.pose.position
        target = np.array([p.x, p.y, p.z])
        with self.lock:
            behaviour = self.script.pop(0) if self.script else "stall"
            self.goals.append((time.time(), target, behaviour, goal.target_pose.header.stamp))
            number = len(self.goals)
            self.lock.notify_all()
        if behaviour == "abort":
            self.server.set_aborted()
            self.end(number, "aborted")
            return
        speed = float(behaviour.split()[1]) if behaviour.startswith("move") else 0.0
        while self.running:
            if self.server.is_preempt_requested():
                how = "replaced" if self.server.is_new_goal_available() else "cancelled"
                self.server.set_preempted()
                self.end(number, how)
                return
            with self.lock:
                gap = target - self.position
                step = min(np.linalg.norm(gap), speed * 0.05)
                if speed > 0 and np.linalg.norm(gap) > 1e-6:
                    self.position = self.position + gap / np.linalg.norm(gap) * step
                arrived = speed > 0 and np.linalg.norm(target - self.position) < 1e-3
            if arrived:
                self.server.set_succeeded()
                self.end(number, "succeeded")
                return
            time.sleep(0.05)

    def wait_goals(self, n, timeout):
        deadline = time.time() + timeout
        with self.lock:
            while len(self.goals) < n:
                left = deadline - time.time()
                if left <= 0:
                    return False
                self.lock.wait(left)
            return True

    def ended(self, number):
        with self.lock:
            return next((e for e in self.ends if e[1] == number), None)


class Latest:
    """The latest message of each of the node's outputs, subscribed when created."""

    def __init__(self, names):
        import rospy
        from geometry_msgs.msg import PoseArray, PoseStamped
        from sensor_msgs.msg import PointCloud2
        from std_msgs.msg import Bool
        from visualization_msgs.msg import MarkerArray
        kinds = {"frontiers": PointCloud2, "goals": PoseArray, "goal": PoseStamped,
                 "goal_markers": MarkerArray, "exploration_done": Bool}
        self.lock = threading.Lock()
        self.latest, self.count = {}, {}
        self.subscribers = [rospy.Subscriber("/e/" + name, kinds[name], self.callback, name)
                            for name in names]

    def callback(self, msg, name):
        with self.lock:
            self.latest[name] = msg
            self.count[name] = self.count.get(name, 0) + 1

    def get(self, name):
        with self.lock:
            return self.latest.get(name)

    def n(self, name):
        with self.lock:
            return self.count.get(name, 0)


def positions(goals_msg):
    return [np.array([p.position.x, p.position.y, p.position.z]) for p in goals_msg.poses]


def check_latched(map_publisher):
    """(e): two maps, then subscribers that connect after the last one."""
    import rospy
    done = Latest(["exploration_done"])
    Check.that(wait_until(lambda: map_publisher.get_num_connections() >= 1, 20.0),
               "pcl_frontier_node subscribed /e/map_cloud_in")
    one = tube(0.0)
    two = np.vstack([one, tube(10.0)])
    stamps = []
    for k, points in enumerate((one, two)):
        stamps.append(rospy.Time.now())
        map_publisher.publish(cloud_message(points, stamps[-1]))
        Check.that(wait_until(lambda: done.n("exploration_done") >= k + 1, 30.0),
                   "map %d (%d points) answered on exploration_done" % (k + 1, len(points)))
    time.sleep(0.5)
    late = Latest(["frontiers", "goals", "goal", "goal_markers"])
    got = wait_until(lambda: all(late.get(n) is not None for n in
                                 ("frontiers", "goals", "goal", "goal_markers")), 5.0)
    Check.that(got, "a late subscriber gets frontiers, goals, goal and goal_markers "
               "without a new input (latched)")
    if not got:
        return None
    Check.that(all(late.get(n).header.stamp == stamps[1] for n in ("frontiers", "goals", "goal")),
               "the late messages are those of the last map (its stamp)")
    goals = positions(late.get("goals"))
    ends = [np.array(e) for e in ((1.0, 0.0, 0.0), (9.0, 0.0, 0.0), (1.0, 10.0, 0.0),
                                  (9.0, 10.0, 0.0))]
    near = [min(np.linalg.norm(g - e) for g in goals) for e in ends]
    Check.that(len(goals) == 4 and max(near) < 0.5,
               "the last map's four goals, one 1 m beyond each tube end (%d goals, farthest "
               "%.2f m from its end)" % (len(goals), max(near) if near else -1))
    Check.that(late.get("goal").pose == late.get("goals").poses[0],
               "the latched goal is the first of the latched goals")
    clusters = [m for m in late.get("goal_markers").markers if m.ns == "clusters"]
    Check.that(len(clusters) == len(goals) and late.get("frontiers").width > 0,
               "the latched markers hold one cluster per goal, the frontiers %d points"
               % late.get("frontiers").width)
    return late


def in_goals(late, point):
    return any(np.linalg.norm(g - point) < 1e-3 for g in positions(late.get("goals")))


def check_abort(robot, late, best):
    """(b): the first goal aborts; the next one comes within a planning period."""
    if not Check.that(robot.wait_goals(2, 20.0), "the client sent a goal, then a second one"):
        return
    _, first, behaviour, _ = robot.goals[0]
    aborted = robot.ended(1)
    second_time, second = robot.sent_time(2), robot.goals[1][1]
    Check.that(behaviour == "abort" and aborted is not None and aborted[2] == "aborted",
               "move_base aborted the first goal (%.2f, %.2f, %.2f)" % tuple(first))
    Check.that(np.linalg.norm(first - best) < 1e-3,
               "the first goal sent is the node's best")
    Check.that(second_time - aborted[0] <= 1.0 / PLANNER_FREQUENCY,
               "the next goal was sent %.3f s after the abort (one planning period: %.1f s)"
               % (second_time - aborted[0], 1.0 / PLANNER_FREQUENCY))
    Check.that(np.linalg.norm(second - first) > BLACKLIST_RADIUS,
               "the next goal is outside the aborted one's blacklisted place")
    Check.that(wait_until(lambda: not in_goals(late, first), 3.0),
               "the aborted goal is gone from the node's goals (blacklist_point)")


def check_stall(robot, late):
    """(c): the second goal stalls (the robot does not move)."""
    sent, stalled = robot.sent_time(2), robot.goals[1][1]
    if not Check.that(robot.wait_goals(3, PROGRESS_TIMEOUT + 10.0),
                      "a third goal after the stalled one"):
        return
    third_time, third = robot.sent_time(3), robot.goals[2][1]
    waited = third_time - sent
    Check.that(PROGRESS_TIMEOUT <= waited <= PROGRESS_TIMEOUT + 1.0 / PLANNER_FREQUENCY + 0.3,
               "the stalled goal was given up %.2f s after it was sent (progress_timeout %.1f s, "
               "planning period %.1f s)" % (waited, PROGRESS_TIMEOUT, 1.0 / PLANNER_FREQUENCY))
    end = robot.ended(2)
    Check.that(end is not None and end[2] in ("cancelled", "replaced"),
               "move_base's stalled goal was %s" % (end[2] if end else "never ended"))
    Check.that(wait_until(lambda: not in_goals(late, stalled), 3.0),
               "the stalled goal is gone from the node's goals")
    Check.that(np.linalg.norm(third - stalled) > BLACKLIST_RADIUS,
               "the third goal is outside the stalled one's blacklisted place")


def call(service):
    import rospy
    from std_srvs.srv import Trigger
    rospy.wait_for_service(service, timeout=10)
    return rospy.ServiceProxy(service, Trigger)()


def check_progress_and_stop(robot):
    """A moving robot keeps its goal past progress_timeout; (d) ~stop and ~start."""
    time.sleep(PROGRESS_TIMEOUT + 1.5)
    Check.that(len(robot.goals) == 3 and robot.ended(3) is None,
               "a robot that moves towards its goal (0.2 m/s) keeps it for %.1f s > "
               "progress_timeout" % (PROGRESS_TIMEOUT + 1.5))
    stopped = time.time()
    response = call("/e/pcl_frontier_explore/stop")
    Check.that(response.success, "~stop: %s" % response.message)
    Check.that(wait_until(lambda: robot.ended(3) is not None, 2.0) and
               robot.ended(3)[2] == "cancelled",
               "~stop cancelled the active goal (%.2f s later)"
               % ((robot.ended(3)[0] - stopped) if robot.ended(3) else -1))
    time.sleep(4.0 / PLANNER_FREQUENCY)
    Check.that(len(robot.goals) == 3, "no goal sent while stopped (%.1f s, %d planning periods)"
               % (4.0 / PLANNER_FREQUENCY, 4))
    started = time.time()
    response = call("/e/pcl_frontier_explore/start")
    Check.that(response.success, "~start: %s" % response.message)
    Check.that(robot.wait_goals(4, 1.0 / PLANNER_FREQUENCY) and
               robot.sent_time(4) - started <= 1.0 / PLANNER_FREQUENCY,
               "~start sent a goal within a planning period (%.3f s after the call)"
               % ((robot.sent_time(4) - started) if len(robot.goals) > 3 else -1))


def check_done(robot, late, client_log, goals_before):
    """On a static map a reached goal's frontier stays: the goal is sent again, and reached
    max_visits (2) times it is given up at the next plan. When none is left the node says
    exploration_done and the client stops."""
    done = Latest(["exploration_done"])
    ok = wait_until(lambda: done.get("exploration_done") is not None and
                    done.get("exploration_done").data, 10.0)
    Check.that(ok, "exploration_done true once every goal is reached or blacklisted")
    Check.that(wait_until(lambda: "exploration done" in open(client_log).read(), 3.0),
               "the client logs that exploration is done")
    n = len(robot.goals)
    time.sleep(3.0 / PLANNER_FREQUENCY)
    Check.that(len(robot.goals) == n, "no goal after exploration is done (%d sent; the node had "
               "%d goals)" % (n, goals_before))
    # Goals 4 to 7: the two goals left, each reached twice, then the next one.
    last = [robot.goals[k][1] for k in range(3, n)]
    twice = (n == 7 and np.allclose(last[0], last[1]) and np.allclose(last[2], last[3]) and
             not np.allclose(last[1], last[2]) and
             all(robot.ended(k) is not None and robot.ended(k)[2] == "succeeded"
                 for k in range(4, 8)))
    Check.that(twice, "each goal left was reached max_visits = 2 times, then given up")
    if twice:
        gap = robot.sent_time(6) - robot.ended(5)[0]
        Check.that(gap <= 1.0 / PLANNER_FREQUENCY + 0.3,
                   "the next goal went out %.2f s after the second visit (within a planning "
                   "period, not after progress_timeout)" % gap)
    Check.that(len(late.get("goals").poses) == 0, "the node's goals are empty")
    # Retry the given-up places: clear both blacklists; the client waits for ~start.
    Check.that(call("/e/pcl_frontier/clear_blacklist").success and
               call("/e/pcl_frontier_explore/clear_blacklist").success,
               "the node's and the client's ~clear_blacklist")
    Check.that(wait_until(lambda: len(late.get("goals").poses) == goals_before, 3.0),
               "the node's goals are back")
    time.sleep(2.0 / PLANNER_FREQUENCY)
    Check.that(len(robot.goals) == n, "no goal before ~start")
    started = time.time()
    call("/e/pcl_frontier_explore/start")
    Check.that(robot.wait_goals(n + 1, 1.0 / PLANNER_FREQUENCY) and
               robot.sent_time(n + 1) - started <= 1.0 / PLANNER_FREQUENCY,
               "~start after exploration was done sends a goal again")
    call("/e/pcl_frontier_explore/stop")


class Clock:
    """Simulated time on /clock, advancing `rate` simulated seconds per wall second."""

    def __init__(self, start):
        import rospy
        from rosgraph_msgs.msg import Clock as ClockMsg
        self.publisher = rospy.Publisher("/clock", ClockMsg, queue_size=10)
        self.now, self.rate, self.running = start, 1.0, True
        self.lock = threading.Lock()
        threading.Thread(target=self.loop, daemon=True).start()

    def loop(self):
        import rospy
        from rosgraph_msgs.msg import Clock as ClockMsg
        while self.running:
            with self.lock:
                self.now += 0.01 * self.rate
                msg = ClockMsg(clock=rospy.Time.from_sec(self.now))
            self.publisher.publish(msg)
            time.sleep(0.01)

    def set_rate(self, rate):
        with self.lock:
            self.rate = rate


class ScriptedGoals:
    """A scripted pcl_frontier_node in namespace ns: goals, goal_markers (the clusters' sizes, as
    the node publishes them) and exploration_done, latched."""

    def __init__(self, ns="s"):
        import rospy
        from geometry_msgs.msg import PoseArray
        from std_msgs.msg import Bool
        from visualization_msgs.msg import MarkerArray
        self.goals = rospy.Publisher("/%s/goals" % ns, PoseArray, queue_size=1, latch=True)
        self.markers = rospy.Publisher("/%s/goal_markers" % ns, MarkerArray, queue_size=1,
                                       latch=True)
        self.done = rospy.Publisher("/%s/exploration_done" % ns, Bool, queue_size=1, latch=True)

    def publish(self, goals):
        """goals: (x, y, z, size) best first."""
        import rospy
        from geometry_msgs.msg import Point, Pose, PoseArray
        from visualization_msgs.msg import Marker, MarkerArray
        poses = PoseArray()
        poses.header.frame_id, poses.header.stamp = "map", rospy.Time.now()
        markers = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
        for k, (x, y, z, size) in enumerate(goals):
            pose = Pose()
            pose.position.x, pose.position.y, pose.position.z = x, y, z
            pose.orientation.w = 1.0
            poses.poses.append(pose)
            markers.markers.append(Marker(ns="goals", id=k, type=Marker.ARROW, pose=pose))
            markers.markers.append(Marker(ns="clusters", id=k, type=Marker.POINTS,
                                          points=[Point(x, y, z)] * size))
        self.markers.publish(markers)
        self.goals.publish(poses)


def check_margin_and_sim_time(env, work):
    """A scripted goals list: a better goal replaces the current one only beyond
    goal_switch_margin; progress_timeout counts simulated time; exploration_done stops."""
    import rospy
    from geometry_msgs.msg import PointStamped
    rospy.set_param("/use_sim_time", True)
    clock = Clock(100.0)
    robot = Robot("/s/move_base", "s_base_link")
    scripted = ScriptedGoals()
    blacklisted = []
    rospy.Subscriber("/s/blacklist_point", PointStamped, lambda m: blacklisted.append(m))
    timeout = 20.0  # simulated seconds
    client_log = os.path.join(work, "explore_s.log")
    start([ARGS.explore, "__ns:=s", "_planner_frequency:=%g" % PLANNER_FREQUENCY,
           "_progress_timeout:=%g" % timeout, "_robot_base_frame:=s_base_link"], env, client_log)
    period = 1.0 / PLANNER_FREQUENCY
    a, b = (5.0, 0.0, 0.0), (0.0, 7.0, 0.0)
    scripted.publish([a + (50,)])
    if not Check.that(robot.wait_goals(1, 20.0), "scripted goals: the client sent the goal A"):
        return
    # From the robot at the origin: A's utility 50 - 5 = 45, B's 58 - 7 = 51 (+6) or 70 - 7 = 63
    # (+18); the default margin is 10 points.
    scripted.publish([b + (58,), a + (50,)])
    time.sleep(3 * period)
    Check.that(len(robot.goals) == 1, "a best goal better by 6 points (margin 10) does not "
               "replace the current one (%d goals sent in %d periods)" % (len(robot.goals), 3))
    published = time.time()
    scripted.publish([b + (70,), a + (50,)])
    Check.that(robot.wait_goals(2, period + 0.5) and
               robot.sent_time(2) - published <= period + 0.3 and
               np.linalg.norm(robot.goals[1][1] - np.array(b)) < 1e-6,
               "a best goal better by 18 points replaces it within a planning period (%.2f s)"
               % ((robot.sent_time(2) - published) if len(robot.goals) > 1 else -1))
    if len(robot.goals) < 2:
        return
    clock.set_rate(10.0)
    got = robot.wait_goals(3, 2.0 * timeout / 10.0 + 2.0)
    if Check.that(got, "the stalled goal B was given up with the clock at 10x"):
        sim_gap = (robot.goals[2][3] - robot.goals[1][3]).to_sec()
        wall_gap = robot.goals[2][0] - robot.goals[1][0]
        Check.that(timeout <= sim_gap <= timeout + period + 1.0 and wall_gap < timeout / 2.0,
                   "progress_timeout counts simulated time: B given up after %.2f simulated s "
                   "(%.2f wall s; progress_timeout %.0f s)" % (sim_gap, wall_gap, timeout))
        Check.that(len(blacklisted) == 1 and blacklisted[0].header.frame_id == "map" and
                   (blacklisted[0].point.x, blacklisted[0].point.y) == b[:2],
                   "B was published on blacklist_point, in frame map")
        # The node did not get it (a lost blacklist_point) and lists B alone: without a second
        # blacklist_point it would never say done, and the client would wait for ever.
        scripted.publish([b + (70,)])
        Check.that(wait_until(lambda: len(blacklisted) == 2, 2 * period) and
                   (blacklisted[1].point.x, blacklisted[1].point.y) == b[:2] and
                   len(robot.goals) == 3,
                   "B, given up and then the node's only goal, goes out on blacklist_point "
                   "again (%d messages) and is not sent" % len(blacklisted))
    from std_msgs.msg import Bool
    scripted.done.publish(Bool(data=True))
    Check.that(wait_until(lambda: robot.ended(3) is not None, 3.0) and
               robot.ended(3)[2] == "cancelled" and
               wait_until(lambda: "exploration done" in open(client_log).read(), 3.0),
               "exploration_done cancels the active goal, and the client logs it")
    clock.running = False
    robot.running = False


def check_nearest(env, work):
    """~ranking nearest with a scripted node and a scripted make_plan in namespace n: the goal
    with the shortest planned path is sent, not the node's best nor the nearest in a straight
    line; a goal without a plan waits, is sent once it has one and is given up only after
    progress_timeout without a goal; the current goal is kept when a nearer one comes."""
    import rospy
    from geometry_msgs.msg import PointStamped, PoseStamped
    from nav_msgs.msg import Path
    from nav_msgs.srv import GetPlan, GetPlanResponse
    clock = Clock(300.0)
    robot = Robot("/n/move_base", "n_base_link")
    scripted = ScriptedGoals("n")
    blacklisted, requests = [], []
    rospy.Subscriber("/n/blacklist_point", PointStamped, lambda m: blacklisted.append(m))
    # From the robot at the origin: A lies 2 m away behind a wall (16 m by its path), B 5 m away
    # (5 m), C 1.4 m away (no path), D 0.5 m away (0.5 m).
    a, b, c, d = (2.0, 0.0, 0.0), (0.0, 5.0, 0.0), (1.0, 1.0, 0.0), (-0.5, 0.0, 0.0)
    paths = {a[:2]: [(0, 0), (0, -3), (6, -3), (6, 0), (2, 0)], b[:2]: [(0, 0), (0, 5)],
             c[:2]: [], d[:2]: [(0, 0), (-0.5, 0)]}

    def make_plan(request):
        g = request.goal.pose.position
        requests.append(request)
        plan = Path(header=request.goal.header)
        for x, y in paths.get((round(g.x, 3), round(g.y, 3)), []):
            pose = PoseStamped(header=request.goal.header)
            pose.pose.position.x, pose.pose.position.y, pose.pose.orientation.w = x, y, 1.0
            plan.poses.append(pose)
        return GetPlanResponse(plan=plan)
    service = rospy.Service("/n/move_base/make_plan", GetPlan, make_plan)
    start([ARGS.explore, "__ns:=n", "_planner_frequency:=%g" % PLANNER_FREQUENCY,
           "_ranking:=nearest", "_robot_base_frame:=n_base_link"], env,
          os.path.join(work, "explore_n.log"))
    scripted.publish([a + (50,), c + (40,), b + (10,)])  # the node's order: A first
    sent = robot.wait_goals(1, 20.0)
    Check.that(sent and np.allclose(robot.goals[0][1], b),
               "~ranking nearest sends B, the shortest planned path (5 m), not A (the node's "
               "best, 2 m away, 16 m by its path) nor C (the nearest, without a path)")
    Check.that(not blacklisted, "C, whose plan is empty, waits while B has a path (not given up)")
    Check.that(requests and all(abs(r.tolerance - 2.0) < 1e-6 and r.start.header.frame_id ==
                                "map" and r.start.pose.position.x == 0.0 for r in requests),
               "make_plan is asked from the robot in map with the tolerance ~goal_search_radius "
               "(2 m; %d requests)" % len(requests))
    scripted.publish([d + (20,), a + (50,), b + (10,)])
    time.sleep(3.0 / PLANNER_FREQUENCY)
    Check.that(len(robot.goals) == 1, "B is kept while it is listed, also when D's path (0.5 m) "
               "is shorter (%d goals sent in 3 periods)" % len(robot.goals))
    scripted.publish([d + (20,), a + (50,)])
    Check.that(robot.wait_goals(2, 2.0 / PLANNER_FREQUENCY) and
               np.allclose(robot.goals[1][1], d),
               "once B has left the list, D, the shortest path, is sent within a planning period")
    # D stalls and is given up after progress_timeout (30 s); C, without a path, is left alone.
    scripted.publish([c + (40,)])
    clock.set_rate(20.0)
    Check.that(wait_until(lambda: len(blacklisted) == 1, 40.0 / 20.0) and
               (blacklisted[0].point.x, blacklisted[0].point.y) == d[:2],
               "D, stalled, is given up after progress_timeout")
    clock.set_rate(1.0)
    time.sleep(4.0 / PLANNER_FREQUENCY)
    Check.that(len(blacklisted) == 1 and len(robot.goals) == 2,
               "C, the only goal and without a path, is held back: neither given up nor sent "
               "in 4 planning periods (%d given up, %d sent)" % (len(blacklisted),
                                                                 len(robot.goals)))
    # A new scan opens the way to C: the goal held back is sent, as the in-process loop does.
    paths[c[:2]] = [(0, 0), (1, 1)]
    robot.script = ["abort"]
    scripted.publish([c + (41,)])
    Check.that(robot.wait_goals(3, 3.0 / PLANNER_FREQUENCY) and
               np.allclose(robot.goals[2][1], c),
               "once make_plan has a path to C (the map changed), C is sent within a planning "
               "period")
    def given_up(place):
        return any((m.point.x, m.point.y) == place[:2] for m in blacklisted)
    Check.that(wait_until(lambda: given_up(c), 2.0 / PLANNER_FREQUENCY),
               "C, aborted by move_base, is given up (as explore_lite)")
    # E never gets a path and the robot stands: E is given up after progress_timeout, not before.
    e = (0.0, -2.0, 0.0)
    with clock.lock:
        held_from = clock.now
    scripted.publish([e + (30,)])
    clock.set_rate(20.0)
    Check.that(wait_until(lambda: given_up(e), 60.0 / 20.0),
               "E, without a path while the robot has no goal, is given up on blacklist_point")
    with clock.lock:
        gap = clock.now - held_from
    Check.that(30.0 <= gap <= 36.0 and len(robot.goals) == 3,
               "E was given up %.1f simulated s after it was held back (progress_timeout 30 s, "
               "within a few planning periods after), and never sent" % gap)
    clock.set_rate(1.0)
    call("/n/pcl_frontier_explore/stop")
    service.shutdown()
    clock.running = False
    robot.running = False


def run(env, work):
    if not Check.that(start_master(env, work), "roscore is up"):
        return
    import rospy
    from sensor_msgs.msg import PointCloud2
    node = start([ARGS.node, "__ns:=e", "_input:=map"], env, os.path.join(work, "node.log"))
    rospy.init_node("pcl_frontier_explore_test", disable_signals=True)
    robot = Robot("/e/move_base")
    map_publisher = rospy.Publisher("/e/map_cloud_in", PointCloud2, queue_size=2)
    late = check_latched(map_publisher)
    if late is None:
        return
    goals_before = len(late.get("goals").poses)
    best = positions(late.get("goals"))[0]
    robot.script = ["abort", "stall", "move 0.2", "move 20", "move 20", "move 20", "move 20"]
    client_log = os.path.join(work, "explore.log")
    client = start([ARGS.explore, "__ns:=e", "_planner_frequency:=%g" % PLANNER_FREQUENCY,
                    "_progress_timeout:=%g" % PROGRESS_TIMEOUT, "_visualize:=true"], env,
                   client_log)
    check_abort(robot, late, best)
    check_stall(robot, late)
    check_progress_and_stop(robot)
    check_done(robot, late, client_log, goals_before)
    Check.that(node.poll() is None and client.poll() is None,
               "pcl_frontier_node and pcl_frontier_explore still running")
    robot.running = False
    check_margin_and_sim_time(env, work)
    check_nearest(env, work)
    rospy.signal_shutdown("done")


def main():
    work = tempfile.mkdtemp(prefix="pcl_frontier_explore_test_")
    env = private_ros_env(work, {"ROSCONSOLE_STDOUT_LINE_BUFFERED": "1"})
    try:
        run(env, work)
    finally:
        stop_all()
        if Check.failures or os.environ.get("PCL_FRONTIER_TEST_LOGS"):
            for name in ("node.log", "explore.log", "explore_s.log"):
                path = os.path.join(work, name)
                if os.path.exists(path):
                    print("---- %s\n%s" % (name, open(path).read()))
        shutil.rmtree(work, ignore_errors=True)
    print("%d failed checks" % Check.failures)
    return 1 if Check.failures else 0


if __name__ == "__main__":
    import argparse
    parser = argparse.ArgumentParser()
    parser.add_argument("--node", required=True, help="pcl_frontier_node")
    parser.add_argument("--explore", required=True, help="pcl_frontier_explore")
    ARGS = parser.parse_args()
    sys.exit(main())
