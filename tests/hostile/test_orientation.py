"""Orientation under every rotation mode, and CURVE bakes under mirrored and zero-scale parents."""

import math

import bpy
import numpy as np
import pytest
from conftest import HELIX, assert_all_finite, assert_refused, bezier_curve, empty, key_channel, keyed_path, refused_or

from pathpace import api

ROTATION_MODES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "QUATERNION", "AXIS_ANGLE"]


def world_frames(obj, frames):
    """(F, 3) world positions and (F, 3, 3) world axes (unit columns) as Blender evaluates them."""
    scene = bpy.context.scene
    positions, axes = [], []
    for frame in frames:
        whole = math.floor(frame)
        scene.frame_set(int(whole), subframe=float(frame - whole))
        matrix = np.array(obj.matrix_world)
        positions.append(matrix[:3, 3])
        axes.append(matrix[:3, :3] / np.linalg.norm(matrix[:3, :3], axis=0))
    scene.frame_set(1)
    return np.array(positions), np.array(axes)


def angles_between(a, b):
    return np.arccos(np.clip(np.einsum("ij,ij->i", a, b), -1.0, 1.0))


def tangents(positions):
    t = np.gradient(positions, axis=0)
    return t / np.linalg.norm(t, axis=1, keepdims=True)


@pytest.mark.parametrize("orientation", ["TANGENT", "MINIMAL_TWIST", "FRENET"])
@pytest.mark.parametrize("mode", ROTATION_MODES)
def test_path_orientation_in_every_rotation_mode_faces_along_the_path(scene, mode, orientation):
    obj = keyed_path("Rocket")
    obj.rotation_mode = mode
    summary = api.bake_path(obj, orientation=orientation)
    assert_all_finite(obj)
    positions, axes = world_frames(obj, summary.frames)
    forward = axes[:, :, 1]  # local Y
    assert np.all(np.einsum("ij,ij->i", forward[1:-1], tangents(positions)[1:-1]) > 0.98)
    steps = angles_between(forward[1:], forward[:-1])
    path_turn = angles_between(tangents(positions)[1:], tangents(positions)[:-1])
    worst = int(np.argmax(steps - 2 * path_turn))
    assert steps[worst] < 2 * path_turn[worst] + 0.05, (
        f"the forward axis turns {np.degrees(steps[worst]):.1f} degrees after frame {summary.frames[worst]:g}; "
        f"the path turns {np.degrees(path_turn[worst]):.1f}"
    )


@pytest.mark.parametrize("mode", ROTATION_MODES)
def test_rotation_keys_in_every_rotation_mode_are_interpolated_through(scene, mode):
    """orientation KEYS: at each key frame, the baked rotation is the keyed one."""
    obj = keyed_path("Rocket")
    obj.rotation_mode = mode
    frames = [1.0, 30.0, 60.0]
    if mode == "QUATERNION":
        path, values = "rotation_quaternion", [[1, 0, 0, 0], [0.9238795, 0, 0, 0.3826834], [0.7071068, 0, 0.7071068, 0]]
    elif mode == "AXIS_ANGLE":
        path, values = "rotation_axis_angle", [[0.0, 0, 0, 1], [0.8, 0, 0, 1], [1.2, 0, 1, 0]]
    else:
        path, values = "rotation_euler", [[0, 0, 0], [0.2, 0.4, 0.8], [0.5, -0.3, 1.2]]
    values = np.array(values, dtype=float)
    for i in range(values.shape[1]):
        key_channel(obj, path, i, frames, values[:, i])
    expected = []
    for frame in frames:
        bpy.context.scene.frame_set(int(frame))
        expected.append(np.array(obj.matrix_world)[:3, :3])
    api.bake_path(obj, orientation="KEYS")
    assert_all_finite(obj)
    _, axes = world_frames(obj, frames)
    np.testing.assert_allclose(axes, np.array(expected), atol=1e-4)


MIRRORS = [(-1.0, 1.0, 1.0), (-1.0, -1.0, 1.0), (2.0, -3.0, 0.5), (1.0, 1.0, -1.0)]


@pytest.mark.parametrize("orientation", ["TANGENT", "MINIMAL_TWIST", "FRENET"])
@pytest.mark.parametrize("scale", MIRRORS, ids=[str(s) for s in MIRRORS])
def test_mirrored_parent_gives_continuous_orientation_on_the_curve(scene, scale, orientation):
    """Row 3: under a parent with a negative scale the forward axis flipped by up to 180 degrees
    on random frames. The child stays on the curve and turns, frame to frame, no more than the
    same bake without a parent does (Frenet frames may flip where the path's own curvature
    vanishes; that is the path, not the parent). Under a uniform scale the forward and up axes
    are the unparented bake's exactly: the mirror flips the third (side) axis only."""
    curve = bezier_curve("Track", HELIX)
    reference = empty("Reference")
    api.bake_path(reference, source="CURVE", curve="Track", orientation=orientation, frame_start=1, frame_end=80)
    parent = empty("Mirror")
    parent.scale = scale
    parent.rotation_euler = (0.3, -0.2, 0.9)
    parent.location = (1.0, -2.0, 0.5)
    child = empty("Rider", parent=parent)
    bpy.context.view_layer.update()
    summary = api.bake_path(child, source="CURVE", curve="Track", orientation=orientation, frame_start=1, frame_end=80)
    assert_all_finite(child)
    positions, axes = world_frames(child, summary.frames)
    _, reference_axes = world_frames(reference, summary.frames)
    # On the curve: within a millimetre of a dense sampling of the exact path.
    from pathpace.blender import sources

    dense = sources.path_from_curve(curve, 0).curve
    samples = dense.evaluate(np.linspace(*dense.domain, 20000))
    distances = np.min(np.linalg.norm(positions[:, None, :] - samples[None, :, :], axis=2), axis=1)
    assert distances.max() < 2e-3, f"{distances.max():.2g} off the curve"
    # A non-uniform parent scale shears the child's axes: then only continuity is promised.
    if len({abs(s) for s in scale}) == 1:
        for column, name in ((1, "forward (Y)"), (2, "up (Z)")):
            along = np.einsum("ij,ij->i", axes[:, :, column], reference_axes[:, :, column])
            assert along.min() > 0.9999, (
                f"{name} axis off the unparented bake's by {np.degrees(np.arccos(along.min())):.1f} deg"
            )
    # A parent that scales unevenly turns world directions up to its condition number faster than
    # the local ones (6 for (2, -3, 0.5)); a flip (the row's bug) is 180 degrees at once.
    amplification = max(abs(s) for s in scale) / min(abs(s) for s in scale)
    for column, name in ((0, "X"), (1, "Y"), (2, "Z")):
        steps = angles_between(axes[1:, :, column], axes[:-1, :, column])
        reference_steps = angles_between(reference_axes[1:, :, column], reference_axes[:-1, :, column])
        worst = int(np.argmax(steps - amplification * reference_steps))
        assert steps[worst] < amplification * reference_steps[worst] + 0.05, (
            f"world {name} axis turns {np.degrees(steps[worst]):.1f} degrees from frame "
            f"{summary.frames[worst]:g} to {summary.frames[worst + 1]:g}; without the parent "
            f"{np.degrees(reference_steps[worst]):.1f}"
        )


@pytest.mark.parametrize("scale", [(0.0, 1.0, 1.0), (0.0, 0.0, 0.0)], ids=["x0", "all0"])
@pytest.mark.parametrize("orientation", ["NONE", "TANGENT"])
def test_zero_scale_parent_is_refused_naming_it(scene, scale, orientation):
    """Row 5: LinAlgError traceback (3.4), 'Singular matrix' (4.5 / 5.0)."""
    bezier_curve("Track", HELIX)
    parent = empty("Flat")
    parent.scale = scale
    child = empty("Rider", parent=parent)
    bpy.context.view_layer.update()
    assert_refused(
        lambda: api.bake_path(
            child, source="CURVE", curve="Track", orientation=orientation, frame_start=1, frame_end=40
        ),
        names=["Rider"],
        words=["scale"],
    )


@pytest.mark.parametrize("orientation", ["NONE", "TANGENT"])
def test_tiny_scale_parent_is_refused_naming_it_or_follows_the_curve(scene, orientation):
    """A parent scaled by 1e-30 on one axis is invertible: following the curve is a valid answer,
    a refusal must name the object and the scale."""
    bezier_curve("Track", HELIX)
    parent = empty("Thin")
    parent.scale = (1.0, 1e-30, 1.0)
    child = empty("Rider", parent=parent)
    bpy.context.view_layer.update()

    def on_the_curve(summary):
        assert_all_finite(child)
        positions, _ = world_frames(child, summary.frames[:1])
        np.testing.assert_allclose(positions[0], HELIX[0], atol=1e-3)

    refused_or(
        lambda: api.bake_path(
            child, source="CURVE", curve="Track", orientation=orientation, frame_start=1, frame_end=40
        ),
        on_the_curve,
        names=["Rider"],
        words=["scale"],
    )


def test_animated_zero_scale_parent_is_refused_and_the_frame_restored(scene):
    """A parent that passes through scale 0 at frame 20: the parent space at that frame does not
    exist. The scene's current frame comes back as it was (the snapshot checks it)."""
    bezier_curve("Track", HELIX)
    parent = empty("Shrinker")
    for i in range(3):
        key_channel(parent, "scale", i, [1.0, 20.0, 40.0], [1.0, 0.0, 1.0], interpolation="LINEAR")
    child = empty("Rider", parent=parent)
    bpy.context.scene.frame_set(7)
    assert_refused(
        lambda: api.bake_path(child, source="CURVE", curve="Track", frame_start=1, frame_end=40),
        names=["Rider"],
        words=["scale"],
        values=[20],
    )


def test_zero_scale_object_itself_is_refused_naming_it_or_follows_the_curve(scene):
    """Its own scale does not change its parent space: following the curve is the better
    answer; a refusal must name it and say why."""
    bezier_curve("Track", HELIX)
    parent = empty("Parent")
    parent.location = (1.0, 2.0, 3.0)
    child = empty("Rider", parent=parent)
    child.scale = (1.0, 0.0, 1.0)
    bpy.context.view_layer.update()

    def on_the_curve(summary):
        positions, _ = world_frames(child, summary.frames[:1])
        np.testing.assert_allclose(positions[0], HELIX[0], atol=1e-4)

    refused_or(
        lambda: api.bake_path(child, source="CURVE", curve="Track", frame_start=1, frame_end=40),
        on_the_curve,
        names=["Rider"],
        words=["scale"],
    )
