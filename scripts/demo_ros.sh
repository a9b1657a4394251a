#!/usr/bin/env bash
# pcl_frontier: exploration frontiers on sparse point-cloud maps.
# SPDX-License-Identifier: BSD-3-Clause
#
# The whole exploration loop in ROS, headless: roscore on a free loopback port, then
# sim_exploration.launch (the sim robot, pcl_frontier_node, pcl_frontier_explore; rviz:=false)
# for a given simulated time or until exploration_done. Writes the robot's coverage against
# distance to DIR/coverage.csv and DIR/coverage.png (doc/ros.md, "The whole loop in ROS").
#
#   scripts/demo_ros.sh [--scenario W] [--seconds S] [--out DIR] [--seed N] [--rate-factor F]
#                       [--build DIR] [name:=value ...]
#
# A name:=value goes to the launch as it is (for example scan_on_arrival:=false).
# Every process it starts is stopped at the end, also on failure or Ctrl-C. Exits non-zero with
# one line saying why on failure.
set -u

scenario=tunnel
seconds=900
out=demo_ros
seed=1
rate_factor=10
build=build
launch_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --rate-factor) rate_factor=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    -h|--help) sed -n '4,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *:=*) launch_args+=("$1"); shift ;;
    *) echo "demo_ros.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

die() {
  echo "demo_ros.sh: $*" >&2
  exit 1
}

python=/usr/bin/python3
prefix=$(cd "$build/ros" 2>/dev/null && pwd) ||
  die "no ROS build in $build/ros (configure and build with Debian's ROS first)"
for program in pcl_frontier_sim_robot pcl_frontier_node pcl_frontier_explore; do
  [ -x "$prefix/lib/pcl_frontier/$program" ] || die "$prefix/lib/pcl_frontier/$program is not built"
done
command -v roscore > /dev/null && command -v roslaunch > /dev/null ||
  die "roscore and roslaunch are not installed (scripts/install_deps.sh)"
mkdir -p "$out" || die "cannot create the output folder $out"
out=$(cd "$out" && pwd)

port=$($python -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])')
work=$(mktemp -d /tmp/pcl_frontier_demo_ros.XXXXXX)
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 ROS_HOME=$work/home
export ROS_LOG_DIR=$work/log ROS_PACKAGE_PATH=$prefix/share CMAKE_PREFIX_PATH=$prefix
unset ROS_IP

pids=()
cleanup() {
  local pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    kill -INT -- "-$pid" 2> /dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.2; done
    kill -KILL -- "-$pid" 2> /dev/null
    wait "$pid" 2> /dev/null
  done
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Each in its own process group (setsid), so that the group is stopped with its children.
setsid roscore -p "$port" > "$out/roscore.log" 2>&1 &
pids+=($!)
$python - <<'EOF' || die "roscore did not answer on $ROS_MASTER_URI within 30 s ($out/roscore.log)"
import time, rosgraph
master = rosgraph.Master("/pcl_frontier_demo")
for _ in range(150):
    try:
        master.getPid()
        raise SystemExit(0)
    except Exception:
        time.sleep(0.2)
raise SystemExit(1)
EOF

setsid roslaunch pcl_frontier sim_exploration.launch scenario:="$scenario" seed:="$seed" \
  rate_factor:="$rate_factor" rviz:=false "${launch_args[@]}" > "$out/launch.log" 2>&1 &
pids+=($!)
launch=$!

SECONDS_SIM=$seconds OUT=$out LAUNCH=$launch $python - <<'EOF' || exit 1
# Records (simulated time, path, observed share) after each scan until the simulated time is
# spent, exploration is done or the launch ends; prints one summary line.
import os, sys, threading, time
import rospy
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Bool, Float64
limit, out, launch = float(os.environ["SECONDS_SIM"]), os.environ["OUT"], int(os.environ["LAUNCH"])
rospy.init_node("pcl_frontier_demo_recorder", disable_signals=True)
lock = threading.Lock()
state = {"clock": 0.0, "path": None, "observed": None, "done": False, "rows": []}
def on_clock(m):
    with lock:
        state["clock"] = m.clock.to_sec()
def on_value(key):
    def callback(m):
        with lock:
            state[key] = m.data
            if state["path"] is not None and state["observed"] is not None:
                row = (state["clock"], state["path"], state["observed"])
                if not state["rows"] or state["rows"][-1][1:] != row[1:]:
                    state["rows"].append(row)
    return callback
def on_done(m):
    with lock:
        state["done"] = state["done"] or m.data  # the first true ends the run
rospy.Subscriber("/clock", Clock, on_clock, queue_size=10)
rospy.Subscriber("/pcl_frontier_sim_robot/path_length", Float64, on_value("path"), queue_size=100)
rospy.Subscriber("/pcl_frontier_sim_robot/observed_fraction", Float64, on_value("observed"),
                 queue_size=100)
rospy.Subscriber("/exploration_done", Bool, on_done, queue_size=10)
wall0, reason = time.time(), None
while reason is None:
    time.sleep(0.2)
    with lock:
        if state["done"]:
            reason = "exploration_done"
        elif state["clock"] >= limit:
            reason = "simulated time spent"
    try:
        os.kill(launch, 0)
        ended = os.waitpid(launch, os.WNOHANG)[0] == launch
    except ChildProcessError:
        ended = False
    except ProcessLookupError:
        ended = True
    if reason is None and ended:
        print("demo_ros.sh: the launch ended before the run did (%s/launch.log)" % out,
              file=sys.stderr)
        sys.exit(1)
    if reason is None and time.time() - wall0 > 120 and state["path"] is None:
        print("demo_ros.sh: no path_length from the robot after 120 s (%s/launch.log)" % out,
              file=sys.stderr)
        sys.exit(1)
wall = time.time() - wall0
with lock:
    rows, sim = list(state["rows"]), state["clock"]
if not rows:
    print("demo_ros.sh: the robot published no coverage (%s/launch.log)" % out, file=sys.stderr)
    sys.exit(1)
with open(os.path.join(out, "coverage.csv"), "w") as f:
    f.write("sim_time,path_length,observed_fraction\n")
    f.writelines("%.2f,%.3f,%.6f\n" % r for r in rows)
with open(os.path.join(out, "summary.txt"), "w") as f:
    line = ("%s after %.1f simulated s in %.1f wall s (%.1fx real time): path %.1f m, observed "
            "%.1f %%" % (reason, sim, wall, sim / max(wall, 1e-9), rows[-1][1], 100 * rows[-1][2]))
    f.write(line + "\n")
print(line)
rospy.signal_shutdown("done")
EOF

{
  echo "set terminal pngcairo size 1200,800"
  echo "set output '$out/coverage.png'"
  echo "set datafile separator ','"
  echo "set key bottom right"
  echo "set grid"
  echo "set xlabel 'path length [m]'"
  echo "set ylabel 'observed surface [%]'"
  echo "set yrange [0:100]"
  echo "set title '$scenario (seed $seed), ROS loop: coverage against distance driven' noenhanced"
  echo "plot '$out/coverage.csv' every ::1 using 2:(100*\$3) with linespoints pt 7 ps 0.5" \
    "title 'ROS loop (sim_exploration.launch)' noenhanced"
} > "$work/coverage.gp"
gnuplot "$work/coverage.gp" 2> "$out/gnuplot.log" ||
  die "gnuplot could not draw $out/coverage.png ($out/gnuplot.log); the numbers are in" \
    "$out/coverage.csv"
echo "wrote $out/coverage.csv and $out/coverage.png"
