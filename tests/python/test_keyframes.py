"""Keyframe math without bpy: stretches, exact handles, sample frames, the Bezier frame solve."""

import numpy as np
import pytest

from pathpace.core import keyframes
from pathpace.core.splines import CatmullRom


def test_stretches_are_runs_of_two_or_more():
    mask = [True, True, False, True, False, True, True, True]
    assert keyframes.stretches(mask) == [(0, 1), (5, 7)]
    assert keyframes.stretches([False, True]) == []


def test_exact_handles_reproduce_the_curve_through_the_bezier_solve():
    frames = np.array([0.0, 3.0, 4.5, 10.0, 12.0])
    values = np.array([1.0, -2.0, 0.5, 3.0, 2.0])
    keys = keyframes.stretch_as_bezier("CATMULL_ROM", frames, values)
    t = np.linspace(0, 12, 1001)
    k = np.clip(np.searchsorted(frames, t, side="right") - 1, 0, 3)
    solved = keyframes.solve_bezier_frames(keys.co[k], keys.handle_right[k], keys.handle_left[k + 1], keys.co[k + 1], t)
    np.testing.assert_allclose(solved, CatmullRom(values, frames).evaluate(t), atol=1e-12)


def test_sample_frames_end_exactly_on_the_last_frame():
    np.testing.assert_array_equal(keyframes.sample_frames(1.0, 3.0, 0.5), [1.0, 1.5, 2.0, 2.5, 3.0])
    np.testing.assert_array_equal(keyframes.sample_frames(1.0, 2.2, 0.5), [1.0, 1.5, 2.0, 2.2])
    frames = keyframes.sample_frames(0.0, 1.0 + 1e-8, 0.25)
    assert len(frames) == 5 and frames[-1] == 1.0 + 1e-8


def test_sample_frames_refuse_steps_float32_cannot_hold():
    with pytest.raises(ValueError, match="below what float32 key frames can hold"):
        keyframes.sample_frames(20000.0, 20001.0, 0.001)
    assert len(keyframes.sample_frames(100.0, 101.0, 0.001)) == 1001


def test_bspline_keeps_the_end_keys():
    frames = np.array([1.0, 4.0, 9.0, 11.0, 20.0])
    values = np.array([0.0, 3.0, -1.0, 2.0, 1.0])
    keys = keyframes.stretch_as_bezier("B_SPLINE", frames, values)
    np.testing.assert_allclose(keys.co[[0, -1]], [[1.0, 0.0], [20.0, 1.0]], atol=1e-12)
    assert np.all(np.diff(keys.co[:, 0]) > 0)
