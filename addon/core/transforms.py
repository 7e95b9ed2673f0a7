"""Bulk rigid-transform helpers for baking (no bpy needed): quaternions (w, x, y, z) to and from
rotation matrices, continuous Euler angles and axis-angle, and moving world-space poses into an
object's parent space. Arrays in, arrays out; no per-sample Python loops."""

import numpy as np

from .. import _native

EULER_ORDERS = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
# Below this angle (radians) an axis-angle rotation has no defined axis; the previous one is kept.
AXIS_ANGLE_DEGENERATE = 1e-12


def normalized(quaternions):
    q = np.asarray(quaternions, dtype=np.float64)
    norms = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(~np.isfinite(norms)) or np.any(norms == 0):
        bad = int(np.flatnonzero(~np.isfinite(norms.ravel()) | (norms.ravel() == 0))[0])
        raise ValueError(f"quaternion {bad} cannot be normalized: {q.reshape(-1, 4)[bad]}")
    return q / norms


def sign_continuous(quaternions):
    """Flip signs so consecutive quaternions have non-negative dot products (same rotations)."""
    q = normalized(quaternions).copy()
    if len(q) > 1:
        flips = np.einsum("ij,ij->i", q[1:], q[:-1]) < 0
        # Sample n is flipped when an odd number of flips happened up to it.
        parity = np.concatenate([[False], np.logical_xor.accumulate(flips)])
        q[parity] *= -1
    return q


def quaternions_to_matrices(quaternions):
    """(M, 4) (w, x, y, z) -> (M, 3, 3) rotation matrices acting on column vectors."""
    w, x, y, z = normalized(quaternions).T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1),
    ], axis=1)


def matrices_to_quaternions(matrices):
    """(M, 3, 3) rotation matrices -> (M, 4) unit quaternions (w, x, y, z), w >= 0 before any
    continuity fix. Shepperd's method: the largest of the four squared components is the pivot."""
    m = np.asarray(matrices, dtype=np.float64)
    trace = m[:, 0, 0] + m[:, 1, 1] + m[:, 2, 2]
    candidates = np.stack([trace, m[:, 0, 0], m[:, 1, 1], m[:, 2, 2]], axis=1)
    pivot = np.argmax(candidates, axis=1)
    q = np.empty((len(m), 4))
    for case in range(4):
        rows = pivot == case
        r = m[rows]
        if case == 0:
            s = np.sqrt(1 + trace[rows]) * 2
            q[rows] = np.stack([s / 4, (r[:, 2, 1] - r[:, 1, 2]) / s, (r[:, 0, 2] - r[:, 2, 0]) / s,
                                (r[:, 1, 0] - r[:, 0, 1]) / s], axis=1)
        else:
            i = case - 1
            j, k = (i + 1) % 3, (i + 2) % 3
            s = np.sqrt(1 + r[:, i, i] - r[:, j, j] - r[:, k, k]) * 2
            comp = np.empty((rows.sum(), 4))
            comp[:, 0] = (r[:, k, j] - r[:, j, k]) / s
            comp[:, 1 + i] = s / 4
            comp[:, 1 + j] = (r[:, j, i] + r[:, i, j]) / s
            comp[:, 1 + k] = (r[:, k, i] + r[:, i, k]) / s
            q[rows] = comp
    q[q[:, 0] < 0] *= -1
    return normalized(q)


def quaternions_to_euler(quaternions, order, reference=(0.0, 0.0, 0.0)):
    """Continuous Euler angles (M, 3) (X, Y, Z components, radians) for a Blender Euler order."""
    return _native.quaternions_to_euler(normalized(quaternions).reshape(-1, 4), str(order),
                                        np.asarray(reference, dtype=np.float64))


def euler_to_quaternions(angles, order):
    return _native.euler_to_quaternions(np.asarray(angles, dtype=np.float64).reshape(-1, 3), str(order))


def quaternions_to_axis_angle(quaternions):
    """(M, 4) -> (M, 4) (angle, x, y, z) as Blender's rotation_axis_angle stores it. The input is
    made sign-continuous; where the angle vanishes the previous axis is kept (before any defined
    axis: Blender's default (0, 1, 0)) so the axis channels do not jump."""
    q = sign_continuous(quaternions)
    vector_norm = np.linalg.norm(q[:, 1:], axis=1)
    angle = 2 * np.arctan2(vector_norm, q[:, 0])
    axis = np.where(vector_norm[:, None] > AXIS_ANGLE_DEGENERATE, q[:, 1:] / np.maximum(vector_norm, 1e-300)[:, None], np.nan)
    # Forward-fill undefined axes from the last defined one (default: Blender's (0, 1, 0)).
    valid = ~np.isnan(axis[:, 0])
    index = np.where(valid, np.arange(len(q)), -1)
    np.maximum.accumulate(index, out=index)
    filled = np.where(index[:, None] >= 0, axis[np.maximum(index, 0)], np.array([0.0, 1.0, 0.0]))
    return np.column_stack([angle, filled])


def axis_angle_to_quaternions(axis_angle):
    a = np.asarray(axis_angle, dtype=np.float64).reshape(-1, 4)
    axis = a[:, 1:] / np.maximum(np.linalg.norm(a[:, 1:], axis=1, keepdims=True), 1e-300)
    half = a[:, :1] / 2
    return np.column_stack([np.cos(half), np.sin(half) * axis])


def world_to_parent_space(positions, quaternions, parent_matrices):
    """World positions (M, 3) and rotations (M, 4) into the space an object's basis lives in.

    ``parent_matrices`` (M, 4, 4) or (4, 4): parent.matrix_world @ matrix_parent_inverse per
    sample (world = parent_matrices @ basis). Rotation columns are re-normalized so a scaled
    parent yields a pure rotation; positions are exact for any affine parent.
    """
    p = np.asarray(parent_matrices, dtype=np.float64)
    if p.ndim == 2:
        p = np.broadcast_to(p, (len(positions), 4, 4))
    inverse = np.linalg.inv(p)
    local_positions = np.einsum("mij,mj->mi", inverse[:, :3, :3], positions) + inverse[:, :3, 3]
    local_rotations = inverse[:, :3, :3] @ quaternions_to_matrices(quaternions)
    # Remove the parent's scale: orthonormalize by polar decomposition (SVD), exact for rotations.
    u, _, vt = np.linalg.svd(local_rotations)
    rotation = u @ vt
    flip = np.linalg.det(rotation) < 0
    if np.any(flip):  # a mirroring parent: keep a proper rotation
        u[flip, :, -1] *= -1
        rotation = u @ vt
    return local_positions, sign_continuous(matrices_to_quaternions(rotation))
