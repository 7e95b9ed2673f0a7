"""Every option name, and the frozen options of a bake and of an F-curve interpolation (no bpy).

Names the native library parses (ease shapes, axes, frame modes, rotation methods, end
conditions) are defined once, in C++, exported as ``_native.option_names`` and exposed by the
wrapper modules (``timing.EASE_SHAPES``, ``rotations.AXES``, ...), which this module re-uses; the names
only the planning layer knows (sources, timings, ...) are defined here. Blender's EnumProperty
items (``pathpace.blender.properties``) and the API's documentation are derived from these
tuples. Each options class validates its own choices once, at construction; the native calls
below it validate their numeric inputs themselves.
"""

import math
from dataclasses import dataclass, fields

from .rotations import AXES, FRAME_MODES, ROTATION_METHODS
from .splines import END_CONDITIONS
from .timing import EASE_SHAPES

# ---- names of the planning layer -------------------------------------------------------------
SOURCES = ("KEYFRAMES", "CURVE")
PATH_INTERPOLATIONS = ("CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "B_SPLINE", "LINEAR")
TIMINGS = ("KEEP", "CONSTANT", "EASE", "CURVE")
TIMING_MODES = ("FRACTION", "SPEED")
# Orientation: none, a path frame of every native frame mode, or the object's own rotation keys.
ORIENTATIONS = ("NONE",) + tuple(mode.upper() for mode in FRAME_MODES) + ("KEYS",)
# Rotation keys are interpolated by the native rotation methods without per-key parameters
# (Kochanek-Bartels needs tension / continuity / bias per key, which a bake does not take).
ROTATION_INTERPOLATIONS = tuple(method.upper() for method in ROTATION_METHODS if method != "kochanek_bartels")
FCURVE_METHODS = ("CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "MONOTONE", "B_SPLINE")
# The end conditions an F-curve stretch can take (a stretch is never closed).
FCURVE_END_CONDITIONS = tuple(end for end in END_CONDITIONS if end in ("natural", "clamped", "not_a_knot"))
SCOPES = ("SELECTED", "ALL")
OUTPUTS = ("HANDLES", "BAKE")

# Smallest step between baked keys, in frames: Blender stores key frames as float32, and below
# a thousandth of a frame keys stop being editable (sample_frames also refuses steps float32
# cannot hold at the baked frames).
MIN_STEP = 1e-3
# Baked frames at most, per object: 10^6 samples is hours of animation at subframe steps.
MAX_BAKED_FRAMES = 1_000_000


def check_choice(name, value, allowed):
    """``value`` must be one of ``allowed``; the error names the option, the value and the choices."""
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}, got {value!r}")


def check_step(step):
    if not (isinstance(step, (int, float)) and math.isfinite(step) and step >= MIN_STEP):
        raise ValueError(f"step must be at least {MIN_STEP} frames, got {step!r}")


def _check_choices(options, tables):
    for name, allowed in tables.items():
        check_choice(name, getattr(options, name), allowed)


@dataclass(frozen=True)
class BakeOptions:
    """The options of one bake (``pathpace.api.bake_path`` documents each). Names and defaults
    are the API's and the operator's; ``None`` frames mean "automatic"."""

    source: str = "KEYFRAMES"
    curve: str = ""
    spline_index: int = 0
    interpolation: str = "CATMULL_ROM"
    alpha: float = 0.5
    tension: float = 0.0
    continuity: float = 0.0
    bias: float = 0.0
    timing: str = "CONSTANT"
    frame_start: float | None = None
    frame_end: float | None = None
    accel_end: float | None = None
    decel_start: float | None = None
    ease_shape: str = "sine"
    timing_property: str = "pathpace_timing"
    timing_mode: str = "FRACTION"
    orientation: str = "NONE"
    forward_axis: str = "Y"
    up_axis: str = "Z"
    bank: float = 0.0
    max_bank: float = math.radians(45.0)
    bank_smoothing: float = 0.0
    rotation_interpolation: str = "SQUAD"
    step: float = 1.0
    new_action: bool = False

    def __post_init__(self):
        _check_choices(
            self,
            {
                "source": SOURCES,
                "interpolation": PATH_INTERPOLATIONS,
                "timing": TIMINGS,
                "timing_mode": TIMING_MODES,
                "ease_shape": EASE_SHAPES,
                "orientation": ORIENTATIONS,
                "forward_axis": AXES,
                "up_axis": AXES,
                "rotation_interpolation": ROTATION_INTERPOLATIONS,
            },
        )
        if self.forward_axis.lstrip("-") == self.up_axis.lstrip("-"):
            raise ValueError(f"forward_axis {self.forward_axis} and up_axis {self.up_axis} must be different axes")
        check_step(self.step)
        if self.source == "CURVE" and self.timing == "KEEP":
            raise ValueError("timing KEEP keeps key frames, but a curve object has none: use CONSTANT, EASE or CURVE")
        if self.interpolation == "B_SPLINE" and self.timing == "KEEP" and self.source == "KEYFRAMES":
            raise ValueError(
                "B_SPLINE approximates the keys (it does not pass through them), so it cannot keep "
                "their frames: use timing CONSTANT, EASE or CURVE"
            )

    @classmethod
    def names(cls):
        return tuple(f.name for f in fields(cls))


@dataclass(frozen=True)
class InterpolateOptions:
    """The options of one F-curve interpolation (``pathpace.api.interpolate_fcurves``)."""

    method: str = "CATMULL_ROM"
    scope: str = "SELECTED"
    output: str = "HANDLES"
    step: float = 1.0
    tension: float = 0.0
    continuity: float = 0.0
    bias: float = 0.0
    end: str = "natural"

    def __post_init__(self):
        _check_choices(
            self, {"method": FCURVE_METHODS, "scope": SCOPES, "output": OUTPUTS, "end": FCURVE_END_CONDITIONS}
        )
        if self.output == "BAKE":
            check_step(self.step)

    @classmethod
    def names(cls):
        return tuple(f.name for f in fields(cls))
