"""pathpace.core.timing's own promise: marshalling of frames and keys, ValueError for bad input
passed through from each native constructor, the ease-shape names from the native table.

The timing math (monotone 0 -> 1, rate and acceleration as derivatives, the ease closed forms,
keys and speed keys) is tested once, in tests/native/test_timing.cpp.
"""

import numpy as np
import pytest

from pathpace import _native
from pathpace.core import timing as timing_module
from pathpace.core.timing import EASE_SHAPES, Timing

# Constant timing over frames 5..45: fraction (f - 5) / 40, rate 1 / 40, acceleration 0 (closed
# form), so a marshalled result can be checked value by value, not just by shape. Roundoff of
# one subtraction and one division on O(1) values.
START, END = 5.0, 45.0
EXACT = 1e-15


def closed_form(frames):
    return (np.asarray(frames, dtype=float) - START) / (END - START)


# ---- marshalling ------------------------------------------------------------------------------


def test_scalars_give_floats():
    timing = Timing.constant(START, END)
    for frame in (15, 15.0, np.float32(15.0), np.int64(15)):
        for query in (timing.fraction, timing.rate, timing.acceleration, timing):
            assert type(query(frame)) is float, (query, type(frame))
    assert timing(15) == timing.fraction(15) == pytest.approx(0.25, abs=EXACT)
    assert timing.rate(15) == pytest.approx(1 / 40, abs=EXACT)


@pytest.mark.parametrize("shape", [(0,), (7,), (3, 4), (2, 3, 2)])
def test_arrays_keep_their_shape(shape):
    timing = Timing.constant(START, END)
    frames = np.linspace(0.0, 50.0, int(np.prod(shape))).reshape(shape)
    for query in (timing.fraction, timing.rate, timing.acceleration):
        out = query(frames)
        assert out.shape == shape and out.dtype == np.float64
    np.testing.assert_allclose(timing.fraction(frames), np.clip(closed_form(frames), 0, 1), rtol=0, atol=EXACT)


def test_lists_integers_float32_and_strided_frames_are_accepted():
    timing = Timing.constant(START, END)
    frames = np.arange(5, 45, dtype=np.int64).reshape(8, 5)
    expected = closed_form(frames)
    inputs = {
        "list": (frames.tolist(), expected),
        "int64": (frames, expected),
        "float32": (frames.astype(np.float32), expected),
        "fortran order": (np.asfortranarray(frames.astype(float)), expected),
        "reversed view": (frames.astype(float)[:, ::-1], expected[:, ::-1]),
        "strided view": (np.repeat(frames.astype(float), 2, axis=1)[:, ::2], expected),
    }
    for name, (value, want) in inputs.items():
        out = timing.fraction(value)
        assert out.dtype == np.float64, name
        np.testing.assert_allclose(out, want, rtol=0, atol=EXACT, err_msg=name)


def test_key_arrays_of_any_dtype_and_layout_are_accepted():
    frames, fractions = [0, 10, 15, 40], [0, 0.25, 0.375, 1]  # collinear: constant speed 1/40
    reference = Timing.from_keys(np.array(frames, float), np.array(fractions, float))
    strided_frames = np.repeat(np.array(frames, dtype=np.int32), 2)[::2]
    for built in (
        Timing.from_keys(frames, fractions),
        Timing.from_keys(strided_frames, np.float32(fractions)),
        Timing.from_speed(strided_frames, [1, 1, 1, 1]),
    ):
        np.testing.assert_allclose(built.fraction(np.arange(41)), reference.fraction(np.arange(41)), rtol=0, atol=EXACT)
        assert isinstance(built.start, float) and (built.start, built.end) == (0.0, 40.0)


def test_omitted_ease_keywords_reach_native_as_not_given():
    # None means "not given": the native defaults apply (a third of the span, sine), and giving
    # only one of accel_end / decel_start moves the other's default to meet it.
    default = Timing.ease(0, 30)
    assert (default.native.accel_end, default.native.decel_start, default.native.shape) == (10.0, 20.0, "sine")
    assert Timing.ease(0, 30, accel_end=25).native.decel_start == 25.0
    assert Timing.ease(0, 30, decel_start=np.int64(5)).native.accel_end == 5.0


def test_surface():
    ease = Timing.ease(0, 10, shape="cubic")
    assert (ease.start, ease.end, ease.kind) == (0.0, 10.0, "ease")
    assert isinstance(ease.native, _native.Timing)
    assert repr(ease) == "<Timing ease [0, 10] accel_end=3.33333 decel_start=6.66667 shape='cubic'>"
    assert repr(Timing.from_keys([0, 1, 2], [0, 0.5, 1])) == "<Timing keys [0, 2] keys=3>"
    assert repr(Timing.from_speed([0, 2], [1, 1])).startswith("<Timing speed [0, 2]")
    assert repr(Timing.constant(1, 2)) == "<Timing constant [1, 2]>"
    assert Timing(ease.native).native is ease.native
    with pytest.raises(TypeError, match="use Timing.constant"):
        Timing(0.5)
    assert set(timing_module.__all__) == {"Timing", "EASE_SHAPES"}


# ---- option names -----------------------------------------------------------------------------


def test_ease_shapes_are_the_native_table():
    assert _native.option_names["ease_shape"] == EASE_SHAPES
    assert isinstance(EASE_SHAPES, tuple) and len(EASE_SHAPES) == len(set(EASE_SHAPES)) >= 1
    for shape in EASE_SHAPES:
        assert Timing.ease(0, 30, shape=shape).native.shape == shape
    listed = ", ".join(f"'{name}'" for name in EASE_SHAPES[:-1]) + f" or '{EASE_SHAPES[-1]}'"
    with pytest.raises(ValueError) as error:
        Timing.ease(0, 30, shape="linear")
    assert "'linear'" in str(error.value) and listed in str(error.value)


# ---- errors: one per native entry point and per binding check ------------------------------------


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: Timing.constant(10, 10), r"end must come after start: start = 10, end = 10"),
        (lambda: Timing.ease(22, 67, accel_end=70), r"accel_end must be in \[start, end\] = \[22, 67\], got 70"),
        (lambda: Timing.from_keys([0, 1, 2], [0, 0.6, 0.5]), r"fractions must not decrease .*fractions\[2\] = 0.5"),
        (lambda: Timing.from_keys([[0, 1]], [[0, 1]]), r"(frames|fractions) must have shape \(N,\), got \(1, 2\)"),
        (lambda: Timing.from_speed([0, 1, 2], [1, -0.5, 1]), r"speeds must be >= 0 .*speeds\[1\] = -0.5"),
        (lambda: Timing.from_speed([0, 1], np.zeros((2, 1))), r"speeds must have shape \(N,\), got \(2, 1\)"),
        (lambda: Timing.constant(0, 1).rate([0.5, float("nan")]), r"frame must not be NaN"),
    ],
    ids=["constant", "ease", "from_keys", "keys_shape", "from_speed", "speeds_shape", "evaluate"],
)
def test_bad_input_raises_value_error_quoting_it(build, message):
    with pytest.raises(ValueError, match=message):
        build()
