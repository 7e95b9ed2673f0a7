"""Every spline type through the Python face: the shared properties parametrized over all of
them, then the facts particular to one type, checked against independent references (closed
forms, the Bernstein sum, scipy)."""

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator
from scipy.spatial import Delaunay

from pathpace.core import splines
from pathpace.core.splines import (Bezier, BSpline, CatmullRom, Hermite, KochanekBartels, MonotoneCubic, NaturalCubic,
                              bezier_point)

RNG = np.random.default_rng(20260301)

# Central differences of a cubic in t with step 1e-5 on O(1) data: truncation ~1e-10, roundoff
# ~1e-16 / 1e-5 = 1e-11; relative tolerance for the comparison.
FD_STEP = 1e-5
FD_TOLERANCE = 1e-6
# Roundoff on O(1) data after a few dozen flops.
EXACT = 1e-12


def uneven_times(n, start=3.0):
    return start + np.concatenate([[0.0], np.cumsum(RNG.uniform(0.3, 3.0, n - 1))])


def handles_for(points, times, closed):
    """Blender-ordered Bezier controls with `points` as anchors and free (cornered) handles."""
    n = len(points)
    segments = n if closed else n - 1
    nxt = np.roll(points, -1, axis=0)[:segments]
    offset = np.cos(np.arange(segments)[:, None] * 1.3 + np.arange(points.shape[1]))
    controls = np.empty((3 * segments + (0 if closed else 1), points.shape[1]))
    controls[0::3] = points[: len(controls[0::3])]
    controls[1::3] = points[:segments] + 0.3 * (nxt - points[:segments]) + 0.2 * offset
    controls[2::3] = nxt - 0.4 * (nxt - points[:segments]) - 0.3 * offset
    return controls


@dataclass(frozen=True)
class Spec:
    name: str
    build: Callable  # (points (N, D), times or None, closed) -> Curve
    interpolates: bool = True
    continuity: int = 1
    closed: bool = True
    dimensions: tuple = (1, 2, 3)
    uses_times: bool = True
    extra: dict = field(default_factory=dict)

    def __repr__(self):
        return self.name


def _tangents(points):
    return 2.0 * np.cos(1.7 * np.arange(len(points))[:, None] + 0.9 * np.arange(points.shape[1]))


def _per_key(points, scale, phase):
    return scale * np.sin(phase + np.arange(len(points)))


SPECS = [
    Spec("catmull_rom", lambda p, t, c: CatmullRom(p, t, closed=c)),
    Spec("cardinal", lambda p, t, c: CatmullRom(p, t, tension=0.4, closed=c)),
    Spec("natural_cubic", lambda p, t, c: NaturalCubic(p, t, closed=c), continuity=2),
    Spec("hermite", lambda p, t, c: Hermite(p, _tangents(p), t, closed=c)),
    Spec("kochanek_bartels", lambda p, t, c: KochanekBartels(p, t, tension=0.2, bias=-0.3, closed=c)),
    Spec("kochanek_bartels_corners",
         lambda p, t, c: KochanekBartels(p, t, tension=_per_key(p, 0.1, 1.0), continuity=0.3 + _per_key(p, 0.2, 0.0),
                                         bias=_per_key(p, 0.4, 2.0),
                                         alpha=1.0 if t is None else None, closed=c),
         continuity=0),
    Spec("bezier", lambda p, t, c: Bezier(handles_for(p, t, c), t, closed=c), continuity=0),
    Spec("bspline", lambda p, t, c: BSpline(p, closed=c), interpolates=False, continuity=2, uses_times=False),
    Spec("monotone_steffen", lambda p, t, c: MonotoneCubic(p, t if t is not None else np.arange(len(p), dtype=float)),
         closed=False, dimensions=(1,)),
    Spec("monotone_pchip",
         lambda p, t, c: MonotoneCubic(p, t if t is not None else np.arange(len(p), dtype=float), method="pchip"),
         closed=False, dimensions=(1,)),
]


def scenarios(applies=lambda spec, closed: True):
    """Every (type, dimension, open/closed, knots/times) combination a property applies to."""
    for spec in SPECS:
        for dimension in spec.dimensions:
            for closed in (False, True) if spec.closed else (False,):
                for timed in (False, True) if spec.uses_times else (False,):
                    if applies(spec, closed):
                        yield pytest.param((spec, dimension, closed, timed),
                                           id=f"{spec.name}-{dimension}d-{'closed' if closed else 'open'}-"
                                              f"{'times' if timed else 'knots'}")


def _build_case(param):
    spec, dimension, closed, timed = param
    points = RNG.uniform(-3, 3, (7, dimension))
    times = uneven_times(8 if closed else 7) if timed else None
    return spec, points, times, closed, spec.build(points, times, closed)


@pytest.fixture(params=list(scenarios()))
def case(request):
    return _build_case(request.param)


@pytest.fixture(params=list(scenarios(lambda spec, closed: spec.interpolates)))
def interpolating_case(request):
    return _build_case(request.param)


@pytest.fixture(params=list(scenarios(lambda spec, closed: closed)))
def closed_case(request):
    return _build_case(request.param)


def segment_value(curve, k, u, derivative):
    """Derivative of segment k at local u straight from its monomial coefficients (not evaluate)."""
    c = curve.coefficients()[k]
    h = curve.knots[k + 1] - curve.knots[k]
    if derivative == 0:
        return c[0] + u * c[1] + u**2 * c[2] + u**3 * c[3]
    if derivative == 1:
        return (c[1] + 2 * u * c[2] + 3 * u**2 * c[3]) / h
    return (2 * c[2] + 6 * u * c[3]) / h**2


def test_interpolates_every_point_at_its_knot(interpolating_case):
    spec, points, times, closed, curve = interpolating_case
    knots = curve.knots
    np.testing.assert_allclose(curve.evaluate(knots[: len(points)]), points, atol=EXACT)
    if times is not None:
        np.testing.assert_array_equal(knots, times)
    if closed:
        np.testing.assert_allclose(curve.evaluate(knots[-1]), points[0], atol=EXACT)


def test_continuity_class_at_joints_and_no_better(case):
    spec, _, _, _, curve = case
    jumps = []
    for k in range(1, curve.segment_count):
        for derivative in range(min(spec.continuity + 1, 2) + 1):
            left, right = segment_value(curve, k - 1, 1.0, derivative), segment_value(curve, k, 0.0, derivative)
            gap = np.max(np.abs(left - right)) / (1 + np.max(np.abs(left)))
            if derivative <= spec.continuity:
                assert gap < 1e-10, f"joint {k} derivative {derivative}"
            else:
                jumps.append(gap)
    if spec.continuity < 2:  # the next derivative does jump somewhere: the class is sharp
        assert max(jumps) > 1e-3


def test_derivatives_match_central_differences(case):
    _, _, _, _, curve = case
    t0, t1 = curve.domain
    t = t0 + (t1 - t0) * (np.arange(1, 40) + 0.37) / 41
    d1 = (curve.evaluate(t + FD_STEP) - curve.evaluate(t - FD_STEP)) / (2 * FD_STEP)
    d2 = (curve.evaluate(t + FD_STEP, 1) - curve.evaluate(t - FD_STEP, 1)) / (2 * FD_STEP)
    np.testing.assert_allclose(curve.evaluate(t, 1), d1, rtol=FD_TOLERANCE, atol=FD_TOLERANCE)
    np.testing.assert_allclose(curve.evaluate(t, 2), d2, rtol=FD_TOLERANCE, atol=FD_TOLERANCE)


def test_closed_curves_are_periodic(closed_case):
    spec, _, _, closed, curve = closed_case
    assert curve.closed and curve.extrapolation == "cyclic"
    last = curve.segment_count - 1
    for derivative in range(spec.continuity + 1):
        np.testing.assert_allclose(segment_value(curve, 0, 0.0, derivative), segment_value(curve, last, 1.0, derivative),
                                   atol=1e-10)
    t0, t1 = curve.domain
    t = np.linspace(t0, t1, 50)
    np.testing.assert_allclose(curve.evaluate(t + 3 * (t1 - t0)), curve.evaluate(t), atol=1e-9)


def test_bezier_export_reproduces_evaluate(case):
    _, _, _, _, curve = case
    controls = curve.to_bezier()  # (S, 4, D)
    knots = curve.knots
    u = np.linspace(0, 1, 7)
    bernstein = np.stack([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3], axis=1)  # (7, 4)
    expected = np.einsum("uj,sjd->sud", bernstein, controls)
    t = knots[:-1, None] + u[None, :] * np.diff(knots)[:, None]
    np.testing.assert_allclose(curve.evaluate(t), expected, atol=1e-11)


@pytest.mark.parametrize("mode", ["clamp", "linear", "cyclic"])
def test_extrapolation_modes(case, mode):
    _, _, _, _, curve = case
    curve.extrapolation = mode
    t0, t1 = curve.domain
    period = t1 - t0
    after, before = t1 + 0.37 * period, t0 - 0.21 * period
    if mode == "clamp":
        np.testing.assert_array_equal(curve.evaluate(after), curve.evaluate(t1))
        np.testing.assert_array_equal(curve.evaluate(before, 1), np.zeros(curve.dimension))
    elif mode == "linear":
        np.testing.assert_allclose(curve.evaluate(after), curve.evaluate(t1) + (after - t1) * curve.evaluate(t1, 1),
                                   atol=1e-12)
        np.testing.assert_allclose(curve.evaluate(before), curve.evaluate(t0) + (before - t0) * curve.evaluate(t0, 1),
                                   atol=1e-12)
        np.testing.assert_array_equal(curve.evaluate(after, 2), np.zeros(curve.dimension))
    else:
        np.testing.assert_allclose(curve.evaluate(after), curve.evaluate(after - period), atol=1e-12)
        np.testing.assert_allclose(curve.evaluate(before, 1), curve.evaluate(before + period, 1), atol=1e-10)


def test_shapes_dtypes_and_bulk(case):
    _, _, _, _, curve = case
    t = np.linspace(*curve.domain, 12).reshape(3, 4)
    out = curve.evaluate(t)
    assert out.shape == (3, 4, curve.dimension) and out.dtype == np.float64
    assert curve.to_bezier().shape == (curve.segment_count, 4, curve.dimension)
    assert curve.knots.shape == (curve.segment_count + 1,)
    shuffled = RNG.permutation(t.ravel())
    np.testing.assert_array_equal(curve.evaluate(shuffled), np.array([curve.evaluate(x) for x in shuffled]))


@pytest.mark.parametrize("cls, args", [
    (Hermite, lambda p, t: (p, np.gradient(p, t), t)),
    (KochanekBartels, lambda p, t: (p, t)),
    (Bezier, lambda p, t: (handles_for(p[:, None], t, False)[:, 0], t[::1])),
    (BSpline, lambda p, t: (p,)),
    (MonotoneCubic, lambda p, t: (p, t)),
])
def test_one_dimensional_points_give_scalar_values(cls, args):
    values = np.array([0.0, 1.0, 0.5, 2.0, 3.0])
    times = np.array([0.0, 1.0, 2.5, 3.0, 5.0])
    curve = cls(*args(values, times))
    assert curve.dimension == 1
    assert isinstance(curve.evaluate(curve.domain[0] + 0.1), float)
    assert curve.evaluate(np.array([0.5, 1.5])).shape == (2,)
    assert curve.to_bezier().shape == (curve.segment_count, 4)


# ---- Kochanek-Bartels, Cardinal ---------------------------------------------------------------

@pytest.mark.parametrize("closed", [False, True])
@pytest.mark.parametrize("alpha", [0.0, 0.5, 1.0])
def test_kochanek_bartels_zero_tcb_is_catmull_rom(alpha, closed):
    points = RNG.normal(size=(9, 3))
    times = uneven_times(10 if closed else 9)
    for t, a in ((None, alpha), (times, None)):  # alpha sets the knots only without times
        ours = KochanekBartels(points, t, alpha=a, closed=closed)
        reference = CatmullRom(points, t, alpha=a, closed=closed)
        np.testing.assert_allclose(ours.knots, reference.knots, rtol=0, atol=EXACT)
        np.testing.assert_allclose(ours.coefficients(), reference.coefficients(), rtol=0, atol=EXACT)


def test_kochanek_bartels_tension_is_the_cardinal_tension():
    points = RNG.normal(size=(8, 2))
    times = uneven_times(8)
    for tension in (-0.4, 0.25, 0.9):
        np.testing.assert_allclose(KochanekBartels(points, times, tension=tension).coefficients(),
                                   CatmullRom(points, times, tension=tension).coefficients(), atol=EXACT)


def test_cardinal_uniform_segments_are_the_matrix_form():
    # s = (1 - tension) / 2; P(u) = [u^3 u^2 u 1] M_s [p_{k-1} p_k p_{k+1} p_{k+2}]^T.
    points = RNG.normal(size=(7, 3))
    for tension in (0.0, 0.5, -0.2):
        s = (1 - tension) / 2
        basis = np.array([[-s, 2 - s, s - 2, s], [2 * s, s - 3, 3 - 2 * s, -s], [-s, 0, s, 0], [0, 1, 0, 0]])
        curve = CatmullRom(points, alpha=0.0, tension=tension)
        u = np.linspace(0, 1, 9)
        powers = np.stack([u**3, u**2, u, np.ones_like(u)], axis=1)
        for k in range(1, len(points) - 2):
            np.testing.assert_allclose(curve.evaluate(k + u), powers @ basis @ points[k - 1:k + 3], atol=EXACT)


# ---- Bezier -------------------------------------------------------------------------------------

def bernstein_sum(controls, u):
    n = len(controls) - 1
    u = np.asarray(u, dtype=float)[..., None]
    return sum(math.comb(n, i) * u**i * (1 - u) ** (n - i) * controls[i] for i in range(n + 1))


@pytest.mark.parametrize("degree", [0, 1, 2, 3, 5, 8])
def test_bezier_point_is_the_bernstein_sum_and_has_the_notes_properties(degree):
    controls = RNG.normal(size=(degree + 1, 2))
    u = RNG.uniform(0, 1, (5, 3))
    out = bezier_point(controls, u)
    assert out.shape == (5, 3, 2)
    np.testing.assert_allclose(out, bernstein_sum(controls, u), atol=EXACT)
    np.testing.assert_array_equal(bezier_point(controls, 0.0), controls[0])
    np.testing.assert_array_equal(bezier_point(controls, 1.0), controls[-1])
    if degree >= 1:
        n = degree
        np.testing.assert_allclose(bezier_point(controls, 0.0, derivative=1), n * (controls[1] - controls[0]), atol=EXACT)
        np.testing.assert_allclose(bezier_point(controls, 1.0, derivative=1), n * (controls[-1] - controls[-2]), atol=EXACT)
        x = np.array([0.2, 0.6])
        fd = (bezier_point(controls, x + FD_STEP) - bezier_point(controls, x - FD_STEP)) / (2 * FD_STEP)
        np.testing.assert_allclose(bezier_point(controls, x, derivative=1), fd, rtol=FD_TOLERANCE, atol=FD_TOLERANCE)
    np.testing.assert_array_equal(bezier_point(controls, 0.3, derivative=degree + 1), np.zeros(2))


@pytest.mark.parametrize("degree", [3, 4, 6])
def test_bezier_point_lies_in_the_convex_hull(degree):
    controls = RNG.normal(size=(degree + 1, 2))
    hull = Delaunay(controls)
    u = np.linspace(0, 1, 201)[1:-1]  # the ends are vertices, on the hull's boundary
    assert np.all(hull.find_simplex(bezier_point(controls, u)) >= 0)


def test_bezier_point_of_one_dimensional_controls_is_scalar():
    assert bezier_point([0.0, 3.0, 1.0], 0.5) == pytest.approx(1.75)
    assert bezier_point([0.0, 3.0, 1.0], [0.0, 1.0]).shape == (2,)


@pytest.mark.parametrize("closed", [False, True])
def test_bezier_path_takes_blenders_handles_and_gives_them_back(closed):
    # Blender stores per point (handle_left, co, handle_right); build the flat layout from those.
    n = 5
    co, left, right = RNG.normal(size=(n, 3)), RNG.normal(size=(n, 3)), RNG.normal(size=(n, 3))
    segments = n if closed else n - 1
    controls = np.empty((3 * segments + (0 if closed else 1), 3))
    controls[0::3] = co[: len(controls[0::3])]
    controls[1::3] = right[:segments]
    controls[2::3] = np.roll(left, -1, axis=0)[:segments]
    times = uneven_times(segments + 1)
    path = Bezier(controls, times, closed=closed)
    expected = np.stack([co[:segments], right[:segments], np.roll(left, -1, axis=0)[:segments],
                         np.roll(co, -1, axis=0)[:segments]], axis=1)
    np.testing.assert_allclose(path.to_bezier(), expected, atol=EXACT)
    np.testing.assert_allclose(path.evaluate(times[:-1]), co[:segments], atol=EXACT)
    # Leaving each anchor along its right handle: dP/dt = 3 (right - co) / h.
    np.testing.assert_allclose(path.evaluate(times[:-1], 1), 3 * (right[:segments] - co[:segments]) / np.diff(times)[:, None],
                               rtol=1e-10)


def test_bezier_path_segments_lie_in_their_control_hulls():
    controls = RNG.normal(size=(10, 3))
    path = Bezier(controls)
    u = np.linspace(0, 1, 41)[1:-1]
    for k in range(3):
        hull = Delaunay(controls[3 * k:3 * k + 4])
        assert np.all(hull.find_simplex(path.evaluate(k + u)) >= 0), k


# ---- B-spline -----------------------------------------------------------------------------------

@pytest.mark.parametrize("closed", [False, True])
def test_bspline_stays_in_the_convex_hull_of_each_window(closed):
    points = RNG.uniform(-3, 3, (9, 2))
    curve = BSpline(points, closed=closed)
    n = len(points)
    u = np.linspace(0, 1, 33)
    for k in range(curve.segment_count):
        first = (k + n - 1) if closed else k
        window = points[[(first + j) % n for j in range(4)]]
        hull = Delaunay(window)
        assert np.all(hull.find_simplex(curve.evaluate(k + u)) >= 0), f"segment {k}"
    # ... and not through its control points (approximating): the first joint is an average.
    np.testing.assert_allclose(curve.evaluate(0.0), (points[-1 if closed else 0] + 4 * points[0 if closed else 1]
                                                     + points[1 if closed else 2]) / 6, atol=EXACT)


def test_bspline_is_the_uniform_basis_matrix():
    points = RNG.normal(size=(6, 3))
    basis = np.array([[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]) / 6
    curve = BSpline(points)
    u = np.linspace(0, 1, 11)
    powers = np.stack([u**3, u**2, u, np.ones_like(u)], axis=1)
    assert curve.domain == (0.0, 3.0)
    for k in range(3):
        np.testing.assert_allclose(curve.evaluate(k + u), powers @ basis @ points[k:k + 4], atol=EXACT)


# ---- monotone cubic -----------------------------------------------------------------------------

def random_monotone(n, direction):
    steps = RNG.uniform(0, 2, n - 1) * (RNG.uniform(size=n - 1) > 0.2)  # some flat runs
    return np.concatenate([[0.0], direction * np.cumsum(steps)])


@pytest.mark.parametrize("method", ["steffen", "pchip"])
def test_monotone_never_overshoots_random_monotone_data(method):
    for trial in range(30):
        n = 3 + trial % 12
        direction = 1.0 if trial % 2 else -1.0
        times, values = uneven_times(n), random_monotone(n, direction)
        curve = MonotoneCubic(values, times, method=method)
        t = np.linspace(times[0], times[-1], 2001)
        y = curve.evaluate(t)
        assert np.all(direction * np.diff(y) >= -EXACT), trial
        # Between each pair of keys, between their values.
        k = np.clip(np.searchsorted(times, t, side="right") - 1, 0, n - 2)
        low, high = np.minimum(values[k], values[k + 1]), np.maximum(values[k], values[k + 1])
        assert np.all((y >= low - EXACT) & (y <= high + EXACT)), trial


def test_monotone_pchip_is_scipys_pchip():
    for n in (2, 3, 4, 9, 30):
        times, values = uneven_times(n), RNG.normal(size=n)
        ours = MonotoneCubic(values, times, method="pchip")
        reference = PchipInterpolator(times, values)
        t = np.linspace(times[0], times[-1], 777)
        for derivative in range(3):
            np.testing.assert_allclose(ours.evaluate(t, derivative), reference(t, derivative), rtol=1e-10, atol=1e-10)


def test_monotone_steffen_has_pchips_shape():
    # Different tangents, same shape: both rise and fall exactly where the data do, and both are flat
    # at the same keys (local extrema and plateaus).
    times, values = uneven_times(40), np.cumsum(RNG.normal(size=40))
    ours, reference = MonotoneCubic(values, times), PchipInterpolator(times, values)
    interior = (times[:-1, None] + np.linspace(0.05, 0.95, 19)[None, :] * np.diff(times)[:, None]).ravel()
    slope_sign = np.sign(np.repeat(np.diff(values), 19))
    np.testing.assert_array_equal(np.sign(ours.evaluate(interior, 1)), slope_sign)
    np.testing.assert_array_equal(np.sign(reference(interior, 1)), slope_sign)
    np.testing.assert_array_equal(ours.evaluate(times, 1) == 0, reference(times, 1) == 0)
    spread = np.max(np.abs(np.diff(values)))
    assert np.max(np.abs(ours.evaluate(interior) - reference(interior))) < 0.5 * spread


# ---- errors -------------------------------------------------------------------------------------

@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: Hermite([[0.0, 0.0], [1.0, 1.0]], [[1.0, 0.0]]), "one tangent per point: 2 points, got 1 tangents"),
        (lambda: Hermite([[0.0, 0.0], [1.0, 1.0]], [1.0, 0.0]), r"tangents must have the shape of points \(2, 2\), got \(2,\)"),
        (lambda: Hermite([0.0, 1.0], [0.0, np.nan]), r"tangents\[1\]\[0\] must be finite, got nan"),
        (lambda: KochanekBartels([0.0, 1.0, 2.0], tension=[0.1, 0.2]), r"tension must be one value or one per point \(3\), got 2"),
        (lambda: KochanekBartels([0.0, 1.0, 2.0], bias=[0.0, np.inf, 0.0]), r"bias\[1\] must be finite, got inf"),
        (lambda: KochanekBartels([0.0, 1.0, 2.0], continuity=[[0.0]]), r"continuity must be a float or have shape \(N,\)"),
        (lambda: KochanekBartels([0.0, 1.0], closed=True), "closed Kochanek-Bartels curve needs at least 3 points, got 2"),
        (lambda: Bezier(np.zeros((5, 3))), "3k \\+ 1 control points .* got 5"),
        (lambda: Bezier(np.zeros((7, 2, 2))), r"control_points must have shape \(N,\) or \(N, D\) .* got \(7, 2, 2\)"),
        (lambda: Bezier(np.zeros((4, 3)), closed=True), "3k control points .* got 4"),
        (lambda: Bezier(np.zeros((7, 2)), [0.0, 1.0, 1.0]), r"times\[2\] = 1 after times\[1\] = 1"),
        (lambda: Bezier(np.zeros((7, 2)), [0.0, 1.0]), "times must have 3 entries"),
        (lambda: BSpline(np.zeros((3, 2))), "open uniform cubic B-spline needs at least 4 points, got 3"),
        (lambda: BSpline(np.zeros((4, 6))), r"got \(4, 6\)"),
        (lambda: MonotoneCubic(np.zeros((4, 3)), [0, 1, 2, 3]), "1-D values .* got points of dimension 3"),
        (lambda: MonotoneCubic([0.0, 1.0, 2.0], None), "needs explicit times"),
        (lambda: MonotoneCubic([0.0, 1.0, 2.0], [0.0, 1.0, 2.0], method="akima"), "unknown monotone method 'akima'"),
        (lambda: bezier_point(np.zeros((0, 2)), 0.5), "at least 1 control point, got 0"),
        (lambda: bezier_point([[0.0, 1.0], [1.0, 1.0]], np.nan), "u must be finite, got nan"),
        (lambda: bezier_point([[0.0, 1.0], [1.0, 1.0]], 0.5, derivative=-1), "derivative must be >= 0, got -1"),
    ],
)
def test_bad_input_raises_value_error_quoting_the_value(build, message):
    with pytest.raises(ValueError, match=message):
        build()


def test_module_surface():
    assert set(splines.__all__) >= {"Hermite", "KochanekBartels", "Bezier", "BSpline", "MonotoneCubic", "bezier_point"}
    for name in splines.__all__:
        assert getattr(splines, name).__doc__, name
    for cls in (Hermite, KochanekBartels, Bezier, BSpline, MonotoneCubic):
        assert issubclass(cls, splines.Curve)


# ---- options that would be ignored, option names -----------------------------------------------

@pytest.mark.parametrize("build, message", [
    (lambda: CatmullRom([[0, 0], [1, 0], [2, 1]], [0, 1, 3], alpha=0.5), r"got alpha = 0.5 together with times"),
    (lambda: KochanekBartels([[0, 0], [1, 0], [2, 1]], [0, 1, 3], alpha=1.0), r"got alpha = 1 together with times"),
    (lambda: NaturalCubic([[0, 0], [1, 0], [2, 1]], start_tangent=[1, 2]),
     r"start_tangent applies to end='clamped' only, got start_tangent = \(1, 2\) with end='natural'"),
    (lambda: NaturalCubic([0, 1, 3], end="clamped", start_tangent=1, end_tangent=1, closed=True),
     r"end='clamped' needs the ends of an open spline"),
])
def test_options_that_would_be_ignored_raise(build, message):
    with pytest.raises(ValueError, match=message):
        build()


def test_option_names_come_from_the_native_tables():
    from pathpace import _native
    from pathpace.core import splines

    assert _native.option_names["end_condition"] == ("natural", "clamped", "not_a_knot")
    assert splines.EXTRAPOLATIONS == ("clamp", "linear", "cyclic") == _native.option_names["extrapolation"]
    for method in splines.MONOTONE_METHODS:
        MonotoneCubic([0.0, 1.0, 3.0], [0.0, 1.0, 2.0], method=method)
    for mode in splines.EXTRAPOLATIONS:
        curve = CatmullRom([[0.0, 0.0], [1.0, 2.0]])
        curve.extrapolation = mode
        assert curve.extrapolation == mode
    with pytest.raises(ValueError, match=r"unknown extrapolation 'wrap' \(expected 'clamp', 'linear' or 'cyclic'\)"):
        CatmullRom([[0.0, 0.0], [1.0, 2.0]]).extrapolation = "wrap"
