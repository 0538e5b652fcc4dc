"""A non-editable build ships every file of the source tree: modules and package data (built-in
robots, recipes, the cloud table, furniture goals, the studio bundle, whatever is added later),
and the installed copy finds its data.

The expected files are read from ``src/roombots`` (everything but ``__pycache__``), so a new
data file is covered as soon as it exists: it fails here until ``pyproject.toml`` ships it.
The build is ``pip wheel --no-deps`` of a clean copy of the project (never the working tree,
which other runs use); without an index to fetch the build backend from, setuptools' ``build_py``
(the step that picks a wheel's files) of the installed setuptools stands in for it.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from ._source import ROOT, SRC

PROJECT = SRC.parent


def source_files() -> set[str]:
    """Files of the package as the wheel should hold them (``roombots/...``)."""
    return {p.relative_to(SRC).as_posix() for p in ROOT.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc"}


def _copy_project(to: Path) -> Path:
    to.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(PROJECT / name, to / name)
    shutil.copytree(ROOT, to / "src" / "roombots", ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    return to


def built_files(tmp: Path) -> tuple[set[str], Path, str]:
    """The package files of a non-editable build, a folder holding the built package, and how it
    was built."""
    project = _copy_project(tmp / "project")
    wheels = tmp / "wheels"
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "--disable-pip-version-check",
                           "-w", str(wheels), str(project)], capture_output=True, text=True, timeout=300)
    site = tmp / "site"
    found = sorted(wheels.glob("roombots-*.whl")) if proc.returncode == 0 else []
    if found:
        with zipfile.ZipFile(found[0]) as wheel:
            wheel.extractall(site)
            names = {n for n in wheel.namelist() if n.startswith("roombots/") and not n.endswith("/")}
        return names, site, f"wheel {found[0].name}"
    build = subprocess.run([sys.executable, "-c", "import setuptools; setuptools.setup()", "-q", "build_py",
                            "--build-lib", str(site)], cwd=project, capture_output=True, text=True, timeout=300)
    assert build.returncode == 0, f"pip wheel:\n{proc.stderr}\nbuild_py:\n{build.stderr}"
    names = {p.relative_to(site).as_posix() for p in (site / "roombots").rglob("*") if p.is_file()}
    return names, site, "setuptools build_py (no index for pip's isolated build)"


@pytest.fixture(scope="module")
def build(tmp_path_factory: pytest.TempPathFactory) -> tuple[set[str], Path, str]:
    return built_files(tmp_path_factory.mktemp("build"))


def test_every_source_file_is_in_the_build(build: tuple[set[str], Path, str]) -> None:
    names, _, how = build
    expected = source_files()
    assert {"roombots/robot/builtins/PER.yaml", "roombots/reconfig/recipes/cube.yaml"} <= expected
    assert any(n.startswith("roombots/reconfig/grid/data/clouds-") for n in expected)
    missing = sorted(expected - names)
    assert not missing, f"{how} lacks (add them to [tool.setuptools.package-data]): {missing}"


def test_the_installed_copy_finds_its_data(build: tuple[set[str], Path, str], tmp_path: Path) -> None:
    """Built-in robots, shipped recipes and the packaged cloud table, read from the built copy
    (first on the path, ahead of the editable source tree)."""
    _, site, how = build
    probe = """
import sys
from pathlib import Path
import roombots
assert Path(roombots.__file__).is_relative_to(sys.argv[1]), roombots.__file__
from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.recipe import load_recipe, shipped_recipes
from roombots.robot.loader import builtin_names, load_robot
robots = [load_robot(name).name for name in builtin_names()]
recipes = [load_recipe(name).name for name in shipped_recipes()]
table = CloudTable(cache_dir=Path(sys.argv[2]))
assert table.packaged_path.is_file() and len(table) > 0, table.packaged_path
print(len(robots), len(recipes), len(table))
"""
    env = {**os.environ, "PYTHONPATH": str(site)}
    proc = subprocess.run([sys.executable, "-c", probe, str(site), str(tmp_path)], capture_output=True, text=True,
                          timeout=120, env=env)
    assert proc.returncode == 0, f"{how}:\n{proc.stderr}"
    robots, recipes, entries = (int(v) for v in proc.stdout.split())
    assert robots == len(list((ROOT / "robot" / "builtins").glob("*.yaml")))
    assert recipes == len(list((ROOT / "reconfig" / "recipes").glob("*.yaml")))
    assert entries > 0
