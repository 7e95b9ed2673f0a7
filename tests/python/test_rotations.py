"""pathpace.core.rotations: the quaternion convention and slerp against scipy, the Python face of
rotation splines (shapes, errors, scipy cross-checks, angle re-parametrization against scipy's
chord angles, retiming) and of path_frames (options and paths reaching the one native call). The
math (spline properties, frames, banking, closing loops) is tested in tests/native."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from pathpace.core import rotations
from pathpace.core.arclength import MotionPath
from pathpace.core.rotations import RotationSpline, compose, conjugate, make_sign_continuous, path_frames, rotate, slerp
from pathpace.core.splines import CatmullRom
from pathpace.core.timing import Timing

RNG = np.random.default_rng(20270105)
SMOOTH = [
    ("squad", {}),
    ("catmull_rom", {}),
    ("catmull_rom", {"tension": 0.3}),
    ("kochanek_bartels", {"tension": -0.2, "bias": 0.4}),
]
ALL = [("slerp", {})] + SMOOTH


def wxyz(rotation):
    return rotation.as_quat()[..., [3, 0, 1, 2]]


def scipy_rotation(q):
    return Rotation.from_quat(np.asarray(q)[..., [1, 2, 3, 0]])


def sign_distance(a, b):
    """Distance between quaternions up to sign (the same rotation)."""
    return np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))


def hamilton(a, b):
    """Plain numpy Hamilton product of (..., 4) (w, x, y, z) arrays, no normalization."""
    w1, x1, y1, z1 = np.moveaxis(a, -1, 0)
    w2, x2, y2, z2 = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def pure(v):
    v = np.asarray(v, dtype=float)
    return np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)


def walk_keys(n, step=0.9, seed=0):
    """Keys a random walk apart (steps up to ~100°), given with random signs and scales."""
    rng = np.random.default_rng(seed)
    rotation = Rotation.random(random_state=seed)
    keys = [wxyz(rotation)]
    for _ in range(n - 1):
        rotation = rotation * Rotation.from_rotvec(rng.uniform(-step, step, 3))
        keys.append(wxyz(rotation))
    return np.array(keys) * rng.choice([-1.0, 1.0], (n, 1)) * rng.uniform(0.5, 2.0, (n, 1))


def uneven_times(n, seed=0):
    return np.cumsum(np.random.default_rng(seed).uniform(0.25, 4.0, n)) - 3.0


# ---- convention -------------------------------------------------------------------------------


def test_rotate_is_scipys_active_rotation():
    q = wxyz(Rotation.random(50, random_state=1)) * RNG.uniform(0.2, 3.0, (50, 1))  # any norm
    v = RNG.normal(size=(50, 3))
    np.testing.assert_allclose(rotate(q, v), scipy_rotation(q).apply(v), atol=1e-13)
    # q v q^-1 literally
    unit = q / np.linalg.norm(q, axis=-1, keepdims=True)
    np.testing.assert_allclose(rotate(q, v), hamilton(hamilton(unit, pure(v)), conjugate(unit))[:, 1:], atol=1e-13)
    assert rotate(q[0], v).shape == (50, 3)
    assert rotate(q[:, None, :], v[None, :5, :]).shape == (50, 5, 3)


def test_composition_law_and_inverse_in_the_blender_convention():
    q, p = wxyz(Rotation.random(40, random_state=2)), wxyz(Rotation.random(40, random_state=3))
    v = RNG.normal(size=(40, 3))
    # Rot_q(Rot_p(v)) = Rot_{qp}(v) ...
    np.testing.assert_allclose(rotate(compose(q, p), v), rotate(q, rotate(p, v)), atol=1e-13)
    # ... which is scipy's r_q * r_p ("p first") ...
    assert np.max(sign_distance(compose(q, p), wxyz(scipy_rotation(q) * scipy_rotation(p)))) < 1e-13
    # ... and the Hamilton product.
    np.testing.assert_allclose(compose(q, p), hamilton(q, p), atol=1e-15)
    # The inverse rotation is the conjugate.
    np.testing.assert_allclose(rotate(conjugate(q), rotate(q, v)), v, atol=1e-13)
    np.testing.assert_allclose(
        scipy_rotation(conjugate(q)).as_matrix(), scipy_rotation(q).inv().as_matrix(), atol=1e-13
    )
    # The order matters (the law is not vacuous).
    assert np.min(np.linalg.norm(rotate(compose(p, q), v) - rotate(q, rotate(p, v)), axis=-1)) > 1e-6


def test_slerp_matches_scipy_on_the_shorter_arc():
    q0, q1 = wxyz(Rotation.random(20, random_state=6)), wxyz(Rotation.random(20, random_state=7))
    t = np.linspace(0.0, 1.0, 9)
    for i in range(20):
        reference = Slerp([0.0, 1.0], scipy_rotation(np.stack([q0[i], q1[i]])))(t)
        ours = slerp(q0[i], q1[i], t)
        assert ours.shape == (9, 4)
        assert np.max(sign_distance(ours, wxyz(reference))) < 1e-12
        assert np.max(sign_distance(slerp(q0[i], -q1[i], t), ours)) < 1e-15  # sign of q1 is irrelevant
        np.testing.assert_allclose(np.linalg.norm(ours, axis=-1), 1.0, atol=1e-15)
        # constant angular velocity: equal steps turn equal angles
        steps = (scipy_rotation(ours[1:]) * scipy_rotation(ours[:-1]).inv()).magnitude()
        np.testing.assert_allclose(steps, steps[0], atol=1e-12)
    assert slerp(q0, q1, 0.5).shape == (20, 4)
    assert slerp(q0[0], q1[0], 0.25).shape == (4,)
    with pytest.raises(ValueError, match="q0"):
        slerp([0, 0, 0, 0], q1[0], 0.5)
    for bad in (np.nan, np.inf):
        with pytest.raises(ValueError, match="t must be finite"):
            slerp(q0[0], q1[0], bad)


def test_make_sign_continuous_works_along_the_second_to_last_axis():
    q = wxyz(Rotation.from_rotvec(np.linspace(0, 6 * np.pi, 200)[:, None] * [0, 0, 1]))
    q *= RNG.choice([-1.0, 1.0], (200, 1))
    fixed = make_sign_continuous(q)
    assert np.all(np.sum(fixed[1:] * fixed[:-1], axis=-1) >= 0)
    assert np.max(sign_distance(fixed, q)) == 0.0
    np.testing.assert_array_equal(fixed[0], q[0])
    # Leading axes are independent runs, each starting from its own first row.
    runs = make_sign_continuous(q.reshape(2, 5, 20, 4))
    assert runs.shape == (2, 5, 20, 4)
    np.testing.assert_array_equal(runs[1, 3], make_sign_continuous(q.reshape(2, 5, 20, 4)[1, 3]))
    np.testing.assert_array_equal(make_sign_continuous(q[0]), q[0])  # a single quaternion: unchanged
    with pytest.raises(ValueError, match=r"\(\.\.\., 4\)"):
        make_sign_continuous(q[:, :3])


# ---- rotation splines -------------------------------------------------------------------------


def test_shapes_and_properties():
    spline = RotationSpline(walk_keys(5), uneven_times(5), method="catmull_rom")
    t0, t1 = spline.domain
    assert spline.evaluate(t0).shape == (4,)
    assert spline.evaluate(np.linspace(t0, t1, 7)).shape == (7, 4)
    assert spline.evaluate(np.zeros((2, 3))).shape == (2, 3, 4)
    assert spline.angular_velocity(np.zeros((2, 3))).shape == (2, 3, 3)
    assert isinstance(spline.angle(t1), float) and spline.angle(t1) == pytest.approx(spline.total_angle)
    assert spline.angle(np.array([t0, t1])).shape == (2,)
    assert isinstance(spline.parameter_at_angle(0.1), float)
    assert spline.knots.shape == (5,) and spline.keys.shape == (5, 4)
    np.testing.assert_allclose(np.linalg.norm(spline.keys, axis=-1), 1.0, atol=1e-15)
    assert np.all(np.sum(spline.keys[1:] * spline.keys[:-1], axis=-1) >= 0)
    assert spline.method == "catmull_rom" and not spline.closed
    assert "catmull_rom" in repr(spline)
    assert spline(t0).shape == (4,)


def test_slerp_spline_is_scipys_piecewise_slerp():
    times = uneven_times(5, seed=13)
    spline = RotationSpline(walk_keys(5, seed=13), times)
    t = np.linspace(times[0], times[-1], 301)
    reference = Slerp(times, scipy_rotation(spline.keys))(t)
    assert np.max(sign_distance(spline.evaluate(t), wxyz(reference))) < 1e-12


@pytest.mark.parametrize("method,options", ALL)
def test_angular_velocity_is_world_frame_and_matches_scipy_differences(method, options):
    times = uneven_times(6, seed=14)
    spline = RotationSpline(walk_keys(6, seed=14), times, method=method, **options)
    h = 1e-5
    t = np.concatenate([np.linspace(times[k], times[k + 1], 7)[1:-1] for k in range(5)])
    # World frame: R(t + h) R(t - h)^-1 is the rotation that happened in between, in world axes.
    increment = scipy_rotation(spline.evaluate(t + h)) * scipy_rotation(spline.evaluate(t - h)).inv()
    np.testing.assert_allclose(spline.angular_velocity(t), increment.as_rotvec() / (2 * h), atol=1e-7)


def test_bad_keys_raise_value_errors_naming_them():
    good = walk_keys(3)
    zero = good.copy()
    zero[1] = 0.0
    with pytest.raises(ValueError, match=r"quaternions\[1\]"):
        RotationSpline(zero)
    nan = good.copy()
    nan[2, 3] = np.nan
    with pytest.raises(ValueError, match=r"quaternions\[2\]"):
        RotationSpline(nan)
    with pytest.raises(ValueError, match=r"shape \(N, 4\)"):
        RotationSpline(good[:, :3])
    with pytest.raises(ValueError, match="method"):
        RotationSpline(good, method="linear")
    with pytest.raises(ValueError, match="kochanek_bartels"):
        RotationSpline(good, method="catmull_rom", continuity=0.2)
    with pytest.raises(ValueError, match="increase strictly"):
        RotationSpline(good, [0.0, 2.0, 2.0])
    with pytest.raises(ValueError, match="4 entries"):
        RotationSpline(good, [0.0, 1.0, 2.0], closed=True)


# ---- constant angular speed and retiming ------------------------------------------------------


@pytest.mark.parametrize("method,options", ALL)
def test_angle_reparametrization_turns_at_constant_angular_speed(method, options):
    times = uneven_times(6, seed=17)
    spline = RotationSpline(walk_keys(6, seed=17), times, method=method, **options)
    # Total angle: for slerp, the sum of the key-to-key angles (scipy), else the integral of |omega|.
    if method == "slerp":
        r = scipy_rotation(spline.keys)
        assert spline.total_angle == pytest.approx(np.sum((r[1:] * r[:-1].inv()).magnitude()), rel=1e-13)
    fractions = np.linspace(0.0, 1.0, 601)
    t = spline.parameter_at_fraction(fractions)
    assert np.all(np.diff(t) >= 0)
    np.testing.assert_allclose(spline.angle(t), fractions * spline.total_angle, atol=1e-10)
    # The total against an independent measure: the sum of the angles between dense samples
    # (each chord angle is shorter than its arc by O(step^2) relative).
    dense = spline.evaluate(np.union1d(np.linspace(times[0], times[-1], 50001), times))  # no chord cuts a key
    chords = (scipy_rotation(dense[1:]) * scipy_rotation(dense[:-1]).inv()).magnitude()
    assert spline.total_angle == pytest.approx(np.sum(chords), rel=1e-6)

    # Equal fractions, equal turns: no step's chord angle exceeds its arc, and most equal it up to
    # the chord's O(step^2) shortfall -- where equal steps in t turn by very different angles.
    def step_angles(q):
        return (scipy_rotation(q[1:]) * scipy_rotation(q[:-1]).inv()).magnitude()

    steps = step_angles(spline.evaluate_at_fraction(fractions))
    arc = spline.total_angle / 600
    assert np.all(steps <= arc * (1 + 1e-9))
    assert np.median(steps) == pytest.approx(arc, rel=1e-4)
    uniform_in_t = step_angles(spline.evaluate(np.linspace(times[0], times[-1], 601)))
    assert np.std(uniform_in_t) > 0.1 * np.mean(uniform_in_t)
    assert spline.parameter_at_angle(-1.0) == times[0] and spline.parameter_at_angle(1e6) == times[-1]


class SmoothstepTiming:
    """Stand-in for pathpace.core.timing.Timing: fraction(frames) eases from 0 at `start` to 1 at `end`."""

    def __init__(self, start, end):
        self.start, self.end = start, end

    def fraction(self, frames):
        x = np.clip((np.asarray(frames, dtype=float) - self.start) / (self.end - self.start), 0.0, 1.0)
        return x * x * (3 - 2 * x)


def test_retimed_rotation_follows_the_timing_by_angle():
    spline = RotationSpline(walk_keys(5, seed=18), uneven_times(5, seed=18), method="squad")
    timing = SmoothstepTiming(10.0, 70.0)
    retimed = spline.retimed(timing)
    frames = np.arange(0.0, 81.0)
    q = retimed.evaluate(frames)
    assert q.shape == (81, 4)
    np.testing.assert_allclose(q, spline.evaluate_at_fraction(timing.fraction(frames)), atol=0)
    assert np.max(sign_distance(q[:11], spline.keys[0])) < 1e-12
    assert np.max(sign_distance(q[70:], spline.keys[-1])) < 1e-12
    np.testing.assert_allclose(
        spline.angle(retimed.parameter(frames)), timing.fraction(frames) * spline.total_angle, atol=1e-10
    )
    assert retimed(40.0).shape == (4,)
    with pytest.raises(TypeError, match="fraction"):
        spline.retimed(object())


# ---- frames along paths -----------------------------------------------------------------------


def test_tangent_frames_pass_the_axes_and_world_up_through():
    world_up = np.array([0.2, 0.1, 1.0])
    curve = CatmullRom(RNG.normal(size=(6, 3)) * 2, alpha=0.5)
    t = np.linspace(*curve.domain, 333)
    tangent = curve.evaluate(t, 1)
    tangent /= np.linalg.norm(tangent, axis=-1, keepdims=True)
    for forward, up, f_local, u_local in (
        ("Y", "Z", [0, 1, 0], [0, 0, 1]),
        ("-Z", "Y", [0, 0, -1], [0, 1, 0]),
        ("X", "-Y", [1, 0, 0], [0, -1, 0]),
    ):
        q = path_frames(curve, t, forward=forward, up=up, world_up=world_up)
        F, U = rotate(q, f_local), rotate(q, u_local)
        np.testing.assert_allclose(F, tangent, atol=1e-12)
        np.testing.assert_allclose(np.einsum("ij,j->i", np.cross(F, U), world_up), 0.0, atol=1e-12)  # coplanar
        assert np.all(U @ world_up > 0)


def banked_turn_curve():
    """Straight along x (four collinear points: the middle segment is exactly straight), then a
    left turn, then a right turn."""
    points = [[0, 0, 0], [2, 0, 0], [4, 0, 0], [6, 0, 0], [8, 2, 0], [8, 4, 0], [10, 6, 0], [12, 6, 0]]
    return CatmullRom(points, alpha=0.0)


def roll_angles(path, t, **options):
    """Signed bank angle: the rotation from the unbanked to the banked frame about the tangent (scipy)."""
    plain = path_frames(path, t, mode=options.get("mode", "tangent"))
    banked = path_frames(path, t, **options)
    relative = scipy_rotation(banked) * scipy_rotation(plain).inv()
    tangent = rotate(plain, [0, 1, 0])
    rotvec = relative.as_rotvec()
    np.testing.assert_allclose(np.cross(rotvec, tangent), 0, atol=1e-12)  # a pure roll about the tangent
    return -np.einsum("ij,ij->i", rotvec, tangent)  # positive: leaning left


def test_bank_and_max_bank_reach_the_native_call():
    curve = banked_turn_curve()
    t = np.linspace(*curve.domain, 701)
    angles = roll_angles(curve, t, bank=0.5, max_bank=math.radians(30))
    # clamp(bank * kappa_s * speed^2) with speed per unit t for a curve
    d1, d2 = curve.evaluate(t, 1), curve.evaluate(t, 2)
    expected = np.clip(0.5 * np.cross(d1, d2)[:, 2] / np.linalg.norm(d1, axis=-1), -math.radians(30), math.radians(30))
    np.testing.assert_allclose(angles, expected, atol=1e-12)
    assert np.isclose(np.max(np.abs(angles)), math.radians(30))  # the clamp was reached


def test_bank_smoothing_reaches_the_native_call():
    curve = banked_turn_curve()
    t = np.linspace(*curve.domain, 701)
    raw = roll_angles(curve, t, bank=2.0, max_bank=0.4)
    smooth = roll_angles(curve, t, bank=2.0, max_bank=0.4, bank_smoothing=1.5)
    assert np.max(np.abs(np.diff(smooth))) < 0.5 * np.max(np.abs(np.diff(raw)))  # gentler changes
    with pytest.raises(ValueError, match="non-decreasing"):
        path_frames(curve, t[::-1], bank=1.0, bank_smoothing=1.0)


def test_motion_path_frames_take_frames_and_bank_by_speed_per_frame():
    curve = banked_turn_curve()
    path = MotionPath(curve, Timing.ease(1.0, 90.0))
    frames = np.arange(1.0, 91.0)
    u = path.parameter(frames)
    for mode in rotations.FRAME_MODES:
        np.testing.assert_array_equal(path_frames(path, frames, mode=mode), path_frames(curve, u, mode=mode))
    np.testing.assert_array_equal(path_frames(path.native, frames), path_frames(path, frames))  # the native object too
    q = path_frames(path, frames, mode="minimal_twist", bank=3.0, max_bank=1.0)
    tangent = curve.evaluate(u, 1)
    np.testing.assert_allclose(
        rotate(q, [0, 1, 0]), tangent / np.linalg.norm(tangent, axis=-1, keepdims=True), atol=1e-12
    )  # also at rest (frame 1)
    d1, d2 = curve.evaluate(u, 1), curve.evaluate(u, 2)
    kappa = np.cross(d1, d2)[:, 2] / np.linalg.norm(d1, axis=-1) ** 3
    speed = np.linalg.norm(path.velocity(frames), axis=-1)
    angles = roll_angles(path, frames, mode="minimal_twist", bank=3.0, max_bank=1.0)
    np.testing.assert_allclose(angles, np.clip(3.0 * kappa * speed**2, -1.0, 1.0), atol=1e-12)
    assert np.max(np.abs(angles)) > 0.01  # the speeds per frame are small: the check is not 0 = 0


def test_path_frames_shapes_and_errors():
    curve = banked_turn_curve()
    assert path_frames(curve, 2.5).shape == (4,)
    assert path_frames(curve, np.full((2, 3), 2.5)).shape == (2, 3, 4)
    assert path_frames(curve, np.array([])).shape == (0, 4)
    q = path_frames(curve, [1, 2, 3])  # ints are fine
    assert q.dtype == np.float64 and q.shape == (3, 4)
    np.testing.assert_array_equal(path_frames(curve.native, [1.0, 2.0, 3.0]), q)
    with pytest.raises(ValueError, match="different axes"):
        path_frames(curve, 1.0, forward="Z", up="-Z")
    with pytest.raises(ValueError, match="unknown forward axis 'W'"):
        path_frames(curve, 1.0, forward="W")
    with pytest.raises(ValueError, match="unknown frame mode 'banked'"):
        path_frames(curve, 1.0, mode="banked")
    with pytest.raises(ValueError, match="3-D"):
        path_frames(CatmullRom([[0, 0], [1, 1], [2, 0]]), 1.0)
    with pytest.raises(ValueError, match="world_up"):
        path_frames(curve, 1.0, world_up=(0, 0, 0))
    with pytest.raises(ValueError, match="max_bank"):
        path_frames(curve, 1.0, bank=1.0, max_bank=-1.0)
    with pytest.raises(TypeError, match="MotionPath"):
        path_frames(object(), 1.0)


def test_huge_key_quaternions_normalise_without_overflow():
    spline = RotationSpline([[1e155, 0, 0, 0], [1, 0, 0, 0]])
    np.testing.assert_allclose(spline.keys[0], [1.0, 0.0, 0.0, 0.0])
    assert spline.total_angle == 0.0
