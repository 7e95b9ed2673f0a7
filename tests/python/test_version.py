"""The version lives in blender_manifest.toml; bl_info (legacy add-ons) and CMake follow it."""

import re
from pathlib import Path

import tomllib

import pathpace

ROOT = Path(__file__).resolve().parents[2]


def manifest_version():
    return tomllib.loads((ROOT / "blender_manifest.toml").read_text())["version"]


def test_bl_info_has_the_manifest_version():
    assert ".".join(map(str, pathpace.bl_info["version"])) == manifest_version()


def test_the_assembled_package_carries_the_same_manifest():
    assembled = Path(pathpace.__file__).resolve().parent / "blender_manifest.toml"
    assert tomllib.loads(assembled.read_text())["version"] == manifest_version()


def test_cmake_took_the_version_from_the_manifest():
    # The package's parent is the build tree, whose cache records the project version.
    cache = (Path(pathpace.__file__).resolve().parents[1] / "CMakeCache.txt").read_text()
    assert re.search(r"^CMAKE_PROJECT_VERSION:STATIC=(.*)$", cache, re.M).group(1) == manifest_version()
