"""Bulk F-curve reading and writing against Blender's own evaluation."""

import numpy as np
import pytest
from conftest import evaluate_fcurve, keyed_object

from pathpace.blender import compat, sources, write


@pytest.mark.parametrize("extrapolation", ["CONSTANT", "LINEAR"])
@pytest.mark.parametrize("handles", ["AUTO_CLAMPED", "VECTOR", "FREE_OVERLAPPING"])
def test_bulk_evaluation_matches_blender(scene, extrapolation, handles):
    rng = np.random.default_rng(len(handles) + len(extrapolation))
    frames = np.cumsum(rng.uniform(0.5, 6.0, 12))
    values = rng.normal(size=12) * 3
    obj = keyed_object("Bulk", {("location", 0): (frames, values)})
    fcurve = compat.action_fcurves(obj)[0]
    fcurve.extrapolation = extrapolation
    interpolation = rng.integers(0, 3, 12).astype(np.int32)
    fcurve.keyframe_points.foreach_set("interpolation", interpolation)
    if handles == "FREE_OVERLAPPING":
        # Handles reaching past the neighbouring key: Blender shrinks them before evaluating.
        compat.set_handle_types(fcurve, np.ones(12, dtype=bool), "FREE")
        left = np.column_stack([frames - rng.uniform(0.5, 8.0, 12), values + rng.normal(size=12)])
        right = np.column_stack([frames + rng.uniform(0.5, 8.0, 12), values + rng.normal(size=12)])
        fcurve.keyframe_points.foreach_set("handle_left", left.astype(np.float32).ravel())
        fcurve.keyframe_points.foreach_set("handle_right", right.astype(np.float32).ravel())
    else:
        compat.set_handle_types(fcurve, np.ones(12, dtype=bool), handles)
    fcurve.update()
    t = np.linspace(frames[0] - 5, frames[-1] + 5, 3001)
    # Blender solves for the Bezier parameter in float32; where a handle was shrunk to the full
    # segment, x'(u) vanishes at one point and float32's root is off by ~1e-3 in u there.
    atol = 2e-4 if handles == "FREE_OVERLAPPING" else 2e-5
    np.testing.assert_allclose(sources.evaluate_fcurve(fcurve, t), evaluate_fcurve(fcurve, t), atol=atol, rtol=1e-5)


def test_modifiers_fall_back_to_blender(scene):
    obj = keyed_object("Noisy", {("location", 0): (np.array([1.0, 10.0]), np.array([0.0, 1.0]))})
    fcurve = compat.action_fcurves(obj)[0]
    fcurve.modifiers.new("NOISE")
    assert not sources.can_evaluate_in_bulk(fcurve)
    t = np.linspace(0, 12, 50)
    np.testing.assert_array_equal(sources.evaluate_fcurve(fcurve, t), evaluate_fcurve(fcurve, t))


def test_replace_range_keeps_keys_outside(scene):
    frames = np.array([1.0, 5.0, 10.0, 20.0, 30.0])
    obj = keyed_object("Range", {("location", 0): (frames, np.array([0.0, 1.0, 2.0, 3.0, 4.0]))})
    fcurve = compat.action_fcurves(obj)[0]
    outside_before = [
        (tuple(k.co), tuple(k.handle_left), tuple(k.handle_right), k.handle_left_type)
        for k in fcurve.keyframe_points
        if k.co[0] < 5 or k.co[0] > 20
    ]
    new_frames = np.arange(5.0, 20.5, 0.5)
    written = write.replace_range(fcurve, new_frames, np.sin(new_frames), 5.0, 20.0)
    assert written == len(new_frames)
    co = np.array([tuple(k.co) for k in fcurve.keyframe_points])
    assert np.all(np.diff(co[:, 0]) > 0)
    np.testing.assert_allclose(co[1:-1], np.column_stack([new_frames, np.sin(new_frames)]), atol=1e-6)
    outside_after = [
        (tuple(k.co), tuple(k.handle_left), tuple(k.handle_right), k.handle_left_type)
        for k in fcurve.keyframe_points
        if k.co[0] < 5 or k.co[0] > 20
    ]
    assert outside_after == outside_before
    assert all(k.interpolation == "LINEAR" for k in fcurve.keyframe_points if 5 <= k.co[0] <= 20)
