"""pathpace.core.arclength's own promise: marshalling of parameters, distances and frames,
ValueError / TypeError for bad input, and arc length cross-checked with scipy.integrate.quad.

The arc-length math (closed forms, the tolerance bound against an independent Simpson
reference, the inverse, uniform sampling, the notes' table, zero-length stretches, MotionPath's
derivatives) is tested once, in tests/native/test_arc_length.cpp.
"""

import numpy as np
import pytest
from scipy.integrate import quad

from pathpace import _native
from pathpace.core import arclength as arclength_module
from pathpace.core.arclength import DEFAULT_TOLERANCE, ArcLength, ArcLengthTable, MotionPath
from pathpace.core.splines import CatmullRom, NaturalCubic
from pathpace.core.timing import Timing

RNG = np.random.default_rng(20261215)

# A straight line from (1, 1, 1) to (9, -3, 9) over t in [0, 2]: a two-point Catmull-Rom is the
# chord at constant speed |(8, -4, 8)| / 2 = 6, so distance(t) = 6 t and parameter(s) = s / 6
# (closed form: marshalled values can be checked one by one). Roundoff of the quadrature and the
# inverse on a length of 12.
LINE_SPEED, LINE_LENGTH = 6.0, 12.0
LINE_EXACT = 1e-12


def line():
    return CatmullRom([[1.0, 1.0, 1.0], [9.0, -3.0, 9.0]], [0.0, 2.0])


# ---- scipy.integrate.quad cross-check -------------------------------------------------------------

# quad's own tolerance, far below every tolerance checked against it.
QUAD_TOLERANCE = 1e-13


def quad_distance(curve, t):
    """Arc length from the curve's start to t: scipy's adaptive quadrature of |dP/dt| per segment."""

    def speed(x):
        return float(np.linalg.norm(np.atleast_1d(curve.evaluate(x, 1))))

    knots = curve.knots
    total = 0.0
    for a, b in zip(knots[:-1], knots[1:], strict=True):
        if t <= a:
            break
        total += quad(speed, a, min(t, b), epsabs=QUAD_TOLERANCE, epsrel=QUAD_TOLERANCE, limit=200)[0]
    return total


def helix():
    theta = np.linspace(0, 4 * np.pi, 13)
    return CatmullRom(np.column_stack([np.cos(theta), np.sin(theta), 0.3 * theta]), alpha=0.5)


CURVES = {
    "helix": helix,
    "catmull_rom_times": lambda: CatmullRom(RNG.uniform(-3, 3, (6, 3)), np.cumsum(RNG.uniform(0.3, 3.0, 6))),
    "catmull_rom_closed": lambda: CatmullRom(RNG.uniform(-3, 3, (5, 2)), closed=True),
    "natural_times": lambda: NaturalCubic(RNG.uniform(-3, 3, (6, 3)), np.cumsum(RNG.uniform(0.3, 3.0, 6)) - 4.0),
}


@pytest.mark.parametrize("tolerance", [1e-5, 1e-12])
@pytest.mark.parametrize("name", CURVES)
def test_distance_agrees_with_scipy_quad_within_the_tolerance(name, tolerance):
    # The documented bound |distance(t) - exact| <= tolerance * length.
    curve = CURVES[name]()
    arc = ArcLength(curve, tolerance=tolerance)
    reference = quad_distance(curve, curve.domain[1])
    assert abs(arc.length - reference) <= tolerance * reference
    t = RNG.uniform(*curve.domain, 5)
    np.testing.assert_allclose(
        arc.distance(t), [quad_distance(curve, x) for x in t], rtol=0, atol=tolerance * reference
    )


# ---- closed form through the whole stack -----------------------------------------------------------


def test_notes_example_on_a_straight_path():
    # (-5, 0, 0) at frame 22 to (5, 0, 0) at 67, at rest at 22, fastest at 34, stopped at 67: the
    # speed is length 10 times the timing's triangle of height 2/45, and along a straight line the
    # distance covered is the x offset.
    path = MotionPath(
        CatmullRom([[-5.0, 0, 0], [5.0, 0, 0]]), Timing.ease(22, 67, accel_end=34, decel_start=34, shape="parabolic")
    )
    np.testing.assert_allclose(path.position([22, 67]), [[-5, 0, 0], [5, 0, 0]], atol=1e-12)
    frames = np.linspace(22, 67, 4501)
    speed = path.speed(frames)
    assert frames[np.argmax(speed)] == pytest.approx(34.0)
    assert speed.max() == pytest.approx(10 * 2 / 45, rel=1e-12)
    np.testing.assert_allclose(path.position(frames)[:, 0] + 5.0, path.distance(frames), atol=1e-12)


# ---- marshalling ----------------------------------------------------------------------------------


def test_scalars_give_floats():
    arc, table = ArcLength(line()), ArcLengthTable(line(), 8)
    path = MotionPath(line(), Timing.constant(0, 10))
    for value in (1, 1.0, np.float32(1.0), np.int64(1)):
        for query in (
            arc.distance,
            arc.parameter,
            table.distance,
            table.parameter,
            path.parameter,
            path.distance,
            path.speed,
        ):
            assert type(query(value)) is float, query
    assert arc.distance(1) == pytest.approx(LINE_SPEED, abs=LINE_EXACT)
    assert arc.parameter(3) == pytest.approx(3 / LINE_SPEED, abs=LINE_EXACT)
    assert isinstance(arc.length, float) and arc.length == pytest.approx(LINE_LENGTH, abs=LINE_EXACT)
    assert path.position(5.0).shape == (3,) and path.velocity(5).dtype == np.float64


@pytest.mark.parametrize("shape", [(0,), (7,), (3, 4), (2, 3, 2)])
def test_arrays_keep_their_shape(shape):
    arc = ArcLength(line())
    t = np.linspace(0.0, 2.0, int(np.prod(shape))).reshape(shape)
    for out in (arc.distance(t), arc.parameter(t), ArcLengthTable(line(), 4).distance(t)):
        assert out.shape == shape and out.dtype == np.float64
    np.testing.assert_allclose(arc.distance(t), LINE_SPEED * t, rtol=0, atol=LINE_EXACT)
    np.testing.assert_allclose(arc.parameter(LINE_SPEED * t), t, rtol=0, atol=LINE_EXACT)
    path = MotionPath(line(), Timing.constant(0, 2))  # frame f is at parameter f
    for query in (path.parameter, path.distance, path.speed):
        assert query(t).shape == shape and query(t).dtype == np.float64
    for query in (path.position, path.velocity, path.acceleration):
        assert query(t).shape == shape + (3,) and query(t).dtype == np.float64
    np.testing.assert_allclose(path.position(t), line().evaluate(t), rtol=0, atol=LINE_EXACT)


def test_lists_integers_float32_and_strided_input_are_accepted():
    arc = ArcLength(line())
    s = np.arange(12, dtype=np.int64).reshape(3, 4)
    expected = s / LINE_SPEED
    inputs = {
        "list": (s.tolist(), expected),
        "int64": (s, expected),
        "float32": (s.astype(np.float32), expected),
        "fortran order": (np.asfortranarray(s.astype(float)), expected),
        "reversed view": (s.astype(float)[:, ::-1], expected[:, ::-1]),
        "strided view": (np.repeat(s.astype(float), 2, axis=1)[:, ::2], expected),
    }
    for name, (value, want) in inputs.items():
        out = arc.parameter(value)
        assert out.dtype == np.float64, name
        np.testing.assert_allclose(out, want, rtol=0, atol=LINE_EXACT, err_msg=name)


def test_uniform_samples_and_table_shapes():
    arc = ArcLength(line())
    assert arc.parameters_uniform(np.int64(5)).shape == (5,)
    np.testing.assert_allclose(arc.sample_uniform(5), line().evaluate(np.linspace(0, 2, 5)), rtol=0, atol=LINE_EXACT)
    table = ArcLengthTable(line(), 20)
    assert table.samples == 20
    assert table.parameters.shape == table.distances.shape == (21,) and table.distances.dtype == np.float64
    assert table.sample_uniform(6).shape == (6, 3) and table.parameters_uniform(6).shape == (6,)


def test_one_dimensional_points_give_scalar_points():
    # Like Curve.evaluate: no trailing axis for a curve of 1-D points.
    curve = CatmullRom([0.0, 2.0, 1.0, 4.0])
    assert ArcLength(curve).sample_uniform(5).shape == (5,)
    assert ArcLengthTable(curve, 10).sample_uniform(5).shape == (5,)
    path = MotionPath(curve, Timing.constant(0, 10))
    assert type(path.position(2.0)) is float and type(path.velocity(2)) is float
    assert path.position(np.arange(4.0)).shape == (4,)
    assert path.acceleration(np.arange(8.0).reshape(2, 4)).shape == (2, 4)
    # A native PiecewiseCubic has no 1-D flag: it keeps the (D,) axis.
    assert ArcLength(curve.native).sample_uniform(5).shape == (5, 1)


def test_adapters_take_curves_and_native_objects():
    curve = helix()
    arc = ArcLength(curve)
    assert arc.curve is curve and isinstance(arc.native, _native.ArcLength)
    assert arc.tolerance == DEFAULT_TOLERANCE == _native.DEFAULT_ARC_LENGTH_TOLERANCE
    assert arc.interval_count >= 2 * curve.segment_count
    assert ArcLength(curve.native).length == arc.length
    assert repr(arc).startswith(f"<ArcLength length={arc.length:.12g} of <CatmullRom D=3")
    assert repr(ArcLengthTable(curve, 5)).startswith("<ArcLengthTable length=")
    timing = Timing.ease(10, 40)
    path = MotionPath(curve, timing)
    assert path.curve is curve and path.timing is timing and isinstance(path.native, _native.MotionPath)
    assert path.length == arc.length
    shared = path.arc_length
    assert isinstance(shared, ArcLength) and shared.curve is curve and shared.length == path.length
    from_native = MotionPath(curve, timing.native)  # a native Timing is wrapped
    assert isinstance(from_native.timing, Timing) and from_native.timing.native is timing.native
    assert repr(path).startswith("<MotionPath length=") and "<Timing ease [10, 40]" in repr(path)
    assert set(arclength_module.__all__) == {"ArcLength", "ArcLengthTable", "MotionPath", "DEFAULT_TOLERANCE"}


# ---- errors ---------------------------------------------------------------------------------------

STILL = [[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]]  # uniform Catmull-Rom through one point: zero length


@pytest.mark.parametrize(
    "build, error, message",
    [
        (lambda: ArcLength(line(), tolerance=0.5), ValueError, r"tolerance.*got 0.5"),
        (lambda: ArcLength(CatmullRom(STILL, alpha=0.0)), ValueError, "zero length"),
        (lambda: ArcLengthTable(CatmullRom(STILL, alpha=0.0), 10), ValueError, "zero length"),
        (lambda: MotionPath(CatmullRom(STILL, alpha=0.0), Timing.constant(0, 10)), ValueError, "zero length"),
        (lambda: ArcLengthTable(line(), 0), ValueError, r"samples >= 1.*got 0"),
        (lambda: ArcLength(line()).sample_uniform(1), ValueError, r"count >= 2.*got 1"),
        (lambda: ArcLength(line()).parameters_uniform(-1), ValueError, r"count must be >= 0, got -1"),
        (lambda: ArcLength(line()).parameter([0.0, float("nan")]), ValueError, "NaN"),
        (lambda: MotionPath(line(), Timing.constant(0, 1)).position(float("nan")), ValueError, "NaN"),
        (lambda: ArcLength(line()).sample_uniform(2.5), TypeError, r"count must be an integer, got 2.5"),
        (lambda: ArcLengthTable(line(), True), TypeError, r"count must be an integer, got True"),
        (lambda: ArcLength(np.zeros((3, 3))), TypeError, r"expected a pathpace.splines.Curve .* got ndarray"),
        (lambda: ArcLength(line(), 1e-8), TypeError, "positional"),  # tolerance is keyword-only
        (lambda: MotionPath(line(), "ease"), TypeError, r"expected a pathpace.timing.Timing, got str"),
    ],
    ids=[
        "tolerance",
        "zero_length",
        "zero_length_table",
        "zero_length_path",
        "samples",
        "count_native",
        "count_binding",
        "parameter_nan",
        "frame_nan",
        "count_float",
        "count_bool",
        "not_a_curve",
        "keyword_only",
        "not_a_timing",
    ],
)
def test_bad_input_raises(build, error, message):
    with pytest.raises(error, match=message):
        build()


def test_sample_counts_beyond_the_limit_are_refused_up_front():
    arc = ArcLength(CatmullRom(np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 0.0, 0.0]])))
    with pytest.raises(ValueError, match="count 1000000000000 exceeds the limit of 10000000 samples"):
        arc.sample_uniform(10**12)
