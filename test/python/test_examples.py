"""The Python examples run as a user runs them (examples/python), drawing into a file."""

import os
import re
import subprocess
import sys

import numpy as np
import pytest

import pcl_frontier as pf
import pcd
from conftest import plane_with_hole

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python")


def run(script, *arguments):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *arguments],
                          check=True, capture_output=True, text=True).stdout


def test_pcd_frontiers_reads_with_open3d_and_draws(tmp_path):
    points = plane_with_hole().astype(np.float32)
    points[7] = np.nan
    pcd.write_xyz(tmp_path / "map.pcd", points)
    out = run("pcd_frontiers.py", str(tmp_path / "map.pcd"), "--filters", "none",
              "--output", str(tmp_path / "top.png"))
    indices, scores = pf.detect(points, filters="none")
    assert out.splitlines()[0] == "%d frontier points of %d" % (len(indices), len(points))
    goals = pf.goals(points, indices, scores)
    assert len(re.findall(r"^goal \d+: ", out, re.M)) == len(goals) > 0
    assert (tmp_path / "top.png").stat().st_size > 10000


def test_incremental_sim_feeds_a_frontier_map(tmp_path):
    if not hasattr(pf, "sim"):
        pytest.skip("the module was built without pcl_frontier_sim")
    out = run("incremental_sim.py", "--scans", "3", "--output", str(tmp_path / "top.png"))
    lines = out.splitlines()
    assert [line.split(":")[0] for line in lines[:3]] == ["scan 0", "scan 1", "scan 2"]
    last = re.match(r"(\d+) frontier points of (\d+) map points after 3 scans", lines[3])
    assert last and 0 < int(last.group(1)) < int(last.group(2))
    assert (tmp_path / "top.png").stat().st_size > 10000
