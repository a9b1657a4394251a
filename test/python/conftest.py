"""Shared fixtures: the clouds the tests run on, made reproducibly from a seed."""

import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))


def plane_with_hole(seed=3, size=4.0, step=0.1, hole=1.0, jitter=0.02):
    """A square patch of the plane z = 0 sampled every step metres (jittered), with a square hole
    in its middle: open edges outside and around the hole, a flat interior."""
    rng = np.random.default_rng(seed)
    g = np.arange(0.0, size + 1e-9, step)
    x, y = np.meshgrid(g, g)
    xy = np.c_[x.ravel(), y.ravel()]
    centre = size / 2
    keep = np.max(np.abs(xy - centre), axis=1) > hole / 2
    xy = xy[keep] + rng.uniform(-jitter, jitter, size=(keep.sum(), 2))
    z = rng.normal(0.0, 0.005, size=len(xy))
    return np.c_[xy, z]


@pytest.fixture
def cloud():
    """The plane with a hole, float64, with three NaN rows among the points."""
    points = plane_with_hole()
    points[[5, 300, 900]] = np.nan
    return points
