"""pcl_frontier.detect and mean_vector: numpy conventions, errors, and agreement with the
library's CLI (tools/pcl_frontier_detect) on the same cloud."""

import math
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import pcl_frontier as pf
import pcd

SCORE_FIELDS = ["score", "neighbours", "projected_score", "confidence"]


def assert_scores_equal(actual, expected):
    """Every field equal, NaN where the other has NaN."""
    for field in SCORE_FIELDS + ["direction"]:
        np.testing.assert_array_equal(actual[field], expected[field], err_msg=field)


def cli(name):
    path = os.environ.get(name)
    if not path:
        pytest.skip("%s is not set (ctest sets it to the built tool)" % name)
    return path


@pytest.mark.parametrize(
    "filters", ["none", "count", "plane_distance", "plane_projection", "count,plane_distance"]
)
def test_detect_equals_the_cli(cloud, tmp_path, filters):
    points = cloud.astype(np.float32)
    pcd.write_xyz(tmp_path / "map.pcd", points)
    subprocess.run(
        [cli("PCL_FRONTIER_DETECT"), str(tmp_path / "map.pcd"), str(tmp_path / "out.pcd"),
         "-filter", filters, "-scores", str(tmp_path / "scores.pcd")],
        check=True, capture_output=True)
    expected = pcd.read(tmp_path / "scores.pcd")

    indices, scores = pf.detect(points, filters=filters)

    assert indices.dtype == np.int64
    np.testing.assert_array_equal(indices, np.flatnonzero(expected["frontier"]))
    for field in SCORE_FIELDS:
        np.testing.assert_array_equal(scores[field], expected[field], err_msg=field)
    for axis, name in enumerate(["direction_x", "direction_y", "direction_z"]):
        np.testing.assert_array_equal(scores["direction"][:, axis], expected[name])
    assert len(indices) > 0


def test_the_defaults_are_the_clis(cloud, tmp_path):
    """detect() without options is pcl_frontier_detect without options: the plain score, no
    false-positive filter, the same MPD, LNR and T."""
    points = cloud.astype(np.float32)
    pcd.write_xyz(tmp_path / "map.pcd", points)
    subprocess.run(
        [cli("PCL_FRONTIER_DETECT"), str(tmp_path / "map.pcd"), str(tmp_path / "out.pcd"),
         "-scores", str(tmp_path / "scores.pcd")],
        check=True, capture_output=True)
    expected = pcd.read(tmp_path / "scores.pcd")

    indices, _ = pf.detect(points)
    unfiltered, _ = pf.detect(points, filters="none")
    counted, _ = pf.detect(points, filters="count")

    np.testing.assert_array_equal(indices, np.flatnonzero(expected["frontier"]))
    np.testing.assert_array_equal(indices, unfiltered)
    assert len(counted) < len(indices)


def test_scores_are_one_structured_record_per_row(cloud):
    indices, scores = pf.detect(cloud)
    assert scores.dtype == pf.SCORE_DTYPE
    assert scores.shape == (len(cloud),)
    assert scores.dtype["direction"].shape == (3,)
    assert np.all(np.diff(indices) > 0)


def test_float32_float64_c_and_fortran_order_agree(cloud):
    f32 = cloud.astype(np.float32)
    reference_indices, reference_scores = pf.detect(f32)
    for points in [f32.astype(np.float64), np.asfortranarray(f32),
                   np.asfortranarray(f32.astype(np.float64)), f32[::1].copy()]:
        indices, scores = pf.detect(points)
        np.testing.assert_array_equal(indices, reference_indices)
        assert_scores_equal(scores, reference_scores)
    # A strided view (every other column of a wider array) is read as it is.
    wide = np.zeros((len(f32), 6), dtype=np.float32)
    wide[:, ::2] = f32
    np.testing.assert_array_equal(pf.detect(wide[:, ::2])[0], reference_indices)


def test_nan_rows_are_kept_and_never_frontiers(cloud):
    indices, scores = pf.detect(cloud, filters="none")
    nan_rows = np.flatnonzero(np.isnan(cloud).any(axis=1))
    assert len(scores) == len(cloud)
    assert not np.isin(nan_rows, indices).any()
    assert np.isnan(scores["score"][nan_rows]).all()
    assert (scores["neighbours"][nan_rows] == 0).all()


def test_the_same_result_on_every_thread_count(cloud):
    reference = pf.detect(cloud, threads=1)
    for threads in [2, 3, 0]:
        result = pf.detect(cloud, threads=threads)
        np.testing.assert_array_equal(result[0], reference[0])
        assert_scores_equal(result[1], reference[1])


@pytest.mark.parametrize(
    "points, text",
    [
        (np.zeros((10, 2)), "shape (10, 2)"),
        (np.zeros((10, 3, 1)), "shape (10, 3, 1)"),
        (np.zeros(9), "shape (9,)"),
        (np.zeros((10, 3), dtype=np.int64), "dtype int64"),
        (np.zeros((10, 3), dtype=np.float16), "dtype float16"),
    ],
)
def test_other_shapes_and_dtypes_are_refused(points, text):
    for function in [pf.detect, pf.mean_vector]:
        with pytest.raises(ValueError, match=text.replace("(", r"\(").replace(")", r"\)")):
            function(points)


@pytest.mark.parametrize(
    "parameters, text",
    [
        (dict(radius=-1.0), "LNR = -1 m"),
        (dict(mpd=0.5), "MPD = 0.5 m"),
        (dict(threshold=1.5), "T = 1.5"),
        (dict(mpd=float("nan")), "MPD = nan"),
        (dict(filters="count,bogus"), "unknown filter 'bogus'"),
        (dict(filters=["count", 3]), "expected filter names"),
        (dict(threads=-2), "threads: -2"),
        (dict(plane_distance=-1.0, filters="plane_distance"), "-1"),
    ],
)
def test_parameter_errors_raise_the_library_message(cloud, parameters, text):
    with pytest.raises(ValueError, match=text):
        pf.detect(cloud, **parameters)


def test_parameter_errors_name_the_class(cloud):
    with pytest.raises(ValueError, match=r"^\[pcl_frontier::FrontierDetection::filter\]"):
        pf.detect(cloud, radius=0.0)
    with pytest.raises(ValueError, match="MeanVectorEstimation.*LNR = 0 m"):
        pf.mean_vector(cloud, radius=0.0)


def test_an_empty_cloud_gives_empty_results():
    indices, scores = pf.detect(np.zeros((0, 3)))
    assert indices.shape == (0,) and scores.shape == (0,)
    scores, directions = pf.mean_vector(np.zeros((0, 3), dtype=np.float32))
    assert scores.shape == (0,) and directions.shape == (0, 3)


def test_mean_vector_is_the_detector_score(cloud):
    scores, directions = pf.mean_vector(cloud)
    _, detected = pf.detect(cloud, filters="none")
    np.testing.assert_array_equal(scores, detected["score"])
    np.testing.assert_array_equal(directions, detected["direction"])
    assert scores.dtype == np.float32 and directions.shape == (len(cloud), 3)


def test_mean_vector_of_a_straight_edge_is_four_over_three_pi():
    # A half plane sampled on a grid of step h: the score of a point on its straight edge is the
    # half disc's 4 / (3 pi), lowered by the edge row (about R / h points at distance 0 added to
    # the half disc's pi R^2 / (2 h^2)) by the factor 1 / (1 + 2 h / (pi R)); inside it is 0.
    i, j = np.meshgrid(np.arange(-100, 101), np.arange(0, 101))
    points = np.c_[0.02 * i.ravel(), 0.02 * j.ravel(), np.zeros(i.size)]
    scores, directions = pf.mean_vector(points, radius=0.35)
    edge = np.flatnonzero((i.ravel() == 0) & (j.ravel() == 0))[0]
    inside = np.flatnonzero((i.ravel() == 0) & (j.ravel() == 50))[0]
    h, r = 0.02, 0.35
    expected = 4.0 / (3.0 * math.pi) / (1.0 + 2.0 * h / (math.pi * r))
    assert scores[edge] == pytest.approx(expected, abs=0.005)
    assert scores[inside] < 1e-4
    np.testing.assert_allclose(directions[edge], [0.0, -1.0, 0.0], atol=1e-5)


def test_the_gil_is_released_during_the_work():
    # With a switch interval far longer than the call, the observer thread gets the GIL only
    # when the main thread gives it up: it counts before detect returns exactly when detect
    # releases the GIL (math.factorial (150000), which holds it, leaves the count at 0).
    points = np.random.default_rng(1).uniform(0.0, 5.0, size=(50000, 3))
    go = threading.Event()
    stop = []
    count = [0]

    def observe():
        go.wait()
        while not stop:
            count[0] += 1
            time.sleep(0.001)  # gives the GIL back at once

    observer = threading.Thread(target=observe)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(60.0)
    try:
        observer.start()
        go.set()
        pf.detect(points, threads=1)
        counted = count[0]
    finally:
        stop.append(True)
        sys.setswitchinterval(interval)
        observer.join()
    assert counted > 0


def test_without_confidence_the_plain_scores_are_the_same(cloud):
    indices, scores = pf.detect(cloud)
    plain_indices, plain = pf.detect(cloud, confidence=False)
    assert plain.dtype == pf.PLAIN_SCORE_DTYPE
    assert plain.dtype.names == ("score", "neighbours", "direction")
    np.testing.assert_array_equal(plain_indices, indices)
    for field in plain.dtype.names:
        np.testing.assert_array_equal(plain[field], scores[field])
