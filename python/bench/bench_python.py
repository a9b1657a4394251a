#!/usr/bin/env python3
"""pcl_frontier.detect against the same library calls from C++ (bench_python_detect) on one
cloud of about 1 M points, by the wall clock: the first call and the median of the runs.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py build [points] [runs]

BENCH_MODES=plain (or full) runs one mode only.

The cloud: a plane 100 m x 100 m sampled every 0.1 m, jittered by up to 2 cm, with square holes
(open edges), written to a binary PCD in a temporary folder. The C++ program loads it and times
FrontierDetection (count filter, CellHash), then computeNeighbourhoodScores in the mode "full";
Python times detect (confidence=False) and detect () on the (N, 3) float64 array a user holds
(Open3D's layout) and on float32, conversion and records included.
"""

import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import pcl_frontier as pf

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "test", "python"))
import pcd  # noqa: E402


def cloud(points):
    side = int(round(np.sqrt(points)))
    rng = np.random.default_rng(7)
    i, j = np.meshgrid(np.arange(side), np.arange(side))
    xy = 0.1 * np.c_[i.ravel(), j.ravel()].astype(np.float64)
    holes = ((i.ravel() % 100) > 40) & ((i.ravel() % 100) < 60) & ((j.ravel() % 100) > 40) & (
        (j.ravel() % 100) < 60)
    xy = xy[~holes] + rng.uniform(-0.02, 0.02, size=(np.count_nonzero(~holes), 2))
    return np.c_[xy, rng.normal(0.0, 0.005, size=len(xy))]


def summary(name, times):
    return "%-40s first %8.1f ms   median %8.1f ms   (%d runs)" % (
        name, times[0], statistics.median(times), len(times))


def modes():
    """The modes to run, from the environment (BENCH_MODES=plain,full by default)."""
    return [m for m in os.environ.get("BENCH_MODES", "plain,full").split(",") if m]


def cpp_times(build, path, runs, mode):
    out = subprocess.run([os.path.join(build, "python", "bench_python_detect"), path, str(runs),
                          mode], check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    return ([float(line.split()[2]) for line in lines],
            [float(line.split()[-3]) for line in lines], lines[0])


def python_times(array, confidence):
    """Wall clock and CPU time (every thread of the process) of one detect(), ms."""
    start, cpu_start = time.perf_counter(), time.process_time()
    indices, _ = pf.detect(array, filters="count", confidence=confidence)
    cpu = 1000.0 * (time.process_time() - cpu_start)
    return 1000.0 * (time.perf_counter() - start), cpu, len(indices)


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    points = int(sys.argv[2]) if len(sys.argv) > 2 else 1040000
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    data = cloud(points)
    f32 = data.astype(np.float32)
    print("cloud: %d points; load average before: %.2f %.2f %.2f" % (len(data), *os.getloadavg()))
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "map.pcd")
        pcd.write_xyz(path, f32)
        for mode in modes():
            confidence = mode == "full"
            # Interleaved, so that a change of the machine's load hits both sides alike.
            rows = {name: ([], []) for name in ["C++", "float64", "float32"]}
            for _ in range(runs):
                wall, cpu, line = cpp_times(build, path, 1, mode)
                rows["C++"][0].extend(wall)
                rows["C++"][1].extend(cpu)
                for name, array in [("float64", data), ("float32", f32)]:
                    wall, cpu, count = python_times(array, confidence)
                    rows[name][0].append(wall)
                    rows[name][1].append(cpu)
            print("confidence=%s (C++ mode %s): %d frontiers (C++: %s)" % (
                confidence, mode, count, line.split(", ")[1].split()[0]))
            for name, label in [("C++", "C++ (bench_python_detect)"),
                                ("float64", "pcl_frontier.detect, float64"),
                                ("float32", "pcl_frontier.detect, float32")]:
                print("  " + summary(label + ", wall", rows[name][0]))
                print("  " + summary(label + ", CPU", rows[name][1]))
            for index, kind in [(0, "wall"), (1, "CPU")]:
                cpp = statistics.median(rows["C++"][index])
                print("  median %s ratio Python / C++: float64 %.3f, float32 %.3f" % (
                    kind, statistics.median(rows["float64"][index]) / cpp,
                    statistics.median(rows["float32"][index]) / cpp))
    print("load average after: %.2f %.2f %.2f" % os.getloadavg())


if __name__ == "__main__":
    main()
