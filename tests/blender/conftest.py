"""Fixtures for the headless Blender suite: a clean scene per test and keyed objects built in
bulk (the add-on is installed and enabled by run_suite.py before pytest starts)."""

import bpy
import numpy as np
import pytest

from pathpace.blender import compat


def _clear_data():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for collection in (bpy.data.actions, bpy.data.curves):
        for item in list(collection):
            collection.remove(item)


@pytest.fixture
def scene():
    _clear_data()
    yield bpy.context.scene
    _clear_data()


def keyed_object(name, channels, interpolation="BEZIER"):
    """An empty keyed from ``channels``: {(data_path, index): (frames, values)}; all keys selected."""
    obj = bpy.data.objects.new(name, None)
    bpy.context.scene.collection.objects.link(obj)
    action = compat.ensure_action(obj, name + "Action")
    for (data_path, index), (frames, values) in channels.items():
        fcurve = compat.ensure_fcurve(obj, action, data_path, index)
        points = fcurve.keyframe_points
        points.add(len(frames))
        points.foreach_set("co", np.column_stack([frames, values]).astype(np.float32).ravel())
        code = {"CONSTANT": 0, "LINEAR": 1, "BEZIER": 2}[interpolation]
        points.foreach_set("interpolation", np.full(len(frames), code, dtype=np.int32))
        points.foreach_set("select_control_point", np.ones(len(frames), dtype=bool))
        fcurve.select = True
        fcurve.update()
    return obj


def select_only(*objects):
    for obj in bpy.context.scene.objects:
        obj.select_set(False)
    for obj in objects:
        obj.select_set(True)
    if objects:
        bpy.context.view_layer.objects.active = objects[0]


def evaluate_fcurve(fcurve, frames):
    """Blender's own evaluation of an F-curve at each frame (Blender has no bulk evaluate)."""
    return np.array([fcurve.evaluate(float(f)) for f in frames])


def fcurve_state(fcurve):
    """Everything about the keys that an operation may change, for exact before/after checks."""
    n = len(fcurve.keyframe_points)
    state = {}
    for attribute in ("co", "handle_left", "handle_right"):
        data = np.empty(n * 2, dtype=np.float64)
        fcurve.keyframe_points.foreach_get(attribute, data)
        state[attribute] = data
    state["interpolation"] = compat.key_interpolations(fcurve)  # bulk enum reads of linked keys fail in 3.4
    state["handle_types"] = [(k.handle_left_type, k.handle_right_type) for k in fcurve.keyframe_points]
    return state


def action_state(obj):
    """fcurve_state of every F-curve of the object's action, keyed by (data_path, index)."""
    return {(fc.data_path, fc.array_index): fcurve_state(fc) for fc in compat.action_fcurves(obj)}


def assert_same_state(before, after):
    """Two fcurve_state / action_state snapshots are identical, to the bit."""
    if isinstance(before, dict) and "co" not in before:
        assert sorted(before) == sorted(after), f"F-curves differ: {sorted(before)} vs {sorted(after)}"
        for name in before:
            assert_same_state(before[name], after[name])
        return
    for key in before:
        np.testing.assert_array_equal(np.asarray(before[key]), np.asarray(after[key]), err_msg=key)
