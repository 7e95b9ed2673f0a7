"""Regression tests for the data-loss and crash rows of issue 15, on every Blender: linked data,
Blender's key merging, mirrored and zero-scale parents, bad keys, wrong types, backwards
fractions. (The breadth of hostile input is tests/hostile/.)"""

import math
import os
import tempfile

import bpy
import numpy as np
import pytest
from conftest import action_state, assert_same_state, fcurve_state, keyed_object, select_only

from pathpace import api
from pathpace.blender import compat, sources, write

FRAMES = np.array([1.0, 20.0, 40.0, 60.0])
POINTS = np.array([[0.0, 0.0, 0.0], [4.0, 3.0, 0.0], [8.0, -2.0, 1.0], [12.0, 0.0, 0.0]])


def keyed(name):
    return keyed_object(name, {("location", i): (FRAMES, POINTS[:, i]) for i in range(3)})


def key_count(obj, data_path="location"):
    return sum(len(fc.keyframe_points) for fc in compat.action_fcurves(obj) if fc.data_path == data_path)


def circle(name="Path", radius=5.0):
    bpy.ops.curve.primitive_bezier_circle_add(radius=radius)
    curve = bpy.context.active_object
    curve.name = name
    return curve


# ---- row 1: linked data ------------------------------------------------------------------------


@pytest.fixture
def linked(scene):
    """An object and its action written to a library .blend and linked back."""
    obj = keyed("Linked")
    action = compat.assigned_action(obj)
    folder = tempfile.mkdtemp()
    path = os.path.join(folder, "library.blend")
    bpy.data.libraries.write(path, {obj, action}, fake_user=True)
    bpy.data.objects.remove(obj)
    bpy.data.actions.remove(action)
    with bpy.data.libraries.load(path, link=True) as (source, target):
        target.objects = ["Linked"]
        target.actions = list(source.actions)
    linked_object = bpy.data.objects["Linked"]
    scene.collection.objects.link(linked_object)
    yield linked_object, bpy.data.actions[0]
    for library in list(bpy.data.libraries):
        bpy.data.libraries.remove(library)


def test_a_linked_object_is_refused_and_nothing_changes(linked):
    obj, _ = linked
    before = action_state(obj)
    with pytest.raises(ValueError, match="'Linked' is linked from the library '.*library.blend': its animation cannot"):
        api.bake_path(obj)
    assert_same_state(before, action_state(obj))


def test_a_linked_action_on_a_local_object_is_baked_into_a_local_copy(linked):
    _, action = linked
    local = bpy.data.objects.new("Local", None)
    bpy.context.scene.collection.objects.link(local)
    compat.assign_action(local, action)
    before = action_state(local)
    summary = api.bake_path(local, step=2.0)
    new_action = compat.assigned_action(local)
    assert new_action is not action and new_action.library is None and summary.action == new_action.name
    assert any("linked from the library" in warning and "new local action" in warning for warning in summary.warnings)
    linked_after = {(fc.data_path, fc.array_index): fcurve_state(fc) for fc in compat.action_fcurves(local, action)}
    assert_same_state(before, linked_after)  # the linked action is unchanged
    assert key_count(local) == summary.keys_written  # every key written is there


def test_fcurves_of_a_linked_action_are_skipped_not_written(linked):
    _, action = linked
    fcurves = compat.action_fcurves(linked[0])
    summary = api.interpolate_fcurves(fcurves, scope="ALL")
    assert summary.curves_changed == 0 and all("linked from the library" in w for w in summary.warnings)


# ---- row 2: Blender merges keys closer than 0.01 frame -----------------------------------------


def test_steps_blender_would_merge_are_refused_up_front(scene):
    obj = keyed("Dense")
    before = action_state(obj)
    if compat.KEY_MERGE_DISTANCE:
        with pytest.raises(ValueError, match="step 0.001 is too small: Blender merges keys closer than 0.01 frame"):
            api.bake_path(obj, step=0.001)
        assert_same_state(before, action_state(obj))
    summary = api.bake_path(obj, step=0.0125 if compat.KEY_MERGE_DISTANCE else 0.001, frame_end=30)
    assert key_count(obj) == summary.keys_written + 6  # the keys after the range stay (frames 40, 60)


def test_the_key_count_is_verified_after_writing(scene, monkeypatch):
    """With the planning's merge bound switched off, Blender's merge is caught by the check after writing."""
    if not compat.KEY_MERGE_DISTANCE:
        pytest.skip("this Blender keeps keys 0.001 apart: nothing to merge")
    obj = keyed("Merged")
    monkeypatch.setattr(compat, "KEY_MERGE_DISTANCE", 0.0)
    with pytest.raises(write.KeysLost, match=r"location\[0\]: Blender kept \d+ of the \d+ keys written"):
        api.bake_path(obj, step=0.005, frame_end=5)


# ---- row 3: mirrored parents keep a continuous orientation ------------------------------------


@pytest.mark.parametrize("scale", [(-1.0, 1.0, 1.0), (-1.0, -1.0, -1.0), (2.0, -3.0, 0.5)])
def test_a_mirrored_parent_gives_a_continuous_orientation(scene, scale):
    curve = circle()
    parent = bpy.data.objects.new("Mirror", None)
    scene.collection.objects.link(parent)
    parent.scale = scale
    parent.rotation_euler = (0.3, -0.2, 0.5)
    child = bpy.data.objects.new("Child", None)
    scene.collection.objects.link(child)
    child.parent = parent
    child.rotation_mode = "QUATERNION"
    api.bake_path(
        child, source="CURVE", curve=curve, timing="CONSTANT", frame_start=1, frame_end=121, orientation="TANGENT"
    )
    world = []
    for frame in range(1, 122, 2):
        scene.frame_set(frame)
        world.append(np.array(child.matrix_world.to_3x3().normalized()))
    world = np.array(world)
    # The forward axis (local Y) turns with the circle: 2 pi over 120 frames, 0.105 rad per 2 frames.
    forward = world[:, :, 1] / np.linalg.norm(world[:, :, 1], axis=1, keepdims=True)
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", forward[1:], forward[:-1]), -1, 1))
    assert turn.max() < 0.2, f"orientation jumps by {turn.max():.3f} rad"
    up = world[:, :, 2] / np.linalg.norm(world[:, :, 2], axis=1, keepdims=True)
    assert np.all(np.abs(np.einsum("ij,ij->i", up[1:], up[:-1])) > 0.99)


def test_a_zero_scale_parent_is_a_clear_error(scene):
    curve = circle()
    parent = bpy.data.objects.new("Flat", None)
    scene.collection.objects.link(parent)
    parent.scale = (1.0, 0.0, 1.0)
    child = keyed("Child")
    child.parent = parent
    before = action_state(child)
    with pytest.raises(ValueError, match="'Child'.*(zero scale|singular|cannot be inverted)"):
        api.bake_path(child, source="CURVE", curve=curve, timing="CONSTANT", orientation="TANGENT")
    assert_same_state(before, action_state(child))


# ---- row 4 and the messages: keys Blender itself would not evaluate --------------------------


def test_an_inf_key_is_named_by_object_channel_and_key(scene):
    obj = keyed("Bad")
    fcurve = next(fc for fc in compat.action_fcurves(obj) if fc.array_index == 1)
    co = np.empty(2 * len(fcurve.keyframe_points), dtype=np.float32)
    fcurve.keyframe_points.foreach_get("co", co)
    co[5] = np.inf  # key 2's value (RNA assignment would clamp it to the float32 maximum)
    fcurve.keyframe_points.foreach_set("co", co)
    before = action_state(obj)
    with pytest.raises(ValueError, match=r"'Bad' location\[1\] key 2 has value inf at frame 40: keys must be finite"):
        api.bake_path(obj)
    with pytest.raises(ValueError, match=r"location\[1\], key 2 \(frame 40\) has value inf"):
        api.interpolate_fcurves([fcurve], scope="ALL", output="BAKE")
    assert_same_state(before, action_state(obj))


def test_keys_out_of_order_are_refused_by_every_method(scene):
    obj = keyed("Unsorted")
    fcurve = next(fc for fc in compat.action_fcurves(obj) if fc.array_index == 0)
    co = np.array([1.0, 0.0, 40.0, 4.0, 20.0, 8.0, 60.0, 12.0], dtype=np.float32)
    fcurve.keyframe_points.foreach_set("co", co)  # no update(): left out of order
    before = action_state(obj)
    for method in ("CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "MONOTONE", "B_SPLINE"):
        for output in ("HANDLES", "BAKE"):
            with pytest.raises(
                ValueError, match=r"location\[0\], keys 1 and 2 are not in frame order \(frames 40, 20\)"
            ):
                api.interpolate_fcurves([fcurve], method=method, scope="ALL", output=output)
    select_only(obj)
    with pytest.raises(RuntimeError, match="not in frame order"):
        bpy.ops.pathpace.interpolate_fcurves(scope="ALL", output="BAKE")
    assert_same_state(before, action_state(obj))


# ---- rows 9 - 11: fractions that fall, wrong types, the curve as an object ---------------------


def test_a_fraction_that_runs_backwards_is_refused(scene):
    obj = keyed("Backwards")
    obj["pathpace_timing"] = 0.0
    for frame, value in ((1, 0.0), (30, 0.8), (60, 0.4)):
        obj["pathpace_timing"] = value
        obj.keyframe_insert('["pathpace_timing"]', frame=frame)
    before = action_state(obj)
    with pytest.raises(ValueError, match="'pathpace_timing' falls from .* it must never decrease"):
        api.bake_path(obj, timing="CURVE")
    assert_same_state(before, action_state(obj))


@pytest.mark.parametrize("bad", [None, "Cube", 3])
def test_wrong_types_are_type_errors_naming_the_entry(scene, bad):
    obj = keyed("Typed")
    with pytest.raises(TypeError, match=r"objects\[1\] must be a Object, got"):
        api.bake_paths([obj, bad])
    with pytest.raises(TypeError, match="obj must be an Object"):
        api.bake_path(bad)
    fcurve = compat.action_fcurves(obj)[0]
    with pytest.raises(TypeError, match=r"fcurves\[1\] must be a FCurve"):
        api.interpolate_fcurves([fcurve, bad])


def test_a_mesh_datablock_is_not_an_object(scene):
    mesh = bpy.data.meshes.new("Data")
    with pytest.raises(TypeError, match=r"objects\[0\] must be a Object, got Mesh"):
        api.bake_paths([mesh])
    bpy.data.meshes.remove(mesh)


def test_the_curve_may_be_given_as_the_object(scene):
    curve = circle("Ring")
    mover = bpy.data.objects.new("Mover", None)
    scene.collection.objects.link(mover)
    by_object = api.bake_path(mover, source="CURVE", curve=curve, frame_start=1, frame_end=50)
    by_name = api.bake_path(mover, source="CURVE", curve="Ring", frame_start=1, frame_end=50)
    assert by_object.length == by_name.length and by_object.keys_written == by_name.keys_written


@pytest.mark.parametrize(
    "options, message",
    [
        (dict(frame_start=-1.7e308, frame_end=1.7e308), r"frame_start must lie in \[-1.04857e\+06, 1.04857e\+06\]"),
        (dict(spline_index=math.nan), "spline_index must be an integer, got nan"),
        (dict(tension=1e308), r"tension must lie in \[-1, 1\], got 1e\+308"),
    ],
)
def test_out_of_range_options_are_refused(scene, options, message):
    obj = keyed("Range")
    before = action_state(obj)
    with pytest.raises(ValueError, match=message):
        api.bake_path(obj, **options)
    assert_same_state(before, action_state(obj))


def test_operator_properties_have_the_api_ranges_as_hard_limits(scene):
    from pathpace.blender import properties
    from pathpace.core.options import RANGES

    definitions = properties.bake_path_properties()
    for name, (low, high) in RANGES.items():
        keywords = definitions[name].keywords
        assert (keywords["min"], keywords["max"]) == (low, high), name


def test_an_action_without_a_slot_is_named(scene):
    if not compat.SLOTTED_ACTIONS:
        pytest.skip("actions have slots from Blender 4.4 on")
    obj = keyed("Slotless")
    obj.animation_data.action_slot = None
    with pytest.raises(ValueError, match="'Slotless' has the action 'SlotlessAction' assigned but no action slot"):
        api.bake_path(obj)


def test_sources_read_what_blender_evaluates(scene):
    obj = keyed("Reads")
    frames, values = sources.keyed_channels(obj, "location", 3, (0.0, 0.0, 0.0))
    np.testing.assert_array_equal(frames, FRAMES)
    np.testing.assert_allclose(values, POINTS, atol=1e-6)
