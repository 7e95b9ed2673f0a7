"""NURBS -> exact Bezier chains, against scipy's B-spline evaluation."""

import numpy as np
import pytest
from scipy.interpolate import BSpline

from pathpace.core import nurbs

RNG = np.random.default_rng(11)


def bezier_values(segments, boundaries, t):
    k = np.clip(np.searchsorted(boundaries, t, side="right") - 1, 0, len(segments) - 1)
    u = ((t - boundaries[k]) / (boundaries[k + 1] - boundaries[k]))[:, None]
    b = segments[k]
    return (1 - u) ** 3 * b[:, 0] + 3 * u * (1 - u) ** 2 * b[:, 1] + 3 * u**2 * (1 - u) * b[:, 2] + u**3 * b[:, 3]


@pytest.mark.parametrize("order", [2, 3, 4])
@pytest.mark.parametrize("endpoint", [False, True])
def test_open_chain_matches_scipy(order, endpoint):
    points = RNG.normal(size=(7, 3))
    segments, boundaries = nurbs.bezier_chain(points, np.ones(7), order, endpoint=endpoint)
    knots = nurbs.blender_knots(7, order, endpoint=endpoint)
    reference = BSpline(knots, points, order - 1)
    t = np.linspace(boundaries[0], boundaries[-1], 301)
    np.testing.assert_allclose(bezier_values(segments, boundaries, t), reference(t), atol=1e-12)
    if endpoint:  # clamped: passes through the end control points
        np.testing.assert_allclose(segments[0, 0], points[0], atol=1e-12)
        np.testing.assert_allclose(segments[-1, 3], points[-1], atol=1e-12)


def test_knot_vectors_as_blender_builds_them():
    np.testing.assert_array_equal(nurbs.blender_knots(4, 4), np.arange(8.0))
    np.testing.assert_array_equal(nurbs.blender_knots(4, 4, endpoint=True), [0, 0, 0, 0, 1, 1, 1, 1])
    np.testing.assert_array_equal(nurbs.blender_knots(5, 3, endpoint=True), [0, 0, 0, 1, 2, 3, 3, 3])


def test_cyclic_chain_closes_smoothly():
    points = RNG.normal(size=(6, 3))
    segments, boundaries = nurbs.bezier_chain(points, np.ones(6), 4, cyclic=True)
    assert len(segments) == 6
    np.testing.assert_allclose(segments[-1, 3], segments[0, 0], atol=1e-12)
    # C1 across the seam: equal end derivatives 3 (b3 - b2) and 3 (b1 - b0) for unit spans.
    np.testing.assert_allclose(segments[-1, 3] - segments[-1, 2], segments[0, 1] - segments[0, 0], atol=1e-12)


@pytest.mark.parametrize(
    "weights, order, message",
    [
        (np.array([1, 1, 2.0, 1, 1]), 4, "point 2 has weight 2"),
        (np.ones(5), 5, "order 5 is not a cubic"),
        (np.ones(5), 1, "order 1 is not a cubic"),
    ],
)
def test_unsupported_input_is_refused(weights, order, message):
    with pytest.raises(ValueError, match=message):
        nurbs.bezier_chain(RNG.normal(size=(5, 3)), weights, order)


@pytest.mark.parametrize(
    "count, order, flags, message",
    [
        (1, 2, {}, "at least two points"),
        (3, 4, {}, "order 4 needs at least 4 points"),
        (5, 3, dict(bezier=True, cyclic=True), "needs 1 more point"),
        (4, 4, dict(bezier=True), "needs 1 more point"),
    ],
)
def test_blenders_validity_rule(count, order, flags, message):
    with pytest.raises(ValueError, match=message):
        nurbs.validate(count, order, **flags)


def test_valid_bezier_knot_splines_pass():
    nurbs.validate(6, 3, bezier=True, cyclic=True)
    nurbs.validate(4, 4, bezier=True, endpoint=True)
    nurbs.validate(7, 4, bezier=True)
