"""Property-based tests of the Python surface (hypothesis): any input either gives a result with
the promised properties or a ValueError, never a wrong answer, a hang or another exception.

Covers core.splines (finite evaluation, interpolation at the knots), core.arclength (distance
monotone, parameter(distance(t)) = t), core.timing (fraction in [0, 1], non-decreasing),
core.rotations (unit, sign-continuous quaternions) and core.options (every invalid BakeOptions
value refused naming the option). Example counts stay small (the suite adds a few seconds);
the native fuzz targets (fuzz/) explore the same promises far longer.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from pathpace.core import arclength, options, rotations, splines, timing

# Deadline off: the first call of a test builds native objects; max_examples keeps the suite fast.
SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# Ordinary coordinates (squares and sums far from overflow), with the hostile values the
# builders must refuse mixed in by the strategies that want them.
coordinate = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False, allow_infinity=False)
hostile = st.sampled_from([math.nan, math.inf, -math.inf])


def point_lists(min_size=0, max_size=12, dimension=3):
    return st.lists(st.lists(coordinate, min_size=dimension, max_size=dimension), min_size=min_size, max_size=max_size)


def increasing_times(count):
    """count strictly increasing times: a start and gaps of at least 1e-3."""
    return st.tuples(
        st.floats(-1e3, 1e3), st.lists(st.floats(1e-3, 1e2), min_size=max(count - 1, 0), max_size=max(count - 1, 0))
    ).map(lambda start_gaps: list(np.cumsum([start_gaps[0], *start_gaps[1]])))


# Builders of interpolating curves: (name, build(points, times, closed)).
INTERPOLATING = {
    "catmull_rom": lambda p, t, closed: splines.CatmullRom(p, t, closed=closed),
    "natural": lambda p, t, closed: splines.NaturalCubic(p, t, closed=closed),
    "kochanek_bartels": lambda p, t, closed: splines.KochanekBartels(
        p, t, tension=0.3, continuity=-0.2, bias=0.1, closed=closed
    ),
    "hermite": lambda p, t, closed: splines.Hermite(p, np.full(np.shape(p), 0.5), t, closed=closed),
}


def _scale(points):
    return 1.0 + float(np.max(np.abs(points))) if len(points) else 1.0


# ---- splines ----------------------------------------------------------------------------------


@SETTINGS
@given(
    name=st.sampled_from(sorted(INTERPOLATING)),
    points=point_lists(),
    closed=st.booleans(),
    explicit=st.booleans(),
    data=st.data(),
)
def test_interpolating_splines_pass_through_their_points_or_refuse(name, points, closed, explicit, data):
    times = data.draw(increasing_times(len(points) + (1 if closed else 0))) if explicit else None
    try:
        curve = INTERPOLATING[name](points, times, closed)
    except ValueError:
        return
    p = np.asarray(points, dtype=float)
    knots = curve.knots
    assert np.all(np.diff(knots) > 0)
    through = np.vstack([p, p[:1]]) if closed else p
    values = curve.evaluate(knots)
    assert np.all(np.isfinite(values))
    np.testing.assert_allclose(values, through, rtol=0, atol=1e-9 * _scale(p))
    inside = np.linspace(knots[0], knots[-1], 17)
    for derivative in (0, 1, 2):
        assert np.all(np.isfinite(curve.evaluate(inside, derivative)))


@SETTINGS
@given(
    name=st.sampled_from(sorted(INTERPOLATING)),
    points=point_lists(min_size=3, max_size=6),
    bad=hostile,
    index=st.integers(0, 5),
    axis=st.integers(0, 2),
)
def test_a_non_finite_coordinate_is_refused_naming_its_index(name, points, bad, index, axis):
    index %= len(points)
    points[index][axis] = bad
    with pytest.raises(ValueError, match=rf"\[{index}\]\[{axis}\]"):
        INTERPOLATING[name](points, None, False)


@SETTINGS
@given(
    values=st.lists(coordinate, min_size=2, max_size=12), data=st.data(), method=st.sampled_from(["steffen", "pchip"])
)
def test_monotone_cubic_stays_between_neighbouring_keys(values, data, method):
    times = data.draw(increasing_times(len(values)))
    curve = splines.MonotoneCubic(values, times, method=method)
    for k in range(len(values) - 1):
        t = np.linspace(times[k], times[k + 1], 9)
        y = curve.evaluate(t)
        lo, hi = min(values[k], values[k + 1]), max(values[k], values[k + 1])
        slack = 1e-9 * (1.0 + max(abs(lo), abs(hi)))
        assert np.all(y >= lo - slack) and np.all(y <= hi + slack)


@SETTINGS
@given(
    points=point_lists(min_size=2),
    extrapolation=st.sampled_from(["clamp", "linear", "cyclic"]),
    t=st.lists(st.floats(-1e4, 1e4), min_size=1, max_size=8),
)
def test_extrapolation_is_finite_and_clamp_holds_the_ends(points, extrapolation, t):
    try:
        curve = splines.CatmullRom(points, extrapolation=extrapolation)
    except ValueError:
        return
    values = curve.evaluate(np.asarray(t))
    assert np.all(np.isfinite(values))
    if extrapolation == "clamp":
        first, last = curve.domain
        ends = curve.evaluate(np.clip(np.asarray(t), first, last))
        np.testing.assert_array_equal(values, ends)


# ---- arc length -------------------------------------------------------------------------------


@SETTINGS
@given(
    points=point_lists(min_size=2, max_size=8), table=st.booleans(), fractions=st.lists(st.floats(0, 1), max_size=10)
)
def test_arc_length_is_monotone_and_inverts(points, table, fractions):
    try:
        curve = splines.CatmullRom(points)
        measure = arclength.ArcLengthTable(curve, 200) if table else arclength.ArcLength(curve)
    except ValueError:
        return  # zero length (coincident points) is refused
    length = measure.length
    assert math.isfinite(length) and length > 0
    first, last = curve.domain
    t = np.sort(first + (last - first) * np.asarray(fractions + [0.0, 1.0]))
    s = np.asarray(measure.distance(t))
    assert np.all(np.diff(s) >= 0)
    assert s[0] == 0 and abs(s[-1] - length) <= 1e-12 * length
    back = np.asarray(measure.distance(np.asarray(measure.parameter(s))))
    np.testing.assert_allclose(back, s, rtol=0, atol=1e-9 * length)
    uniform = measure.parameters_uniform(5)
    assert uniform[0] == first and uniform[-1] == last and np.all(np.diff(uniform) >= 0)


# ---- timing -----------------------------------------------------------------------------------


@st.composite
def timings(draw):
    kind = draw(st.sampled_from(["constant", "ease", "from_keys", "from_speed"]))
    start = draw(st.floats(-1e4, 1e4))
    end = start + draw(st.floats(1e-2, 1e4))
    if kind == "constant":
        return timing.Timing.constant(start, end)
    if kind == "ease":
        a, b = sorted(draw(st.lists(st.floats(0, 1), min_size=2, max_size=2)))
        shape = draw(st.sampled_from(timing.EASE_SHAPES))
        return timing.Timing.ease(
            start, end, accel_end=start + a * (end - start), decel_start=start + b * (end - start), shape=shape
        )
    frames = draw(increasing_times(draw(st.integers(2, 8))))
    if kind == "from_keys":
        steps = np.asarray(draw(st.lists(st.floats(0, 10), min_size=len(frames) - 1, max_size=len(frames) - 1)))
        assume(steps.sum() > 0)
        fractions = np.concatenate([[0.0], np.cumsum(steps) / steps.sum()])
        fractions[-1] = 1.0
        return timing.Timing.from_keys(frames, fractions)
    speeds = draw(st.lists(st.floats(0, 1e3), min_size=len(frames), max_size=len(frames)))
    assume(any(v > 0 for v in speeds))
    return timing.Timing.from_speed(frames, speeds)


@SETTINGS
@given(curve=timings(), offsets=st.lists(st.floats(-0.2, 1.2), min_size=1, max_size=20))
def test_timing_fraction_is_in_unit_interval_and_non_decreasing(curve, offsets):
    start, end = curve.start, curve.end
    frames = np.sort(start + (end - start) * np.asarray(offsets))
    fraction = np.asarray(curve.fraction(frames))
    assert np.all((fraction >= 0) & (fraction <= 1))
    assert np.all(np.diff(fraction) >= 0)
    assert np.all(np.asarray(curve.rate(frames)) >= -1e-12)
    assert abs(float(curve.fraction(start))) <= 1e-15 and abs(float(curve.fraction(end)) - 1) <= 1e-12


@SETTINGS
@given(start=st.floats(allow_nan=True), end=st.floats(allow_nan=True))
def test_timing_with_non_finite_or_reversed_bounds_is_refused(start, end):
    assume(not (math.isfinite(start) and math.isfinite(end) and end > start))
    with pytest.raises(ValueError):
        timing.Timing.constant(start, end)


# ---- rotations --------------------------------------------------------------------------------

quaternion = st.lists(st.floats(-1, 1), min_size=4, max_size=4).filter(lambda q: sum(c * c for c in q) > 1e-6)


@SETTINGS
@given(
    keys=st.lists(quaternion, min_size=2, max_size=8),
    method=st.sampled_from(rotations.ROTATION_METHODS),
    closed=st.booleans(),
    fractions=st.lists(st.floats(-0.1, 1.1), min_size=1, max_size=16),
)
def test_rotation_splines_give_unit_sign_continuous_quaternions(keys, method, closed, fractions):
    try:
        spline = rotations.RotationSpline(keys, method=method, closed=closed)
    except ValueError:
        return
    knots = spline.native.knots
    q = np.asarray(spline.evaluate(knots))
    unit = np.asarray(keys) / np.linalg.norm(keys, axis=1, keepdims=True)
    unit = np.vstack([unit, unit[:1]]) if closed else unit
    assert np.all(np.abs(np.abs(np.sum(q * unit, axis=1)) - 1) <= 1e-9)  # the keys, up to sign
    t = np.sort(knots[0] + (knots[-1] - knots[0]) * np.asarray(fractions))
    q = np.asarray(spline.evaluate(t))
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
    continuous = rotations.make_sign_continuous(q)
    assert np.all(np.sum(continuous[1:] * continuous[:-1], axis=1) >= -1e-12)
    angle = np.asarray(spline.angle(t))
    assert np.all(np.diff(angle) >= -1e-12)


@SETTINGS
@given(q=st.lists(quaternion, min_size=1, max_size=20))
def test_make_sign_continuous_keeps_rotations_and_removes_jumps(q):
    out = rotations.make_sign_continuous(q)
    q = np.asarray(q, dtype=float)
    assert np.all(np.sum(out[1:] * out[:-1], axis=1) >= 0)
    # Each output is its input or its negation.
    same = np.all(np.isclose(out, q), axis=1) | np.all(np.isclose(out, -q), axis=1)
    assert np.all(same)


# ---- options ----------------------------------------------------------------------------------

CHOICES = {
    "source": options.SOURCES,
    "interpolation": options.PATH_INTERPOLATIONS,
    "timing": options.TIMINGS,
    "timing_mode": options.TIMING_MODES,
    "ease_shape": timing.EASE_SHAPES,
    "orientation": options.ORIENTATIONS,
    "forward_axis": rotations.AXES,
    "up_axis": rotations.AXES,
    "rotation_interpolation": options.ROTATION_INTERPOLATIONS,
}


@SETTINGS
@given(name=st.sampled_from(sorted(CHOICES)), value=st.one_of(st.text(max_size=12), st.none(), st.integers()))
def test_bake_options_refuse_every_unknown_choice_naming_it(name, value):
    assume(value not in CHOICES[name])
    with pytest.raises(ValueError, match=name):
        options.BakeOptions(**{name: value})


@SETTINGS
@given(name=st.sampled_from(sorted(options.RANGES)), data=st.data())
def test_bake_options_refuse_every_out_of_range_number_naming_it(name, data):
    low, high = options.RANGES[name]
    value = data.draw(
        st.one_of(hostile, st.floats(max_value=low, exclude_max=True), st.floats(min_value=high, exclude_min=True))
    )
    with pytest.raises(ValueError, match=name):
        options.BakeOptions(**{name: value})


@SETTINGS
@given(
    name=st.sampled_from(sorted(options.RANGES)),
    value=st.one_of(st.text(max_size=4), st.booleans(), st.lists(st.none())),
)
def test_bake_options_refuse_every_non_number_naming_it(name, value):
    with pytest.raises(TypeError, match=name):
        options.BakeOptions(**{name: value})
