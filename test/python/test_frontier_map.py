"""pcl_frontier.FrontierMap: PointCloudMap and IncrementalFrontiers fed with numpy scans."""

import gc

import numpy as np
import pytest

import pcl_frontier as pf
from conftest import plane_with_hole


def rotation_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def scans_of(points, pieces=4, seed=2):
    """The cloud cut into pieces along x, each given in the frame of a sensor pose (R, t)."""
    rng = np.random.default_rng(seed)
    order = np.argsort(points[:, 0], kind="stable")
    for part in np.array_split(order, pieces):
        angle, t = rng.uniform(-np.pi, np.pi), rng.uniform(-3.0, 3.0, size=3)
        r = rotation_z(angle)
        sensor = (points[part] - t) @ r  # world = R * sensor + t
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = r, t
        yield sensor, pose, angle, t


def test_the_incremental_frontiers_equal_a_full_detection():
    points = plane_with_hole()
    frontier_map = pf.FrontierMap(filters="count")
    seen_frontiers = set()
    for sensor, pose, _, _ in scans_of(points):
        added = frontier_map.insert(sensor, pose)
        changes = frontier_map.update()
        assert set(added) <= set(changes.rescored)
        full_indices, _ = pf.detect(frontier_map.points, filters="count")
        np.testing.assert_array_equal(frontier_map.frontiers, full_indices)
        seen_frontiers = (seen_frontiers - set(changes.stopped_frontier)) | set(
            changes.became_frontier)
        assert seen_frontiers == set(frontier_map.frontiers)
    assert 0 < len(frontier_map) == len(frontier_map.points) <= len(points)
    assert len(frontier_map.frontiers) > 0


def test_the_default_map_detects_as_the_default_detect():
    """FrontierMap() and detect() share their defaults: the plain score, no filter chained."""
    frontier_map = pf.FrontierMap()
    for sensor, pose, _, _ in scans_of(plane_with_hole()):
        frontier_map.insert(sensor, pose)
        frontier_map.update()
    default_indices, _ = pf.detect(frontier_map.points)
    unfiltered, _ = pf.detect(frontier_map.points, filters="none")
    np.testing.assert_array_equal(frontier_map.frontiers, default_indices)
    np.testing.assert_array_equal(default_indices, unfiltered)
    assert len(default_indices) > 0


def test_a_4x4_pose_and_position_quaternion_give_the_same_map():
    points = plane_with_hole()
    by_matrix, by_quaternion = pf.FrontierMap(), pf.FrontierMap()
    for sensor, pose, angle, t in scans_of(points):
        by_matrix.insert(sensor, pose)
        quaternion = (0.0, 0.0, np.sin(angle / 2), np.cos(angle / 2))  # x, y, z, w
        by_quaternion.insert(sensor, (t, quaternion))
    np.testing.assert_allclose(by_matrix.points, by_quaternion.points, atol=1e-5)
    # Without a pose the points are taken in the map frame; MPD keeps them 0.1 m apart.
    world = pf.FrontierMap(mpd=0.1)
    world.insert(points)
    p = world.points.astype(np.float64)
    d = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
    np.fill_diagonal(d, np.inf)
    assert d.min() >= 0.1 - 1e-6


def test_points_view_the_library_memory_and_keep_the_map_alive():
    frontier_map = pf.FrontierMap()
    frontier_map.insert(plane_with_hole())
    first, second = frontier_map.points, frontier_map.points
    assert first.dtype == np.float32 and first.shape == (len(frontier_map), 3)
    assert np.shares_memory(first, second)  # both view the same cloud, neither is a copy
    assert not first.flags.writeable
    copy = first.copy()
    del frontier_map, second
    gc.collect()
    np.testing.assert_array_equal(first, copy)  # the view still owns the map


def test_insert_refuses_while_a_view_lives():
    frontier_map = pf.FrontierMap()
    frontier_map.insert(plane_with_hole()[:100])
    view = frontier_map.points
    part = view[10:20]
    del view
    with pytest.raises(BufferError, match="1 array"):
        frontier_map.insert(plane_with_hole()[100:200])
    del part
    assert len(frontier_map.insert(plane_with_hole()[100:200])) > 0
    kept = frontier_map.points.copy()  # a copy does not hold the map
    frontier_map.insert(plane_with_hole()[200:300])
    assert len(frontier_map.points) > len(kept)


def test_changes_of_an_update_without_new_points_are_empty():
    frontier_map = pf.FrontierMap()
    frontier_map.insert(plane_with_hole())
    assert len(frontier_map.update().became_frontier) > 0
    changes = frontier_map.update()
    for name in ["rescored", "became_frontier", "stopped_frontier"]:
        assert getattr(changes, name).dtype == np.int64
        assert len(getattr(changes, name)) == 0


@pytest.mark.parametrize(
    "parameters, text",
    [
        (dict(mpd=0.0), "MPD = 0 m"),
        (dict(radius=0.05), "LNR = 0.05 m"),
        (dict(threshold=0.0), "T = 0"),
        (dict(filters="count,plane"), "unknown filter 'plane'"),
        (dict(threads=-1), "threads: -1"),
    ],
)
def test_parameter_errors(parameters, text):
    with pytest.raises(ValueError, match=text):
        pf.FrontierMap(**parameters)


@pytest.mark.parametrize(
    "pose, text",
    [
        (np.eye(3), "expected a 4x4 matrix"),
        (np.diag([1.0, 1.0, 1.0, 2.0]), "last row"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), "must be a rotation"),
        (np.diag([-1.0, 1.0, 1.0, 1.0]), "must be a rotation"),
        (np.full((4, 4), np.nan), "finite"),
        (((0, 0, 0), (0, 0, 0, 2)), "norm 1"),
        (((0, 0), (0, 0, 0, 1)), r"position: expected shape \(3,\)"),
        (((0, 0, 0), (0, 0, 1)), r"quaternion \(x, y, z, w\): expected shape \(4,\)"),
    ],
)
def test_bad_poses_and_scans_are_refused(pose, text):
    frontier_map = pf.FrontierMap()
    with pytest.raises(ValueError, match=text):
        frontier_map.insert(np.zeros((3, 3)), pose)
    with pytest.raises(ValueError, match=r"scan: expected an \(N, 3\) array, got shape \(3, 4\)"):
        frontier_map.insert(np.zeros((3, 4)), np.eye(4))
    assert len(frontier_map) == 0
