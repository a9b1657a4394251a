"""pcl_frontier.sim: the simulated lidar, and a FrontierMap fed with its scans."""

import numpy as np
import pytest

import pcl_frontier as pf

sim = pytest.importorskip("pcl_frontier.sim") if hasattr(pf, "sim") else None
if sim is None:
    pytest.skip("the module was built without pcl_frontier_sim", allow_module_level=True)


def test_scans_are_reproducible_and_in_the_sensor_frame():
    simulator = pf.sim.Simulator("tunnel", seed=4, lidar="vlp-16")
    poses = simulator.poses
    assert len(poses) > 3 and poses[0].shape == (4, 4)
    scan = simulator.scan(poses[0])
    assert scan.dtype == np.float32 and scan.ndim == 2 and scan.shape[1] == 3 and len(scan) > 1000
    ranges = np.linalg.norm(scan, axis=1)
    assert ranges.min() >= 0.3 - 0.1 and ranges.max() <= 100.0 + 0.1  # the vlp-16's range
    again = pf.sim.Simulator("tunnel", seed=4, lidar="vlp-16").scan(poses[0])
    np.testing.assert_array_equal(scan, again)


def test_a_frontier_map_of_simulated_scans_equals_a_full_detection():
    simulator = pf.sim.Simulator("tunnel", seed=1, lidar="vlp-16")
    frontier_map = pf.FrontierMap()
    for pose in simulator.poses[:3]:
        frontier_map.insert(simulator.scan(pose), pose)
        frontier_map.update()
    full, _ = pf.detect(frontier_map.points)
    np.testing.assert_array_equal(frontier_map.frontiers, full)
    assert len(full) > 0


def test_bad_simulator_settings():
    with pytest.raises(ValueError, match="unknown world 'moon'"):
        pf.sim.Simulator("moon")
    with pytest.raises(ValueError, match="unknown lidar 'x'"):
        pf.sim.Simulator(lidar="x")
    with pytest.raises(ValueError, match="noise"):
        pf.sim.Simulator(noise=-1.0)
