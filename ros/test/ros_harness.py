# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
"""What the ROS tests share: the processes they start and stop, a free loopback port, a private
master, and the ok/FAIL lines they report with."""

import os
import shutil
import signal
import socket
import subprocess
import time

PROCESSES = []


def start(command, env, log_path):
    """Starts command in a session of its own, its output in log_path; stop_all() stops it."""
    log = open(log_path, "w")
    process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                               start_new_session=True)
    PROCESSES.append((process, log))
    return process


def stop_all(timeout=10):
    """Stops every process start() started, the last first: SIGINT, then SIGKILL after timeout
    seconds."""
    for process, log in reversed(PROCESSES):
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()
        log.close()
    del PROCESSES[:]


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(predicate, timeout, period=0.02):
    """True once predicate() is, checked every period seconds for timeout seconds."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return True
        time.sleep(period)
    return predicate()


def start_master(env, work, caller="/pcl_frontier_test", timeout=30.0):
    """Starts roscore on env's ROS_MASTER_URI port (its log in work); True once it answers."""
    import rosgraph
    start(["roscore", "-p", str(env["ROS_MASTER_URI"].rsplit(":", 1)[1])], env,
          os.path.join(work, "roscore.log"))
    master = rosgraph.Master(caller, master_uri=env["ROS_MASTER_URI"])

    def alive():
        try:
            master.getPid()
            return True
        except Exception:
            return False
    return wait_until(alive, timeout, 0.2)


class Check:
    """Prints one ok or FAIL line per check and counts the failures."""
    failures = 0

    @staticmethod
    def that(condition, message):
        print(("ok    " if condition else "FAIL  ") + message, flush=True)
        if not condition:
            Check.failures += 1
        return condition


def private_ros_env(work, extra=None):
    """The environment of a private master on a free loopback port, its ROS_HOME and logs in
    work; also set in os.environ, for rospy in this process."""
    env = dict(os.environ)
    env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % free_port(),
                "ROS_HOSTNAME": "127.0.0.1", "ROS_HOME": os.path.join(work, "ros_home"),
                "ROS_LOG_DIR": os.path.join(work, "ros_log")})
    env.update(extra or {})
    env.pop("ROS_IP", None)
    os.environ.update({k: env[k] for k in ("ROS_MASTER_URI", "ROS_HOSTNAME", "ROS_HOME",
                                           "ROS_LOG_DIR")})
    return env


def finish(work, stop_timeout=10):
    """Stops every process, removes the work folder (kept and named when the environment sets
    KEEP), prints the failure count and returns the exit code."""
    stop_all(timeout=stop_timeout)
    if os.environ.get("KEEP"):
        print("kept", work)
    else:
        shutil.rmtree(work, ignore_errors=True)
    print("%d failed checks" % Check.failures)
    return 1 if Check.failures else 0
