"""pathpace.core.rotations: the quaternion convention against scipy, slerp, rotation splines (keys,
C1 across uneven keys, angular velocity, angle re-parametrization, retiming) and frames along
paths (the analytic rotation-minimizing frame of a helix, closed loops, tangent frames, banking)."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from pathpace.core import rotations
from pathpace.core.rotations import RotationSpline, compose, conjugate, make_sign_continuous, path_frames, rotate, slerp
from pathpace.core.splines import CatmullRom

RNG = np.random.default_rng(20270105)
SMOOTH = [("squad", {}), ("catmull_rom", {}), ("catmull_rom", {"tension": 0.3}),
          ("kochanek_bartels", {"tension": -0.2, "bias": 0.4})]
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
    return np.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], axis=-1)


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


def world_omega(q, dq):
    """2 vec(q' q*): world-frame angular velocity from a derivative estimate."""
    return 2.0 * hamilton(dq, conjugate(q))[..., 1:]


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
    np.testing.assert_allclose(scipy_rotation(conjugate(q)).as_matrix(), scipy_rotation(q).inv().as_matrix(), atol=1e-13)
    # The order matters (the law is not vacuous).
    assert np.min(np.linalg.norm(rotate(compose(p, q), v) - rotate(q, rotate(p, v)), axis=-1)) > 1e-6


def test_the_notes_law_holds_in_the_notes_convention():
    """Notes: Rot_q(v) = q^-1 v q, Rot_q(Rot_p(v)) = Rot_{pq}(v), Rot^-1(Rot(v)) = q (q^-1 v q) q^-1 = v."""
    q, p = wxyz(Rotation.random(30, random_state=4)), wxyz(Rotation.random(30, random_state=5))
    v = RNG.normal(size=(30, 3))

    def notes_rotate(a, x):
        return hamilton(hamilton(conjugate(a), pure(x)), a)[..., 1:]

    np.testing.assert_allclose(notes_rotate(q, notes_rotate(p, v)), notes_rotate(hamilton(p, q), v), atol=1e-13)
    back = hamilton(hamilton(q, pure(notes_rotate(q, v))), conjugate(q))[..., 1:]
    np.testing.assert_allclose(back, v, atol=1e-13)
    # The notes' rotation by q is PathPace's rotation by the conjugate.
    np.testing.assert_allclose(notes_rotate(q, v), rotate(conjugate(q), v), atol=1e-13)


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


def test_make_sign_continuous():
    q = wxyz(Rotation.from_rotvec(np.linspace(0, 6 * np.pi, 200)[:, None] * [0, 0, 1]))
    q *= RNG.choice([-1.0, 1.0], (200, 1))
    fixed = make_sign_continuous(q)
    assert np.all(np.sum(fixed[1:] * fixed[:-1], axis=-1) >= 0)
    assert np.max(sign_distance(fixed, q)) == 0.0
    np.testing.assert_array_equal(fixed[0], q[0])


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


@pytest.mark.parametrize("method,options", ALL)
@pytest.mark.parametrize("closed", [False, True])
def test_interpolates_keys_with_unit_norm_and_no_sign_flips(method, options, closed):
    keys = walk_keys(6, seed=11)
    times = uneven_times(7 if closed else 6, seed=11)
    spline = RotationSpline(keys, times, method=method, closed=closed, **options)
    key_times = times[:6]
    assert np.max(sign_distance(spline.evaluate(key_times), keys / np.linalg.norm(keys, axis=-1, keepdims=True))) < 1e-12
    t = np.linspace(times[0] - 2.0, times[-1] + 2.0, 4001)
    q = spline.evaluate(t)
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, atol=1e-14)
    assert np.min(np.sum(q[1:] * q[:-1], axis=-1)) > 0.9


def one_sided_omegas(spline, t, h=1e-4):
    """World angular velocity just left and right of t, from values only (second-order one-sided
    differences: truncation h^2 |q'''| / 3 ~ 1e-7 here)."""
    q = spline.evaluate(t)
    left = (3 * q - 4 * spline.evaluate(t - h) + spline.evaluate(t - 2 * h)) / (2 * h)
    right = (-3 * q + 4 * spline.evaluate(t + h) - spline.evaluate(t + 2 * h)) / (2 * h)
    return world_omega(q, left), world_omega(q, right)


@pytest.mark.parametrize("method,options", SMOOTH)
def test_smooth_methods_are_c1_across_uneven_keys(method, options):
    times = uneven_times(7, seed=12)
    spline = RotationSpline(walk_keys(7, seed=12), times, method=method, **options)
    left, right = one_sided_omegas(spline, times[1:-1])
    jumps = np.linalg.norm(left - right, axis=-1)
    assert np.max(jumps) < 1e-6 * max(1.0, np.max(np.linalg.norm(right, axis=-1)))
    np.testing.assert_allclose(spline.angular_velocity(times[1:-1]), right, atol=1e-6)


def test_slerp_is_only_c0_and_turns_at_constant_rate_per_segment():
    times = uneven_times(5, seed=13)
    keys = walk_keys(5, seed=13)
    spline = RotationSpline(keys, times)
    left, right = one_sided_omegas(spline, times[1:-1])
    assert np.min(np.linalg.norm(left - right, axis=-1)) > 1e-2
    # It is scipy's piecewise Slerp over the same times.
    t = np.linspace(times[0], times[-1], 301)
    reference = Slerp(times, scipy_rotation(spline.keys))(t)
    assert np.max(sign_distance(spline.evaluate(t), wxyz(reference))) < 1e-12
    for k in range(4):
        inside = np.linspace(times[k], times[k + 1], 12)[1:-1]
        w = spline.angular_velocity(inside)
        np.testing.assert_allclose(w, np.broadcast_to(w[0], w.shape), atol=1e-12)
        angle = (scipy_rotation(spline.keys[k + 1]) * scipy_rotation(spline.keys[k]).inv()).magnitude()
        assert np.linalg.norm(w[0]) == pytest.approx(angle / (times[k + 1] - times[k]), rel=1e-12)


@pytest.mark.parametrize("method,options", ALL)
def test_angular_velocity_is_world_frame_and_matches_scipy_differences(method, options):
    times = uneven_times(6, seed=14)
    spline = RotationSpline(walk_keys(6, seed=14), times, method=method, **options)
    h = 1e-5
    t = np.concatenate([np.linspace(times[k], times[k + 1], 7)[1:-1] for k in range(5)])
    # World frame: R(t + h) R(t - h)^-1 is the rotation that happened in between, in world axes.
    increment = scipy_rotation(spline.evaluate(t + h)) * scipy_rotation(spline.evaluate(t - h)).inv()
    np.testing.assert_allclose(spline.angular_velocity(t), increment.as_rotvec() / (2 * h), atol=1e-7)


@pytest.mark.parametrize("method,options", [("squad", {}), ("catmull_rom", {}), ("catmull_rom", {"tension": 0.3}),
                                            ("kochanek_bartels", {"tension": 0.3})])
def test_coaxial_keys_follow_the_euclidean_catmull_rom_of_their_angles(method, options):
    """Rotations about one axis commute: every method reduces to a scalar spline of the angle,
    which for squad and the Bezier construction is the Hermite cubic with the same tangents
    (Kochanek-Bartels with tension only is the Cardinal spline, splines.CatmullRom(tension=...))."""
    times = uneven_times(7, seed=15)
    angles = np.cumsum(np.random.default_rng(15).uniform(-1.2, 1.2, 7))
    axis = np.array([0.3, -0.6, 0.74]) / np.linalg.norm([0.3, -0.6, 0.74])
    keys = wxyz(Rotation.from_rotvec(angles[:, None] * axis))
    spline = RotationSpline(keys, times, method=method, **options)
    reference = CatmullRom(angles, times, tension=options.get("tension", 0.0))
    t = np.linspace(times[0], times[-1], 401)
    expected = wxyz(Rotation.from_rotvec(reference.evaluate(t)[:, None] * axis))
    assert np.max(sign_distance(spline.evaluate(t), expected)) < 1e-12
    np.testing.assert_allclose(spline.angular_velocity(t), reference.evaluate(t, 1)[:, None] * axis, atol=1e-11)


def test_two_keys_are_the_slerp_for_every_method():
    keys = walk_keys(2, step=1.2, seed=16)
    for method, _ in ALL:
        spline = RotationSpline(keys, [3.0, 7.0], method=method)
        u = np.linspace(0, 1, 11)
        assert np.max(sign_distance(spline.evaluate(3.0 + 4.0 * u), slerp(keys[0], keys[1], u))) < 1e-13


def test_closed_spline_is_periodic_and_continuous():
    keys = wxyz(Rotation.from_rotvec(np.array([[0, 0, 0], [0, 0, 2.1], [0, 0, 4.2]])))  # loop ends at -q0
    spline = RotationSpline(keys, [0.0, 1.0, 2.5, 3.0], method="catmull_rom", closed=True)
    t = np.linspace(-3.0, 9.0, 2401)
    q = spline.evaluate(t)
    assert np.min(np.sum(q[1:] * q[:-1], axis=-1)) > 0.99
    assert np.max(sign_distance(spline.evaluate(t[:200] + 3.0), spline.evaluate(t[:200]))) < 1e-13
    left, right = one_sided_omegas(spline, np.array([0.0, 3.0]))
    np.testing.assert_allclose(left, right, atol=1e-6)
    np.testing.assert_allclose(spline.angle(1.7 + 6.0), spline.angle(1.7) + 2 * spline.total_angle, atol=1e-9)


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
    np.testing.assert_allclose(spline.angle(retimed.parameter(frames)), timing.fraction(frames) * spline.total_angle,
                               atol=1e-10)
    assert retimed(40.0).shape == (4,)
    with pytest.raises(TypeError, match="fraction"):
        spline.retimed(object())


# ---- frames along paths -----------------------------------------------------------------------

class Helix:
    """Analytic helix by arc length s, behind the Curve surface path_frames uses (evaluate, domain).

    x = (a cos(s/c), a sin(s/c), b s/c), c = sqrt(a² + b²); torsion τ = b/c². With Frenet-Serret
    (N' = -κT + τB, B' = -τN) a normal r = cos θ N + sin θ B is rotation-minimizing (r' ∥ T) iff
    θ' = -τ, so from the tangent-mode start U(0) = B(0) (θ₀ = π/2): r(s) = sin(τs) N + cos(τs) B.
    """

    a, b = 2.0, 0.7
    c = math.hypot(a, b)
    tau = b / c ** 2
    closed = False

    def __init__(self, turns=2.0):
        self.domain = (0.0, 2 * math.pi * self.c * turns)

    def evaluate(self, s, derivative=0):
        s = np.asarray(s, dtype=float)
        th = s / self.c
        if derivative == 0:
            return np.stack([self.a * np.cos(th), self.a * np.sin(th), self.b * th], axis=-1)
        if derivative == 1:
            return np.stack([-self.a * np.sin(th), self.a * np.cos(th), np.full_like(th, self.b)], axis=-1) / self.c
        return np.stack([-self.a * np.cos(th), -self.a * np.sin(th), np.zeros_like(th)], axis=-1) / self.c ** 2

    def normal(self, s):
        th = np.asarray(s) / self.c
        return np.stack([-np.cos(th), -np.sin(th), np.zeros_like(th)], axis=-1)

    def binormal(self, s):
        th = np.asarray(s) / self.c
        return np.stack([self.b * np.sin(th), -self.b * np.cos(th), np.full_like(th, self.a)], axis=-1) / self.c

    def rmf_up(self, s):
        s = np.asarray(s)[..., None]
        return np.sin(self.tau * s) * self.normal(s[..., 0]) + np.cos(self.tau * s) * self.binormal(s[..., 0])


def test_minimal_twist_on_a_helix_is_the_analytic_rmf():
    helix = Helix()
    s = np.linspace(*helix.domain, 157)
    q = path_frames(helix, s, mode="minimal_twist")
    forward, up = rotate(q, [0, 1, 0]), rotate(q, [0, 0, 1])
    np.testing.assert_allclose(forward, helix.evaluate(s, 1), atol=1e-12)
    assert np.max(np.linalg.norm(up - helix.rmf_up(s), axis=-1)) < 1e-6
    assert np.max(np.linalg.norm(up - helix.binormal(s), axis=-1)) > 0.5  # it is not the Frenet frame
    # Twist rate relative to the minimal frame: zero. The Frenet frame twists at the torsion.
    fine = np.linspace(10.0, 10.02, 3)
    for mode, expected in (("minimal_twist", 0.0), ("frenet", helix.tau)):
        f = path_frames(helix, fine, mode=mode)
        u = rotate(f, [0, 0, 1])
        rate = np.dot((u[2] - u[0]) / 0.02, np.cross(rotate(f[1], [0, 1, 0]), u[1]))
        assert rate == pytest.approx(expected, abs=1e-6)


def test_minimal_twist_frames_depend_only_on_their_own_parameter():
    curve = CatmullRom(RNG.normal(size=(7, 3)) * 3)
    t = np.sort(RNG.uniform(*curve.domain, 50))
    full = path_frames(curve, t, mode="minimal_twist")
    assert np.max(sign_distance(path_frames(curve, t[::7], mode="minimal_twist"), full[::7])) == 0.0
    assert np.max(sign_distance(path_frames(curve, t[::-1], mode="minimal_twist")[::-1], full)) == 0.0
    # and agree with a transport on a 16 times finer grid to the double reflection's error
    coarse = rotate(full, [0, 0, 1])
    steps = rotations._RMF_STEPS_PER_SEGMENT
    try:
        rotations._RMF_STEPS_PER_SEGMENT = 16 * steps
        fine = rotate(path_frames(curve, t, mode="minimal_twist"), [0, 0, 1])
    finally:
        rotations._RMF_STEPS_PER_SEGMENT = steps
    assert np.max(np.linalg.norm(coarse - fine, axis=-1)) < 1e-7


def trefoil():
    t = np.linspace(0, 2 * np.pi, 13)[:-1]
    r = 2 + np.cos(3 * t)
    return CatmullRom(np.stack([r * np.cos(2 * t), r * np.sin(2 * t), np.sin(3 * t)], axis=-1), closed=True)


def test_minimal_twist_closes_on_a_closed_curve():
    curve = trefoil()
    t0, t1 = curve.domain
    ends = path_frames(curve, np.array([t0, t1]), mode="minimal_twist")
    assert sign_distance(ends[0], ends[1]) < 1e-12
    # Periodic over several loops, with no sign flips between consecutive samples.
    t = np.linspace(t0, t0 + 3 * (t1 - t0), 1200)
    q = path_frames(curve, t, mode="minimal_twist")
    assert np.min(np.sum(q[1:] * q[:-1], axis=-1)) > 0.9
    np.testing.assert_allclose(sign_distance(q[:400], path_frames(curve, t[:400] + (t1 - t0), mode="minimal_twist")), 0,
                               atol=1e-12)
    # It starts from the tangent-mode frame.
    assert sign_distance(path_frames(curve, np.array([t0]), mode="tangent")[0], ends[0]) < 1e-12
    # The loop really has a twist to close: transported without the correction, the frame comes
    # back turned about the tangent, and the correction spreads exactly that.
    grid = rotations._rmf_grid(curve)
    x, d1 = curve.evaluate(grid), curve.evaluate(grid, 1)
    forward, up, twist = rotations._native.minimal_twist_frames(x, d1, np.array([0.0, 0, 1]), closed=False)
    phi = math.atan2(np.cross(up[-1], up[0]) @ forward[0], up[-1] @ up[0])
    assert abs(phi) > 1e-2 and twist == 0.0
    _, _, closing = rotations._native.minimal_twist_frames(x, d1, np.array([0.0, 0, 1]), closed=True)
    length = np.sum(np.linalg.norm(np.diff(x, axis=0), axis=-1))
    assert closing == pytest.approx(phi / length, rel=1e-4)


@pytest.mark.parametrize("forward,up", [("Y", "Z"), ("-Z", "Y"), ("X", "-Y"), ("-X", "Z")])
def test_tangent_frames_put_forward_on_the_tangent_and_up_toward_world_up(forward, up):
    axes = {"X": [1, 0, 0], "Y": [0, 1, 0], "Z": [0, 0, 1]}
    f_local = np.array(axes[forward[-1]]) * (-1 if forward[0] == "-" else 1)
    u_local = np.array(axes[up[-1]]) * (-1 if up[0] == "-" else 1)
    world_up = np.array([0.2, 0.1, 1.0])
    curve = CatmullRom(RNG.normal(size=(6, 3)) * 2, alpha=0.5)
    t = np.linspace(*curve.domain, 333)
    q = path_frames(curve, t, forward=forward, up=up, world_up=world_up)
    tangent = curve.evaluate(t, 1)
    tangent /= np.linalg.norm(tangent, axis=-1, keepdims=True)
    F, U = rotate(q, f_local), rotate(q, u_local)
    np.testing.assert_allclose(F, tangent, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,j->i", np.cross(F, U), world_up), 0.0, atol=1e-12)  # coplanar
    assert np.all(U @ world_up > 0)
    assert np.min(np.sum(q[1:] * q[:-1], axis=-1)) >= 0


def test_frenet_up_is_the_binormal_on_a_helix():
    helix = Helix()
    s = np.linspace(*helix.domain, 50)
    np.testing.assert_allclose(rotate(path_frames(helix, s, mode="frenet"), [0, 0, 1]), helix.binormal(s), atol=1e-12)


def banked_turn_curve():
    """Straight along x (four collinear points: the middle segment is exactly straight), then a
    left turn, then a right turn."""
    points = [[0, 0, 0], [2, 0, 0], [4, 0, 0], [6, 0, 0], [8, 2, 0], [8, 4, 0], [10, 6, 0], [12, 6, 0]]
    return CatmullRom(points, alpha=0.0)


def roll_angles(curve, t, **options):
    """Signed bank angle: the rotation from the unbanked to the banked frame, about the tangent."""
    plain = path_frames(curve, t)
    banked = path_frames(curve, t, **options)
    relative = scipy_rotation(banked) * scipy_rotation(plain).inv()
    tangent = rotate(plain, [0, 1, 0])
    rotvec = relative.as_rotvec()
    np.testing.assert_allclose(np.cross(rotvec, tangent), 0, atol=1e-12)  # a pure roll about the tangent
    return -np.einsum("ij,ij->i", rotvec, tangent)  # positive: leaning left


def test_banking_leans_into_turns_is_zero_on_straights_and_respects_max_bank():
    curve = banked_turn_curve()
    t = np.linspace(*curve.domain, 701)
    angles = roll_angles(curve, t, bank=0.5, max_bank=math.radians(30))
    straight = (t >= 1.0) & (t < 2.0)  # segment 1; at t = 2 segment 2 (the turn) begins
    assert np.max(np.abs(angles[straight])) < 1e-12
    assert np.max(np.abs(angles)) <= math.radians(30) + 1e-12
    assert np.isclose(np.max(np.abs(angles)), math.radians(30))  # the clamp was reached
    # Formula: clamp(bank * kappa_s * speed^2) with speed per unit t for a curve.
    d1, d2 = curve.evaluate(t, 1), curve.evaluate(t, 2)
    expected = np.clip(0.5 * np.cross(d1, d2)[:, 2] / np.linalg.norm(d1, axis=-1), -math.radians(30), math.radians(30))
    np.testing.assert_allclose(angles, expected, atol=1e-12)
    # Left turn (segment 3-4) leans left (up toward the centre, +y); right turn (5-6) leans right.
    assert np.all(angles[(t > 3.3) & (t < 3.7)] > 0.05) and np.all(angles[(t > 5.3) & (t < 5.7)] < -0.05)
    # The banked up axis tilts toward the centre of curvature N (d2 without its tangential part).
    for ti in (3.5, 5.5):
        d1, d2 = curve.evaluate(ti, 1), curve.evaluate(ti, 2)
        centre = d2 - (d2 @ d1) / (d1 @ d1) * d1
        up = rotate(path_frames(curve, ti, bank=0.5), [0, 0, 1])
        assert up @ centre > 0.01 * np.linalg.norm(centre)


def test_bank_smoothing_averages_the_clamped_angles():
    curve = banked_turn_curve()
    t = np.linspace(*curve.domain, 701)
    raw = roll_angles(curve, t, bank=2.0, max_bank=0.4)
    smooth = roll_angles(curve, t, bank=2.0, max_bank=0.4, bank_smoothing=1.5)
    assert np.max(np.abs(smooth)) <= 0.4 + 1e-12
    assert np.max(np.abs(np.diff(smooth))) < 0.5 * np.max(np.abs(np.diff(raw)))  # gentler changes
    assert np.sum(np.abs(smooth - raw)) > 1.0
    with pytest.raises(ValueError, match="non-decreasing"):
        path_frames(curve, t[::-1], bank=1.0, bank_smoothing=1.0)


class FakeMotionPath:
    """Stand-in for pathpace.core.arclength.MotionPath: frames -> curve parameters by a smoothstep
    (at rest at both ends), velocity by the chain rule, in units per frame."""

    def __init__(self, curve, start, end):
        self.curve, self.start, self.end = curve, start, end

    def _x(self, frames):
        return np.clip((np.asarray(frames, dtype=float) - self.start) / (self.end - self.start), 0, 1)

    def parameter(self, frames):
        x = self._x(frames)
        t0, t1 = self.curve.domain
        return t0 + (t1 - t0) * x * x * (3 - 2 * x)

    def velocity(self, frames):
        x = self._x(frames)
        t0, t1 = self.curve.domain
        dudf = (t1 - t0) * 6 * x * (1 - x) / (self.end - self.start)
        return self.curve.evaluate(self.parameter(frames), 1) * dudf[..., None]

    def acceleration(self, frames):
        raise AssertionError("path_frames does not need the acceleration")


def test_motion_path_frames_use_curve_directions_and_frame_speeds():
    curve = banked_turn_curve()
    path = FakeMotionPath(curve, 1.0, 120.0)
    frames = np.arange(1.0, 121.0)
    u = path.parameter(frames)
    for mode in rotations.FRAME_MODES:
        np.testing.assert_allclose(path_frames(path, frames, mode=mode), path_frames(curve, u, mode=mode), atol=1e-12)
    # At rest (frame 1, zero velocity) the object still faces along the curve.
    q = path_frames(path, frames, bank=3.0, max_bank=1.0)
    np.testing.assert_allclose(rotate(q[0], [0, 1, 0]), [1, 0, 0], atol=1e-12)
    # Bank from the speed in units per frame.
    d1, d2 = curve.evaluate(u, 1), curve.evaluate(u, 2)
    speed = np.linalg.norm(path.velocity(frames), axis=-1)
    kappa = np.cross(d1, d2)[:, 2] / np.linalg.norm(d1, axis=-1) ** 3
    plain = path_frames(path, frames)
    rotvec = (scipy_rotation(q) * scipy_rotation(plain).inv()).as_rotvec()
    angles = -np.einsum("ij,ij->i", rotvec, rotate(plain, [0, 1, 0]))
    np.testing.assert_allclose(angles, np.clip(3.0 * kappa * speed ** 2, -1.0, 1.0), atol=1e-12)
    assert np.max(np.abs(angles)) > 0.01  # the speeds per frame are small: the check is not 0 = 0


def test_real_motion_path_when_available():
    arclength = pytest.importorskip("pathpace.core.arclength")
    timing = pytest.importorskip("pathpace.core.timing")
    curve = banked_turn_curve()
    path = arclength.MotionPath(curve, timing.Timing.ease(1.0, 90.0))
    frames = np.arange(1.0, 91.0)
    q = path_frames(path, frames, mode="minimal_twist", bank=2.0)
    tangent = curve.evaluate(path.parameter(frames), 1)
    np.testing.assert_allclose(rotate(q, [0, 1, 0]), tangent / np.linalg.norm(tangent, axis=-1, keepdims=True),
                               atol=1e-12)
    assert np.min(np.sum(q[1:] * q[:-1], axis=-1)) >= 0


def test_path_frames_shapes_and_errors():
    curve = banked_turn_curve()
    assert path_frames(curve, 2.5).shape == (4,)
    assert path_frames(curve, np.full((2, 3), 2.5)).shape == (2, 3, 4)
    assert path_frames(curve, np.array([])).shape == (0, 4)
    with pytest.raises(ValueError, match="different axes"):
        path_frames(curve, 1.0, forward="Z", up="-Z")
    with pytest.raises(ValueError, match="forward"):
        path_frames(curve, 1.0, forward="W")
    with pytest.raises(ValueError, match="mode"):
        path_frames(curve, 1.0, mode="banked")
    with pytest.raises(ValueError, match="3-D"):
        path_frames(CatmullRom([[0, 0], [1, 1], [2, 0]]), 1.0)
    with pytest.raises(ValueError, match="world_up"):
        path_frames(curve, 1.0, world_up=(0, 0, 0))
    with pytest.raises(ValueError, match="max_bank"):
        path_frames(curve, 1.0, bank=1.0, max_bank=-1.0)
