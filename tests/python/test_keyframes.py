"""Keyframe math without bpy: stretches, exact handles, sample frames, the Bezier frame solve."""

import numpy as np
import pytest

from pathpace.core import keyframes
from pathpace.core.options import InterpolateOptions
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
    with pytest.raises(ValueError, match="step 0.001 is too small: float32 key frames near frame 20001 are 0.00195"):
        keyframes.sample_frames(20000.0, 20001.0, 0.001)
    assert len(keyframes.sample_frames(100.0, 101.0, 0.001)) == 1001


def test_bspline_keeps_the_end_keys():
    frames = np.array([1.0, 4.0, 9.0, 11.0, 20.0])
    values = np.array([0.0, 3.0, -1.0, 2.0, 1.0])
    keys = keyframes.stretch_as_bezier("B_SPLINE", frames, values)
    np.testing.assert_allclose(keys.co[[0, -1]], [[1.0, 0.0], [20.0, 1.0]], atol=1e-12)
    assert np.all(np.diff(keys.co[:, 0]) > 0)


def _keys(frames, values, select=None, interpolation=keyframes.INTERPOLATION_BEZIER):
    co = np.column_stack([frames, values]).astype(np.float64)
    n = len(co)
    return keyframes.Keys(
        co,
        co - [1.0, 0.0],
        co + [1.0, 0.0],
        np.ones(n, dtype=bool) if select is None else np.asarray(select),
        np.full(n, interpolation, dtype=np.int32),
    )


def test_planned_handles_make_blenders_evaluation_the_natural_spline_of_scipy():
    from scipy.interpolate import CubicSpline

    frames = np.array([1.0, 4.0, 5.0, 9.0, 20.0, 22.0])
    values = np.array([0.0, 2.0, -1.0, 3.0, 0.5, 1.0])
    plan = keyframes.plan_interpolation(_keys(frames, values), InterpolateOptions(method="NATURAL", scope="ALL"))
    assert plan.changed.all() and plan.keys_changed == 6 and plan.bakes == []
    t = np.linspace(1.0, 22.0, 2001)
    np.testing.assert_allclose(
        keyframes.evaluate_keys(plan.keys, t), CubicSpline(frames, values, bc_type="natural")(t), atol=1e-12
    )


def test_planning_copies_the_keys_and_acts_on_selected_runs_only():
    frames = np.arange(8.0)
    values = np.sin(frames)
    keys = _keys(frames, values, select=[True, True, True, False, False, True, True, False])
    before = keys.handle_right.copy()
    plan = keyframes.plan_interpolation(keys, InterpolateOptions(method="CATMULL_ROM"))
    np.testing.assert_array_equal(keys.handle_right, before)  # the input is not modified
    np.testing.assert_array_equal(plan.changed, [True, True, True, False, False, True, True, False])
    np.testing.assert_array_equal(plan.keys.handle_right[3:5], before[3:5])
    assert keyframes.plan_interpolation(_keys(frames, values, select=[False, True] * 4), InterpolateOptions()) is None


def test_planned_bake_keeps_the_stretch_ends():
    frames = np.array([0.0, 2.0, 6.0])
    plan = keyframes.plan_interpolation(
        _keys(frames, [0.0, 1.0, 0.0]), InterpolateOptions(method="MONOTONE", scope="ALL", output="BAKE", step=0.5)
    )
    ((sample, values),) = plan.bakes
    np.testing.assert_array_equal(sample, np.arange(0.0, 6.5, 0.5))
    assert plan.keys_changed == len(sample) - 2
    assert np.all(values <= 1.0) and np.all(values >= 0.0)


def test_planning_errors_name_the_stretch():
    with pytest.raises(ValueError, match="keys 0..2: .*float32"):
        keyframes.plan_interpolation(
            _keys([20000.0, 20000.5, 20001.0], [0.0, 1.0, 0.0]),
            InterpolateOptions(scope="ALL", output="BAKE", step=0.001),
        )


def test_bulk_evaluation_extrapolates_as_blender_does():
    keys = _keys([0.0, 10.0], [0.0, 5.0], interpolation=keyframes.INTERPOLATION_LINEAR)
    t = np.array([-2.0, 5.0, 12.0])
    np.testing.assert_allclose(keyframes.evaluate_keys(keys, t), [0.0, 2.5, 5.0])
    np.testing.assert_allclose(keyframes.evaluate_keys(keys, t, linear_extrapolation=True), [-1.0, 2.5, 6.0])
    constant = _keys([0.0, 10.0], [1.0, 5.0], interpolation=keyframes.INTERPOLATION_CONSTANT)
    np.testing.assert_allclose(keyframes.evaluate_keys(constant, [5.0, 9.99]), [1.0, 1.0])


def test_handle_correction_clamps_each_handle_to_its_segment():
    k1, k2 = np.array([[0.0, 0.0]]), np.array([[3.0, 3.0]])
    h1, h2 = np.array([[6.0, 6.0]]), np.array([[2.0, 3.0]])  # the first handle reaches past the next key
    c1, c2 = keyframes.corrected_handles(k1, h1, h2, k2)
    np.testing.assert_allclose(c1, [[3.0, 3.0]])
    np.testing.assert_allclose(c2, h2)


def test_sample_frames_keep_blenders_merge_distance():
    with pytest.raises(ValueError, match="step 0.005 is too small: Blender merges keys closer than 0.01 frame"):
        keyframes.sample_frames(1.0, 60.0, 0.005, key_merge_distance=0.01)
    frames = keyframes.sample_frames(1.0, 2.003, 0.25, key_merge_distance=0.01)
    assert frames[-1] == 2.003 and np.all(np.diff(frames) > 0.01)  # 2.0 moved onto 2.003, not kept 0.003 before it
    assert np.diff(frames.astype(np.float32)).min() > 0.01
    with pytest.raises(ValueError, match="frames 5 and 5.004 are too close to both hold a key"):
        keyframes.sample_frames(5.0, 5.004, 0.02, key_merge_distance=0.01)


@pytest.mark.parametrize(
    "frames, values, message",
    [
        ([0.0, np.inf, 3.0], [0.0, 1.0, 2.0], r"key 1 \(frame inf\) has frame inf: key frames must be finite"),
        ([0.0, 1.0, 3.0], [0.0, np.nan, 2.0], r"key 1 \(frame 1\) has value nan: key values must be finite"),
        ([0.0, 2.0, 1.0], [0.0, 1.0, 2.0], r"keys 1 and 2 are not in frame order \(frames 2, 1\)"),
        ([0.0, 1.0, 1.0], [0.0, 1.0, 2.0], r"keys 1 and 2 are not in frame order"),
    ],
)
def test_planning_refuses_keys_blender_would_not_evaluate(frames, values, message):
    for output in ("HANDLES", "BAKE"):
        with pytest.raises(ValueError, match=message):
            keyframes.plan_interpolation(_keys(frames, values), InterpolateOptions(scope="ALL", output=output))


def test_planning_refuses_handles_beyond_float32():
    frames = np.array([0.0, 1.0, 2.0, 3.0])
    values = np.array([0.0, 3.3e38, -3.3e38, 0.0])
    with pytest.raises(ValueError, match="beyond the range of Blender's float32 keys"):
        keyframes.plan_interpolation(_keys(frames, values), InterpolateOptions(method="NATURAL", scope="ALL"))
