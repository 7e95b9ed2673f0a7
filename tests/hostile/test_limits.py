"""Sub-frame steps (Blender 4.x / 5.x merge keys closer than 0.01 frame), huge counts and costs:
a limit is refused up front, quickly, saying what the limit is; a bake reports what it wrote."""

import numpy as np
import pytest
from conftest import assert_refused, baked_fcurves, empty, key_array, key_channel, keyed_path

from pathpace import api


def quick(call):
    """Runs ``call`` with a progress callback and checks that long work shows its progress: reported,
    never going back, ending at 1. (No wall-clock assertion: the cost of each native stage is
    counted by tests/native/test_limits.cpp; the conftest watchdog ends a run that hangs.)"""
    fractions = []
    result = call(fractions.append)
    assert fractions, "no progress was reported"
    assert all(b >= a - 1e-12 for a, b in zip(fractions[:-1], fractions[1:], strict=True)), "progress went back"
    assert fractions[-1] == pytest.approx(1.0)
    return result


@pytest.mark.parametrize("step", [0.001, 0.005, 0.01, 0.02, 0.1])
def test_subframe_bake_writes_exactly_the_keys_it_reports(scene, step):
    """Row 2: 4.5 / 5.0 reported 59,001 keys, 5,614 survived. Either a refusal naming the step
    and the smallest one that works, or every reported key is in the F-curve at its frame."""
    obj = keyed_path("Rocket", frames=[1.0, 4.0, 7.0, 10.0])
    before_refusal = None
    try:
        summary = api.bake_path(obj, step=step)
    except ValueError as error:
        before_refusal = str(error)
    if before_refusal is not None:
        # Refused: check it as a refusal (fresh object, same input, nothing changed).
        scene_obj = keyed_path("Rocket2", frames=[1.0, 4.0, 7.0, 10.0])
        assert_refused(lambda: api.bake_path(scene_obj, step=step), names=["step"], values=[step])
        return
    fcurves = baked_fcurves(obj, "location")
    counts = [len(fc.keyframe_points) for fc in fcurves]
    assert sum(counts) == summary.keys_written, f"{summary.keys_written} keys reported, {counts} in the F-curves"
    for fc in fcurves:
        frames = key_array(fc)[:, 0]
        np.testing.assert_array_equal(frames, np.asarray(summary.frames, dtype=np.float32))
        assert np.all(np.diff(frames) > 0)


@pytest.mark.parametrize("step", [0.001, 0.005, 0.01, 0.02])
def test_subframe_fcurve_bake_keeps_every_sample_or_refuses(scene, step):
    """F-curve BAKE with step <= 0.01 (row 2): every sample between the end keys survives."""
    obj = empty("Dial")
    fcurve = key_channel(obj, "location", 0, [1.0, 3.0, 6.0], [0.0, 2.0, 1.0])
    try:
        summary = api.interpolate_fcurves([fcurve], scope="ALL", output="BAKE", step=step)
    except ValueError as error:
        assert "step" in str(error) and any(abs(v - step) < 1e-9 for v in _numbers(str(error))), str(error)
        return
    frames = key_array(fcurve)[:, 0]
    expected = int(round(5.0 / step)) + 1
    assert len(frames) == expected, (
        f"{expected} samples expected from 1 to 6 at step {step}, {len(frames)} in the F-curve"
    )
    assert summary.keys_changed >= expected - 2
    assert np.all(np.diff(frames) > 0)


def _numbers(message):
    from conftest import numbers_in

    return numbers_in(message)


def test_frame_range_beyond_the_baked_frame_limit_is_refused_quickly(scene):
    obj = keyed_path("Rocket")
    message = assert_refused(
        lambda: quick(lambda p: api.bake_path(obj, frame_end=3_000_000, progress=p)), names=["frame"]
    )
    assert any(n >= 1e5 for n in _numbers(message)), f"the limit is not stated: {message!r}"


def test_million_keys_with_minimal_twist_are_refused_or_bounded(scene):
    """Row 6: 10^6 location keys with MINIMAL_TWIST allocated 5.7 GiB; 10^5 took 15 s."""
    obj = empty("Swarm")
    count = 1_000_000
    frames = np.arange(count, dtype=np.float64) + 1.0
    key_channel(obj, "location", 0, frames, np.sin(frames * 1e-3))
    key_channel(obj, "location", 1, [1.0, float(count)], [0.0, 5.0])
    key_channel(obj, "location", 2, [1.0, float(count)], [0.0, 1.0])
    try:
        quick(lambda p: api.bake_path(obj, orientation="MINIMAL_TWIST", step=100.0, progress=p))
    except ValueError as error:
        assert "Swarm" in str(error) and any(n >= 1e4 for n in _numbers(str(error))), str(error)


def test_bank_smoothing_over_many_frames_is_refused_or_linear(scene):
    """Row 7: bank_smoothing=1e9 over 10^5 frames froze the UI for 70 s (quadratic: 100 s here).
    The smoothing's work is counted natively (test_limits.cpp); here the bake completes, finite."""
    obj = keyed_path("Rocket", frames=[1.0, 6000.0, 12000.0, 20000.0])
    try:
        quick(lambda p: api.bake_path(obj, orientation="TANGENT", bank=1.0, bank_smoothing=1e9, progress=p))
    except ValueError as error:
        assert "bank_smoothing" in str(error), str(error)


def test_modest_bank_smoothing_completes(scene):
    obj = keyed_path("Rocket", frames=[1.0, 300.0, 600.0, 1000.0])
    summary = quick(lambda p: api.bake_path(obj, orientation="TANGENT", bank=1.0, bank_smoothing=200.0, progress=p))
    assert summary.keys_written == 6 * len(summary.frames)


def test_progress_that_raises_leaves_everything_as_it_was(scene):
    """A progress callback that fails half way (an interrupted bake) writes nothing."""
    obj = keyed_path("Rocket")

    def progress(fraction):
        if fraction > 0.2:
            raise KeyboardInterrupt("stopped by the user")

    assert_refused(lambda: api.bake_path(obj, orientation="TANGENT", progress=progress), errors=(KeyboardInterrupt,))
