"""What tools/package puts into dist/: exactly the add-on, every ABI's module, one version.

python -m pytest tests/install/test_package_contents.py   (PATHPACE_DIST: default dist/)
"""

import os
import re
import subprocess
import zipfile
from pathlib import Path

import pytest
import tomllib

ROOT = Path(__file__).resolve().parents[2]
DIST = Path(os.environ.get("PATHPACE_DIST", ROOT / "dist"))
VERSION = tomllib.loads((ROOT / "blender_manifest.toml").read_text())["version"]
ADDON_ZIP = DIST / f"pathpace-{VERSION}-addon.zip"
EXTENSION_ZIP = DIST / f"pathpace-{VERSION}-linux-x64.zip"
SOURCES = sorted(
    p.relative_to(ROOT / "addon").as_posix() for p in (ROOT / "addon").rglob("*.py") if "__pycache__" not in p.parts
)


def names(zip_path):
    if not zip_path.is_file():
        pytest.skip(f"{zip_path} is not built (tools/package)")
    with zipfile.ZipFile(zip_path) as archive:
        return sorted(archive.namelist())


def modules(entries):
    return sorted(re.sub(r".*/", "", n) for n in entries if n.endswith(".so"))


def test_the_addon_zip_is_one_pathpace_folder_with_every_abi():
    entries = names(ADDON_ZIP)
    assert {n.split("/")[0] for n in entries} == {"pathpace"}
    assert modules(entries) == [f"_native.cpython-3{m}-x86_64-linux-gnu.so" for m in (10, 11, 13)]
    python = sorted(n.removeprefix("pathpace/") for n in entries if n.endswith(".py"))
    assert python == SOURCES
    assert len(entries) == len(SOURCES) + 3  # nothing else: no stubs, caches, tests, build files


def test_the_extension_holds_the_manifest_the_sources_and_the_4_2_abis():
    entries = names(EXTENSION_ZIP)
    assert modules(entries) == [f"_native.cpython-3{m}-x86_64-linux-gnu.so" for m in (11, 13)]
    assert sorted(n for n in entries if n.endswith(".py")) == SOURCES
    assert len(entries) == len(SOURCES) + 3
    with zipfile.ZipFile(EXTENSION_ZIP) as archive:
        manifest = tomllib.loads(archive.read("blender_manifest.toml").decode())
    assert manifest["version"] == VERSION
    assert manifest["platforms"] == ["linux-x64"]


def test_the_extension_passes_blenders_validate():
    names(EXTENSION_ZIP)
    tools = sorted(
        ROOT.glob(".venv-bpy-5.0/lib/python3.*/site-packages/bpy/5.0/scripts/addons_core/bl_pkg/cli/blender_ext.py")
    )
    if not tools:
        pytest.skip("no bpy 5.0 venv (tools/deps)")
    result = subprocess.run([str(ROOT / ".venv-bpy-5.0/bin/python"), str(tools[0]), "validate", str(EXTENSION_ZIP)],
                            capture_output=True, text=True)  # fmt: skip
    assert result.returncode == 0, result.stdout + result.stderr
