"""The scripting API: what the operators do, callable from any script (``blender -b``).

Every function computes all results first and writes last, so a ValueError leaves every
datablock as it was.
"""

from dataclasses import dataclass, field

import numpy as np

from .blender import bake as _bake, compat, fcurves as fcurve_io
from .core import keyframes
from .blender.bake import BakeSummary

__all__ = ["BakeSummary", "InterpolationSummary", "bake_path", "bake_paths", "interpolate_fcurves",
           "selected_fcurves"]


@dataclass
class InterpolationSummary:
    curves_changed: int = 0
    keys_changed: int = 0
    warnings: list = field(default_factory=list)

    def message(self):
        text = f"{self.curves_changed} F-curve(s), {self.keys_changed} key(s) written"
        return text + (f"; {len(self.warnings)} skipped" if self.warnings else "")


def _describe(fcurve):
    return f"{fcurve.data_path}[{fcurve.array_index}]"


def selected_fcurves(objects):
    """Selected (``fcurve.select``), visible, unlocked F-curves of the objects' actions."""
    result = []
    for obj in objects:
        result.extend(fc for fc in compat.action_fcurves(obj) if fc.select)
    return result


def _outer_slope(key, handle):
    """Slope of a key's handle (value units per frame), 0 for a handle without frame extent."""
    dx = key[0] - handle[0]
    return 0.0 if dx == 0 else (key[1] - handle[1]) / dx


def interpolate_fcurves(fcurves, method="CATMULL_ROM", *, scope="SELECTED", output="HANDLES", step=1.0,
                        tension=0.0, continuity=0.0, bias=0.0, end="natural"):
    """Make ``fcurves`` follow ``method``'s curve through their keys; returns an :class:`InterpolationSummary`.

    ``method``: ``"CATMULL_ROM"`` (``tension``: Cardinal), ``"NATURAL"`` (``end`` = "natural" |
    "clamped" | "not_a_knot"; clamped takes the slopes of the stretch's outer handles, so it joins
    the keys outside smoothly), ``"KOCHANEK_BARTELS"`` (``tension``, ``continuity``, ``bias``),
    ``"MONOTONE"`` (never leaves the keyed range between keys) or ``"B_SPLINE"`` (a C2
    approximation: it moves the inner keys, in frame and value, onto the smoothed curve; the
    first and last key of each stretch stay). The knots are the key frames.

    ``scope``: ``"SELECTED"``, every run of two or more consecutive selected keys; ``"ALL"``.
    ``output``: ``"HANDLES"``, exact Bezier handles (FREE), keys stay editable, Blender's own
    evaluation follows the curve to float32 precision; ``"BAKE"``, LINEAR keys every ``step``
    frames (subframes allowed) over each stretch, replacing its inner keys (its end keys stay, so
    the curve beyond them keeps its shape). Segments outside the stretches do not change. Locked and hidden curves are skipped, as are curves with fewer than 2
    keys in scope (a warning each). Everything is computed before anything is written.
    """
    if scope not in ("SELECTED", "ALL"):
        raise ValueError(f"scope must be 'SELECTED' or 'ALL', got {scope!r}")
    if output not in ("HANDLES", "BAKE"):
        raise ValueError(f"output must be 'HANDLES' or 'BAKE', got {output!r}")
    if method not in keyframes.METHODS:
        raise ValueError(f"unknown method {method!r} (expected one of {', '.join(keyframes.METHODS)})")
    if output == "BAKE" and not (step >= 1e-3):
        raise ValueError(f"step must be at least 0.001 frames, got {step}")
    options = dict(tension=tension, continuity=continuity, bias=bias, end=end)
    summary = InterpolationSummary()
    planned = []
    for fcurve in fcurves:
        if fcurve.lock or fcurve.hide:
            summary.warnings.append(f"{_describe(fcurve)}: {'locked' if fcurve.lock else 'hidden'}, skipped")
            continue
        keys = fcurve_io.read_keys(fcurve)
        mask = keys.select if scope == "SELECTED" else np.ones(len(keys), dtype=bool)
        runs = keyframes.stretches(mask)
        if not runs:
            summary.warnings.append(f"{_describe(fcurve)}: fewer than 2 consecutive keys in scope, skipped")
            continue
        changed = np.zeros(len(keys), dtype=bool)
        bakes = []
        for first, last in runs:
            span = slice(first, last + 1)
            frames, values = keys.frames[span], keys.values[span]
            run_options = dict(options)
            if method == "NATURAL" and end == "clamped":
                run_options.update(start_slope=_outer_slope(keys.co[first], keys.handle_left[first]),
                                   end_slope=_outer_slope(keys.co[last], keys.handle_right[last]))
            try:
                if output == "BAKE":
                    sample = keyframes.sample_frames(frames[0], frames[-1], float(step))
                    bakes.append((sample, keyframes.sample_stretch(method, frames, values, sample, **run_options)))
                    continue
                stretch = keyframes.stretch_as_bezier(method, frames, values, **run_options)
            except ValueError as error:
                raise ValueError(f"{_describe(fcurve)}, keys {first}..{last}: {error}") from None
            keys.co[span] = stretch.co
            keys.handle_right[first:last] = stretch.handle_right[:-1]
            keys.handle_left[first + 1:last + 1] = stretch.handle_left[1:]
            keys.interpolation[first:last] = compat.INTERPOLATION_BEZIER
            changed[span] = True
        planned.append((fcurve, keys, changed, bakes))
    # Everything is computed: now write.
    for fcurve, keys, changed, bakes in planned:
        if bakes:
            for sample, values in bakes:
                # The stretch's end keys stay: the segments beyond them keep their shape.
                summary.keys_changed += fcurve_io.replace_range(fcurve, sample[1:-1], values[1:-1], sample[0], sample[-1],
                                                                keep_ends=True)
        else:
            fcurve_io.write_keys(fcurve, keys, changed)
            summary.keys_changed += int(changed.sum())
        summary.curves_changed += 1
    return summary


def bake_path(obj, *, progress=None, **options):
    """Bake ``obj``'s motion along a path into keys; returns a :class:`BakeSummary`.

    Options (the operator's properties have the same names and defaults):

    - ``source``: ``"KEYFRAMES"`` (the path through the object's location keys, in the space the
      keys are in) or ``"CURVE"`` (spline ``spline_index`` of the curve object named ``curve``,
      in world space, evaluated exactly from its control points).
    - ``interpolation`` (KEYFRAMES): ``"CATMULL_ROM"`` (``alpha``, ``tension``), ``"NATURAL"``,
      ``"KOCHANEK_BARTELS"`` (``tension``, ``continuity``, ``bias``), ``"B_SPLINE"``
      (approximating), ``"LINEAR"``. With timing KEEP the key frames are the knots; otherwise
      the knots follow ``alpha`` (0.5 centripetal) and only the shape of the path matters.
    - ``timing``: ``"KEEP"`` (keys stay at their frames), ``"CONSTANT"`` (constant speed from
      ``frame_start`` to ``frame_end``), ``"EASE"`` (at rest at the ends, accelerating until
      ``accel_end``, decelerating from ``decel_start``; ``ease_shape`` "sine" | "parabolic" |
      "cubic" | "quintic") or ``"CURVE"`` (the object's keyed custom property
      ``timing_property``, read per ``timing_mode`` as the fraction of the path covered
      (``"FRACTION"``) or as a relative speed (``"SPEED"``)). Frame range defaults: the first and
      last key (KEYFRAMES) or the scene's range (CURVE).
    - ``orientation``: ``"NONE"``, ``"TANGENT"``, ``"MINIMAL_TWIST"``, ``"FRENET"`` (local
      ``forward_axis`` along the path, ``up_axis`` up; ``bank`` and ``max_bank`` (radians) roll
      into turns, smoothed over ``bank_smoothing`` frames) or ``"KEYS"`` (the object's own
      rotation keys, interpolated by ``rotation_interpolation`` "SLERP" | "SQUAD" | "CATMULL_ROM").
      Written in the object's rotation mode (continuous Euler angles for Euler modes).
    - ``step``: frames between baked keys (subframes allowed). Keys on [frame_start, frame_end]
      of the baked channels are replaced by LINEAR keys; everything else is kept.
      ``new_action=True`` bakes into a copy of the action and assigns it, keeping the original.

    A CURVE path is followed in world space whatever the object is parented to: each frame is
    written in its parent space (the parent's animation and matrix_parent_inverse included).
    ``progress``: optional callable taking a fraction in [0, 1].
    """
    return _bake.write_bake(_bake.plan_bake(obj, progress, **options))


def bake_paths(objects, *, progress=None, **options):
    """Bake several objects with the same options: every bake is computed before any is written.

    With ``source="CURVE"`` an object and one of its ancestors cannot be baked together (the
    child's world-space path depends on the parent's new motion): bake the parent first.
    """
    return [_bake.write_bake(plan) for plan in _bake.plan_bakes(objects, progress, **options)]
