"""Wrong types through the API (row 10, row 11): Objects or names are accepted, anything else is a
TypeError or ValueError naming what was passed, never an AttributeError, and nothing changes."""

import bpy
import numpy as np
import pytest
from conftest import HELIX, assert_refused, baked_fcurves, bezier_curve, empty, key_array, key_channel, keyed_path

from pathpace import api

ERRORS = (TypeError, ValueError)


def mesh():
    return bpy.data.meshes.new("Mesh")


@pytest.mark.parametrize(
    "extra,words",
    [
        (lambda: None, ["None"]),
        (lambda: mesh(), ["Mesh"]),
        (lambda: 42, ["42"]),
        (lambda: "NoSuchObject", ["NoSuchObject"]),
        (lambda: bpy.data.actions.new("Act"), ["Act"]),
    ],
    ids=["None", "mesh", "int", "missing-name", "action"],
)
def test_bake_paths_with_a_wrong_item_is_refused_before_anything_is_written(scene, extra, words):
    obj = keyed_path("Rocket")
    item = extra()
    assert_refused(lambda: api.bake_paths([obj, item]), errors=ERRORS, words=words, absent=["has no attribute"])


@pytest.mark.parametrize(
    "value,words",
    [(None, ["None"]), (42, ["42"]), ("NoSuchObject", ["NoSuchObject"])],
    ids=["None", "int", "missing-name"],
)
def test_bake_path_of_no_object_is_refused(scene, value, words):
    keyed_path("Rocket")
    assert_refused(lambda: api.bake_path(value), errors=ERRORS, words=words, absent=["has no attribute"])


def test_bake_path_of_a_mesh_datablock_is_refused(scene):
    data = mesh()
    assert_refused(lambda: api.bake_path(data), errors=ERRORS, words=["Mesh"], absent=["has no attribute"])


def test_an_object_name_is_accepted_like_the_object(scene):
    by_object, by_name = keyed_path("Rocket"), keyed_path("Booster")
    api.bake_path(by_object)
    api.bake_paths(["Booster"])
    for a, b in zip(baked_fcurves(by_object, "location"), baked_fcurves(by_name, "location"), strict=True):
        np.testing.assert_array_equal(key_array(a), key_array(b))


def test_a_bare_string_for_bake_paths_is_refused_or_means_that_object(scene):
    """bake_paths("Rocket") must not iterate the letters ("no object named 'R'")."""
    obj = keyed_path("Rocket")
    try:
        summaries = api.bake_paths("Rocket")
    except ERRORS as error:
        assert "'R'" not in str(error), str(error)
    else:
        assert len(summaries) == 1 and summaries[0].keys_written > 0 and baked_fcurves(obj, "location")


def test_curve_object_is_accepted_as_well_as_its_name(scene):
    """Row 11: curve=<Object> raised SystemError."""
    curve = bezier_curve("Track", HELIX)
    by_name, by_object = empty("ByName"), empty("ByObject")
    api.bake_path(by_name, source="CURVE", curve="Track", frame_start=1, frame_end=40)
    api.bake_path(by_object, source="CURVE", curve=curve, frame_start=1, frame_end=40)
    for a, b in zip(baked_fcurves(by_name, "location"), baked_fcurves(by_object, "location"), strict=True):
        np.testing.assert_array_equal(key_array(a), key_array(b))


@pytest.mark.parametrize(
    "make,words",
    [
        (lambda: 42, ["int"]),
        (lambda: mesh(), ["Mesh"]),
        (lambda: empty("NotACurve"), ["NotACurve"]),
        (lambda: "", ["curve"]),
    ],
    ids=["int", "mesh-data", "empty-object", "empty-name"],
)
def test_curve_that_is_not_a_curve_object_is_refused(scene, make, words):
    mover = empty("Mover")
    value = make()
    assert_refused(
        lambda: api.bake_path(mover, source="CURVE", curve=value, frame_start=1, frame_end=40),
        errors=ERRORS,
        words=words,
        absent=["exception set"],
    )


@pytest.mark.parametrize(
    "option,value",
    [
        ("frame_start", "1"),
        ("step", "1"),
        ("tension", [0.5]),
        ("bank", None),
        ("spline_index", "0"),
        ("alpha", complex(1, 1)),
        ("source", None),
        ("orientation", 3),
        ("forward_axis", "y"),
        ("new_action", "yes"),
    ],
)
def test_option_of_the_wrong_type_is_refused_naming_it(scene, option, value):
    obj = keyed_path("Rocket")
    bezier_curve("Track", HELIX)
    kwargs = {option: value}
    if option == "spline_index":
        kwargs.update(source="CURVE", curve="Track", frame_start=1, frame_end=40)
    assert_refused(lambda: api.bake_path(obj, **kwargs), errors=ERRORS, names=[option])


def test_progress_that_is_not_callable_is_refused(scene):
    obj = keyed_path("Rocket")
    assert_refused(lambda: api.bake_path(obj, progress=42), errors=ERRORS, words=["progress"])


@pytest.mark.parametrize(
    "extra,words",
    [(lambda fc: None, ["None"]), (lambda fc: "location", ["location"]), (lambda fc: fc.id_data, ["Dial"])],
    ids=["None", "string", "action"],
)
def test_interpolate_fcurves_with_a_wrong_item_is_refused_before_anything_is_written(scene, extra, words):
    obj = empty("Dial")
    fcurve = key_channel(obj, "location", 0, [1.0, 10.0, 20.0, 30.0], [0.0, 1.0, 0.0, 2.0])
    assert_refused(
        lambda: api.interpolate_fcurves([fcurve, extra(fcurve)], scope="ALL"),
        errors=ERRORS,
        words=words + ["F-curve"],
        absent=["has no attribute"],
    )


@pytest.mark.parametrize("value", [None, 42])
def test_interpolate_fcurves_of_no_list_is_refused(scene, value):
    assert_refused(lambda: api.interpolate_fcurves(value), errors=ERRORS, absent=["has no attribute"])


@pytest.mark.parametrize("option,value", [("step", "1"), ("tension", None), ("method", 1), ("end", None)])
def test_interpolate_option_of_the_wrong_type_is_refused_naming_it(scene, option, value):
    obj = empty("Dial")
    fcurve = key_channel(obj, "location", 0, [1.0, 10.0, 20.0, 30.0], [0.0, 1.0, 0.0, 2.0])
    kwargs = {"output": "BAKE", option: value} if option == "step" else {option: value}
    assert_refused(lambda: api.interpolate_fcurves([fcurve], scope="ALL", **kwargs), errors=ERRORS, names=[option])
