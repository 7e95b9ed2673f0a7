"""Bulk rigid-transform helpers for baking (no bpy needed): quaternions (w, x, y, z) to and from
rotation matrices, continuous Euler angles and axis-angle, and moving world-space poses into an
object's parent space. Arrays in, arrays out; each function is one call of the native quaternion
toolkit (``native/include/pathpace/quaternion.hpp``), which validates its input (ValueError with
the offending value)."""

import numpy as np

from .. import _native

EULER_ORDERS = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")


def _float_array(values):
    return np.ascontiguousarray(values, dtype=np.float64)


def _rows(values, shape):
    """values as a C-contiguous float64 array of rows of `shape`, e.g. (4,) -> (N, 4); a trailing
    shape that does not match is reported by the native call."""
    array = _float_array(values)
    if array.shape[array.ndim - len(shape) :] != shape:
        return array  # the native call reports the shape it received
    return array.reshape((-1,) + shape)


def normalized(quaternions):
    """Unit copies of quaternions (..., 4) (w, x, y, z), shape unchanged. ValueError naming the
    (flattened) index for NaN/Inf or a norm below 1e-12."""
    q = _float_array(quaternions)
    return _native.normalized(_rows(q, (4,))).reshape(q.shape)


def sign_continuous(quaternions):
    """Normalized quaternions (M, 4) with signs flipped so consecutive ones have non-negative dot
    products (the same rotations); the first keeps its sign."""
    return _native.sign_continuous(_float_array(quaternions), normalize=True)


def quaternions_to_matrices(quaternions):
    """(M, 4) (w, x, y, z) -> (M, 3, 3) rotation matrices acting on column vectors (normalized first)."""
    return _native.quaternions_to_matrices(_rows(quaternions, (4,)))


def matrices_to_quaternions(matrices):
    """(M, 3, 3) rotation matrices -> (M, 4) unit quaternions (w, x, y, z), w >= 0 (Shepperd's
    method: the largest of the four squared components is the pivot)."""
    return _native.matrices_to_quaternions(_rows(matrices, (3, 3)))


def quaternions_to_euler(quaternions, order, reference=(0.0, 0.0, 0.0)):
    """Continuous Euler angles (M, 3) (X, Y, Z components, radians) for a Blender Euler order; the
    first sample is continuous with ``reference`` (e.g. the object's current rotation_euler)."""
    return _native.quaternions_to_euler(_rows(quaternions, (4,)), str(order), _float_array(reference))


def euler_to_quaternions(angles, order):
    """(M, 3) Euler angles ((X, Y, Z) components, radians) in a Blender order -> (M, 4) (w, x, y, z)."""
    return _native.euler_to_quaternions(_rows(angles, (3,)), str(order))


def quaternions_to_axis_angle(quaternions):
    """(M, 4) -> (M, 4) (angle, x, y, z) as Blender's rotation_axis_angle stores it. The input is
    normalized and made sign-continuous; where the angle vanishes (below 1e-12) the previous axis is
    kept (before any defined axis: Blender's default (0, 1, 0)) so the axis channels do not jump."""
    return _native.quaternions_to_axis_angle(_rows(quaternions, (4,)))


def axis_angle_to_quaternions(axis_angle):
    """(M, 4) (angle, x, y, z) -> (M, 4) unit quaternions; a zero axis gives the identity (as in Blender)."""
    return _native.axis_angle_to_quaternions(_rows(axis_angle, (4,)))


_MIRROR_AXES = {"X": 0, "Y": 1, "Z": 2}


def world_to_parent_space(positions, quaternions, parent_matrices, *, mirror_axis="X"):
    """World positions (M, 3) and rotations (M, 4) into the space an object's basis lives in.

    ``parent_matrices`` (M, 4, 4) or (4, 4): parent.matrix_world @ matrix_parent_inverse per
    sample (world = parent_matrices @ basis). Positions are exact for any affine parent. Rotations
    are the proper rotation nearest to ``inverse(parent) @ R(q)``, so a scaled parent yields a pure
    rotation. A mirroring parent (negative determinant) cannot be matched by a rotation: the
    reflection goes onto the local axis ``mirror_axis`` ("X", "Y" or "Z"), and under a uniformly
    scaled mirror the other two local axes land exactly on the world pose's. The result is
    continuous and sign-continuous. Returns (positions (M, 3), quaternions (M, 4)).
    """
    if mirror_axis not in _MIRROR_AXES:
        raise ValueError(f"mirror_axis must be 'X', 'Y' or 'Z', got {mirror_axis!r}")
    return _native.world_to_parent_space(
        _rows(positions, (3,)), _rows(quaternions, (4,)), _float_array(parent_matrices), _MIRROR_AXES[mirror_axis]
    )
