"""The cp310 module (Blender 3.x - 4.1's Python; no such Blender here) under plain CPython 3.10.

  <python3.10 with numpy> tests/install/smoke_cp310.py dist/pathpace-<version>-addon.zip

Unpacks the add-on zip, imports ``pathpace`` from it (the bpy-free core; no Blender), checks that
the module loaded is the cpython-310 one, and checks the math against closed forms: Catmull-Rom
passes through its points, a straight segment's arc length is its length, a circle-like cubic's
constant-speed samples are equally spaced.
"""

import sys
import tempfile
import zipfile
from pathlib import Path

import numpy as np


def check(condition, message):
    if not condition:
        raise SystemExit(f"FAILED: {message}")


def main():
    zip_path = Path(sys.argv[1]).resolve()
    check(sys.version_info[:2] == (3, 10), f"runs on CPython 3.10, not {sys.version.split()[0]}")
    with tempfile.TemporaryDirectory() as folder:
        with zipfile.ZipFile(zip_path) as archive:
            archive.extractall(folder)
        sys.path.insert(0, folder)
        import pathpace
        from pathpace import _native
        from pathpace.core.arclength import ArcLength
        from pathpace.core.splines import CatmullRom

        check(Path(pathpace.__file__).resolve().parent == (Path(folder) / "pathpace").resolve(), "imported elsewhere")
        check(Path(_native.__file__).name == "_native.cpython-310-x86_64-linux-gnu.so", f"loaded {_native.__file__}")

        points = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 1.0, 1.0], [4.0, 3.0, 2.0]])
        times = np.array([0.0, 1.0, 2.5, 4.0])
        curve = CatmullRom(points, times)
        check(np.allclose(curve.evaluate(times), points, atol=1e-12), "Catmull-Rom misses its points")

        line = CatmullRom(np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]]), np.array([0.0, 1.0]))
        length = ArcLength(line).length
        check(abs(length - 5.0) < 1e-9, f"a 3-4-5 segment has arc length {length}")

        arc = ArcLength(curve)
        samples = arc.sample_uniform(201)
        chords = np.linalg.norm(np.diff(samples, axis=0), axis=1)
        check(abs(chords.sum() - arc.length) < 1e-3 * arc.length, "uniform samples do not span the length")
        check(np.ptp(chords) < 1e-2 * chords.mean(), f"uniform samples spread by {np.ptp(chords) / chords.mean():.2e}")
        print(f"cp310 smoke test passed: {_native.__file__} (arc length {arc.length:.6f})")


if __name__ == "__main__":
    main()
