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

from dataclasses import dataclass

import numpy as np

from . import splines

METHODS = ("CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "MONOTONE", "B_SPLINE")
# Methods whose curve passes through the keys (keys keep frame and value).
INTERPOLATING = ("CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "MONOTONE")
END_CONDITIONS = ("natural", "clamped", "not_a_knot")

# Newton iterations for solving frame(u) = t on a Bezier segment whose frame coordinate is
# monotonic; safeguarded by bisection bounds, 8 steps reach float64 round-off from the linear guess.
BEZIER_SOLVE_ITERATIONS = 8


@dataclass
class BezierKeys:
    """A stretch of keys as Blender stores a Bezier F-curve: (K, 2) arrays of (frame, value)."""

    co: np.ndarray
    handle_left: np.ndarray   # rows 1..K-1 are set (row 0: the stretch's outer handle, untouched)
    handle_right: np.ndarray  # rows 0..K-2 are set (row K-1: outer handle, untouched)


def channel_curve(method, frames, values, *, tension=0.0, continuity=0.0, bias=0.0, end="natural",
                  start_slope=None, end_slope=None):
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
        if end not in END_CONDITIONS:
            raise ValueError(f"unknown end condition {end!r} (expected one of {', '.join(END_CONDITIONS)})")
        if end == "clamped":
            return splines.NaturalCubic(values, frames, end="clamped", start_tangent=start_slope, end_tangent=end_slope)
        return splines.NaturalCubic(values, frames, end=end)
    if method == "MONOTONE":
        return splines.MonotoneCubic(values, frames)
    raise ValueError(f"unknown method {method!r} (expected one of {', '.join(METHODS)})")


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
    return list(zip(starts[keep].tolist(), stops[keep].tolist()))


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
        return BezierKeys(co, left, right)
    curve = channel_curve(method, frames, values, **options)
    right, left = exact_handles(curve)
    co = np.column_stack([frames, values]).astype(np.float64)
    return BezierKeys(co, np.vstack([[[np.nan, np.nan]], left]), np.vstack([right, [[np.nan, np.nan]]]))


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
        return solve_bezier_frames(keys.co[k], keys.handle_right[k], keys.handle_left[k + 1], keys.co[k + 1],
                                   np.asarray(sample_frames, dtype=np.float64))
    return channel_curve(method, frames, values, **options).evaluate(np.asarray(sample_frames, dtype=np.float64))


# Keys are stored as float32: two baked frames must stay this many float32 spacings apart.
FLOAT32_FRAME_SPACINGS = 8
# A last sample this close to ``last`` (in frames) is moved onto it instead of adding another.
SAMPLE_END_MATCH = 1e-4


def sample_frames(first, last, step):
    """Frames every ``step`` from ``first``, always ending exactly on ``last``.

    Raises ValueError when ``step`` is too small for float32 key frames at ``last``.
    """
    resolution = FLOAT32_FRAME_SPACINGS * float(np.spacing(np.float32(max(abs(first), abs(last)))))
    if step < resolution:
        raise ValueError(f"step {step:g} is below what float32 key frames can hold near frame "
                         f"{max(abs(first), abs(last)):g} (at least {resolution:.3g})")
    count = int(np.floor((last - first) / step + 1e-9)) + 1
    frames = first + step * np.arange(count)
    if last - frames[-1] <= SAMPLE_END_MATCH:
        frames[-1] = last
        return frames
    return np.append(frames, last)
