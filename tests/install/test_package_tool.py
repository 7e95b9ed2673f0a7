"""tools/package names a missing Blender Python and fails before building anything when 3.11 or
3.13 is missing (a missing 3.10 only warns)."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def run_without_pythons(tmp_path, **extra):
    """tools/package with no pyenv and only /usr/bin:/bin on PATH (no python3.13 there)."""
    if shutil.which("python3.13", path="/usr/bin:/bin"):
        pytest.skip("this system has a python3.13 in /usr/bin")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PATHPACE_", "PYENV"))}
    env.update(
        PATH="/usr/bin:/bin", PATHPACE_PACKAGE_BUILD=str(tmp_path / "work"), PATHPACE_DIST=str(tmp_path / "dist")
    )
    env.update(extra)
    return subprocess.run([str(ROOT / "tools" / "package")], env=env, capture_output=True, text=True, timeout=120)


def test_a_missing_3_13_is_named_and_fails_before_any_build(tmp_path):
    result = run_without_pythons(tmp_path)
    assert result.returncode != 0
    assert "CPython 3.13 (with headers) not found; it is required" in result.stderr
    assert "missing required CPython: 3.13" in result.stderr
    assert not (tmp_path / "work").exists() and not (tmp_path / "dist").exists()


def test_a_missing_3_11_is_named_too(tmp_path):
    result = run_without_pythons(tmp_path, PATHPACE_PYTHON_3_11="/nonexistent/python3.11")
    if "CPython 3.11" not in result.stderr:
        pytest.skip("/usr/bin has a CPython 3.11 with headers, so 3.11 is not missing here")
    assert result.returncode != 0
    assert "missing required CPython: 3.11" in result.stderr
