"""The committed typed stub addon/_native.pyi must describe the built module: regenerate it with
pybind11-stubgen and compare (tools/stubs rewrites it)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

import pathpace

REPO = Path(__file__).resolve().parents[2]


def test_stub_is_in_step_with_the_module(tmp_path):
    stubgen = Path(sys.executable).with_name("pybind11-stubgen")
    if not stubgen.exists():
        pytest.fail(f"pybind11-stubgen is not installed next to {sys.executable} (tools/deps installs it)")
    package_parent = str(Path(pathpace.__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONPATH=package_parent)
    subprocess.run(
        [str(stubgen), "pathpace._native", "-o", str(tmp_path), "--numpy-array-use-type-var"],
        check=True,
        env=env,
        capture_output=True,
    )
    generated = (tmp_path / "pathpace" / "_native.pyi").read_text()
    committed = (REPO / "addon" / "_native.pyi").read_text()
    assert generated == committed, "addon/_native.pyi is out of step with the module: run tools/stubs"
