"""tools/build and tools/test on a throwaway project: a compile error must fail the build and stop
tools/test before any test runs (regression: the build's status used to be lost in a pipe)."""

import os
import shutil
import stat
import subprocess
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[2] / "tools"

CMAKELISTS = """cmake_minimum_required(VERSION 3.18)
project(scratch LANGUAGES CXX)
add_executable(scratch main.cpp)
"""


def _executable(path, text):
    path.write_text(text)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)


@pytest.fixture
def project(tmp_path):
    """A CMake project with PathPace's tools/build and tools/test; tools/deps, package, sanitize
    and fuzz do nothing and ctest only records that it ran."""
    (tmp_path / "tools").mkdir()
    for name in ("build", "test"):
        shutil.copy(TOOLS / name, tmp_path / "tools" / name)
    for stage in ("deps", "package", "sanitize", "fuzz"):  # the stages around the build and ctest
        _executable(tmp_path / "tools" / stage, "#!/bin/sh\nexit 0\n")
    (tmp_path / "CMakeLists.txt").write_text(CMAKELISTS)
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    _executable(bin_dir / "ctest", f"#!/bin/sh\ntouch {tmp_path}/ctest-ran\nexit 0\n")
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}", PATHPACE_BUILD_PYTHON="/bin/true")
    return tmp_path, env


def run(project, script):
    root, env = project
    return subprocess.run(
        [str(root / "tools" / script)], cwd=root, env=env, capture_output=True, text=True, timeout=300
    )


def test_a_compile_error_fails_the_build_and_stops_the_tests(project):
    root, _ = project
    (root / "main.cpp").write_text("int main() { return 0 }\n")  # missing semicolon
    build = run(project, "build")
    assert build.returncode != 0
    assert "error" in build.stdout + build.stderr
    test = run(project, "test")
    assert test.returncode != 0
    assert not (root / "ctest-ran").exists()


def test_a_good_build_succeeds_and_the_tests_run(project):
    root, _ = project
    (root / "main.cpp").write_text("int main() { return 0; }\n")
    build = run(project, "build")
    assert build.returncode == 0, build.stderr
    assert "%]" not in build.stdout  # progress lines are filtered out
    assert run(project, "test").returncode == 0
    assert (root / "ctest-ran").exists()
