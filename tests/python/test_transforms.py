"""Bulk transform helpers against scipy.spatial.transform.Rotation (scipy stores (x, y, z, w))."""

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
    q = wxyz(rotations)
    np.testing.assert_allclose(transforms.quaternions_to_matrices(q), rotations.as_matrix(), atol=1e-14)
    same_rotation(transforms.matrices_to_quaternions(rotations.as_matrix()), q)


@pytest.mark.parametrize("order", transforms.EULER_ORDERS)
def test_euler_matches_scipy_extrinsic_order(order):
    rotations = Rotation.random(300, random_state=4)
    angles = transforms.quaternions_to_euler(wxyz(rotations), order)
    # Blender's "XYZ" rotates about X first, about fixed axes: scipy's extrinsic "xyz".
    sequence = order.lower()
    per_axis = np.column_stack([angles[:, "XYZ".index(axis)] for axis in order])
    np.testing.assert_allclose(Rotation.from_euler(sequence, per_axis).as_matrix(), rotations.as_matrix(), atol=1e-12)
    same_rotation(transforms.euler_to_quaternions(angles, order), wxyz(rotations))


@pytest.mark.parametrize("order", ["XYZ", "ZXY"])
def test_euler_is_continuous_through_many_turns(order):
    # Spin three times about a tilted axis: angles must never jump by a whole turn.
    t = np.linspace(0, 6 * np.pi, 2000)
    axis = np.array([0.3, 0.2, 0.93]) / np.linalg.norm([0.3, 0.2, 0.93])
    q = np.column_stack([np.cos(t / 2), np.sin(t / 2)[:, None] * axis])
    angles = transforms.quaternions_to_euler(q, order)
    assert np.max(np.abs(np.diff(angles, axis=0))) < 0.1
    same_rotation(transforms.euler_to_quaternions(angles, order), q, atol=1e-10)


def test_euler_starts_near_the_reference():
    q = transforms.euler_to_quaternions(np.array([[0.1, 0.2, 0.3]]), "XYZ")
    angles = transforms.quaternions_to_euler(q, "XYZ", reference=(2 * np.pi, 0.0, -2 * np.pi))
    np.testing.assert_allclose(angles[0], [0.1 + 2 * np.pi, 0.2, 0.3 - 2 * np.pi], atol=1e-12)


def test_sign_continuity_and_axis_angle():
    q = wxyz(Rotation.random(50, random_state=5))
    q[1::2] *= -1
    continuous = transforms.sign_continuous(q)
    assert np.all(np.einsum("ij,ij->i", continuous[1:], continuous[:-1]) >= 0)
    same_rotation(continuous, q)
    axis_angle = transforms.quaternions_to_axis_angle(q)
    same_rotation(transforms.axis_angle_to_quaternions(axis_angle), q)
    identity = transforms.quaternions_to_axis_angle(np.array([[1.0, 0, 0, 0]]))
    np.testing.assert_allclose(identity, [[0.0, 0.0, 1.0, 0.0]])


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


def test_bad_quaternions_raise():
    with pytest.raises(ValueError, match="quaternion 1 cannot be normalized"):
        transforms.normalized([[1, 0, 0, 0], [0, 0, 0, 0]])
    with pytest.raises(ValueError, match="unknown Euler order 'XXY'"):
        transforms.quaternions_to_euler([[1.0, 0, 0, 0]], "XXY")
