"""Keyframe math without bpy: which keys a method acts on, the channel curve through them, and
the Bezier keys and handles that make Blender's own F-curve evaluation follow that curve.

A Blender Bezier F-curve segment between keys (t0, v0) and (t1, v1) is the 2-D Bezier curve
with control points key, right handle, left handle of the next key, key, solved for the
parameter u at which its frame coordinate equals the frame. When the handles' frames sit at
t0 + h/3 and t1 - h/3 (h = t1 - t0), the frame coordinate is linear in u, so u = (t - t0)/h and
the value is the 1-D cubic Bezier (v0, b1, b2, v1) in u: exactly the segment's cubic when b1,
b2 are its Bezier control values. That is how every interpolating method is written exactly.

The B-spline approximation is a 2-D curve (frame and value both splined over the key index), so
its keys move: each becomes the curve's joint (p_{i-1} + 4 p_i + p_{i+1}) / 6 in frame and value,
and the handles are its exact 2-D Bezier control points. Phantom points reflected at the ends
(p_{-1} = 2 p_0 - p_1, the notes' "phantom control points") keep the first and last key in place.
"""

from dataclasses import dataclass, field

import numpy as np

from . import splines
from .options import FCURVE_METHODS

# Methods whose curve passes through the keys (keys keep frame and value).
INTERPOLATING = tuple(method for method in FCURVE_METHODS if method != "B_SPLINE")

# Newton iterations for solving frame(u) = t on a Bezier segment whose frame coordinate is
# monotonic; safeguarded by bisection bounds, 8 steps reach float64 round-off from the linear guess.
BEZIER_SOLVE_ITERATIONS = 8

# Blender's Keyframe.interpolation enum indices (the order of rna_enum_beztriple_interpolation_mode_items).
INTERPOLATION_CONSTANT = 0
INTERPOLATION_LINEAR = 1
INTERPOLATION_BEZIER = 2


@dataclass
class Keys:
    """Keyframes as Blender stores a Bezier F-curve: (K, 2) arrays of (frame, value), float64.

    Read from an F-curve (``pathpace.blender.sources.read_keys``) every field is set; a stretch
    computed by :func:`stretch_as_bezier` sets positions and the inner handles only (its outer
    handles are NaN: the stretch does not change them).
    """

    co: np.ndarray
    handle_left: np.ndarray
    handle_right: np.ndarray
    select: np.ndarray | None = None  # (K,) bool: the key's control point is selected
    interpolation: np.ndarray | None = None  # (K,) int32 Keyframe.interpolation enum index

    @property
    def frames(self):
        return self.co[:, 0]

    @property
    def values(self):
        return self.co[:, 1]

    def __len__(self):
        return len(self.co)


def channel_curve(
    method, frames, values, *, tension=0.0, continuity=0.0, bias=0.0, end="natural", start_slope=None, end_slope=None
):
    """The 1-D curve of an interpolating ``method`` through keys (frames strictly increasing).

    ``end`` (NATURAL): "natural", "clamped" (first derivatives ``start_slope``/``end_slope`` in
    value units per frame) or "not_a_knot".
    """
    frames = np.asarray(frames, dtype=np.float64)
    values = np.asarray(values, dtype=np.float64)
    if method == "CATMULL_ROM":
        return splines.CatmullRom(values, frames, tension=tension)
    if method == "KOCHANEK_BARTELS":
        return splines.KochanekBartels(values, frames, tension=tension, continuity=continuity, bias=bias)
    if method == "NATURAL":
        if end == "clamped":
            return splines.NaturalCubic(values, frames, end="clamped", start_tangent=start_slope, end_tangent=end_slope)
        return splines.NaturalCubic(values, frames, end=end)
    if method == "MONOTONE":
        return splines.MonotoneCubic(values, frames)
    raise ValueError(f"{method!r} is not an interpolating method (expected one of {', '.join(INTERPOLATING)})")


def bspline_curve(frames, values):
    """The 2-D uniform cubic B-spline through (frame, value) controls with reflected phantom ends."""
    points = np.column_stack([frames, values]).astype(np.float64)
    controls = np.vstack([2 * points[0] - points[1], points, 2 * points[-1] - points[-2]])
    return splines.BSpline(controls)


def stretches(mask, minimum=2):
    """Maximal runs of consecutive True entries in ``mask`` as (first, last) index pairs (inclusive),
    keeping runs of at least ``minimum`` keys."""
    mask = np.asarray(mask, dtype=bool)
    padded = np.concatenate([[False], mask, [False]])
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    starts, stops = edges[::2], edges[1::2] - 1
    keep = (stops - starts + 1) >= minimum
    return list(zip(starts[keep].tolist(), stops[keep].tolist(), strict=True))


def exact_handles(curve):
    """Right handles of keys 0..S-1 and left handles of keys 1..S of a 1-D curve, (S, 2) each.

    Frames at 1/3 and 2/3 of each segment, values the segment's Bezier control values.
    """
    knots = curve.knots
    controls = np.asarray(curve.to_bezier())
    if controls.ndim != 2:
        raise ValueError("exact handles need a 1-D channel curve")
    h = np.diff(knots)
    right = np.stack([knots[:-1] + h / 3.0, controls[:, 1]], axis=1)
    left = np.stack([knots[1:] - h / 3.0, controls[:, 2]], axis=1)
    return right, left


def stretch_as_bezier(method, frames, values, **options):
    """Keys and handles for a stretch: Blender's evaluation of them follows ``method`` exactly."""
    if method == "B_SPLINE":
        segments = bspline_curve(frames, values).to_bezier()  # (K-1, 4, 2), 2-D Bezier per segment
        co = np.vstack([segments[:, 0], segments[-1:, 3]])
        right = np.vstack([segments[:, 1], [[np.nan, np.nan]]])
        left = np.vstack([[[np.nan, np.nan]], segments[:, 2]])
        return Keys(co, left, right)
    curve = channel_curve(method, frames, values, **options)
    right, left = exact_handles(curve)
    co = np.column_stack([frames, values]).astype(np.float64)
    return Keys(co, np.vstack([[[np.nan, np.nan]], left]), np.vstack([right, [[np.nan, np.nan]]]))


def solve_bezier_frames(p0, p1, p2, p3, t):
    """Values of 2-D Bezier segments (rows of (M, 2) control arrays, frame-monotonic) at frames t (M,)."""
    a = p3[:, 0] - p0[:, 0] + 3 * (p1[:, 0] - p2[:, 0])
    b = 3 * (p0[:, 0] - 2 * p1[:, 0] + p2[:, 0])
    c = 3 * (p1[:, 0] - p0[:, 0])
    lo, hi = np.zeros_like(t), np.ones_like(t)
    u = np.clip((t - p0[:, 0]) / (p3[:, 0] - p0[:, 0]), 0.0, 1.0)
    for _ in range(BEZIER_SOLVE_ITERATIONS):
        f = ((a * u + b) * u + c) * u + p0[:, 0] - t
        lo = np.where(f < 0, u, lo)
        hi = np.where(f > 0, u, hi)
        derivative = (3 * a * u + 2 * b) * u + c
        safe = np.where(derivative != 0, derivative, 1.0)
        candidate = u - np.where(derivative != 0, f / safe, 0.0)
        # Newton inside the bracket; bisection when it would leave it. A root already found stays.
        step = np.where((candidate >= lo) & (candidate <= hi), candidate, 0.5 * (lo + hi))
        u = np.where(f == 0, u, step)
    v = 1 - u
    return v**3 * p0[:, 1] + 3 * u * v * v * p1[:, 1] + 3 * u * u * v * p2[:, 1] + u**3 * p3[:, 1]


def sample_stretch(method, frames, values, sample_frames, **options):
    """Values of the method's curve at ``sample_frames`` (within the stretch), for baking."""
    if method == "B_SPLINE":
        keys = stretch_as_bezier(method, frames, values)
        k = np.clip(np.searchsorted(keys.co[:, 0], sample_frames, side="right") - 1, 0, len(keys.co) - 2)
        return solve_bezier_frames(
            keys.co[k],
            keys.handle_right[k],
            keys.handle_left[k + 1],
            keys.co[k + 1],
            np.asarray(sample_frames, dtype=np.float64),
        )
    return channel_curve(method, frames, values, **options).evaluate(np.asarray(sample_frames, dtype=np.float64))


# Keys are stored as float32: two baked frames must stay this many float32 spacings apart.
FLOAT32_FRAME_SPACINGS = 8
# A last sample this close to ``last`` (in frames) is moved onto it instead of adding another.
SAMPLE_END_MATCH = 1e-4


def sample_frames(first, last, step, *, key_merge_distance=0.0):
    """Frames every ``step`` from ``first``, always ending exactly on ``last``; no two closer
    than ``step`` allows, so Blender keeps every one of them.

    Blender stores key frames as float32, and from 3.5 on ``fcurve.update()`` merges keys closer
    than ``key_merge_distance`` (0.01 frame; ``pathpace.blender.compat.KEY_MERGE_DISTANCE``).
    Raises ValueError when ``step`` is below the merge distance plus FLOAT32_FRAME_SPACINGS
    float32 spacings at the range's largest frame. A last sample that would fall closer than
    that to ``last`` is moved onto it.
    """
    if not (np.isfinite(first) and np.isfinite(last) and np.isfinite(step)) or last < first or step <= 0:
        raise ValueError(f"cannot sample frames {first:g} to {last:g} every {step:g} frames")
    largest = max(abs(first), abs(last))
    resolution = FLOAT32_FRAME_SPACINGS * float(np.spacing(np.float32(largest)))
    closest = key_merge_distance + resolution
    if step < closest:
        if key_merge_distance and step >= resolution:
            reason = f"Blender merges keys closer than {key_merge_distance:g} frame"
        else:
            reason = f"float32 key frames near frame {largest:g} are {resolution / FLOAT32_FRAME_SPACINGS:.3g} apart"
        raise ValueError(f"step {step:g} is too small: {reason} (the step must be at least {closest:.4g})")
    if 0 < last - first < closest:
        raise ValueError(
            f"frames {first:g} and {last:g} are too close to both hold a key (at least {closest:.4g} apart)"
        )
    count = int(np.floor((last - first) / step + 1e-9)) + 1
    frames = first + step * np.arange(count)
    if last - frames[-1] < max(closest, SAMPLE_END_MATCH):
        frames[-1] = last
        return frames
    return np.append(frames, last)


# ---- Blender's own evaluation of Bezier F-curves, in bulk ------------------------------------


def corrected_handles(k1, h1, h2, k2):
    """Blender's BKE_fcurve_correct_bezpart: a handle reaching past the neighbouring key in frame
    is shrunk (towards its key, keeping its direction) to the segment's length, which keeps the
    frame coordinate monotonic. Each handle is clamped on its own. Arrays (S, 2)."""
    length = (k2[:, 0] - k1[:, 0])[:, None]
    d1, d2 = k1 - h1, k2 - h2
    reach1, reach2 = np.abs(d1[:, :1]), np.abs(d2[:, :1])
    f1 = np.where(reach1 > length, length / np.where(reach1 > 0, reach1, 1.0), 1.0)
    f2 = np.where(reach2 > length, length / np.where(reach2 > 0, reach2, 1.0), 1.0)
    return k1 - f1 * d1, k2 - f2 * d2


# Interpolation modes evaluate_keys reproduces.
BULK_INTERPOLATIONS = (INTERPOLATION_CONSTANT, INTERPOLATION_LINEAR, INTERPOLATION_BEZIER)


def _extrapolation_slope(keys, linear_extrapolation, endpoint, neighbour, handle):
    """Slope Blender extrapolates with beyond an end key (fcurve_eval_keyframes_extrapolate):
    zero for CONSTANT extrapolation or a CONSTANT end key; towards the neighbouring key for a
    LINEAR end key; along the end key's outer handle for a BEZIER one."""
    mode = keys.interpolation[endpoint]
    if not linear_extrapolation or mode == INTERPOLATION_CONSTANT or len(keys) < 2:
        return 0.0
    key = keys.co[endpoint]
    towards = keys.co[neighbour] if mode == INTERPOLATION_LINEAR else handle
    dx = towards[0] - key[0]
    return 0.0 if dx == 0 else (towards[1] - key[1]) / dx


def evaluate_keys(keys, frames, *, linear_extrapolation=False):
    """Values of an F-curve with ``keys`` (sorted by frame, interpolation CONSTANT / LINEAR /
    BEZIER, no modifiers) at ``frames`` (M,), as Blender's ``fcurve.evaluate`` computes them:
    Bezier segments with Blender's handle correction, solved for their parameter by safeguarded
    Newton; ``linear_extrapolation`` is ``fcurve.extrapolation == 'LINEAR'``."""
    frames = np.asarray(frames, dtype=np.float64)
    co = keys.co
    n = len(co)
    values = np.empty_like(frames)
    before, after = frames <= co[0, 0], frames >= co[-1, 0]
    for side, endpoint, neighbour, handle in (
        (before, 0, 1, keys.handle_left[0]),
        (after, n - 1, n - 2, keys.handle_right[-1]),
    ):
        slope = _extrapolation_slope(keys, linear_extrapolation, endpoint, neighbour, handle)
        values[side] = co[endpoint, 1] + slope * (frames[side] - co[endpoint, 0])
    inside = ~(before | after)
    if n < 2 or not inside.any():
        return values
    t = frames[inside]
    k = np.clip(np.searchsorted(co[:, 0], t, side="right") - 1, 0, n - 2)
    k1, k2 = co[k], co[k + 1]
    mode = keys.interpolation[k]
    result = np.where(mode == INTERPOLATION_CONSTANT, k1[:, 1], 0.0)
    linear = mode == INTERPOLATION_LINEAR
    result[linear] = k1[linear, 1] + (k2[linear, 1] - k1[linear, 1]) * (t[linear] - k1[linear, 0]) / (
        k2[linear, 0] - k1[linear, 0]
    )
    bezier = mode == INTERPOLATION_BEZIER
    if bezier.any():
        kb = k[bezier]
        p0, p3 = co[kb], co[kb + 1]
        p1, p2 = corrected_handles(p0, keys.handle_right[kb], keys.handle_left[kb + 1], p3)
        result[bezier] = solve_bezier_frames(p0, p1, p2, p3, t[bezier])
    values[inside] = result
    return values


# ---- planning an F-curve interpolation -------------------------------------------------------


@dataclass
class FCurvePlan:
    """What an interpolation writes into one F-curve.

    HANDLES output: ``keys`` is the whole curve with every stretch's keys and inner handles
    replaced and ``changed`` marks the keys that get FREE handles. BAKE output: ``bakes`` holds,
    per stretch, the sample frames and values; the stretch's end keys stay (only the samples
    between them are written), so the curve beyond them keeps its shape.
    """

    keys: Keys
    changed: np.ndarray
    bakes: list = field(default_factory=list)

    @property
    def keys_changed(self):
        if self.bakes:
            return sum(len(frames) - 2 for frames, _ in self.bakes)
        return int(self.changed.sum())


def _outer_slope(key, handle):
    """Slope of a key's handle (value units per frame), 0 for a handle without frame extent."""
    dx = key[0] - handle[0]
    return 0.0 if dx == 0 else (key[1] - handle[1]) / dx


# Largest magnitude Blender's float32 key storage holds.
FLOAT32_MAX = float(np.finfo(np.float32).max)


def check_keys(keys):
    """Key frames and values must be finite and the frames strictly increasing (Blender sorts
    keys on ``fcurve.update()``; keys written with ``foreach_set`` alone may be out of order)."""
    frames, values = keys.frames, keys.values
    for what, array in (("frame", frames), ("value", values)):
        bad = np.flatnonzero(~np.isfinite(array))
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"key {i} (frame {frames[i]:g}) has {what} {array[i]:g}: key {what}s must be finite")
    order = np.flatnonzero(np.diff(frames) <= 0)
    if order.size:
        i = int(order[0])
        raise ValueError(
            f"keys {i} and {i + 1} are not in frame order (frames {frames[i]:g}, {frames[i + 1]:g}): "
            "sort them (fcurve.update()) and remove duplicates first"
        )


def check_storable(what, array, frames=None):
    """Planned key data must fit Blender's float32 storage: NaN, inf or an overflow is refused,
    naming the row (its frame when ``frames`` are given, else its index)."""
    array = np.asarray(array, dtype=np.float64)
    bad = np.flatnonzero(~np.all(np.isfinite(array) & (np.abs(array) <= FLOAT32_MAX), axis=tuple(range(1, array.ndim))))
    if bad.size:
        i = int(bad[0])
        where = f"at frame {frames[i]:g}" if frames is not None else str(i)
        raise ValueError(f"the computed {what} {where} is {array[i]}: beyond the range of Blender's float32 keys")


def plan_interpolation(keys, options, *, key_merge_distance=0.0):
    """The :class:`FCurvePlan` making an F-curve with ``keys`` follow ``options.method``'s curve
    (``options``: :class:`~pathpace.core.options.InterpolateOptions`), or None when fewer than
    2 consecutive keys are in scope. ``keys`` are not modified. Errors name the key or stretch.
    ``key_merge_distance``: keys closer than this many frames would be merged by Blender (see
    :func:`sample_frames`)."""
    check_keys(keys)
    mask = keys.select if options.scope == "SELECTED" else np.ones(len(keys), dtype=bool)
    runs = stretches(mask)
    if not runs:
        return None
    keys = Keys(
        keys.co.copy(), keys.handle_left.copy(), keys.handle_right.copy(), keys.select, keys.interpolation.copy()
    )
    plan = FCurvePlan(keys, np.zeros(len(keys), dtype=bool))
    method = options.method
    curve_options = dict(tension=options.tension, continuity=options.continuity, bias=options.bias, end=options.end)
    for first, last in runs:
        span = slice(first, last + 1)
        frames, values = keys.frames[span], keys.values[span]
        run_options = dict(curve_options)
        if method == "NATURAL" and options.end == "clamped":
            # Clamped ends take the slopes of the stretch's outer handles: it joins the curve outside.
            run_options.update(
                start_slope=_outer_slope(keys.co[first], keys.handle_left[first]),
                end_slope=_outer_slope(keys.co[last], keys.handle_right[last]),
            )
        try:
            if options.output == "BAKE":
                step = float(options.step)
                sample = sample_frames(frames[0], frames[-1], step, key_merge_distance=key_merge_distance)
                baked = sample_stretch(method, frames, values, sample, **run_options)
                check_storable("value", baked, sample)
                plan.bakes.append((sample, baked))
                continue
            stretch = stretch_as_bezier(method, frames, values, **run_options)
        except ValueError as error:
            raise ValueError(f"keys {first}..{last}: {error}") from None
        keys.co[span] = stretch.co
        keys.handle_right[first:last] = stretch.handle_right[:-1]
        keys.handle_left[first + 1 : last + 1] = stretch.handle_left[1:]
        keys.interpolation[first:last] = INTERPOLATION_BEZIER
        plan.changed[span] = True
    if plan.changed.any():
        for what, array in (("key", keys.co), ("left handle", keys.handle_left), ("right handle", keys.handle_right)):
            check_storable(what, np.where(plan.changed[:, None], array, 0.0))
    return plan
