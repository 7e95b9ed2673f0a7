"""The hostile-input suite's fixtures and checks (run by tests/blender/run_suite.py --suite).

Every refusal is checked three ways: the exception type, a message in the user's terms (it
names the object, the channel and the value, and none of the internal words the issue lists),
and a snapshot of everything a bake or an interpolation could touch, identical to the bit
afterwards: every action's F-curves (keys, handles, interpolation, easing, handle types,
extrapolation, flags, modifiers), every object's transform and assigned action (and slot), the
custom properties, the scene frame, the curve data, and the number of objects and actions.
"""

import faulthandler
import math
import re
import resource
import sys

import bpy
import numpy as np
import pytest

from pathpace.blender import compat

# A hang must never stall the run: a test still running after this many seconds dumps every
# thread's traceback and ends the process (ctest then reports the failure). The whole suite
# takes well under a minute.
HANG_SECONDS = 120

# Words of the implementation that a message in the user's terms never shows
# (the "Messages that do not help").
INTERNAL_TERMS = (
    "points[",
    "parameter must",
    "cannot convert",
    "distance must",
    "ArcLength",
    "Singular matrix",
    "LinAlgError",
    "NoneType' object has no attribute",
    "returned a result with an exception set",
    "-nan",
)


# Nor may a runaway allocation get Blender killed by the kernel (row 6 asked for 5.7 GiB): each
# test may grow the process's data by this much; beyond it an allocation raises MemoryError.
MEMORY_HEADROOM = 3 << 30


def _data_size():
    """The process's data segment (VmData: what RLIMIT_DATA bounds), in bytes."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmData:"):
                return int(line.split()[1]) * 1024
    return 0


@pytest.fixture(autouse=True)
def guards():
    faulthandler.dump_traceback_later(HANG_SECONDS, exit=True, file=sys.stderr)
    soft, hard = resource.getrlimit(resource.RLIMIT_DATA)
    cap = _data_size() + MEMORY_HEADROOM
    resource.setrlimit(resource.RLIMIT_DATA, (cap if hard == resource.RLIM_INFINITY else min(cap, hard), hard))
    yield
    resource.setrlimit(resource.RLIMIT_DATA, (soft, hard))
    faulthandler.cancel_dump_traceback_later()


def _clear_data():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    for collection in (bpy.data.actions, bpy.data.curves, bpy.data.meshes):
        for item in list(collection):
            collection.remove(item)
    for library in list(bpy.data.libraries):
        bpy.data.libraries.remove(library)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 250
    scene.frame_set(1)


@pytest.fixture
def scene():
    _clear_data()
    yield bpy.context.scene
    _clear_data()


# ---- building scenes ---------------------------------------------------------------------------


def empty(name, parent=None):
    obj = bpy.data.objects.new(name, None)
    bpy.context.scene.collection.objects.link(obj)
    obj.parent = parent
    return obj


def key_channel(obj, data_path, index, frames, values, *, update=True, interpolation="BEZIER"):
    """Keys (frames[i], values[i]) on one channel, written in bulk as float32 (as Blender stores
    them); ``update=False`` leaves them exactly as given (out of order, say)."""
    action = compat.ensure_action(obj, obj.name + "Action")
    fcurve = compat.ensure_fcurve(obj, action, data_path, index)
    points = fcurve.keyframe_points
    points.add(len(frames))
    with np.errstate(over="ignore", invalid="ignore"):
        co = np.column_stack([np.asarray(frames, dtype=np.float64), np.asarray(values, dtype=np.float64)])
        points.foreach_set("co", co.astype(np.float32).ravel())
    code = {"CONSTANT": 0, "LINEAR": 1, "BEZIER": 2}[interpolation]
    points.foreach_set("interpolation", np.full(len(frames), code, dtype=np.int32))
    points.foreach_set("select_control_point", np.ones(len(frames), dtype=bool))
    fcurve.select = True
    if update:
        fcurve.update()
    return fcurve


PATH_FRAMES = np.array([1.0, 20.0, 40.0, 60.0])
PATH_POINTS = np.array([[0.0, 0.0, 0.0], [4.0, 3.0, 0.5], [8.0, -1.0, 1.0], [12.0, 2.0, 0.0]])


def keyed_path(name, frames=PATH_FRAMES, points=PATH_POINTS, *, update=True):
    """An empty whose location keys are ``points`` at ``frames`` (a tidy path by default)."""
    obj = empty(name)
    points = np.asarray(points, dtype=np.float64)
    for i in range(3):
        key_channel(obj, "location", i, frames, points[:, i], update=update)
    return obj


def bezier_curve(name, points, *, handles=None, cyclic=False, scale=None):
    """A Bezier curve object through ``points`` (N, 3); FREE handles at a third of the chords
    unless ``handles`` = (left, right) is given."""
    points = np.asarray(points, dtype=np.float64)
    data = bpy.data.curves.new(name, "CURVE")
    data.dimensions = "3D"
    spline = data.splines.new("BEZIER")
    spline.bezier_points.add(len(points) - 1)
    if handles is None:
        tangent = np.gradient(points, axis=0) / 3 if len(points) > 1 else np.zeros_like(points)
        handles = (points - tangent, points + tangent)
    with np.errstate(over="ignore", invalid="ignore"):
        for attribute, values in (("co", points), ("handle_left", handles[0]), ("handle_right", handles[1])):
            spline.bezier_points.foreach_set(attribute, np.asarray(values, dtype=np.float32).ravel())
    for point in spline.bezier_points:
        point.handle_left_type = point.handle_right_type = "FREE"
    spline.use_cyclic_u = cyclic
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    if scale is not None:
        obj.scale = scale
    bpy.context.view_layer.update()
    return obj


def poly_curve(name, points):
    points = np.asarray(points, dtype=np.float64)
    data = bpy.data.curves.new(name, "CURVE")
    data.dimensions = "3D"
    spline = data.splines.new("POLY")
    spline.points.add(len(points) - 1)
    with np.errstate(over="ignore", invalid="ignore"):
        co = np.column_stack([points, np.ones(len(points))]).astype(np.float32)
    spline.points.foreach_set("co", co.ravel())
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.update()
    return obj


HELIX = np.array([[3 * math.cos(t), 3 * math.sin(t), 0.4 * t] for t in np.linspace(0, 2 * math.pi, 9)])


def select_only(*objects):
    for obj in bpy.context.scene.objects:
        obj.select_set(False)
    for obj in objects:
        obj.select_set(True)
    if objects:
        bpy.context.view_layer.objects.active = objects[0]


def all_fcurves(action):
    """Every F-curve of an action, over every slot (4.4+) or the flat list (3.4)."""
    if not compat.SLOTTED_ACTIONS:
        return list(action.fcurves)
    result = []
    for layer in action.layers:
        for strip in layer.strips:
            for channelbag in strip.channelbags:
                result.extend(channelbag.fcurves)
    return result


def set_key(fcurve, key, column, value):
    """Key ``key``'s frame (column 0) or value (1) set to ``value`` through foreach_set, as a
    script can: assigning ``key.co[1] = inf`` clamps to +-FLT_MAX, foreach_set stores inf."""
    co = key_array(fcurve).copy()
    co[key, column] = value
    fcurve.keyframe_points.foreach_set("co", co.ravel())
    assert np.array_equal(key_array(fcurve)[key, column], np.float32(value), equal_nan=True)


def baked_fcurves(obj, data_path):
    found = {fc.array_index: fc for fc in compat.action_fcurves(obj) if fc.data_path == data_path}
    return [found[i] for i in sorted(found)]


def key_array(fcurve, attribute="co"):
    n = len(fcurve.keyframe_points)
    flat = np.empty(2 * n, dtype=np.float32)
    fcurve.keyframe_points.foreach_get(attribute, flat)
    return flat.reshape(n, 2)


def assert_all_finite(obj):
    """Every key and handle of the object's action is a finite float32."""
    for fcurve in compat.action_fcurves(obj):
        for attribute in ("co", "handle_left", "handle_right"):
            values = key_array(fcurve, attribute)
            bad = np.flatnonzero(~np.isfinite(values).all(axis=1))
            assert not len(bad), (
                f"{fcurve.data_path}[{fcurve.array_index}] {attribute} of key {bad[0]}: {values[bad[0]]}"
            )


# ---- snapshots ---------------------------------------------------------------------------------

# Per-key enums and flags read one key at a time (3.4 returns zeros from their bulk reads);
# past this many keys a curve's enums are read in bulk (exact on 4.5 / 5.0).
PER_KEY_READ_LIMIT = 20_000
KEY_ENUMS = ("handle_left_type", "handle_right_type", "easing", "type")


def _float_bytes(collection, attribute, width):
    flat = np.empty(len(collection) * width, dtype=np.float32)
    collection.foreach_get(attribute, flat)
    return flat.tobytes()


def _fcurve_snapshot(fcurve):
    points = fcurve.keyframe_points
    n = len(points)
    state = {
        "flags": (
            fcurve.lock,
            fcurve.mute,
            fcurve.hide,
            fcurve.extrapolation,
            fcurve.group.name if fcurve.group else None,
        ),
        "count": n,
    }
    for attribute in ("co", "handle_left", "handle_right"):
        state[attribute] = _float_bytes(points, attribute, 2)
    for attribute in ("back", "amplitude", "period"):
        state[attribute] = _float_bytes(points, attribute, 1)
    if n <= PER_KEY_READ_LIMIT:
        # Per key: 3.4's bulk read of a linked action's interpolation returns junk that varies.
        state["enums"] = [tuple(getattr(k, name) for name in ("interpolation",) + KEY_ENUMS) for k in points]
    else:
        interpolation = np.empty(n, dtype=np.int32)
        points.foreach_get("interpolation", interpolation)
        state["interpolation"] = interpolation.tobytes()
    state["modifiers"] = [
        (m.type, m.mute, m.active, m.use_restricted_range, m.frame_start, m.frame_end, m.use_influence, m.influence)
        for m in fcurve.modifiers
    ]
    return state


def _action_snapshot(action):
    return {
        "library": action.library.filepath if action.library else None,
        "fcurves": {
            (fc.data_path, fc.array_index, n): _fcurve_snapshot(fc) for n, fc in enumerate(all_fcurves(action))
        },
        "slots": [slot.identifier for slot in action.slots] if compat.SLOTTED_ACTIONS else None,
    }


def _vector_bytes(*vectors):
    return np.array([tuple(v) for v in vectors], dtype=np.float32).tobytes()


def _object_snapshot(obj):
    anim = obj.animation_data
    state = {
        "transform": _vector_bytes(
            obj.location,
            obj.scale,
            obj.rotation_euler,
            obj.delta_location,
            obj.delta_scale,
            obj.delta_rotation_euler,
        )
        + _vector_bytes(obj.rotation_quaternion, obj.rotation_axis_angle, obj.delta_rotation_quaternion)
        + np.array(obj.matrix_parent_inverse, dtype=np.float32).tobytes(),
        "rotation_mode": obj.rotation_mode,
        "parent": obj.parent.name if obj.parent else None,
        "action": anim.action.name if anim and anim.action else None,
        "slot": (anim.action_slot.identifier if anim.action_slot else None)
        if anim and compat.SLOTTED_ACTIONS
        else None,
        "properties": {key: repr(obj[key]) for key in obj.keys() if not key.startswith("_")},  # noqa: SIM118 (ID properties)
    }
    if obj.type == "CURVE":
        splines = []
        for spline in obj.data.splines:
            if spline.type == "BEZIER":
                splines.append(
                    tuple(_float_bytes(spline.bezier_points, a, 3) for a in ("co", "handle_left", "handle_right"))
                )
            else:
                splines.append(_float_bytes(spline.points, "co", 4))
        state["splines"] = splines
    return state


def snapshot():
    """Everything an operation may change, for a bit-exact before / after comparison. The view
    layer is updated first, so animated properties hold their evaluated values (any depsgraph
    update sets them, a refused bake included)."""
    bpy.context.view_layer.update()
    scene = bpy.context.scene
    return {
        "counts": (len(bpy.data.objects), len(bpy.data.actions), len(bpy.data.curves)),
        "frame": (scene.frame_current, scene.frame_subframe),
        "objects": {(obj.name, obj.library is not None): _object_snapshot(obj) for obj in bpy.data.objects},
        "actions": {(a.name, a.library is not None): _action_snapshot(a) for a in bpy.data.actions},
    }


def assert_unchanged(before, after, path="state"):
    """Two snapshots are identical; the first difference is named."""
    if isinstance(before, dict) and isinstance(after, dict):
        assert sorted(before, key=repr) == sorted(after, key=repr), (
            f"{path}: keys {sorted(before, key=repr)} became {sorted(after, key=repr)}"
        )
        for key in before:
            assert_unchanged(before[key], after[key], f"{path}[{key!r}]")
        return
    if before != after:
        if isinstance(before, bytes) and isinstance(after, bytes) and len(before) == len(after):
            a, b = np.frombuffer(before, np.float32), np.frombuffer(after, np.float32)
            first = int(np.flatnonzero(a.view(np.uint32) != b.view(np.uint32))[0])
            raise AssertionError(f"{path} changed: float {first} was {a[first]!r}, is {b[first]!r}")
        raise AssertionError(f"{path} changed: {before!r:.300} became {after!r:.300}")


# ---- messages ----------------------------------------------------------------------------------

_NUMBER = re.compile(
    r"(?<![A-Za-z0-9_.])[-+]?(?:inf(?:inity)?|nan|(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)(?![A-Za-z0-9_])",
    re.IGNORECASE,
)


def numbers_in(message):
    # Every token the pattern finds is a float literal Python reads (inf, nan, 1e+30, ...).
    return [float(token) for token in _NUMBER.findall(message)]


def mentions_value(message, value):
    """The message shows ``value`` (as given, or as the float32 Blender stored), with its sign."""
    value = float(value)
    candidates = {value}
    with np.errstate(over="ignore"):
        candidates.add(float(np.float32(value)))
    for number in numbers_in(message):
        for candidate in candidates:
            if math.isnan(candidate) and math.isnan(number):
                return True
            if math.isinf(candidate) and number == candidate:
                return True
            # Six significant digits (``:g``) are enough to recognise a value.
            finite = math.isfinite(candidate) and math.isfinite(number)
            if finite and abs(number - candidate) <= 1e-5 * abs(candidate):
                return True
    return False


AXIS_LETTERS = "XYZW"
CHANNEL_WORDS = {
    "location": "Location",
    "rotation_euler": "Euler Rotation",
    "rotation_quaternion": "Quaternion Rotation",
    "rotation_axis_angle": "Axis-Angle Rotation",
    "scale": "Scale",
}


def mentions_channel(message, data_path, index):
    """``location[1]`` as Python names it, or ``Y Location`` as Blender's channel list does."""
    if f"{data_path}[{index}]" in message:
        return True
    word = CHANNEL_WORDS.get(data_path)
    letters = "WXYZ" if data_path in ("rotation_quaternion", "rotation_axis_angle") else AXIS_LETTERS
    return word is not None and f"{letters[index]} {word}".lower() in message.lower()


def check_message(message, *, names=(), channel=None, values=(), words=(), absent=()):
    """The message names every object / option in ``names``, the channel (data_path, index),
    each value, and each of ``words`` (case-insensitive); and no internal term or ``absent`` word."""
    for name in names:
        assert name in message, f"the message does not name {name!r}: {message!r}"
    if channel is not None:
        assert mentions_channel(message, *channel), f"the message does not name the channel {channel}: {message!r}"
    for value in values:
        assert mentions_value(message, value), f"the message does not show the value {value!r}: {message!r}"
    for word in words:
        assert word.lower() in message.lower(), f"the message does not say {word!r}: {message!r}"
    for term in INTERNAL_TERMS + tuple(absent):
        assert term not in message, f"the message shows {term!r}: {message!r}"


def assert_refused(call, errors=(ValueError,), **expected):
    """``call()`` raises one of ``errors`` with a message that passes :func:`check_message`
    (``expected``), and changes nothing. Returns the message."""
    before = snapshot()
    with pytest.raises(errors) as info:
        call()
    message = str(info.value)
    check_message(message, **expected)
    assert_unchanged(before, snapshot())
    return message


def refused_or(call, on_success, errors=(ValueError, TypeError), **expected):
    """Either a refusal as :func:`assert_refused` checks it, or a result that ``on_success``
    accepts. Returns ("refused", message) or ("done", result)."""
    before = snapshot()
    try:
        result = call()
    except errors as error:
        message = str(error)
        check_message(message, **expected)
        assert_unchanged(before, snapshot())
        return "refused", message
    on_success(result)
    return "done", result


def operator_refused(operator, expected, **properties):
    """An operator call that must report an ERROR (RuntimeError in a script) with a message that
    passes :func:`check_message`, and change nothing."""
    return assert_refused(lambda: operator(**properties), errors=(RuntimeError,), **expected)
