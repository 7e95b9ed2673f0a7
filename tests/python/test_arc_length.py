"""ArcLength, ArcLengthTable and MotionPath from Python: closed forms, scipy.integrate.quad
references, inverse round trips, equal spacing, degenerate curves and shapes."""

import numpy as np
import pytest
from scipy.integrate import quad

from pathpace.core.arclength import DEFAULT_TOLERANCE, ArcLength, ArcLengthTable, MotionPath
from pathpace.core.splines import CatmullRom, NaturalCubic
from pathpace.core.timing import Timing

RNG = np.random.default_rng(20261215)


def speed(curve, t):
    return float(np.linalg.norm(np.atleast_1d(curve.evaluate(t, 1))))


def reference_distance(curve, t):
    """Arc length from the curve's start to t by adaptive quadrature per segment (scipy)."""
    knots = curve.knots
    total = 0.0
    for a, b in zip(knots[:-1], knots[1:]):
        if t <= a:
            break
        value, _ = quad(lambda x: speed(curve, x), a, min(t, b), epsabs=1e-13, epsrel=1e-13, limit=200)
        total += value
    return total


def reference_between(curve, a, b):
    """Arc length between parameters a < b, splitting at the knots inside."""
    cuts = np.concatenate(([a], curve.knots[(curve.knots > a) & (curve.knots < b)], [b]))
    return sum(quad(lambda x: speed(curve, x), lo, hi, epsabs=1e-13, epsrel=1e-13, limit=200)[0]
               for lo, hi in zip(cuts[:-1], cuts[1:]))


def random_curves():
    return [
        CatmullRom(RNG.uniform(-3, 3, (6, 3)), np.cumsum(RNG.uniform(0.3, 3.0, 6))),
        CatmullRom(RNG.uniform(-3, 3, (5, 2)), closed=True),
        NaturalCubic(RNG.uniform(-3, 3, (6, 3)), np.cumsum(RNG.uniform(0.3, 3.0, 6)) - 4.0),
    ]


# ---- closed forms ---------------------------------------------------------------------------------

def test_straight_line_distance_is_the_chord():
    direction = np.array([2.0, -1.0, 2.0])  # |direction| = 3
    curve = CatmullRom([[1.0, 1.0, 1.0], [1.0, 1.0, 1.0] + 4 * direction], [0.0, 2.0])
    arc = ArcLength(curve)
    assert arc.length == pytest.approx(12.0, rel=1e-14)
    t = np.linspace(0.0, 2.0, 17)
    np.testing.assert_allclose(arc.distance(t), np.linalg.norm(curve.evaluate(t) - curve.evaluate(0.0), axis=1),
                               rtol=0, atol=1e-12)


def parabola():
    """y = x^2 on [0, 1], exactly: the clamped cubic through (0,0), (1,1) with tangents (1,0),
    (1,2) is the parametric parabola (u, u^2) (Hermite data of a quadratic determine it)."""
    return NaturalCubic([[0.0, 0.0], [1.0, 1.0]], [0.0, 1.0], end="clamped", start_tangent=[1.0, 0.0],
                        end_tangent=[1.0, 2.0])


def parabola_distance(u):
    # int_0^u sqrt(1 + 4x^2) dx
    return u * np.sqrt(1 + 4 * u * u) / 2 + np.arcsinh(2 * u) / 4


@pytest.mark.parametrize("tolerance", [1e-6, 1e-10, 1e-13])
def test_parabola_matches_asinh_closed_form(tolerance):
    arc = ArcLength(parabola(), tolerance=tolerance)
    length = np.sqrt(5) / 2 + np.arcsinh(2) / 4
    assert abs(arc.length - length) <= tolerance * length
    u = np.linspace(0, 1, 101)
    assert np.max(np.abs(arc.distance(u) - parabola_distance(u))) <= tolerance * length
    # The speed is >= 1, so a distance error e moves the parameter by at most e.
    np.testing.assert_allclose(arc.parameter(parabola_distance(u)), u, rtol=0, atol=max(1e-13, tolerance * length))


def test_helix_against_scipy_quad():
    theta = np.linspace(0, 4 * np.pi, 13)
    curve = CatmullRom(np.column_stack([np.cos(theta), np.sin(theta), 0.3 * theta]), alpha=0.5)
    arc = ArcLength(curve, tolerance=1e-12)
    reference = reference_distance(curve, curve.domain[1])
    assert arc.length == pytest.approx(reference, rel=1e-12)
    for t in RNG.uniform(*curve.domain, 6):
        assert abs(arc.distance(t) - reference_distance(curve, t)) <= 1e-12 * reference


@pytest.mark.parametrize("tolerance", [1e-5, 1e-10])
def test_random_curves_meet_the_tolerance(tolerance):
    for curve in random_curves():
        arc = ArcLength(curve, tolerance=tolerance)
        reference = reference_distance(curve, curve.domain[1])
        assert abs(arc.length - reference) <= tolerance * reference
        for t in RNG.uniform(*curve.domain, 4):
            assert abs(arc.distance(t) - reference_distance(curve, t)) <= tolerance * reference


# ---- inverse, sampling, shapes -----------------------------------------------------------------

def test_parameter_inverts_distance():
    for curve in random_curves():
        arc = ArcLength(curve)
        t0, t1 = curve.domain
        t = np.sort(RNG.uniform(t0, t1, 500))
        np.testing.assert_allclose(arc.parameter(arc.distance(t)), t, rtol=0, atol=1e-13 * (t1 - t0))
        shuffled = RNG.permutation(t)
        np.testing.assert_allclose(arc.parameter(arc.distance(shuffled)), shuffled, rtol=0, atol=1e-13 * (t1 - t0))
        assert arc.parameter(0.0) == t0 and arc.parameter(arc.length) == t1
        assert arc.parameter(-1.0) == t0 and arc.parameter(2 * arc.length) == t1
        assert arc.distance(t0 - 5.0) == 0.0 and arc.distance(t1 + 5.0) == arc.length


def test_shapes_and_scalars():
    curve = random_curves()[0]
    arc = ArcLength(curve)
    assert isinstance(arc.distance(curve.domain[0] + 0.5), float)
    assert isinstance(arc.parameter(1.0), float)
    grid = np.linspace(*curve.domain, 12).reshape(3, 4)
    assert arc.distance(grid).shape == (3, 4) and arc.distance(grid).dtype == np.float64
    assert arc.parameter(arc.distance(grid)).shape == (3, 4)
    assert arc.sample_uniform(7).shape == (7, 3)
    assert arc.parameters_uniform(7).shape == (7,)
    assert arc.curve is curve
    assert arc.tolerance == DEFAULT_TOLERANCE == 1e-10
    assert arc.interval_count >= 2 * curve.segment_count
    # 1-D points give scalar points, like Curve.evaluate.
    scalar = ArcLength(CatmullRom([0.0, 2.0, 1.0, 4.0]))
    assert scalar.sample_uniform(5).shape == (5,)
    assert scalar.length == pytest.approx(2 + 1 + 3, rel=1e-12)  # a 1-D path's length is its total variation


def test_sample_uniform_is_equally_spaced_along_the_curve():
    for curve in random_curves():
        arc = ArcLength(curve)
        t = arc.parameters_uniform(30)
        points = arc.sample_uniform(30)
        np.testing.assert_allclose(points, curve.evaluate(t), rtol=0, atol=1e-14)
        spacing = np.array([reference_between(curve, a, b) for a, b in zip(t[:-1], t[1:])])
        np.testing.assert_allclose(spacing, arc.length / 29, rtol=1e-9)
        assert t[0] == curve.domain[0] and t[-1] == curve.domain[1]


# ---- the notes' table -----------------------------------------------------------------------------

def test_table_error_shrinks_as_samples_grow():
    for curve in random_curves():
        exact = ArcLength(curve, tolerance=1e-13)
        t = np.linspace(*curve.domain, 301)
        s = np.linspace(0, exact.length, 301)
        errors = []
        for samples in (20, 200, 2000):
            table = ArcLengthTable(curve, samples)
            assert table.length < exact.length  # chords are shorter than arcs
            assert table.parameters.shape == table.distances.shape == (samples + 1,)
            errors.append(max(np.max(np.abs(table.distance(t) - exact.distance(t))),
                              np.max(np.abs(exact.distance(table.parameter(s * table.length / exact.length)) - s))))
            assert table.sample_uniform(5).shape == (5, curve.dimension)
        # O(1/samples^2): each tenfold refinement gains about a hundredfold.
        assert errors[1] < errors[0] / 30 and errors[2] < errors[1] / 30, errors


def test_table_entries_are_cumulative_chords():
    curve = parabola()
    table = ArcLengthTable(curve, 20)  # the notes' 21 entries, parametric steps of 0.05
    np.testing.assert_allclose(table.parameters, np.arange(21) * 0.05, atol=1e-15)
    chords = np.linalg.norm(np.diff(curve.evaluate(table.parameters), axis=0), axis=1)
    np.testing.assert_allclose(np.diff(table.distances), chords, atol=1e-15)
    assert table.distance(0.125) == pytest.approx((table.distances[2] + table.distances[3]) / 2, abs=1e-15)
    with pytest.raises(ValueError, match="samples >= 1"):
        ArcLengthTable(curve, 0)


# ---- degenerate input ---------------------------------------------------------------------------

def test_repeated_points_make_zero_length_segments():
    points = [[0, 0], [0, 0], [0, 0], [1, 1], [3, 0]]  # uniform Catmull-Rom: segment 0 stands still
    curve = CatmullRom(points, alpha=0.0)
    arc = ArcLength(curve)
    assert arc.length == pytest.approx(reference_distance(curve, curve.domain[1]), rel=1e-10)
    assert arc.distance(0.6) == 0.0
    t = arc.parameter(np.linspace(0, arc.length, 50))
    assert t[0] == 0.0 and np.all(t[1:] >= 1.0) and np.all(np.diff(t) > 0)
    assert np.all(np.isfinite(arc.sample_uniform(20)))


def test_zero_length_curve_raises():
    still = CatmullRom([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]], alpha=0.0)
    for build in (lambda: ArcLength(still), lambda: ArcLengthTable(still, 10),
                  lambda: MotionPath(still, Timing.constant(0, 10))):
        with pytest.raises(ValueError, match="zero length"):
            build()


def test_bad_arguments():
    curve = parabola()
    for tolerance in (0.0, 1e-16, 0.5, float("nan")):
        with pytest.raises(ValueError, match="tolerance"):
            ArcLength(curve, tolerance=tolerance)
    with pytest.raises(TypeError):
        ArcLength(np.zeros((3, 3)))
    with pytest.raises(TypeError):
        ArcLength(curve, 1e-8)  # tolerance is keyword-only
    arc = ArcLength(curve)
    with pytest.raises(ValueError, match="count >= 2"):
        arc.sample_uniform(1)
    with pytest.raises(ValueError, match="NaN"):
        arc.parameter(float("nan"))


# ---- MotionPath ---------------------------------------------------------------------------------

def test_constant_timing_gives_equal_steps_along_a_catmull_rom():
    curve = CatmullRom(RNG.uniform(-3, 3, (7, 3)), alpha=0.5)
    path = MotionPath(curve, Timing.constant(1, 49))
    frames = np.arange(1, 50, dtype=float)
    t = path.parameter(frames)
    assert t.shape == (49,)
    steps = np.array([reference_between(curve, a, b) for a, b in zip(t[:-1], t[1:])])
    np.testing.assert_allclose(steps, path.length / 48, rtol=1e-9)
    np.testing.assert_allclose(np.diff(path.distance(frames)), path.length / 48, rtol=1e-12)
    np.testing.assert_allclose(path.speed(frames), path.length / 48, rtol=1e-14)


@pytest.mark.parametrize("timing", [Timing.constant(0, 30), Timing.ease(0, 30, shape="quintic"),
                                    Timing.from_speed([0, 10, 30], [0.5, 2.0, 1.0])], ids=["constant", "ease", "speed"])
def test_velocity_and_acceleration_are_derivatives(timing):
    curve = NaturalCubic(RNG.uniform(-3, 3, (6, 3)))
    path = MotionPath(curve, timing)
    frames = np.linspace(1.1, 28.7, 23)
    # Central differences: truncation h^2 |P'''| / 6, roundoff ~ 1e-14 / h (the inverse's precision).
    h = 1e-4
    velocity_fd = (path.position(frames + h) - path.position(frames - h)) / (2 * h)
    acceleration_fd = (path.velocity(frames + h) - path.velocity(frames - h)) / (2 * h)
    velocity, acceleration = path.velocity(frames), path.acceleration(frames)
    scale_v, scale_a = np.max(np.abs(velocity)), np.max(np.abs(acceleration))
    np.testing.assert_allclose(velocity, velocity_fd, rtol=0, atol=1e-6 * scale_v)
    np.testing.assert_allclose(acceleration, acceleration_fd, rtol=0, atol=1e-5 * scale_a)
    np.testing.assert_allclose(np.linalg.norm(velocity, axis=1), path.speed(frames), rtol=1e-12)
    # The position is the curve at the parameter, and that parameter is at the timed distance.
    np.testing.assert_allclose(path.position(frames), curve.evaluate(path.parameter(frames)), atol=1e-14)
    np.testing.assert_allclose(path.arc_length.distance(path.parameter(frames)),
                               path.length * timing.fraction(frames), rtol=1e-13)


def test_notes_example_on_a_straight_path():
    # (-5, 0, 0) at frame 22 to (5, 0, 0) at 67, at rest at 22, fastest at 34, stopped at 67.
    curve = CatmullRom([[-5.0, 0, 0], [5.0, 0, 0]])
    timing = Timing.ease(22, 67, accel_end=34, decel_start=34, shape="parabolic")
    path = MotionPath(curve, timing)
    np.testing.assert_allclose(path.position([22, 67]), [[-5, 0, 0], [5, 0, 0]], atol=1e-12)
    frames = np.linspace(22, 67, 4501)
    speed = path.speed(frames)
    assert speed[0] == 0.0 and abs(speed[-1]) < 1e-15
    assert frames[np.argmax(speed)] == pytest.approx(34.0)
    assert speed.max() == pytest.approx(10 * 2 / 45, rel=1e-12)
    # Distance along a straight line is the x offset.
    np.testing.assert_allclose(path.position(frames)[:, 0] + 5.0, path.distance(frames), atol=1e-12)


def test_motion_path_surface():
    curve = CatmullRom(RNG.uniform(-3, 3, (5, 3)))
    timing = Timing.ease(10, 40)
    path = MotionPath(curve, timing)
    assert path.curve is curve and path.timing is timing
    assert path.length == pytest.approx(ArcLength(curve).length, rel=1e-14)
    frames = np.array([40.0, 5.0, 12.5, 30.0, 12.5, 45.0])  # unsorted, repeated, outside
    sorted_frames = np.sort(frames)
    order = np.argsort(frames)
    for query in (path.position, path.velocity, path.acceleration, path.parameter, path.distance, path.speed):
        np.testing.assert_allclose(query(frames)[order], query(sorted_frames), rtol=1e-12, atol=1e-14)
    assert path.position(frames).shape == (6, 3) and path.acceleration(frames).shape == (6, 3)
    assert path.position(frames.reshape(2, 3)).shape == (2, 3, 3)
    assert path.parameter(12.5) == pytest.approx(path.parameter(frames)[2]) and isinstance(path.parameter(12.5), float)
    np.testing.assert_array_equal(path.position(5.0), curve.evaluate(curve.domain[0]))
    np.testing.assert_array_equal(path.position(45.0), curve.evaluate(curve.domain[1]))
    np.testing.assert_array_equal(path.velocity([5.0, 45.0]), np.zeros((2, 3)))
    # 1-D points: scalar positions, like the curve.
    line = MotionPath(CatmullRom([0.0, 3.0, 1.0]), Timing.constant(0, 10))
    assert isinstance(line.position(2.0), float) and line.velocity(np.arange(4.0)).shape == (4,)
    with pytest.raises(TypeError):
        MotionPath(curve, "ease")
