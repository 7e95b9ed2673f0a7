"""Every read of Blender data PathPace makes: F-curve keys, an object's location and rotation
keys, a curve object's spline, custom-property timing curves, parent spaces, and the checks
that must pass before a bake writes anything. Everything leaves here as plain arrays or the
bpy-free inputs of ``pathpace.core.bake``.

Curve objects are read from their control points, not from Blender's tessellation: Bezier
splines are cubic Bezier chains as they stand; poly splines are straight segments; NURBS of
order 2 to 4 with unit weights convert exactly (see ``nurbs``). The world matrix is applied to
the control points, which is exact because Bezier curves are affinely invariant.
"""

import math
from dataclasses import dataclass

import bpy
import numpy as np

from ..core import keyframes, nurbs, splines
from ..core.bake import ObjectState, PathSource, RotationKeys
from ..core.keyframes import Keys
from . import compat

# ---- F-curves ------------------------------------------------------------------------------


def read_keys(fcurve):
    """The F-curve's keys as float64 arrays (Blender stores float32), in one bulk read each."""
    points = fcurve.keyframe_points
    n = len(points)

    def vectors(attribute):
        flat = np.empty(2 * n, dtype=np.float32)
        points.foreach_get(attribute, flat)
        return flat.reshape(n, 2).astype(np.float64)

    select = np.empty(n, dtype=bool)
    points.foreach_get("select_control_point", select)
    return Keys(
        vectors("co"), vectors("handle_left"), vectors("handle_right"), select, compat.key_interpolations(fcurve)
    )


def can_evaluate_in_bulk(fcurve):
    """True when ``core.keyframes.evaluate_keys`` reproduces Blender's evaluation of ``fcurve``:
    no modifiers, and only CONSTANT / LINEAR / BEZIER keys."""
    if len(fcurve.modifiers) or len(fcurve.keyframe_points) == 0:
        return False
    return bool(np.all(np.isin(compat.key_interpolations(fcurve), keyframes.BULK_INTERPOLATIONS)))


def evaluate_fcurve(fcurve, frames):
    """Values of ``fcurve`` at ``frames`` (M,), as Blender's ``fcurve.evaluate`` computes them:
    in bulk where :func:`can_evaluate_in_bulk`, otherwise by Blender per frame."""
    frames = np.asarray(frames, dtype=np.float64)
    if not can_evaluate_in_bulk(fcurve):
        return np.array([fcurve.evaluate(float(f)) for f in frames])
    return keyframes.evaluate_keys(read_keys(fcurve), frames, linear_extrapolation=fcurve.extrapolation == "LINEAR")


@dataclass
class KeyedPath:
    frames: np.ndarray  # (K,) key frames, strictly increasing
    points: np.ndarray  # (K, 3) location at each key frame, in the object's parent space


@dataclass
class CurvePath:
    curve: splines.Curve  # a Bezier chain in world space
    closed: bool
    kind: str  # 'BEZIER', 'POLY' or 'NURBS'


def _channel_fcurves(obj, data_path, count):
    found = {fc.array_index: fc for fc in compat.action_fcurves(obj) if fc.data_path == data_path}
    return [found.get(i) for i in range(count)]


def _check_keys_finite(obj, fcurve, co):
    """Key frames and values as Blender stores them must be finite (named by object and channel)."""
    bad = np.flatnonzero(~np.all(np.isfinite(co), axis=1))
    if bad.size:
        i = int(bad[0])
        frame, value = co[i]
        what = f"frame {frame:g}" if not np.isfinite(frame) else f"value {value:g} at frame {frame:g}"
        raise ValueError(
            f"'{obj.name}' {fcurve.data_path}[{fcurve.array_index}] key {i} has {what}: keys must be finite"
        )


def keyed_channels(obj, data_path, count, defaults):
    """Union of the key frames of ``data_path``'s channels and every channel's value there.

    Channels without an F-curve hold ``defaults[i]``. Returns (frames (K,), values (K, count)),
    or (empty, empty) when no channel has keys. Values come from Blender's own evaluation of each
    F-curve, so whatever interpolation the animator chose is what PathPace reads. Non-finite
    keys, or values that evaluate to NaN / inf, are refused naming the object and channel.
    """
    fcurves = _channel_fcurves(obj, data_path, count)
    frame_sets = []
    for fc in fcurves:
        if fc is not None and len(fc.keyframe_points):
            co = np.empty(2 * len(fc.keyframe_points), dtype=np.float32)
            fc.keyframe_points.foreach_get("co", co)
            co = co.reshape(-1, 2).astype(np.float64)
            _check_keys_finite(obj, fc, co)
            frame_sets.append(co[:, 0])
    if not frame_sets:
        return np.empty(0), np.empty((0, count))
    frames = np.unique(np.concatenate(frame_sets))
    values = np.empty((len(frames), count))
    for i, fc in enumerate(fcurves):
        if fc is None or not len(fc.keyframe_points):
            values[:, i] = defaults[i]
        else:
            values[:, i] = evaluate_fcurve(fc, frames)
            bad = np.flatnonzero(~np.isfinite(values[:, i]))
            if bad.size:
                raise ValueError(
                    f"'{obj.name}' {data_path}[{i}] evaluates to {values[bad[0], i]:g} at frame {frames[bad[0]]:g}: "
                    "check its keys' handles and modifiers"
                )
    return frames, values


def path_from_keys(obj):
    """The object's location keys as a path: positions at their key frames (parent space)."""
    frames, points = keyed_channels(obj, "location", 3, tuple(obj.location))
    unslotted = compat.action_without_slot(obj)
    if len(frames) == 0 and unslotted is not None:
        raise ValueError(
            f"'{obj.name}' has the action '{unslotted.name}' assigned but no action slot, so none of its keys "
            "animate it: pick a slot (Object Properties > Animation) and bake again"
        )
    if len(frames) < 2:
        raise ValueError(f"object '{obj.name}' needs location keys on at least 2 frames, has {len(frames)}")
    return KeyedPath(frames, points)


def _transform(matrix, points):
    m = np.array(matrix, dtype=np.float64)
    return points @ m[:3, :3].T + m[:3, 3]


def _read_vectors(collection, attribute, width):
    flat = np.empty(len(collection) * width, dtype=np.float32)
    collection.foreach_get(attribute, flat)
    return flat.reshape(-1, width).astype(np.float64)


def path_from_curve(curve_object, spline_index=0):
    """The spline ``spline_index`` of a curve object as an exact Bezier chain in world space."""
    if curve_object is None or curve_object.type != "CURVE":
        kind = "nothing" if curve_object is None else f"a {curve_object.type.lower()}"
        name = "" if curve_object is None else f" '{curve_object.name}'"
        raise ValueError(f"the path source must be a curve object, got {kind}{name}")
    splines_ = curve_object.data.splines
    if not 0 <= spline_index < len(splines_):
        raise ValueError(
            f"curve '{curve_object.name}' has {len(splines_)} spline(s); spline_index {spline_index} does not exist"
        )
    spline = splines_[spline_index]
    cyclic = bool(spline.use_cyclic_u)
    world = curve_object.matrix_world
    if spline.type == "BEZIER":
        anchors = _transform(world, _read_vectors(spline.bezier_points, "co", 3))
        left = _transform(world, _read_vectors(spline.bezier_points, "handle_left", 3))
        right = _transform(world, _read_vectors(spline.bezier_points, "handle_right", 3))
        n = len(anchors)
        if n < (2 if not cyclic else 2):
            raise ValueError(f"Bezier spline {spline_index} of '{curve_object.name}' needs at least 2 points, has {n}")
        # anchor_i, right_i, left_{i+1}, anchor_{i+1}, ...; cyclic adds the segment back to anchor_0.
        segments = n if cyclic else n - 1
        controls = np.empty((3 * segments + (0 if cyclic else 1), 3))
        controls[0::3] = anchors[: len(controls[0::3])]
        controls[1::3] = right[:segments]
        controls[2::3] = left[1 : segments + 1] if not cyclic else np.roll(left, -1, axis=0)[:segments]
        curve = splines.Bezier(controls, closed=cyclic)
    elif spline.type in ("POLY", "NURBS"):
        co = _read_vectors(spline.points, "co", 4)
        points = _transform(world, co[:, :3])
        if spline.type == "POLY":
            chain = points if not cyclic else np.vstack([points, points[:1]])
            if len(points) < 2:
                raise ValueError(f"poly spline {spline_index} of '{curve_object.name}' needs at least 2 points")
            a, b = chain[:-1], chain[1:]
            segments = np.stack([a, (2 * a + b) / 3, (a + 2 * b) / 3, b], axis=1)
        else:
            segments, _ = nurbs.bezier_chain(
                points,
                co[:, 3],
                spline.order_u,
                endpoint=spline.use_endpoint_u,
                bezier=spline.use_bezier_u,
                cyclic=cyclic,
            )
        controls = np.vstack([segments[:, :3].reshape(-1, 3), segments[-1:, 3]])
        if cyclic:
            controls = controls[:-1]
        curve = splines.Bezier(controls, closed=cyclic)
    else:
        raise ValueError(f"spline type {spline.type} is not supported")
    return CurvePath(curve, cyclic, spline.type)


# ---- what a bake reads ---------------------------------------------------------------------


def bake_source(obj, options, scene):
    """The :class:`~pathpace.core.bake.PathSource` of ``obj``'s bake with ``options``."""
    scene_range = (float(scene.frame_start), float(scene.frame_end))
    if options.source == "KEYFRAMES":
        keyed = path_from_keys(obj)
        return PathSource(obj.name, key_frames=keyed.frames, key_points=keyed.points, scene_range=scene_range)
    name = options.curve
    curve_object = bpy.data.objects.get(name) if name else None
    if curve_object is None:
        raise ValueError(f"no curve object named {name!r}" if name else "source CURVE needs a curve object (curve=...)")
    if curve_object == obj:
        raise ValueError(f"object '{obj.name}' cannot follow itself")
    return PathSource(
        obj.name, curve=path_from_curve(curve_object, int(options.spline_index)).curve, scene_range=scene_range
    )


def object_state(obj):
    """The baked object's current transform, as far as its channel values depend on it."""
    return ObjectState(
        obj.rotation_mode,
        tuple(obj.rotation_quaternion),
        tuple(obj.rotation_euler),
        tuple(obj.delta_location),
        tuple(obj.delta_rotation_quaternion),
        tuple(obj.delta_rotation_euler),
    )


def rotation_keys(obj):
    """The object's own rotation keys in its rotation mode (:class:`~pathpace.core.bake.RotationKeys`)."""
    mode = obj.rotation_mode
    if mode == "QUATERNION":
        frames, values = keyed_channels(obj, "rotation_quaternion", 4, tuple(obj.rotation_quaternion))
    elif mode == "AXIS_ANGLE":
        frames, values = keyed_channels(obj, "rotation_axis_angle", 4, tuple(obj.rotation_axis_angle))
    else:
        frames, values = keyed_channels(obj, "rotation_euler", 3, tuple(obj.rotation_euler))
    return RotationKeys(frames, values, mode)


def property_values(obj, name, frames):
    """The keyed custom property ``name`` of ``obj`` at ``frames`` (timing CURVE)."""
    data_path = f'["{name}"]'
    for fcurve in compat.action_fcurves(obj):
        if fcurve.data_path == data_path:
            return evaluate_fcurve(fcurve, frames)
    raise ValueError(
        f"timing CURVE reads the F-curve of the custom property {name!r} of '{obj.name}', "
        f"which has none (add the property and key it)"
    )


def check_writable(obj, options):
    """Data Blender would not keep, and locked F-curves, are never written: refuse before anything
    changes. (A linked action on a local object is baked into a new local action instead:
    :func:`needs_local_action`.)"""
    reason = compat.not_editable_reason(obj)
    if reason is not None:
        raise ValueError(
            f"'{obj.name}' is {reason}: its animation cannot be changed in this file "
            "(make it local, or add a library override, and bake again)"
        )
    if options.new_action or needs_local_action(obj):
        return  # the bake goes into a fresh copy
    paths = {"location"}
    if options.orientation != "NONE":
        paths.add(object_state(obj).rotation_path)
    locked = [
        f"{fc.data_path}[{fc.array_index}]" for fc in compat.action_fcurves(obj) if fc.data_path in paths and fc.lock
    ]
    if locked:
        raise ValueError(f"F-curve(s) {', '.join(locked)} of '{obj.name}' are locked; unlock them to bake")


def needs_local_action(obj):
    """True when the object's action is linked (or not editable): the bake goes into a local copy."""
    action = compat.assigned_action(obj)
    return action is not None and compat.not_editable_reason(action) is not None


def bake_warnings(obj, options):
    """What the user should know before the bake changes ``obj``."""
    warnings = []
    active = [c.name for c in obj.constraints if not c.mute and c.influence > 0]
    if active:
        warnings.append(f"constraint(s) {', '.join(active)} on '{obj.name}' act on top of the baked channels")
    action = compat.assigned_action(obj)
    if needs_local_action(obj):
        warnings.append(
            f"the action '{action.name}' of '{obj.name}' is {compat.not_editable_reason(action)}: baked into a "
            f"new local action '{obj.name}PathPace' instead (the linked action is unchanged)"
        )
    elif action is not None and action.users > 1 and not options.new_action:
        warnings.append(f"action '{action.name}' has {action.users} users: the bake changes it for all of them")
    return warnings


def _animation_data_moves(datablock):
    anim = getattr(datablock, "animation_data", None) if datablock is not None else None
    return anim is not None and (anim.action is not None or len(anim.drivers) or len(anim.nla_tracks))


def parent_chain_is_static(obj):
    """True only when nothing can move obj's parent space over time: an OBJECT parent chain
    without animation (object, data or shape keys), drivers, NLA or constraints (object or pose).
    Anything else (bone and vertex parents included) is sampled frame by frame."""
    child, parent = obj, obj.parent
    while parent is not None:
        if child.parent_type != "OBJECT" or len(parent.constraints):
            return False
        data = parent.data
        for datablock in (parent, data, getattr(data, "shape_keys", None)):
            if _animation_data_moves(datablock):
                return False
        if parent.pose is not None and any(len(bone.constraints) for bone in parent.pose.bones):
            return False
        child, parent = parent, parent.parent
    return True


def _parent_space(obj):
    """P with world = P @ basis: matrix_world @ matrix_basis^-1, which covers every parent type
    (object, bone, vertex) and matrix_parent_inverse."""
    try:
        return np.array(obj.matrix_world) @ np.linalg.inv(np.array(obj.matrix_basis))
    except np.linalg.LinAlgError:
        raise ValueError(f"object '{obj.name}' has a zero scale: its parent space cannot be computed") from None


def parent_matrices(obj, frames, scene, progress=None):
    """P(f) per baked frame, (F, 4, 4), or one (4, 4) when it cannot change. A moving parent
    chain is sampled with ``scene.frame_set`` per frame, the scene's frame restored afterwards."""
    if obj.parent is None:
        return np.eye(4)
    if parent_chain_is_static(obj):
        return _parent_space(obj)
    current = (scene.frame_current, scene.frame_subframe)
    matrices = np.empty((len(frames), 4, 4))
    try:
        for n, frame in enumerate(frames):
            whole = math.floor(frame)
            scene.frame_set(int(whole), subframe=float(frame - whole))
            # The object's own animation is what the bake replaces; only its parent chain matters.
            matrices[n] = _parent_space(obj)
            if progress is not None and n % 64 == 0:
                progress(n / len(frames))
    finally:
        scene.frame_set(current[0], subframe=current[1])
    return matrices
