"""pathpace.core.transforms: marshalling of the native quaternion toolkit (shapes, dtypes, errors)
and cross-checks against scipy.spatial.transform.Rotation (scipy stores (x, y, z, w)). The math
itself (closed forms, half turns, continuity, mirrors) is tested in tests/native/test_quaternion.cpp."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from pathpace.core import transforms

RNG = np.random.default_rng(99)


def wxyz(rotation):
    xyzw = rotation.as_quat()
    return np.column_stack([xyzw[:, 3], xyzw[:, :3]])


def same_rotation(q1, q2, atol=1e-12):
    dots = np.abs(np.einsum("ij,ij->i", transforms.normalized(q1), transforms.normalized(q2)))
    np.testing.assert_allclose(dots, 1.0, atol=atol)


def test_matrices_round_trip_and_match_scipy():
    rotations = Rotation.random(500, random_state=3)
    q = wxyz(rotations) * RNG.uniform(0.5, 2.0, (500, 1))  # any norm: normalized first
    matrices = transforms.quaternions_to_matrices(q)
    assert matrices.shape == (500, 3, 3) and matrices.dtype == np.float64
    np.testing.assert_allclose(matrices, rotations.as_matrix(), atol=1e-14)
    back = transforms.matrices_to_quaternions(rotations.as_matrix())
    assert back.shape == (500, 4) and np.all(back[:, 0] >= 0)
    same_rotation(back, q)


@pytest.mark.parametrize("order", transforms.EULER_ORDERS)
def test_euler_matches_scipy_extrinsic_order(order):
    rotations = Rotation.random(300, random_state=4)
    angles = transforms.quaternions_to_euler(wxyz(rotations), order)
    assert angles.shape == (300, 3)
    # Blender's "XYZ" rotates about X first, about fixed axes: scipy's extrinsic "xyz".
    per_axis = np.column_stack([angles[:, "XYZ".index(axis)] for axis in order])
    np.testing.assert_allclose(
        Rotation.from_euler(order.lower(), per_axis).as_matrix(), rotations.as_matrix(), atol=1e-12
    )
    same_rotation(transforms.euler_to_quaternions(angles, order), wxyz(rotations))


def test_normalized_and_sign_continuous_keep_shapes_and_rotations():
    q = wxyz(Rotation.random(50, random_state=5)) * 3.0
    q[1::2] *= -1
    unit = transforms.normalized(q.reshape(5, 10, 4))
    assert unit.shape == (5, 10, 4)
    np.testing.assert_allclose(np.linalg.norm(unit, axis=-1), 1.0, atol=1e-15)
    assert transforms.normalized([1, 0, 0, 0]).shape == (4,)  # ints and a single quaternion
    continuous = transforms.sign_continuous(q)
    assert np.all(np.einsum("ij,ij->i", continuous[1:], continuous[:-1]) >= 0)
    same_rotation(continuous, q)


def test_axis_angle_matches_scipys_rotation_vectors():
    q = wxyz(Rotation.random(50, random_state=5))
    axis_angle = transforms.quaternions_to_axis_angle(q)
    assert axis_angle.shape == (50, 4)
    rotvec = axis_angle[:, :1] * axis_angle[:, 1:]
    np.testing.assert_allclose(
        Rotation.from_rotvec(rotvec).as_matrix(), Rotation.from_quat(q[:, [1, 2, 3, 0]]).as_matrix(), atol=1e-12
    )
    same_rotation(transforms.axis_angle_to_quaternions(axis_angle), q)
    identity = transforms.quaternions_to_axis_angle(np.array([[1.0, 0, 0, 0]]))
    np.testing.assert_allclose(identity, [[0.0, 0.0, 1.0, 0.0]])  # Blender's default axis


def test_world_to_parent_space_round_trip_with_scaled_parent():
    m = 20
    positions = RNG.normal(size=(m, 3))
    q = wxyz(Rotation.random(m, random_state=6))
    parents = np.tile(np.eye(4), (m, 1, 1))
    parents[:, :3, :3] = Rotation.random(m, random_state=7).as_matrix() * 2.5
    parents[:, :3, 3] = RNG.normal(size=(m, 3))
    local_p, local_q = transforms.world_to_parent_space(positions, q, parents)
    world = np.einsum("mij,mj->mi", parents[:, :3, :3], local_p) + parents[:, :3, 3]
    np.testing.assert_allclose(world, positions, atol=1e-12)
    world_rotation = parents[:, :3, :3] / 2.5 @ transforms.quaternions_to_matrices(local_q)
    np.testing.assert_allclose(world_rotation, transforms.quaternions_to_matrices(q), atol=1e-12)
    # One (4, 4) matrix stands for every sample.
    single_p, single_q = transforms.world_to_parent_space(positions, q, parents[0])
    assert single_p.shape == (m, 3) and single_q.shape == (m, 4)
    np.testing.assert_allclose(single_p[0], local_p[0], atol=1e-15)


def test_bad_input_raises_value_errors_naming_it():
    with pytest.raises(ValueError, match=r"quaternions\[1\] .* has norm 0"):
        transforms.normalized([[1, 0, 0, 0], [0, 0, 0, 0]])
    with pytest.raises(ValueError, match="unknown Euler order 'XXY'"):
        transforms.quaternions_to_euler([[1.0, 0, 0, 0]], "XXY")
    with pytest.raises(ValueError, match=r"quaternions\[0\].*finite"):
        transforms.quaternions_to_matrices([[np.nan, 0, 0, 1]])
    with pytest.raises(ValueError, match=r"\(N, 3, 3\)"):
        transforms.matrices_to_quaternions(np.eye(4)[None])
    with pytest.raises(ValueError, match="parent_matrices"):
        transforms.world_to_parent_space(np.zeros((2, 3)), [[1.0, 0, 0, 0]] * 2, np.eye(3))
    with pytest.raises(ValueError, match="one per sample"):
        transforms.world_to_parent_space(np.zeros((2, 3)), [[1.0, 0, 0, 0]] * 2, np.tile(np.eye(4), (3, 1, 1)))
