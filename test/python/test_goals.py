"""pcl_frontier.goals: FrontierClustering on the frontier points that detect() gives."""

import math

import numpy as np
import pytest

import pcl_frontier as pf
from conftest import plane_with_hole


@pytest.fixture
def detected():
    points = plane_with_hole()
    indices, scores = pf.detect(points, filters="none")
    return points, indices, scores


def test_a_closed_ring_has_no_direction_and_its_goal_is_its_centroid(detected):
    # The patch's outer rim and the hole's rim: two closed rings around the centre (2, 2), whose
    # outward directions cancel.
    points, indices, scores = detected
    goals = pf.goals(points, indices, scores)
    assert [g.rank for g in goals] == [0, 1]
    assert sum(g.size for g in goals) == len(indices)
    for g in goals:
        np.testing.assert_allclose(g.centroid[:2], [2.0, 2.0], atol=0.1)
        assert g.coherence < 0.1
        np.testing.assert_array_equal(g.direction, [0.0, 0.0, 0.0])
        np.testing.assert_array_equal(g.goal, g.centroid)
        assert g.utility == pytest.approx(g.size - np.linalg.norm(g.goal), rel=1e-5)


def test_an_open_edge_points_its_goal_outwards(detected):
    # The frontier points of the patch's right edge (x = 4) alone: their directions point to +x.
    points, indices, scores = detected
    right = indices[points[indices, 0] > 3.5]
    robot = np.array([1.0, 2.0, 0.0])
    (goal,) = pf.goals(points, right, scores, robot=robot, standoff=1.5)
    assert goal.direction[0] > 0.99
    assert goal.heading == pytest.approx(math.atan2(goal.direction[1], goal.direction[0]))
    np.testing.assert_allclose(goal.goal, goal.centroid + 1.5 * goal.direction, atol=1e-5)
    assert goal.distance == pytest.approx(np.linalg.norm(goal.goal - robot), rel=1e-5)
    assert set(goal.indices) <= set(right)
    assert goal.nearest_index in goal.indices


def test_goals_are_ranked_and_disjoint(detected):
    points, indices, scores = detected
    # Four clusters: the four sides of the outer rim without its corners.
    sides = indices[(np.abs(points[indices] - 2.0)[:, :2].min(axis=1) < 1.0)]
    goals = pf.goals(points, sides, scores, min_size=3)
    assert len(goals) >= 2
    utilities = [g.utility for g in goals]
    assert utilities == sorted(utilities, reverse=True)
    members = np.concatenate([g.indices for g in goals])
    assert len(members) == len(set(members))
    assert set(members) <= set(sides)


def test_the_structured_array_holds_the_same_goals(detected):
    points, indices, scores = detected
    goals = pf.goals(points, indices, scores)
    table = pf.goals(points, indices, scores, as_array=True)
    assert table.dtype == pf.GOAL_DTYPE and len(table) == len(goals)
    for row, g in zip(table, goals):
        assert row["rank"] == g.rank and row["size"] == g.size
        assert row["nearest_index"] == g.nearest_index
        for field in ["goal", "direction", "centroid"]:
            np.testing.assert_array_equal(row[field], getattr(g, field))
        for field in ["heading", "utility", "distance", "coherence"]:
            assert row[field] == np.float32(getattr(g, field))


def test_min_size_drops_small_clusters(detected):
    points, indices, scores = detected
    sizes = [g.size for g in pf.goals(points, indices, scores)]
    kept = pf.goals(points, indices, scores, min_size=min(sizes) + 1)
    assert [g.size for g in kept] == [s for s in sizes if s > min(sizes)]
    assert pf.goals(points, indices[:0], scores) == []


@pytest.mark.parametrize(
    "change, text",
    [
        (dict(frontier_indices=[1000000]), "FrontierClustering.*index 1000000 is out of range"),
        (dict(frontier_indices=[-1]), "index -1 is out of range"),
        (dict(frontier_indices=[2**40]), "index 1099511627776 is out of range"),
        (dict(frontier_indices=[0.5]), "integer indices, got dtype float64"),
        (dict(standoff=-1.0), "stand-off -1 m"),
        (dict(tolerance=0.0), "cluster tolerance 0 m"),
        (dict(min_size=-1), "min_size: -1"),
        (dict(robot=(1.0, 2.0)), r"robot: expected shape \(3,\)"),
        (dict(scores=np.zeros(3)), "structured score array of detect"),
    ],
)
def test_parameter_errors(detected, change, text):
    points, indices, scores = detected
    arguments = dict(points=points, frontier_indices=indices, scores=scores)
    arguments.update(change)
    with pytest.raises(ValueError, match=text):
        pf.goals(**arguments)


def test_scores_must_cover_every_point(detected):
    points, indices, scores = detected
    with pytest.raises(ValueError, match=r"one score per point \(%d\), got 5" % len(points)):
        pf.goals(points, indices, scores[:5])


def test_plain_scores_give_the_same_goals(detected):
    points, indices, scores = detected
    _, plain = pf.detect(points, filters="none", confidence=False)
    expected = pf.goals(points, indices, scores, as_array=True)
    np.testing.assert_array_equal(pf.goals(points, indices, plain, as_array=True), expected)
