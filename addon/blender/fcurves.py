"""Bulk keyframe reads and writes (foreach_get / foreach_set), never a per-key Python loop
for values. Handle types go through compat (Blender 3.4 ignores their bulk writes)."""

from dataclasses import dataclass

import numpy as np

from . import compat
from ..core import keyframes


@dataclass
class Keys:
    """Keyframes of one F-curve as arrays (float64 copies of Blender's float32 storage)."""

    co: np.ndarray            # (n, 2) frame, value
    handle_left: np.ndarray   # (n, 2)
    handle_right: np.ndarray  # (n, 2)
    select: np.ndarray        # (n,) bool: the key's control point is selected
    interpolation: np.ndarray  # (n,) int32 Keyframe.interpolation enum index

    @property
    def frames(self):
        return self.co[:, 0]

    @property
    def values(self):
        return self.co[:, 1]

    def __len__(self):
        return len(self.co)


def read_keys(fcurve):
    points = fcurve.keyframe_points
    n = len(points)

    def vectors(attribute):
        flat = np.empty(2 * n, dtype=np.float32)
        points.foreach_get(attribute, flat)
        return flat.reshape(n, 2).astype(np.float64)

    select = np.empty(n, dtype=bool)
    points.foreach_get("select_control_point", select)
    interpolation = np.empty(n, dtype=np.int32)
    points.foreach_get("interpolation", interpolation)
    return Keys(vectors("co"), vectors("handle_left"), vectors("handle_right"), select, interpolation)


def write_keys(fcurve, keys, changed):
    """Write ``keys``' positions, handles and interpolation back (same key count); keys where
    ``changed`` get FREE handles.

    Order matters: handle types first (FREE), then positions, then ``update()``, which
    recomputes only the handles that are not FREE.
    """
    points = fcurve.keyframe_points
    compat.set_handle_types(fcurve, changed, "FREE")
    points.foreach_set("co", keys.co.astype(np.float32).ravel())
    points.foreach_set("handle_left", keys.handle_left.astype(np.float32).ravel())
    points.foreach_set("handle_right", keys.handle_right.astype(np.float32).ravel())
    points.foreach_set("interpolation", keys.interpolation.astype(np.int32))
    fcurve.update()


# Keys within this many frames of a range boundary count as on it (float32 frames near 10^4
# are spaced ~1e-3 apart; baked steps are at least 1e-3).
FRAME_MATCH = 1e-4


def replace_range(fcurve, frames, values, frame_start, frame_end, *, keep_ends=False):
    """Replace the keys on [frame_start, frame_end] by LINEAR keys (frames[i], values[i]).

    Keys outside the range keep every property. With ``keep_ends`` the keys at the two ends stay
    as they are (``frames`` then holds only the inner samples) and only the first one's
    interpolation becomes LINEAR, so the segments beyond the range do not change at all.
    Returns the number of keys written.
    """
    points = fcurve.keyframe_points
    keys = read_keys(fcurve)
    if keep_ends:
        inside = (keys.frames > frame_start + FRAME_MATCH) & (keys.frames < frame_end - FRAME_MATCH)
    else:
        inside = (keys.frames >= frame_start - FRAME_MATCH) & (keys.frames <= frame_end + FRAME_MATCH)
    # Removing from the end keeps the indices of the keys still to remove valid.
    for index in np.flatnonzero(inside)[::-1]:
        points.remove(points[int(index)], fast=True)
    kept = len(points)
    count = len(frames)
    kept_co = np.empty(2 * kept, dtype=np.float32)
    points.foreach_get("co", kept_co)
    points.add(count)
    co = np.empty((kept + count, 2), dtype=np.float32)
    co[:kept] = kept_co.reshape(kept, 2)
    co[kept:, 0] = frames
    co[kept:, 1] = values
    points.foreach_set("co", co.ravel())
    if keep_ends:
        # Automatic handles of the end keys follow their neighbours, which the bake replaced:
        # freeze them where they are (FREE), so the segments beyond keep their exact shape.
        ends = np.zeros(kept + count, dtype=bool)
        ends[:kept] = (np.abs(co[:kept, 0] - frame_start) <= FRAME_MATCH) | (np.abs(co[:kept, 0] - frame_end) <= FRAME_MATCH)
        compat.set_handle_types(fcurve, ends, "FREE")
    for attribute in ("handle_left", "handle_right"):
        handles = np.empty(2 * (kept + count), dtype=np.float32)
        points.foreach_get(attribute, handles)
        handles = handles.reshape(-1, 2)
        handles[kept:] = co[kept:]
        points.foreach_set(attribute, handles.ravel())
    interpolation = np.empty(kept + count, dtype=np.int32)
    points.foreach_get("interpolation", interpolation)
    interpolation[kept:] = compat.INTERPOLATION_LINEAR
    if keep_ends:
        start_key = np.abs(co[:kept, 0] - frame_start) <= FRAME_MATCH
        interpolation[:kept][start_key] = compat.INTERPOLATION_LINEAR
    points.foreach_set("interpolation", interpolation)
    fcurve.update()  # sorts the keys by frame and recomputes automatic handles
    return count


_BULK_INTERPOLATIONS = {0: "CONSTANT", 1: "LINEAR", 2: "BEZIER"}


def _corrected_handles(k1, h1, h2, k2):
    """Blender's BKE_fcurve_correct_bezpart: a handle reaching past the neighbouring key in frame
    is shrunk (towards its key, keeping its direction) to the segment's length, which keeps the
    frame coordinate monotonic. Arrays (S, 2)."""
    length = (k2[:, 0] - k1[:, 0])[:, None]
    d1, d2 = k1 - h1, k2 - h2
    reach1, reach2 = np.abs(d1[:, :1]), np.abs(d2[:, :1])
    f1 = np.where(reach1 > length, length / np.where(reach1 > 0, reach1, 1.0), 1.0)
    f2 = np.where(reach2 > length, length / np.where(reach2 > 0, reach2, 1.0), 1.0)
    return k1 - f1 * d1, k2 - f2 * d2


def _extrapolation_slope(fcurve, keys, endpoint, neighbour, handle):
    """Slope Blender extrapolates with beyond an end key (fcurve_eval_keyframes_extrapolate):
    zero for CONSTANT extrapolation or a CONSTANT end key; towards the neighbouring key for a
    LINEAR end key; along the end key's outer handle for a BEZIER one."""
    mode = keys.interpolation[endpoint]
    if fcurve.extrapolation != "LINEAR" or mode == 0 or len(keys) < 2:
        return 0.0
    key = keys.co[endpoint]
    towards = keys.co[neighbour] if mode == 1 else handle
    dx = towards[0] - key[0]
    return 0.0 if dx == 0 else (towards[1] - key[1]) / dx


def can_evaluate_in_bulk(fcurve):
    """True when ``evaluate_bulk`` reproduces Blender's evaluation: no modifiers, no driver, and
    only CONSTANT / LINEAR / BEZIER keys."""
    if len(fcurve.modifiers) or len(fcurve.keyframe_points) == 0:
        return False
    interpolation = np.empty(len(fcurve.keyframe_points), dtype=np.int32)
    fcurve.keyframe_points.foreach_get("interpolation", interpolation)
    return bool(np.all(np.isin(interpolation, list(_BULK_INTERPOLATIONS))))


def evaluate_bulk(fcurve, frames):
    """Values of ``fcurve`` at ``frames`` (M,), as Blender's ``fcurve.evaluate`` computes them.

    Bulk numpy for CONSTANT / LINEAR / BEZIER keys without modifiers (Bezier segments solved for
    their parameter by safeguarded Newton); anything else falls back to ``fcurve.evaluate``.
    """
    frames = np.asarray(frames, dtype=np.float64)
    if not can_evaluate_in_bulk(fcurve):
        return np.array([fcurve.evaluate(float(f)) for f in frames])
    keys = read_keys(fcurve)
    co = keys.co
    n = len(co)
    values = np.empty_like(frames)
    before, after = frames <= co[0, 0], frames >= co[-1, 0]
    for side, endpoint, neighbour, handle in ((before, 0, 1, keys.handle_left[0]), (after, n - 1, n - 2, keys.handle_right[-1])):
        values[side] = co[endpoint, 1] + _extrapolation_slope(fcurve, keys, endpoint, neighbour, handle) * (
            frames[side] - co[endpoint, 0])
    inside = ~(before | after)
    if n < 2 or not inside.any():
        return values
    t = frames[inside]
    k = np.clip(np.searchsorted(co[:, 0], t, side="right") - 1, 0, n - 2)
    k1, k2 = co[k], co[k + 1]
    mode = keys.interpolation[k]
    result = np.where(mode == 0, k1[:, 1], 0.0)
    linear = mode == 1
    result[linear] = k1[linear, 1] + (k2[linear, 1] - k1[linear, 1]) * (t[linear] - k1[linear, 0]) / (k2[linear, 0] - k1[linear, 0])
    bezier = mode == 2
    if bezier.any():
        kb = k[bezier]
        p0, p3 = co[kb], co[kb + 1]
        p1, p2 = _corrected_handles(p0, keys.handle_right[kb], keys.handle_left[kb + 1], p3)
        result[bezier] = keyframes.solve_bezier_frames(p0, p1, p2, p3, t[bezier])
    values[inside] = result
    return values
