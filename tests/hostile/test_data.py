"""Degenerate and protected data: empty, single and coincident points; keys out of order;
linked (library) objects and actions; locked and muted F-curves; an action without a slot."""

import os
import tempfile

import bpy
import numpy as np
import pytest
from conftest import (
    HELIX,
    PATH_FRAMES,
    PATH_POINTS,
    all_fcurves,
    assert_all_finite,
    assert_refused,
    assert_unchanged,
    baked_fcurves,
    bezier_curve,
    empty,
    key_array,
    key_channel,
    keyed_path,
    poly_curve,
    refused_or,
    snapshot,
)

from pathpace import api
from pathpace.blender import compat

# ---- empty, single, coincident ------------------------------------------------------------------


@pytest.mark.parametrize("count", [0, 1])
def test_too_few_location_keys_are_refused_naming_the_object(scene, count):
    obj = empty("Rocket")
    if count:
        for i in range(3):
            key_channel(obj, "location", i, [5.0], [1.0])
    else:  # keys, but none on location
        key_channel(obj, "rotation_euler", 0, [1.0, 20.0], [0.0, 1.0])
    assert_refused(lambda: api.bake_path(obj), names=["Rocket"], words=["location"])


def test_keys_on_one_frame_only_are_refused(scene):
    obj = empty("Rocket")
    for i in range(3):
        key_channel(obj, "location", i, [5.0, 5.0], [1.0, 2.0])
    assert_refused(lambda: api.bake_path(obj), names=["Rocket"])


@pytest.mark.parametrize("timing", ["CONSTANT", "EASE"])
def test_every_key_at_one_point_is_refused_naming_the_object(scene, timing):
    """A zero-length path: no speed to give it (the issue: 'ArcLength: zero length' named nothing)."""
    obj = keyed_path("Rocket", points=np.tile([[1.0, 2.0, 3.0]], (4, 1)))
    assert_refused(lambda: api.bake_path(obj, timing=timing), names=["Rocket"])


def test_every_key_at_one_point_with_keep_timing_stays_put_or_is_refused(scene):
    """Timing KEEP on a still object: holding the point is the one sensible result."""
    obj = keyed_path("Rocket", points=np.tile([[1.0, 2.0, 3.0]], (4, 1)))

    def still(summary):
        for i, fcurve in enumerate(baked_fcurves(obj, "location")):
            np.testing.assert_array_equal(key_array(fcurve)[:, 1], np.float32([1.0, 2.0, 3.0][i]))

    refused_or(lambda: api.bake_path(obj, timing="KEEP"), still, names=["Rocket"])


@pytest.mark.parametrize("interpolation", ["CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "B_SPLINE", "LINEAR"])
@pytest.mark.parametrize("timing", ["CONSTANT", "KEEP"])
def test_two_coincident_keys_in_a_path_bake_finite(scene, interpolation, timing):
    """An object holding still between two keys is ordinary animation: it bakes, finitely, from
    the first key's position to the last one's."""
    if interpolation == "B_SPLINE" and timing == "KEEP":
        pytest.skip("B_SPLINE cannot keep key frames (refused by design)")
    points = PATH_POINTS.copy()
    points[2] = points[1]
    obj = keyed_path("Rocket", points=points)
    if interpolation == "B_SPLINE" and len(np.unique(points, axis=0)) < 4:
        # An approximating B-spline needs 4 different positions: a plain-words refusal.
        assert_refused(
            lambda: api.bake_path(obj, interpolation=interpolation, timing=timing),
            names=["Rocket"],
            words=["B_SPLINE", "4 different keyed positions"],
        )
        return
    api.bake_path(obj, interpolation=interpolation, timing=timing)
    assert_all_finite(obj)
    for i, fcurve in enumerate(baked_fcurves(obj, "location")):
        values = key_array(fcurve)[:, 1]
        np.testing.assert_allclose([values[0], values[-1]], points[[0, -1], i], atol=1e-5)


@pytest.mark.parametrize("points", [1, "coincident"], ids=["single", "coincident"])
@pytest.mark.parametrize("kind", ["BEZIER", "POLY"])
def test_degenerate_curve_is_refused_naming_it(scene, points, kind):
    coordinates = HELIX[:1] if points == 1 else np.tile(HELIX[:1], (4, 1))
    if kind == "BEZIER":
        bezier_curve("Track", coordinates, handles=(coordinates, coordinates))
    else:
        poly_curve("Track", coordinates)
    mover = empty("Mover")
    assert_refused(
        lambda: api.bake_path(mover, source="CURVE", curve="Track", frame_start=1, frame_end=40), names=["Track"]
    )


def test_curve_without_splines_is_refused_naming_it(scene):
    data = bpy.data.curves.new("Track", "CURVE")
    bpy.context.scene.collection.objects.link(bpy.data.objects.new("Track", data))
    mover = empty("Mover")
    assert_refused(
        lambda: api.bake_path(mover, source="CURVE", curve="Track", frame_start=1, frame_end=40), names=["Track"]
    )


# ---- keys out of order (foreach_set without update()) ------------------------------------------


def scrambled(obj_name="Rocket"):
    order = [0, 2, 1, 3]
    return keyed_path(obj_name, frames=PATH_FRAMES[order], points=PATH_POINTS[order], update=False)


def test_bake_of_keys_out_of_order_is_refused_or_follows_them_in_time(scene):
    """Either a refusal naming the object and channel, or the bake of the keys sorted by frame
    (what Blender itself shows after update())."""
    obj = scrambled()
    reference = keyed_path("Sorted")
    expected = api.plan_bakes([reference], api.BakeOptions())[0].channels["location"]

    def as_sorted(summary):
        written = np.column_stack([key_array(fc)[:, 1] for fc in baked_fcurves(obj, "location")])
        np.testing.assert_allclose(written, expected, atol=1e-5)

    refused_or(lambda: api.bake_path(obj), as_sorted, names=["Rocket"], words=["location"])


@pytest.mark.parametrize("method", ["CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "MONOTONE", "B_SPLINE"])
@pytest.mark.parametrize("output", ["HANDLES", "BAKE"])
def test_interpolate_keys_out_of_order_is_refused_or_leaves_them_in_order(scene, method, output):
    """Row 4 (IndexError / OverflowError tracebacks): a refusal naming the channel, or keys
    in frame order with finite handles."""
    obj = empty("Dial")
    fcurve = key_channel(obj, "location", 1, [1.0, 25.0, 10.0, 40.0], [0.0, -1.0, 2.0, 3.0], update=False)

    def ordered(summary):
        frames = key_array(fcurve)[:, 0]
        assert np.all(np.diff(frames) > 0), frames
        assert_all_finite(obj)

    refused_or(
        lambda: api.interpolate_fcurves([fcurve], method, scope="ALL", output=output),
        ordered,
        channel=("location", 1),
    )


# ---- linked data --------------------------------------------------------------------------------


def library_with_object(directory):
    """A .blend holding 'LibRocket' (keyed along the tidy path, with its action 'LibAction'),
    written and then removed from this file: it only comes back linked."""
    obj = keyed_path("LibRocket")
    action = compat.assigned_action(obj)
    action.name = "LibAction"
    path = os.path.join(directory, "library.blend")
    bpy.data.libraries.write(path, {obj, action}, fake_user=True)
    bpy.data.objects.remove(obj)
    bpy.data.actions.remove(action)
    return path


def link(path, objects=(), actions=()):
    with bpy.data.libraries.load(path, link=True) as (source, target):
        target.objects = list(objects)
        target.actions = list(actions)
    return target


@pytest.fixture
def library(scene):
    with tempfile.TemporaryDirectory() as directory:
        yield library_with_object(directory)


def test_linked_object_is_refused_up_front(library):
    obj = link(library, objects=["LibRocket"]).objects[0]
    bpy.context.scene.collection.objects.link(obj)
    assert obj.library is not None
    message = assert_refused(lambda: api.bake_path(obj), names=["LibRocket"])
    assert "link" in message.lower() or "librar" in message.lower(), message


def test_linked_object_in_bake_paths_is_refused_before_any_other_is_written(library):
    obj = link(library, objects=["LibRocket"]).objects[0]
    bpy.context.scene.collection.objects.link(obj)
    local = keyed_path("Local")
    assert_refused(lambda: api.bake_paths([local, obj]), names=["LibRocket"])


def test_linked_action_is_refused_or_baked_into_a_new_local_action(library):
    """A local object playing a linked action: the bake never writes through the library (the
    keys would come back on reload). A refusal, or a new local action with a warning."""
    action = link(library, actions=["LibAction"]).actions[0]
    obj = empty("Local")
    compat.assign_action(obj, action)
    if compat.SLOTTED_ACTIONS and obj.animation_data.action_slot is None:
        obj.animation_data.action_slot = action.slots[0]
    linked_before = snapshot()["actions"]

    def local_copy(summary):
        assert_unchanged(linked_before[("LibAction", True)], snapshot()["actions"][("LibAction", True)])
        assigned = compat.assigned_action(obj)
        assert assigned.library is None, "the bake wrote into the linked action"
        assert any("link" in w.lower() or "librar" in w.lower() for w in summary.warnings), summary.warnings
        assert len(baked_fcurves(obj, "location")[0].keyframe_points) == len(summary.frames)

    refused_or(lambda: api.bake_path(obj), local_copy, names=["Local"])


@pytest.mark.parametrize("output", ["HANDLES", "BAKE"])
def test_interpolating_linked_fcurves_is_refused_or_skipped(library, output):
    action = link(library, actions=["LibAction"]).actions[0]
    fcurves = all_fcurves(action)

    def skipped(summary):
        assert summary.curves_changed == 0, "a linked F-curve was written"
        assert summary.warnings and all("link" in w.lower() or "librar" in w.lower() for w in summary.warnings)

    before = snapshot()
    refused_or(lambda: api.interpolate_fcurves(fcurves, scope="ALL", output=output), skipped, words=[])
    assert_unchanged(before, snapshot())


# ---- locked, muted ------------------------------------------------------------------------------


@pytest.mark.parametrize("data_path,index,orientation", [("location", 1, "NONE"), ("rotation_euler", 2, "TANGENT")])
def test_locked_fcurve_is_refused_naming_the_channel(scene, data_path, index, orientation):
    obj = keyed_path("Rocket")
    if data_path != "location":
        for i in range(3):
            key_channel(obj, data_path, i, [1.0, 60.0], [0.0, 0.0])
    next(fc for fc in compat.action_fcurves(obj) if (fc.data_path, fc.array_index) == (data_path, index)).lock = True
    assert_refused(
        lambda: api.bake_path(obj, orientation=orientation),
        names=["Rocket"],
        channel=(data_path, index),
        words=["lock"],
    )


def test_locked_fcurve_is_skipped_by_interpolate_with_a_warning(scene):
    obj = empty("Dial")
    locked = key_channel(obj, "location", 0, [1.0, 10.0, 20.0], [0.0, 1.0, 0.0])
    free = key_channel(obj, "location", 1, [1.0, 10.0, 20.0], [0.0, 1.0, 0.0])
    locked.lock = True
    before = snapshot()["actions"]
    summary = api.interpolate_fcurves([locked, free], scope="ALL")
    assert summary.curves_changed == 1
    assert any("location[0]" in w and "lock" in w for w in summary.warnings), summary.warnings
    after = snapshot()["actions"]
    (name,) = list(before)
    locked_key = next(k for k in before[name]["fcurves"] if k[:2] == ("location", 0))
    assert_unchanged(before[name]["fcurves"][locked_key], after[name]["fcurves"][locked_key])


def test_muted_location_fcurve_is_refused_or_baked_with_a_warning(scene):
    """A muted channel has no effect on the object: baking into it silently would show nothing."""
    obj = keyed_path("Rocket")
    baked_fcurves(obj, "location")[1].mute = True

    def warned(summary):
        assert any("location[1]" in w and "mute" in w.lower() for w in summary.warnings), summary.warnings

    refused_or(lambda: api.bake_path(obj), warned, names=["Rocket"], channel=("location", 1), words=["mute"])


def test_muted_fcurve_is_interpolated_like_any_other(scene):
    """Muting is about evaluation; Blender's own Graph Editor tools edit muted curves."""
    obj = empty("Dial")
    fcurve = key_channel(obj, "location", 0, [1.0, 10.0, 20.0, 30.0], [0.0, 1.0, 0.0, 2.0])
    fcurve.mute = True
    summary = api.interpolate_fcurves([fcurve], scope="ALL")
    assert summary.curves_changed == 1
    assert fcurve.mute


@pytest.mark.skipif(not compat.SLOTTED_ACTIONS, reason="slots exist from Blender 4.4")
def test_action_assigned_without_a_slot_is_named_as_such(scene):
    """4.5 / 5.0: 'needs location keys on at least 2 frames, has 0' although the keys exist."""
    source = keyed_path("Source")
    action = compat.assigned_action(source)
    obj = empty("Rocket")
    obj.animation_data_create().action = action
    obj.animation_data.action_slot = None

    def baked(summary):
        assert summary.keys_written > 0

    refused_or(lambda: api.bake_path(obj), baked, names=["Rocket"], words=["slot"], absent=["has 0"])
