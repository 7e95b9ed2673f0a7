"""The Python face of the spline core: shapes, dtypes, errors, and agreement with scipy."""

import numpy as np
import pytest
from scipy.interpolate import CubicSpline

from pathpace.core import splines
from pathpace.core.splines import CatmullRom, NaturalCubic

RNG = np.random.default_rng(20261214)


def uneven_times(n):
    return np.cumsum(RNG.uniform(0.2, 3.0, n)) + 7.0


@pytest.mark.parametrize("dimension", [1, 2, 3, 4])
@pytest.mark.parametrize("cls", [CatmullRom, NaturalCubic])
def test_shapes_and_dtypes(cls, dimension):
    points = RNG.normal(size=(6, dimension))
    curve = cls(points, uneven_times(6))
    assert curve.dimension == dimension
    assert curve.evaluate(curve.domain[0]).shape == (dimension,)
    t = np.linspace(*curve.domain, 11)
    assert curve.evaluate(t).shape == (11, dimension)
    assert curve.evaluate(t.reshape(11, 1), derivative=1).shape == (11, 1, dimension)
    assert curve.evaluate(t).dtype == np.float64
    assert curve.knots.shape == (6,)
    assert curve.to_bezier().shape == (5, 4, dimension)
    assert curve.coefficients().shape == (5, 4, dimension)


@pytest.mark.parametrize("cls", [CatmullRom, NaturalCubic])
def test_scalar_points_give_scalar_values(cls):
    curve = cls([0.0, 2.0, 1.0, 4.0], [1.0, 2.0, 4.0, 5.0])
    value = curve.evaluate(2.0)
    assert isinstance(value, float) and value == pytest.approx(2.0)
    assert curve.evaluate(np.array([1.0, 5.0])).shape == (2,)
    assert curve.to_bezier().shape == (3, 4)


def test_integer_and_float32_input_is_accepted():
    curve = CatmullRom(np.array([[0, 0], [1, 2], [3, 1]], dtype=np.int64))
    curve32 = CatmullRom(np.array([[0, 0], [1, 2], [3, 1]], dtype=np.float32))
    np.testing.assert_array_equal(curve.evaluate([0.1, 0.7]), curve32.evaluate([0.1, 0.7]))


@pytest.mark.parametrize("n", [2, 3, 5, 40])
@pytest.mark.parametrize("dimension", [1, 3])
def test_natural_agrees_with_scipy(n, dimension):
    times = uneven_times(n)
    points = RNG.normal(size=(n, dimension))
    ours = NaturalCubic(points, times)
    reference = CubicSpline(times, points, bc_type="natural")
    t = np.linspace(times[0], times[-1], 997)
    for derivative in range(3):
        np.testing.assert_allclose(ours.evaluate(t, derivative), reference(t, derivative), rtol=1e-10, atol=1e-10)


def test_not_a_knot_and_clamped_agree_with_scipy():
    times = uneven_times(9)
    values = RNG.normal(size=9)
    t = np.linspace(times[0], times[-1], 301)
    np.testing.assert_allclose(NaturalCubic(values, times, end="not_a_knot").evaluate(t),
                               CubicSpline(times, values, bc_type="not-a-knot")(t), atol=1e-10)
    clamped = NaturalCubic(values, times, end="clamped", start_tangent=0.5, end_tangent=-2.0)
    np.testing.assert_allclose(clamped.evaluate(t), CubicSpline(times, values, bc_type=((1, 0.5), (1, -2.0)))(t), atol=1e-10)


def test_closed_natural_agrees_with_scipy_periodic():
    n = 7
    times = uneven_times(n + 1)
    points = RNG.normal(size=(n, 2))
    ours = NaturalCubic(points, times, closed=True)
    reference = CubicSpline(times, np.vstack([points, points[:1]]), bc_type="periodic")
    t = np.linspace(times[0], times[-1], 500)
    np.testing.assert_allclose(ours.evaluate(t), reference(t), atol=1e-10)
    np.testing.assert_allclose(ours.evaluate(t + 3 * (times[-1] - times[0])), reference(t), atol=1e-9)


def test_catmull_rom_uniform_matches_the_matrix_form():
    points = RNG.normal(size=(6, 3))
    curve = CatmullRom(points, alpha=0.0)
    basis = 0.5 * np.array([[-1, 3, -3, 1], [2, -5, 4, -1], [-1, 0, 1, 0], [0, 2, 0, 0]], dtype=float)
    for k in range(1, 4):
        u = np.linspace(0, 1, 9)
        powers = np.stack([u**3, u**2, u, np.ones_like(u)], axis=1)
        expected = powers @ basis @ points[k - 1:k + 3]
        np.testing.assert_allclose(curve.evaluate(k + u), expected, atol=1e-14)


def test_bulk_unsorted_equals_sorted():
    curve = CatmullRom(RNG.normal(size=(30, 3)), uneven_times(30))
    t = np.sort(RNG.uniform(*curve.domain, 2000))
    permutation = RNG.permutation(t.size)
    np.testing.assert_array_equal(curve.evaluate(t)[permutation], curve.evaluate(t[permutation]))


def test_extrapolation_modes():
    curve = CatmullRom([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [0.0, 1.0, 2.0])
    assert curve.extrapolation == "clamp"
    np.testing.assert_array_equal(curve.evaluate(9.0), [2.0, 0.0])
    curve.extrapolation = "cyclic"
    np.testing.assert_allclose(curve.evaluate(2.5), curve.evaluate(0.5))
    with pytest.raises(ValueError, match="extrapolation"):
        curve.extrapolation = "mirror"
    linear = CatmullRom([[0.0], [1.0], [3.0]], [0.0, 1.0, 2.0], extrapolation="linear")
    np.testing.assert_allclose(linear.evaluate(3.0), linear.evaluate(2.0) + linear.evaluate(2.0, 1))


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: CatmullRom([[1.0, 2.0]]), "at least 2 points, got 1"),
        (lambda: CatmullRom([[0.0, 0.0], [np.nan, 1.0]]), r"points\[1\]\[0\] must be finite, got nan"),
        (lambda: CatmullRom([[0.0], [1.0], [2.0]], [0.0, 1.0, 1.0]), r"times\[2\] = 1 after times\[1\] = 1"),
        (lambda: CatmullRom([[0.0, 0.0], [1.0, 1.0], [1.0, 1.0]]), r"points\[1\] and points\[2\] are equal"),
        (lambda: CatmullRom(np.zeros((3, 5))), r"shape \(N,\) or \(N, D\) with D in 1..4, got \(3, 5\)"),
        (lambda: CatmullRom(np.zeros((3, 2, 2))), r"got \(3, 2, 2\)"),
        (lambda: CatmullRom([[0.0], [1.0]], [[0.0, 1.0]]), r"times must have shape \(N,\)"),
        (lambda: NaturalCubic([0.0, 1.0, 2.0], end="periodic"), "unknown end condition 'periodic'"),
        (lambda: NaturalCubic([0.0, 1.0, 2.0], end="clamped"), "needs start_tangent and end_tangent"),
        (lambda: NaturalCubic([[0.0, 1.0], [1.0, 1.0]], end="clamped", start_tangent=[1, 2, 3], end_tangent=[0, 0]),
         r"start_tangent must have shape \(2,\)"),
        (lambda: NaturalCubic([0.0, 1.0, 2.0], [0.0, np.inf, 3.0]), r"times\[1\] must be finite, got inf"),
    ],
)
def test_bad_input_raises_value_error_naming_the_value(build, message):
    with pytest.raises(ValueError, match=message):
        build()


def test_bad_evaluate_arguments():
    curve = CatmullRom([0.0, 1.0, 3.0])
    with pytest.raises(ValueError, match="derivative must be 0, 1 or 2, got 3"):
        curve.evaluate(0.5, derivative=3)
    with pytest.raises(ValueError, match="NaN"):
        curve.evaluate(np.nan)


def test_module_surface():
    assert set(splines.__all__) >= {"Curve", "CatmullRom", "NaturalCubic"}
    assert "CatmullRom" in repr(CatmullRom([0.0, 1.0]))
