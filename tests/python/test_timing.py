"""Timing from Python: monotone from 0 to 1, rates against finite differences and closed forms,
the notes' example, keys and speed keys, and the errors for inconsistent input."""

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid

from pathpace.core.timing import EASE_SHAPES, Timing

RNG = np.random.default_rng(7)

TIMINGS = {
    "constant": Timing.constant(5, 45),
    **{f"notes_{shape}": Timing.ease(22, 67, accel_end=34, decel_start=34, shape=shape) for shape in EASE_SHAPES},
    **{f"cruise_{shape}": Timing.ease(22, 67, accel_end=30, decel_start=55, shape=shape) for shape in EASE_SHAPES},
    "default_ease": Timing.ease(-3, 27),
    "keys": Timing.from_keys([10, 14, 20, 21, 30, 42], [0, 0.05, 0.4, 0.4, 0.9, 1]),
    "speed": Timing.from_speed([10, 14, 20, 21, 30, 42], [0, 2, 3, 0.5, 0.5, 0]),
}


@pytest.mark.parametrize("name", TIMINGS)
def test_monotone_from_zero_to_one_and_clamped(name):
    timing = TIMINGS[name]
    frames = np.linspace(timing.start, timing.end, 4001)
    fraction = timing.fraction(frames)
    assert fraction[0] == 0.0 and fraction[-1] == 1.0
    assert np.all(np.diff(fraction) >= 0) and np.all(timing.rate(frames) >= 0)
    outside = np.array([timing.start - 10, timing.start - 1e-9, timing.end + 1e-9, timing.end + 10])
    np.testing.assert_array_equal(timing.fraction(outside), [0, 0, 1, 1])
    np.testing.assert_array_equal(timing.rate(outside), 0)
    np.testing.assert_array_equal(timing.acceleration(outside), 0)


@pytest.mark.parametrize("name", TIMINGS)
def test_rate_is_the_derivative_of_fraction(name):
    timing = TIMINGS[name]
    frames = np.linspace(timing.start, timing.end, 301)[1:-1] + 0.0123
    h = 1e-4  # central differences: truncation ~h^2 |phi'''|, roundoff ~1e-16 / h
    rate_fd = (timing.fraction(frames + h) - timing.fraction(frames - h)) / (2 * h)
    rate = timing.rate(frames)
    np.testing.assert_allclose(rate, rate_fd, rtol=0, atol=1e-7 * rate.max())
    # ... and the fraction is the integral of the rate (trapezoid on a fine grid).
    fine = np.linspace(timing.start, timing.end, 200001)
    integral = cumulative_trapezoid(timing.rate(fine), fine, initial=0.0)
    np.testing.assert_allclose(integral, timing.fraction(fine), rtol=0, atol=1e-7)


@pytest.mark.parametrize("name", [n for n in TIMINGS if n not in ("keys",)])
def test_acceleration_is_the_derivative_of_rate(name):
    timing = TIMINGS[name]
    breaks = [timing.start, timing.end]
    if timing.kind == "ease":
        breaks += [timing.native.accel_end, timing.native.decel_start]
    frames = np.linspace(timing.start, timing.end, 301)[1:-1] + 0.0123
    frames = frames[np.min(np.abs(frames[:, None] - np.array(breaks)[None, :]), axis=1) > 1e-3]
    h = 1e-4
    acceleration_fd = (timing.rate(frames + h) - timing.rate(frames - h)) / (2 * h)
    acceleration = timing.acceleration(frames)
    np.testing.assert_allclose(acceleration, acceleration_fd, rtol=0, atol=1e-6 * np.abs(acceleration).max() + 1e-18)


# ---- closed forms -------------------------------------------------------------------------------

def test_notes_example_parabolic_closed_form():
    # Triangle of speed: 0 at 22, 2/45 at 34, 0 at 67 (area 1).
    timing = Timing.ease(22, 67, accel_end=34, decel_start=34, shape="parabolic")
    f = np.linspace(22, 67, 181)
    before = f <= 34
    phi = np.where(before, (f - 22) ** 2 / (12 * 45), 1 - (67 - f) ** 2 / (33 * 45))
    rate = np.where(before, 2 * (f - 22) / (12 * 45), 2 * (67 - f) / (33 * 45))
    np.testing.assert_allclose(timing.fraction(f), phi, rtol=0, atol=1e-15)
    np.testing.assert_allclose(timing.rate(f), rate, rtol=0, atol=1e-16)
    assert timing.rate(34) == pytest.approx(2 / 45, rel=1e-15)


@pytest.mark.parametrize("shape", EASE_SHAPES)
def test_notes_example_rests_at_22_and_67_and_peaks_at_34(shape):
    timing = Timing.ease(22, 67, accel_end=34, decel_start=34, shape=shape)
    frames = np.linspace(22, 67, 4501)
    rate = timing.rate(frames)
    assert rate[0] == 0.0 and abs(rate[-1]) < 1e-17
    assert frames[np.argmax(rate)] == pytest.approx(34.0)
    assert timing.fraction(34) == pytest.approx(12 / 45, rel=1e-14)  # no cruise: the ease-in's time share


def test_sine_ease_closed_form():
    # Parent's sine ease: speed v0 sin(pi/2 sigma) on the ramps, v0 = 1 / (cruise + 2/pi * ramps).
    start, accel_end, decel_start, end = 0.0, 10.0, 25.0, 40.0
    timing = Timing.ease(start, end, accel_end=accel_end, decel_start=decel_start, shape="sine")
    k1, k2 = 10 / 40, 25 / 40
    v0 = 1 / ((k2 - k1) + 2 / np.pi * (k1 + 1 - k2))
    f = np.linspace(start, end, 161)
    tau = f / 40
    ramp_in = v0 * k1 * (2 / np.pi) * (1 - np.cos(np.pi / 2 * tau / k1))
    cruise = v0 * (k1 * 2 / np.pi + tau - k1)
    ramp_out = 1 - v0 * (1 - k2) * (2 / np.pi) * (1 - np.cos(np.pi / 2 * (1 - tau) / (1 - k2)))
    phi = np.where(tau < k1, ramp_in, np.where(tau < k2, cruise, ramp_out))
    np.testing.assert_allclose(timing.fraction(f), phi, rtol=0, atol=1e-14)
    speed = np.where(tau < k1, np.sin(np.pi / 2 * tau / k1), np.where(tau < k2, 1.0, np.sin(np.pi / 2 * (1 - tau) / (1 - k2))))
    np.testing.assert_allclose(timing.rate(f), v0 * speed / 40, rtol=0, atol=1e-15)


def test_ease_defaults():
    timing = Timing.ease(0, 30)
    assert (timing.native.accel_end, timing.native.decel_start, timing.native.shape) == (10, 20, "sine")
    assert Timing.ease(0, 30, accel_end=25).native.decel_start == 25
    assert Timing.ease(0, 30, decel_start=5).native.accel_end == 5
    flat = Timing.ease(0, 30, accel_end=0, decel_start=30)
    np.testing.assert_allclose(flat.fraction(np.arange(31.0)), np.arange(31.0) / 30, atol=1e-15)


def test_constant_closed_form():
    timing = Timing.constant(5, 45)
    f = np.linspace(5, 45, 41)
    np.testing.assert_allclose(timing.fraction(f), (f - 5) / 40, atol=1e-16)
    np.testing.assert_allclose(timing.rate(f), 1 / 40, atol=1e-18)


def test_keys_are_interpolated_monotonically():
    for _ in range(10):
        frames = np.cumsum(RNG.uniform(0.5, 5.0, 8))
        fractions = np.concatenate([[0.0], np.cumsum(RNG.uniform(0, 1, 7))])
        fractions[4] = fractions[3]  # a hold
        fractions /= fractions[-1]
        fractions[-1] = 1.0
        timing = Timing.from_keys(frames, fractions)
        np.testing.assert_allclose(timing.fraction(frames), fractions, atol=1e-15)
        grid = np.linspace(frames[0], frames[-1], 5001)
        assert np.all(np.diff(timing.fraction(grid)) >= -1e-16)
        assert timing.rate((frames[3] + frames[4]) / 2) == 0.0
    line = Timing.from_keys([0, 10, 15, 40], [0, 0.25, 0.375, 1])
    np.testing.assert_allclose(line.rate(np.linspace(0, 40, 81)), 1 / 40, atol=1e-15)


def test_speed_keys_are_integrated_and_scaled():
    ramp = Timing.from_speed([22, 67], [0, 3])
    f = np.linspace(22, 67, 91)
    np.testing.assert_allclose(ramp.fraction(f), ((f - 22) / 45) ** 2, atol=1e-15)
    frames, speeds = np.array([0.0, 4, 9, 20]), np.array([1.0, 4, 2, 0])
    keyed = Timing.from_speed(frames, speeds)
    np.testing.assert_allclose(keyed.rate(frames), speeds * keyed.rate(0.0) / speeds[0], atol=1e-15)
    assert keyed.fraction(20) == 1.0
    notes = Timing.from_speed([22, 34, 67], [0, 1, 0])
    rate = notes.rate(np.linspace(22, 67, 4501))
    assert rate[0] == 0 and abs(rate[-1]) < 1e-17 and rate.max() == pytest.approx(notes.rate(34), rel=1e-14)


# ---- surface and errors -------------------------------------------------------------------------

def test_shapes_and_scalars():
    timing = Timing.ease(0, 10)
    assert isinstance(timing.fraction(3), float) and isinstance(timing.rate(3.0), float)
    grid = np.linspace(0, 10, 12).reshape(3, 4)
    assert timing.fraction(grid).shape == (3, 4) and timing.rate(grid).dtype == np.float64
    assert timing(2.5) == timing.fraction(2.5)
    assert (timing.start, timing.end, timing.kind) == (0.0, 10.0, "ease")
    assert "ease" in repr(timing) and "sine" in repr(timing)
    with pytest.raises(TypeError):
        Timing(0.5)


@pytest.mark.parametrize("build, message", [
    (lambda: Timing.constant(10, 10), r"end must come after start: start = 10, end = 10"),
    (lambda: Timing.ease(67, 22), r"end must come after start"),
    (lambda: Timing.ease(22, 67, accel_end=40, decel_start=30), r"accel_end must not come after decel_start"),
    (lambda: Timing.ease(22, 67, accel_end=70), r"accel_end must lie in \[start, end\] = \[22, 67\], got 70"),
    (lambda: Timing.ease(22, 67, decel_start=10), r"decel_start must lie in \[start, end\]"),
    (lambda: Timing.ease(22, 67, shape="linear"), r"unknown ease shape 'linear' \(expected 'sine'"),
    (lambda: Timing.from_keys([0, 1, 2], [0, 0.6, 0.5]), r"fractions must not decrease .*fractions\[2\] = 0.5"),
    (lambda: Timing.from_keys([0, 1], [0.1, 1]), r"fractions must start at 0"),
    (lambda: Timing.from_keys([0, 1], [0, 0.9]), r"fractions must end at 1"),
    (lambda: Timing.from_keys([0, 1, 1], [0, 0.5, 1]), r"frames must increase strictly"),
    (lambda: Timing.from_keys([0, 1], [0, 0.5, 1]), r"same length"),
    (lambda: Timing.from_keys([[0, 1]], [[0, 1]]), r"(frames|fractions) must have shape \(N,\), got \(1, 2\)"),
    (lambda: Timing.from_speed([0, 1, 2], [1, -0.5, 1]), r"speeds must be >= 0 .*speeds\[1\] = -0.5"),
    (lambda: Timing.from_speed([0, 1], [0, 0]), r"speeds must not all be zero"),
    (lambda: Timing.constant(0, 1).fraction(float("nan")), r"NaN"),
])
def test_inconsistent_input_says_which(build, message):
    with pytest.raises(ValueError, match=message):
        build()
