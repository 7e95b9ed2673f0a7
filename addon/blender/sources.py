"""Reading paths out of Blender: an object's location keys, or a curve object's spline.

Curve objects are read from their control points, not from Blender's tessellation: Bezier
splines are cubic Bezier chains as they stand; poly splines are straight segments; NURBS of
order 2 to 4 with unit weights convert exactly (see ``nurbs``). The world matrix is applied to
the control points, which is exact because Bezier curves are affinely invariant.
"""

from dataclasses import dataclass

import numpy as np

from . import compat, fcurves as fcurve_io
from ..core import nurbs, splines


@dataclass
class KeyedPath:
    frames: np.ndarray   # (K,) key frames, strictly increasing
    points: np.ndarray   # (K, 3) location at each key frame, in the object's parent space


@dataclass
class CurvePath:
    curve: splines.Curve  # a Bezier chain in world space
    closed: bool
    kind: str             # 'BEZIER', 'POLY' or 'NURBS'


def _channel_fcurves(obj, data_path, count):
    found = {fc.array_index: fc for fc in compat.action_fcurves(obj) if fc.data_path == data_path}
    return [found.get(i) for i in range(count)]


def keyed_channels(obj, data_path, count, defaults):
    """Union of the key frames of ``data_path``'s channels and every channel's value there.

    Channels without an F-curve hold ``defaults[i]``. Returns (frames (K,), values (K, count)),
    or (empty, empty) when no channel has keys. Values come from Blender's own evaluation of each
    F-curve, so whatever interpolation the animator chose is what PathPace reads.
    """
    fcurves = _channel_fcurves(obj, data_path, count)
    frame_sets = []
    for fc in fcurves:
        if fc is not None and len(fc.keyframe_points):
            co = np.empty(2 * len(fc.keyframe_points), dtype=np.float32)
            fc.keyframe_points.foreach_get("co", co)
            frame_sets.append(co[0::2].astype(np.float64))
    if not frame_sets:
        return np.empty(0), np.empty((0, count))
    frames = np.unique(np.concatenate(frame_sets))
    values = np.empty((len(frames), count))
    for i, fc in enumerate(fcurves):
        if fc is None or not len(fc.keyframe_points):
            values[:, i] = defaults[i]
        else:
            values[:, i] = fcurve_io.evaluate_bulk(fc, frames)
    return frames, values


def path_from_keys(obj):
    """The object's location keys as a path: positions at their key frames (parent space)."""
    frames, points = keyed_channels(obj, "location", 3, tuple(obj.location))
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
        raise ValueError(f"curve '{curve_object.name}' has {len(splines_)} spline(s); spline_index {spline_index} does not exist")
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
        controls[2::3] = left[1:segments + 1] if not cyclic else np.roll(left, -1, axis=0)[:segments]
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
            segments, _ = nurbs.bezier_chain(points, co[:, 3], spline.order_u, endpoint=spline.use_endpoint_u,
                                             bezier=spline.use_bezier_u, cyclic=cyclic)
        controls = np.vstack([segments[:, :3].reshape(-1, 3), segments[-1:, 3]])
        if cyclic:
            controls = controls[:-1]
        curve = splines.Bezier(controls, closed=cyclic)
    else:
        raise ValueError(f"spline type {spline.type} is not supported")
    return CurvePath(curve, cyclic, spline.type)
