"""Baking motion along a path: the computation behind ``api.bake_path`` and the operator.

One bake, end to end (DESIGN.md): read the path (location keys, or a curve object's spline in
world space) -> a pathpace curve -> a timing (keep the keys' frames, constant speed, an ease, or
an animator-keyed articulation variable) -> curve parameters per baked frame (one arc-length
solve each) -> positions and orientations -> parent space -> keys written in bulk.

``plan_bake`` computes everything and touches nothing; ``write_bake`` writes. An error in
planning leaves every datablock as it was.
"""

import math
from dataclasses import dataclass, field

import bpy
import numpy as np

from . import compat, fcurves as fcurve_io, sources
from ..core import keyframes, rotations, splines, transforms
from ..core.arclength import ArcLength, MotionPath
from ..core.timing import Timing

SOURCES = ("KEYFRAMES", "CURVE")
INTERPOLATIONS = ("CATMULL_ROM", "NATURAL", "KOCHANEK_BARTELS", "B_SPLINE", "LINEAR")
TIMINGS = ("KEEP", "CONSTANT", "EASE", "CURVE")
TIMING_MODES = ("FRACTION", "SPEED")
EASE_SHAPES = ("sine", "parabolic", "cubic", "quintic")
ORIENTATIONS = ("NONE", "TANGENT", "MINIMAL_TWIST", "FRENET", "KEYS")
AXES = ("X", "-X", "Y", "-Y", "Z", "-Z")
ROTATION_METHODS = ("SLERP", "SQUAD", "CATMULL_ROM")

# Baked frames at most, per object: 10^6 samples is hours of animation at subframe steps.
MAX_BAKED_FRAMES = 1_000_000
# Smallest step between baked keys, in frames.
MIN_STEP = 1e-3

DEFAULTS = {
    "source": "KEYFRAMES",
    "curve": "",
    "spline_index": 0,
    "interpolation": "CATMULL_ROM",
    "alpha": 0.5,
    "tension": 0.0,
    "continuity": 0.0,
    "bias": 0.0,
    "timing": "CONSTANT",
    "frame_start": None,
    "frame_end": None,
    "accel_end": None,
    "decel_start": None,
    "ease_shape": "sine",
    "timing_property": "pathpace_timing",
    "timing_mode": "FRACTION",
    "orientation": "NONE",
    "forward_axis": "Y",
    "up_axis": "Z",
    "bank": 0.0,
    "max_bank": math.radians(45.0),
    "bank_smoothing": 0.0,
    "rotation_interpolation": "SQUAD",
    "step": 1.0,
    "new_action": False,
}


@dataclass
class BakeSummary:
    """What a bake did (or, from ``plan_bake``, will do)."""

    object: str
    frames: np.ndarray
    length: float             # path length, scene units
    peak_speed: float         # units per frame
    peak_frame: float
    keys_written: int = 0
    channels: list = field(default_factory=list)
    action: str = ""
    warnings: list = field(default_factory=list)

    @property
    def frame_start(self):
        return float(self.frames[0])

    @property
    def frame_end(self):
        return float(self.frames[-1])

    @property
    def duration(self):
        return self.frame_end - self.frame_start

    def message(self):
        return (f"{self.object}: path {self.length:.4g} units over {self.duration:g} frames "
                f"({self.frame_start:g}-{self.frame_end:g}), peak speed {self.peak_speed:.4g}/frame at "
                f"{self.peak_frame:g}, {self.keys_written} keys written")


@dataclass
class BakePlan:
    obj: object
    frames: np.ndarray
    channels: dict            # data_path -> (F, k) values, in the object's basis space
    new_action: bool
    summary: BakeSummary


def _choice(options, name, allowed):
    value = options[name]
    if value not in allowed:
        raise ValueError(f"{name} must be one of {', '.join(allowed)}, got {value!r}")
    return value


def resolve_options(options):
    """Defaults filled in and names checked; unknown keywords are an error."""
    unknown = sorted(set(options) - set(DEFAULTS))
    if unknown:
        raise ValueError(f"unknown bake option(s): {', '.join(unknown)} (known: {', '.join(DEFAULTS)})")
    resolved = dict(DEFAULTS)
    resolved.update(options)
    for name, allowed in (("source", SOURCES), ("interpolation", INTERPOLATIONS), ("timing", TIMINGS),
                          ("timing_mode", TIMING_MODES), ("ease_shape", EASE_SHAPES),
                          ("orientation", ORIENTATIONS), ("forward_axis", AXES), ("up_axis", AXES),
                          ("rotation_interpolation", ROTATION_METHODS)):
        _choice(resolved, name, allowed)
    if resolved["forward_axis"].lstrip("-") == resolved["up_axis"].lstrip("-"):
        raise ValueError(f"forward_axis {resolved['forward_axis']} and up_axis {resolved['up_axis']} must be different axes")
    step = float(resolved["step"])
    if not (step >= MIN_STEP) or not math.isfinite(step):
        raise ValueError(f"step must be at least {MIN_STEP} frames, got {resolved['step']}")
    return resolved


# ---- the path ------------------------------------------------------------------------------


def _without_repeats(points):
    """Drop consecutive duplicates: a hold between two keys adds no path, and chord-length knots
    cannot span a zero-length interval."""
    keep = np.concatenate([[True], np.any(np.diff(points, axis=0) != 0, axis=1)])
    return points[keep]


def _alpha_knots(points, alpha):
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    return np.concatenate([[0.0], np.cumsum(chords**alpha if alpha > 0 else np.ones_like(chords))])


def curve_through(points, times, o):
    """The spline of ``o['interpolation']`` through ``points`` (at ``times``, or knots from alpha)."""
    method = o["interpolation"]
    if method == "CATMULL_ROM":
        return splines.CatmullRom(points, times, alpha=o["alpha"], tension=o["tension"])
    if method == "KOCHANEK_BARTELS":
        return splines.KochanekBartels(points, times, tension=o["tension"], continuity=o["continuity"],
                                       bias=o["bias"], alpha=o["alpha"])
    if method == "NATURAL":
        return splines.NaturalCubic(points, times if times is not None else _alpha_knots(points, o["alpha"]))
    if method == "LINEAR":
        knots = times if times is not None else _alpha_knots(points, 1.0)
        a, b = points[:-1], points[1:]
        controls = np.vstack([np.stack([a, (2 * a + b) / 3, (a + 2 * b) / 3], axis=1).reshape(-1, 3), points[-1:]])
        return splines.Bezier(controls, knots)
    if times is not None:
        raise ValueError("B_SPLINE approximates the keys (it does not pass through them), so it cannot keep "
                         "their frames: use timing CONSTANT, EASE or CURVE")
    if len(points) < 4:
        raise ValueError(f"B_SPLINE needs at least 4 keyed positions, got {len(points)}")
    return splines.BSpline(points)


@dataclass
class _Path:
    curve: object
    key_frames: np.ndarray = None   # KEYFRAMES source: the keys' frames
    world_space: bool = False       # CURVE source: the path is in world space


def _read_path(obj, o):
    if o["source"] == "KEYFRAMES":
        keyed = sources.path_from_keys(obj)
        if o["timing"] == "KEEP":
            return _Path(curve_through(keyed.points, keyed.frames, o), keyed.frames)
        points = _without_repeats(keyed.points)
        if len(points) < 2:
            raise ValueError(f"object '{obj.name}' is keyed at one position only: there is no path to follow")
        return _Path(curve_through(points, None, o), keyed.frames)
    if o["timing"] == "KEEP":
        raise ValueError("timing KEEP keeps key frames, but a curve object has none: use CONSTANT, EASE or CURVE")
    name = o["curve"]
    curve_object = bpy.data.objects.get(name) if name else None
    if curve_object is None:
        raise ValueError(f"no curve object named {name!r}" if name else "source CURVE needs a curve object (curve=...)")
    if curve_object == obj:
        raise ValueError(f"object '{obj.name}' cannot follow itself")
    return _Path(sources.path_from_curve(curve_object, int(o["spline_index"])).curve, world_space=True)


# ---- timing --------------------------------------------------------------------------------


def _frame_range(obj, path, o):
    scene = bpy.context.scene
    if path.key_frames is not None:
        default_start, default_end = float(path.key_frames[0]), float(path.key_frames[-1])
    else:
        default_start, default_end = float(scene.frame_start), float(scene.frame_end)
    start = default_start if o["frame_start"] is None else float(o["frame_start"])
    end = default_end if o["frame_end"] is None else float(o["frame_end"])
    if not (math.isfinite(start) and math.isfinite(end)) or end <= start:
        raise ValueError(f"frame_end must be after frame_start, got frame_start {start:g}, frame_end {end:g}")
    return start, end


def bake_frames(start, end, step):
    """Frames every ``step`` from ``start``; the last frame is always baked."""
    count = int(math.floor((end - start) / step + 1e-9)) + 1
    if count > MAX_BAKED_FRAMES:
        raise ValueError(f"{count} frames to bake from {start:g} to {end:g} at step {step:g}; at most {MAX_BAKED_FRAMES}")
    return keyframes.sample_frames(start, end, step)


def _property_fcurve(obj, name):
    data_path = f'["{name}"]'
    for fcurve in compat.action_fcurves(obj):
        if fcurve.data_path == data_path:
            return fcurve
    raise ValueError(f"timing CURVE reads the F-curve of the custom property {name!r} of '{obj.name}', "
                     f"which has none (add the property and key it)")


def _timing(obj, o, start, end, frames):
    """A Timing, or for an articulation variable keyed as a fraction, the fraction per frame."""
    kind = o["timing"]
    if kind == "CONSTANT":
        return Timing.constant(start, end), None
    if kind == "EASE":
        return Timing.ease(start, end, accel_end=o["accel_end"], decel_start=o["decel_start"],
                           shape=o["ease_shape"]), None
    fcurve = _property_fcurve(obj, o["timing_property"])
    values = fcurve_io.evaluate_bulk(fcurve, frames)
    if o["timing_mode"] == "SPEED":
        if np.any(values < 0):
            bad = int(np.argmax(values < 0))
            raise ValueError(f"speed property {o['timing_property']!r} is negative ({values[bad]:g}) at frame {frames[bad]:g}")
        return Timing.from_speed(frames, values), None
    if np.any((values < -1e-6) | (values > 1 + 1e-6)):
        bad = int(np.argmax((values < -1e-6) | (values > 1 + 1e-6)))
        raise ValueError(f"fraction property {o['timing_property']!r} is {values[bad]:g} at frame {frames[bad]:g}; "
                         "it must stay within 0 (path start) and 1 (path end)")
    return None, np.clip(values, 0.0, 1.0)


# ---- orientation ---------------------------------------------------------------------------


def _rotation_keys(obj):
    """The object's own rotation keys as quaternions at their frames."""
    mode = obj.rotation_mode
    if mode == "QUATERNION":
        frames, values = sources.keyed_channels(obj, "rotation_quaternion", 4, tuple(obj.rotation_quaternion))
        quaternions = values
    elif mode == "AXIS_ANGLE":
        frames, values = sources.keyed_channels(obj, "rotation_axis_angle", 4, tuple(obj.rotation_axis_angle))
        quaternions = transforms.axis_angle_to_quaternions(values)
    else:
        frames, values = sources.keyed_channels(obj, "rotation_euler", 3, tuple(obj.rotation_euler))
        quaternions = transforms.euler_to_quaternions(values, mode)
    if len(frames) < 2:
        raise ValueError(f"orientation KEYS needs rotation keys on at least 2 frames of '{obj.name}', has {len(frames)}")
    return frames, quaternions


def _orientations(obj, o, path, motion, parameters, frames):
    mode = o["orientation"]
    if mode == "NONE":
        return None
    if mode == "KEYS":
        key_frames, keys = _rotation_keys(obj)
        spline = rotations.RotationSpline(keys, key_frames, method=o["rotation_interpolation"].lower())
        return spline.evaluate(frames)
    options = dict(mode=mode.lower(), forward=o["forward_axis"], up=o["up_axis"], bank=float(o["bank"]),
                   max_bank=float(o["max_bank"]), bank_smoothing=float(o["bank_smoothing"]))
    if motion is not None:
        return rotations.path_frames(motion, frames, **options)
    return rotations.path_frames(path.curve, parameters, **options)


# ---- parent space ----------------------------------------------------------------------------


def _animation_data_moves(datablock):
    anim = getattr(datablock, "animation_data", None) if datablock is not None else None
    return anim is not None and (anim.action is not None or len(anim.drivers) or len(anim.nla_tracks))


def _parent_chain_is_static(obj):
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


def _parent_matrices(obj, frames, progress):
    """P(f) per baked frame, (F, 4, 4) or one (4, 4) when it cannot change. A moving parent chain
    is sampled with scene.frame_set per frame, the scene's frame restored afterwards."""
    if obj.parent is None:
        return np.eye(4)
    if _parent_chain_is_static(obj):
        return _parent_space(obj)
    scene = bpy.context.scene
    current = (scene.frame_current, scene.frame_subframe)
    matrices = np.empty((len(frames), 4, 4))
    try:
        for n, frame in enumerate(frames):
            whole = math.floor(frame)
            scene.frame_set(int(whole), subframe=float(frame - whole))
            # The object's own animation is what we replace; only its parent chain matters here.
            matrices[n] = _parent_space(obj)
            if n % 64 == 0:
                progress(n / len(frames))
    finally:
        scene.frame_set(current[0], subframe=current[1])
    return matrices


def _delta_rotation(obj):
    """The delta rotation D of Blender's basis rotation D @ R (identity for axis-angle, which has no delta)."""
    mode = obj.rotation_mode
    if mode == "QUATERNION":
        return transforms.normalized(np.array(obj.delta_rotation_quaternion)[None, :])[0]
    if mode == "AXIS_ANGLE":
        return np.array([1.0, 0.0, 0.0, 0.0])
    return transforms.euler_to_quaternions(np.array(obj.delta_rotation_euler)[None, :], mode)[0]


# ---- plan and write ------------------------------------------------------------------------


def _rotation_channels(obj, quaternions):
    mode = obj.rotation_mode
    if mode == "QUATERNION":
        q = transforms.sign_continuous(quaternions)
        if np.dot(q[0], np.array(obj.rotation_quaternion)) < 0:
            q = -q  # continue the object's current sign, so keys before the range do not flip
        return {"rotation_quaternion": q}
    if mode == "AXIS_ANGLE":
        return {"rotation_axis_angle": transforms.quaternions_to_axis_angle(quaternions)}
    return {"rotation_euler": transforms.quaternions_to_euler(quaternions, mode, tuple(obj.rotation_euler))}


@dataclass
class _Prepared:
    """A bake computed up to the parent-space conversion (which may step through frames)."""

    obj: object
    options: dict
    frames: np.ndarray
    positions: np.ndarray          # path positions: world space (CURVE) or the keys' space
    path_rotations: np.ndarray     # orientation along the path, same space; or None
    key_rotations: np.ndarray      # orientation KEYS: the object's own rotation channel values; or None
    speeds: np.ndarray
    length: float
    world_space: bool
    warnings: list


def _prepare(obj, o, report):
    warnings = []
    path = _read_path(obj, o)
    start, end = _frame_range(obj, path, o)
    frames = bake_frames(start, end, float(o["step"]))
    arc = ArcLength(path.curve)
    motion = None
    if o["timing"] == "KEEP":
        parameters = np.clip(frames, *path.curve.domain)
    else:
        timing, fractions = _timing(obj, o, start, end, frames)
        if timing is not None:
            motion = MotionPath(path.curve, timing)
            parameters = motion.parameter(frames)
        else:
            parameters = arc.parameter(fractions * arc.length)
    report(0.3)
    positions = path.curve.evaluate(parameters)
    rotations_ = _orientations(obj, o, path, motion, parameters, frames)
    report(0.5)
    speeds = motion.speed(frames) if motion is not None else np.linalg.norm(np.gradient(positions, frames, axis=0), axis=1)
    keyed = o["orientation"] == "KEYS"
    _check_writable(obj, o)
    active = [c.name for c in obj.constraints if not c.mute and c.influence > 0]
    if active:
        warnings.append(f"constraint(s) {', '.join(active)} on '{obj.name}' act on top of the baked channels")
    action = compat.assigned_action(obj)
    if action is not None and action.users > 1 and not o["new_action"]:
        warnings.append(f"action '{action.name}' has {action.users} users: the bake changes it for all of them")
    return _Prepared(obj, o, frames, positions, None if keyed else rotations_, rotations_ if keyed else None, speeds,
                     float(arc.length), path.world_space, warnings)


def _rotation_path(obj):
    return {"QUATERNION": "rotation_quaternion", "AXIS_ANGLE": "rotation_axis_angle"}.get(obj.rotation_mode,
                                                                                        "rotation_euler")


def _check_writable(obj, o):
    """Locked F-curves are never written: refuse before anything changes."""
    if o["new_action"]:
        return  # the bake goes into a fresh copy
    paths = {"location"} | ({_rotation_path(obj)} if o["orientation"] != "NONE" else set())
    locked = [f"{fc.data_path}[{fc.array_index}]" for fc in compat.action_fcurves(obj) if fc.data_path in paths and fc.lock]
    if locked:
        raise ValueError(f"F-curve(s) {', '.join(locked)} of '{obj.name}' are locked; unlock them to bake")


def _finish(prepared, report):
    obj, frames = prepared.obj, prepared.frames
    positions, rotations_ = prepared.positions, prepared.path_rotations
    if prepared.world_space:
        parent = _parent_matrices(obj, frames, lambda fraction: report(0.5 + 0.45 * fraction))
        world = rotations_ if rotations_ is not None else np.tile([1.0, 0.0, 0.0, 0.0], (len(frames), 1))
        positions, local = transforms.world_to_parent_space(positions, world, parent)
        # world_to_parent_space gives the basis, which holds location + delta_location.
        positions = positions - np.array(obj.delta_location)
        if rotations_ is not None:
            rotations_ = local
    if rotations_ is not None:
        # Blender's basis rotation is delta @ channel: the channel is delta^-1 @ basis.
        rotations_ = rotations.compose(rotations.conjugate(_delta_rotation(obj)), rotations_)
    elif prepared.key_rotations is not None:
        rotations_ = prepared.key_rotations  # already channel values
    channels = {"location": positions}
    if rotations_ is not None:
        channels.update(_rotation_channels(obj, rotations_))
    report(1.0)
    peak = int(np.argmax(prepared.speeds))
    summary = BakeSummary(obj.name, frames, prepared.length, float(prepared.speeds[peak]), float(frames[peak]),
                          channels=[f"{path}[{i}]" for path, values in channels.items() for i in range(values.shape[1])],
                          warnings=prepared.warnings)
    return BakePlan(obj, frames, channels, bool(prepared.options["new_action"]), summary)


def plan_bake(obj, progress=None, **options):
    """Compute a bake of ``obj`` (see :func:`pathpace.api.bake_path`); writes nothing."""
    return plan_bakes([obj], progress, **options)[0]


def plan_bakes(objects, progress=None, **options):
    """Plans for several objects. Every object is validated and computed before any parent space
    is sampled (which steps the scene through frames), and nothing is written."""
    o = resolve_options(options)
    objects = list(objects)
    bpy.context.view_layer.update()  # matrices of objects moved since the last update
    if o["source"] == "CURVE":
        names = {obj.name for obj in objects}
        for obj in objects:
            ancestor = obj.parent
            while ancestor is not None:
                if ancestor.name in names:
                    raise ValueError(f"'{obj.name}' and its parent '{ancestor.name}' are baked together, but the child's "
                                     f"world-space path depends on the parent's new motion: bake '{ancestor.name}' first")
                ancestor = ancestor.parent

    def reporter(n, share):
        return (lambda f: progress((n + share * f) / len(objects))) if progress else (lambda f: None)

    prepared = []
    for n, obj in enumerate(objects):
        try:
            prepared.append(_prepare(obj, o, reporter(n, 0.5)))
        except ValueError as error:
            raise ValueError(f"{obj.name}: {error}" if len(objects) > 1 else str(error)) from None
    plans = []
    for n, item in enumerate(prepared):
        try:
            plans.append(_finish(item, (lambda f, n=n: reporter(n, 1.0)(0.5 + 0.5 * f))))
        except ValueError as error:
            raise ValueError(f"{item.obj.name}: {error}" if len(objects) > 1 else str(error)) from None
    return plans


def write_bake(plan):
    obj, frames = plan.obj, plan.frames
    original = compat.assigned_action(obj)
    if plan.new_action:
        if original is not None and original.users <= 1:
            original.use_fake_user = True  # kept: without a user it would be lost on save
        action = original.copy() if original is not None else bpy.data.actions.new(f"{obj.name}Action")
        action.name = f"{obj.name}PathPace"
        compat.assign_action(obj, action)
    else:
        action = compat.ensure_action(obj, f"{obj.name}Action")
    written = 0
    for data_path, values in plan.channels.items():
        for index in range(values.shape[1]):
            fcurve = compat.ensure_fcurve(obj, action, data_path, index)
            written += fcurve_io.replace_range(fcurve, frames, values[:, index], frames[0], frames[-1])
    plan.summary.keys_written = written
    plan.summary.action = action.name
    return plan.summary
