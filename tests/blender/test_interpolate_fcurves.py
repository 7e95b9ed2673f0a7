"""interpolate_fcurves in a real Blender: Blender's own fcurve.evaluate must follow the native
curve through the keys (float32 precision), with uneven key spacing."""

import os

import bpy
import numpy as np
import pytest
from conftest import action_state, assert_same_state, evaluate_fcurve, fcurve_state, keyed_object, select_only

from pathpace import api
from pathpace.blender import compat
from pathpace.core.splines import BSpline, CatmullRom, KochanekBartels, MonotoneCubic, NaturalCubic

FRAMES = np.array([1.0, 4.0, 5.5, 11.0, 13.0, 20.0, 31.0, 32.0])
VALUES = np.array([0.0, 2.5, -1.0, 3.0, 3.2, -4.0, 1.0, 1.5])
# Blender stores keys and handles as float32: relative error ~6e-8 per coordinate, amplified
# a little by its Bezier root finding; 2e-6 of the value range is measured headroom.
FLOAT32_TOLERANCE = 2e-6 * (VALUES.max() - VALUES.min())


class BSplineReference:
    """The 2-D B-spline (frame, value) with reflected phantom ends, sampled densely and read
    off by frame: independent of the Bezier conversion and of any root finding."""

    def __init__(self, frames, values):
        points = np.column_stack([frames, values])
        controls = np.vstack([2 * points[0] - points[1], points, 2 * points[-1] - points[-2]])
        curve = BSpline(controls)
        self.samples = curve.evaluate(np.linspace(*curve.domain, 200001))

    def evaluate(self, t):
        return np.interp(t, self.samples[:, 0], self.samples[:, 1])


REFERENCES = {
    "CATMULL_ROM": lambda frames, values: CatmullRom(values, frames),
    "NATURAL": lambda frames, values: NaturalCubic(values, frames),
    "KOCHANEK_BARTELS": lambda frames, values: KochanekBartels(values, frames, tension=0.2, continuity=-0.3, bias=0.4),
    "MONOTONE": lambda frames, values: MonotoneCubic(values, frames),
    "B_SPLINE": BSplineReference,
}
OPTIONS = {"KOCHANEK_BARTELS": dict(tension=0.2, continuity=-0.3, bias=0.4)}


def subframes(frames, count=997):
    return np.linspace(frames[0], frames[-1], count)


def test_runs_on_the_blender_it_names():
    expected = os.environ.get("PATHPACE_EXPECTED_BLENDER")
    assert expected, "run the suite through tests/blender/run_blender, which names the Blender it expects"
    assert "{}.{}".format(*bpy.app.version[:2]) == expected, (
        f"expected Blender {expected}, running {bpy.app.version_string}"
    )
    # The compat layer takes the slotted-action path on every Blender >= 4.4, the legacy one before.
    assert (tuple(bpy.app.version[:2]) >= (4, 4)) == compat.SLOTTED_ACTIONS
    assert hasattr(bpy.ops.pathpace, "interpolate_fcurves") and hasattr(bpy.ops.pathpace, "bake_path")


@pytest.mark.parametrize("method", sorted(REFERENCES))
def test_operator_makes_blender_follow_the_native_curve(scene, method):
    obj = keyed_object("Keyed", {("location", 0): (FRAMES, VALUES), ("location", 2): (FRAMES, VALUES[::-1])})
    select_only(obj)
    result = bpy.ops.pathpace.interpolate_fcurves(method=method, scope="ALL", **OPTIONS.get(method, {}))
    assert result == {"FINISHED"}
    for fcurve in compat.action_fcurves(obj):
        values = VALUES if fcurve.array_index == 0 else VALUES[::-1]
        reference = REFERENCES[method](FRAMES, values)
        t = subframes(FRAMES)
        # The B-spline reference is read off a dense polyline: 2e-5 of the range covers its chords.
        tolerance = FLOAT32_TOLERANCE if method != "B_SPLINE" else 10 * FLOAT32_TOLERANCE
        np.testing.assert_allclose(evaluate_fcurve(fcurve, t), reference.evaluate(t), atol=tolerance)
        keys = np.array([(k.co[0], k.co[1]) for k in fcurve.keyframe_points])
        if method == "B_SPLINE":  # the ends stay, the inner keys move onto the smoothed curve
            np.testing.assert_allclose(keys[[0, -1]], np.column_stack([FRAMES, values])[[0, -1]], atol=1e-6)
            assert np.max(np.abs(keys[1:-1, 1] - values[1:-1])) > 0.1
        else:
            np.testing.assert_allclose(keys, np.column_stack([FRAMES, values]), atol=1e-6)
        assert all(k.handle_left_type == "FREE" and k.handle_right_type == "FREE" for k in fcurve.keyframe_points)


def test_monotone_never_leaves_the_keyed_range_in_blender(scene):
    rng = np.random.default_rng(3)
    values = np.cumsum(rng.choice([0.0, 0.5, 2.0], size=len(FRAMES)))  # monotone with plateaus
    obj = keyed_object("Monotone", {("location", 0): (FRAMES, values)})
    api.interpolate_fcurves(compat.action_fcurves(obj), method="MONOTONE", scope="ALL")
    blender = evaluate_fcurve(compat.action_fcurves(obj)[0], subframes(FRAMES, 4001))
    assert np.all(np.diff(blender) >= -1e-6)


def test_clamped_natural_joins_the_handles_outside(scene):
    obj = keyed_object("Clamped", {("location", 0): (FRAMES, VALUES)})
    fcurve = compat.action_fcurves(obj)[0]
    select = np.zeros(len(FRAMES), dtype=bool)
    select[2:6] = True
    fcurve.keyframe_points.foreach_set("select_control_point", select)
    api.interpolate_fcurves([fcurve], method="NATURAL", end="clamped")
    for index, side in ((2, -1), (5, +1)):  # slope just inside the stretch equals the outer handle's slope
        key = fcurve.keyframe_points[index]
        handle = key.handle_left if side < 0 else key.handle_right
        outer = (key.co[1] - handle[1]) / (key.co[0] - handle[0])
        h = 1e-3
        inside = (fcurve.evaluate(key.co[0] - side * h) - fcurve.evaluate(key.co[0])) / (-side * h)
        assert inside == pytest.approx(outer, abs=5e-3)


@pytest.mark.parametrize("method", sorted(REFERENCES))
def test_bake_output_has_the_right_frames_and_values(scene, method):
    obj = keyed_object("Baked", {("location", 0): (FRAMES, VALUES)})
    summary = api.interpolate_fcurves(
        compat.action_fcurves(obj), method=method, scope="ALL", output="BAKE", step=0.25, **OPTIONS.get(method, {})
    )
    expected_frames = np.arange(FRAMES[0], FRAMES[-1] + 1e-9, 0.25)
    assert summary.keys_changed == len(expected_frames) - 2  # the end keys stay
    fcurve = compat.action_fcurves(obj)[0]
    co = np.array([tuple(k.co) for k in fcurve.keyframe_points])
    np.testing.assert_allclose(co[:, 0], expected_frames, atol=1e-5)
    tolerance = FLOAT32_TOLERANCE if method != "B_SPLINE" else 10 * FLOAT32_TOLERANCE
    np.testing.assert_allclose(co[:, 1], REFERENCES[method](FRAMES, VALUES).evaluate(expected_frames), atol=tolerance)
    assert all(k.interpolation == "LINEAR" for k in list(fcurve.keyframe_points)[:-1])


@pytest.mark.parametrize("output", ["HANDLES", "BAKE"])
def test_segments_beyond_a_stretch_keep_their_shape(scene, output):
    frames = np.arange(11) * 10.0 + 1
    values = np.sin(frames / 13.0) * 3
    obj = keyed_object("Beyond", {("location", 0): (frames, values)})
    fcurve = compat.action_fcurves(obj)[0]
    select = np.zeros(11, dtype=bool)
    select[3:7] = True
    fcurve.keyframe_points.foreach_set("select_control_point", select)
    t = subframes(frames, 2001)
    before = evaluate_fcurve(fcurve, t)
    api.interpolate_fcurves([fcurve], method="CATMULL_ROM", output=output, step=0.5)
    after = evaluate_fcurve(fcurve, t)
    outside = (t <= frames[3]) | (t >= frames[6])  # up to the stretch's first key and from its last key on
    np.testing.assert_allclose(after[outside], before[outside], atol=1e-6)
    inside = ~outside
    np.testing.assert_allclose(
        after[inside],
        CatmullRom(values[3:7], frames[3:7]).evaluate(t[inside]),
        atol=1e-3 if output == "BAKE" else FLOAT32_TOLERANCE,
    )  # BAKE: linear between samples


def test_undo_restores_the_exact_previous_state(scene):
    obj = keyed_object("Undo", {("location", 0): (FRAMES, VALUES), ("location", 1): (FRAMES, VALUES[::-1])})
    select_only(obj)
    before = action_state(obj)
    bpy.ops.ed.undo_push(message="before interpolate")
    assert bpy.ops.pathpace.interpolate_fcurves("EXEC_DEFAULT", True, method="B_SPLINE", scope="ALL") == {"FINISHED"}
    changed = action_state(bpy.data.objects["Undo"])
    assert not np.array_equal(changed[("location", 0)]["co"], before[("location", 0)]["co"])
    bpy.ops.ed.undo()
    assert_same_state(before, action_state(bpy.data.objects["Undo"]))


def test_selected_runs_only_and_outside_segments_unchanged(scene):
    obj = keyed_object("Partial", {("location", 1): (FRAMES, VALUES)})
    fcurve = compat.action_fcurves(obj)[0]
    select = np.array([False, True, True, True, False, False, True, False])
    fcurve.keyframe_points.foreach_set("select_control_point", select)
    t = subframes(FRAMES)
    before = evaluate_fcurve(fcurve, t)
    summary = api.interpolate_fcurves([fcurve], method="CATMULL_ROM")
    assert summary.curves_changed == 1 and summary.keys_changed == 3  # the lone key at 6 is no stretch
    after = evaluate_fcurve(fcurve, t)
    inside = (t >= FRAMES[1]) & (t <= FRAMES[3])
    reference = CatmullRom(VALUES[1:4], FRAMES[1:4]).evaluate(t[inside])
    np.testing.assert_allclose(after[inside], reference, atol=FLOAT32_TOLERANCE)
    outside = (t <= FRAMES[0] + 1e-9) | (t >= FRAMES[4])  # segments whose keys were not in the run
    np.testing.assert_allclose(after[outside], before[outside], atol=1e-6)


def test_locked_hidden_and_short_curves_are_skipped_with_warnings(scene):
    obj = keyed_object(
        "Skips",
        {
            ("location", 0): (FRAMES, VALUES),
            ("location", 1): (FRAMES, VALUES),
            ("location", 2): (FRAMES[:1], VALUES[:1]),
        },
    )
    locked, hidden, short = compat.action_fcurves(obj)
    locked.lock = True
    hidden.hide = True
    before = [fcurve_state(fc) for fc in (locked, hidden, short)]
    summary = api.interpolate_fcurves([locked, hidden, short], method="NATURAL", scope="ALL")
    assert summary.curves_changed == 0
    assert len(summary.warnings) == 3 and "locked" in summary.warnings[0] and "hidden" in summary.warnings[1]
    for b, fc in zip(before, (locked, hidden, short), strict=True):
        assert_same_state(b, fcurve_state(fc))


def test_operator_without_selection_cancels(scene):
    obj = keyed_object("Unselected", {("location", 0): (FRAMES, VALUES)})
    compat.action_fcurves(obj)[0].select = False
    select_only(obj)
    assert bpy.ops.pathpace.interpolate_fcurves() == {"CANCELLED"}


def test_error_leaves_every_curve_as_it_was(scene):
    obj = keyed_object("Errors", {("location", 0): (FRAMES, VALUES), ("location", 1): (FRAMES, VALUES)})
    first, second = compat.action_fcurves(obj)
    before = [fcurve_state(fc) for fc in (first, second)]
    with pytest.raises(ValueError, match="method must be one of CATMULL_ROM, .*got 'SPLINE'"):
        api.interpolate_fcurves([first, second], method="SPLINE")
    with pytest.raises(ValueError, match="end must be one of natural, clamped, not_a_knot, got 'periodic'"):
        api.interpolate_fcurves([first, second], method="NATURAL", end="periodic")
    for fc, b in zip((first, second), before, strict=True):
        assert_same_state(b, fcurve_state(fc))


def test_large_curve_is_written_in_bulk(scene):
    # Keys as Blender stores them (float32), so the reference interpolates the same keys.
    frames = np.cumsum(np.random.default_rng(5).uniform(0.05, 0.3, 5000)).astype(np.float32).astype(np.float64)
    values = np.sin(frames / 7.0).astype(np.float32).astype(np.float64)
    obj = keyed_object("Large", {("location", 0): (frames, values)})
    summary = api.interpolate_fcurves(compat.action_fcurves(obj), method="NATURAL", scope="ALL")
    assert summary.keys_changed == 5000
    fcurve = compat.action_fcurves(obj)[0]
    t = np.linspace(frames[0], frames[-1], 301)
    np.testing.assert_allclose(evaluate_fcurve(fcurve, t), NaturalCubic(values, frames).evaluate(t), atol=2e-5)
