"""Runs a headless Blender suite (tests/blender/test_*.py, or ``--suite DIR``) inside one Blender.

Works both ways Blender runs here:
  blender -b --factory-startup --python-exit-code 1 --python tests/blender/run_suite.py -- --package DIR
  .venv-bpy-4.5/bin/python tests/blender/run_suite.py --package DIR        (the bpy module)

It installs the add-on as a user would: the package folder copied into a throwaway user
scripts folder's addons/, then ``addon_utils.enable``. Extra arguments go to pytest.
"""

import argparse
import os
import sys
from pathlib import Path

import bpy  # noqa: F401  (first: inside the bpy module this starts Blender)

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "tools"))
from blender_install import install_addon  # noqa: E402


def arguments():
    argv = sys.argv[sys.argv.index("--") + 1 :] if "--" in sys.argv else sys.argv[1:]
    parser = argparse.ArgumentParser()
    parser.add_argument("--package", required=True, help="the assembled pathpace/ package folder")
    parser.add_argument("--suite", default=str(HERE), help="the suite folder to run (default: tests/blender)")
    return parser.parse_known_args(argv)


def main():
    options, pytest_args = arguments()
    import pytest

    suite = Path(options.suite).resolve()
    binary = bpy.app.binary_path.endswith("blender") and "site-packages" not in bpy.app.binary_path
    print(
        f"=== PathPace {suite.name} suite on Blender {bpy.app.version_string} "
        f"(Python {sys.version.split()[0]}, {'binary' if binary else 'bpy module'}) ===",
        flush=True,
    )
    install_addon(Path(options.package).resolve())

    class Counts:
        def __init__(self):
            self.passed = self.failed = self.skipped = 0

        def pytest_runtest_logreport(self, report):
            if report.when == "call" or report.outcome != "passed":
                if report.passed and report.when == "call":
                    self.passed += 1
                elif report.failed:
                    self.failed += 1
                elif report.skipped:
                    self.skipped += 1

    counts = Counts()
    code = pytest.main(["-q", "-p", "no:cacheprovider", str(suite), *pytest_args], plugins=[counts])
    print(
        f"=== Blender {bpy.app.version_string} ({suite.name}): {counts.passed} passed, {counts.failed} failed, "
        f"{counts.skipped} skipped (pytest exit code {int(code)}) ===",
        flush=True,
    )
    sys.stdout.flush()
    # Inside the Blender binary, sys.exit from a --python script is caught; os._exit is final.
    os._exit(int(code))


if __name__ == "__main__":
    main()
