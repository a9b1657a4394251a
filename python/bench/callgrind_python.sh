#!/usr/bin/env bash
# Instructions of one pcl_frontier.detect call against the same library calls from C++
# (bench_python_detect), counted by callgrind on one thread, each as the difference between a run
# with the call and one without (so loading, imports and the cloud's making cancel out).
#   bash python/bench/callgrind_python.sh [build] [points (default 100000)]
set -euo pipefail
build=$(realpath "${1:-build}")
points=${2:-100000}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export PYTHONPATH="$build/python:$here:$here/../../test/python"
/usr/bin/python3 -c "import sys, numpy, bench_python, pcd
pcd.write_xyz(sys.argv[1], bench_python.cloud(int(sys.argv[2])).astype(numpy.float32))" \
  "$work/map.pcd" "$points"
cat > "$work/detect.py" <<'PY'
import sys
import bench_python, pcl_frontier
points = bench_python.cloud(int(sys.argv[1]))
if sys.argv[3] == "1":
    pcl_frontier.detect(points, confidence=sys.argv[2] == "full", threads=1)
PY
count() {
  valgrind --tool=callgrind --callgrind-out-file="$work/out" "$@" 2>&1 >/dev/null |
    sed -n 's/.*Collected : //p'
}
for mode in plain full; do
  cpp=$(($(count "$build/python/bench_python_detect" "$work/map.pcd" 1 $mode 1) -
         $(count "$build/python/bench_python_detect" "$work/map.pcd" 0 $mode 1)))
  py=$(($(count /usr/bin/python3 "$work/detect.py" "$points" $mode 1) -
        $(count /usr/bin/python3 "$work/detect.py" "$points" $mode 0)))
  echo "$mode: C++ $cpp, Python $py instructions, Python / C++ $(awk "BEGIN { printf \"%.4f\", $py / $cpp }")"
done
