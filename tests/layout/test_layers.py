"""Import layering: every import runs downwards (CONTRIBUTING.md, docs/architecture.md).

Imports are read with ``ast`` from every module, at any depth: module top, inside functions and
under ``if TYPE_CHECKING:``. Rules:

1. Packages, bottom to top: :data:`LAYERS`. A module imports only its own package, packages of
   lower layers and the root modules (``roombots.errors``, ``roombots.fileformat``,
   ``roombots._lazy``, ``roombots`` itself); packages of one layer do not import each other.
   Root modules import only root modules.
2. Inside ``reconfig``, ``optimize`` and ``paper`` the sub-packages are layered the same way
   (:data:`SUB_LAYERS`; ``""`` is the modules directly in the package).
3. No module imports the face (``__init__``) of a package that contains it: faces sit on top.
4. CPG: the fast path is built on the model, and the model uses it through one door:
   :data:`CPG_FAST_ENTRY` (the reference integrator, which hands feedback-free networks to
   ``cpg.fast``) is the only model module that imports ``cpg.fast``, and ``cpg.fast`` imports no
   model module that leads back to that door (so the two never import each other in a cycle).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

import pytest

from ._source import Import, all_imports, is_package, parse_imports

LAYERS: tuple[tuple[str, ...], ...] = (
    ("lattice",), ("robot",), ("physics", "cpg"), ("sim",), ("optimize", "reconfig"),
    ("furniture", "assembly"), ("viz",), ("paper",), ("studio",), ("cli",),
)
"""Top-level packages, bottom to top; the packages of one layer are independent."""

SUB_LAYERS: dict[str, tuple[tuple[str, ...], ...]] = {
    "reconfig": (("grid",), ("planning",), ("agent",), ("run",)),
    "optimize": (("core",), ("hybrid", "baselines"), ("runs",)),
    "paper": (("",), ("demo",)),
}
"""Sub-packages bottom to top, per package."""

CPG_FAST = "roombots.cpg.fast"
CPG_FAST_ENTRY = frozenset({"roombots.cpg.integrate"})
"""The CPG model modules that may import the fast path."""


def _rank(table: tuple[tuple[str, ...], ...], name: str) -> int | None:
    return next((i for i, layer in enumerate(table) if name in layer), None)


def top(module: str) -> str | None:
    """The top-level package of a module (``None`` for a root module)."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and is_package(".".join(parts[:2])) else None


def sub(module: str) -> str:
    """The sub-package of a module inside its top-level package (``""``: directly in it)."""
    parts = module.split(".")
    return parts[2] if len(parts) > 2 and is_package(".".join(parts[:3])) else ""


def _in_fast(module: str) -> bool:
    return module == CPG_FAST or module.startswith(CPG_FAST + ".")


def _leading_to_fast_entry(imports: Iterable[Import]) -> set[str]:
    """CPG model modules from which cpg-internal imports lead to :data:`CPG_FAST_ENTRY`."""
    edges: dict[str, set[str]] = defaultdict(set)
    for imp in imports:
        if top(imp.importer) == "cpg" and top(imp.target) == "cpg":
            edges[imp.importer].add(imp.target)
    reach = set(CPG_FAST_ENTRY)
    grew = True
    while grew:
        grew = False
        for source, targets in edges.items():
            if source not in reach and not _in_fast(source) and targets & reach:
                reach.add(source)
                grew = True
    return reach | {"roombots.cpg"}


def _problem(imp: Import, fast_doors: set[str]) -> str | None:
    src, tgt = top(imp.importer), top(imp.target)
    if src is None:
        return None if tgt is None else "a root module imports only root modules"
    if tgt is None:
        return None
    if src != tgt:
        rs, rt = _rank(LAYERS, src), _rank(LAYERS, tgt)
        if rs is None or rt is None:
            return f"package {src if rs is None else tgt!r} is missing from LAYERS in tests/layout/test_layers.py"
        return None if rt < rs else f"{tgt} is not below {src} (LAYERS)"
    package = f"roombots.{src}"
    if is_package(imp.target) and imp.importer.startswith(imp.target + "."):
        return f"imports the face of its own package {imp.target} (faces sit on top)"
    if src in SUB_LAYERS and imp.importer != package:
        a, b = sub(imp.importer), sub(imp.target)
        if a != b:
            ra, rb = _rank(SUB_LAYERS[src], a), _rank(SUB_LAYERS[src], b)
            if ra is None or rb is None:
                missing = a if ra is None else b
                return f"sub-package {src}.{missing or '<top>'} is missing from SUB_LAYERS"
            if not rb < ra:
                return f"{src}.{b or '<top>'} is not below {src}.{a or '<top>'} (SUB_LAYERS)"
    if src == "cpg":
        if _in_fast(imp.target) and not _in_fast(imp.importer) and imp.importer not in CPG_FAST_ENTRY | {package}:
            return f"only {', '.join(sorted(CPG_FAST_ENTRY))} of the CPG model may import the fast path"
        if _in_fast(imp.importer) and not _in_fast(imp.target) and imp.target in fast_doors:
            return f"the fast path imports {imp.target}, which leads back to the fast path (a cycle)"
    return None


def layer_problems(imports: Iterable[Import]) -> list[str]:
    """One line per import that breaks a rule of this module's docstring."""
    imports = list(imports)
    doors = _leading_to_fast_entry(imports)
    return [f"{imp}: {why}" for imp in imports if (why := _problem(imp, doors)) is not None]


def test_no_import_runs_upwards() -> None:
    problems = layer_problems(all_imports())
    assert not problems, "upward imports:\n" + "\n".join(problems)


def test_every_package_is_in_the_layer_table() -> None:
    named = {p for layer in LAYERS for p in layer}
    found = {top(imp.importer) for imp in all_imports()} - {None}
    assert found <= named, f"add {sorted(found - named)} to LAYERS"


UPWARD = [
    ("roombots.lattice.fake", "def f():\n    from roombots.cli.main import main\n"),
    ("roombots.physics.fake", "from roombots.cpg import simulate\n"),
    ("roombots.sim.fake", "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
                          "    from roombots.viz.video import GaitVideo\n"),
    ("roombots.reconfig.grid.fake", "from roombots.reconfig.agent.agents import Controller\n"),
    ("roombots.reconfig.run.fake", "from roombots.reconfig import Strategy\n"),
    ("roombots.optimize.hybrid.fake", "from ..baselines.catcma import CatCMABaseline\n"),
    ("roombots.optimize.core.fake", "import roombots.optimize.runs.store\n"),
    ("roombots.paper.fake", "from roombots.paper.demo.run import run_demo\n"),
    ("roombots.cpg.fast.fake", "from roombots.cpg.runner import CpgRunner\n"),
    ("roombots.cpg.fake", "from roombots.cpg.fast.path import integrate_fast\n"),
    ("roombots.fake_root", "from roombots.robot.loader import load_robot\n"),
]


@pytest.mark.parametrize(("module", "source"), UPWARD, ids=[m for m, _ in UPWARD])
def test_a_synthetic_upward_import_is_caught(module: str, source: str) -> None:
    synthetic = parse_imports(module, source)
    assert synthetic, "the import was not parsed"
    problems = layer_problems([*all_imports(), *synthetic])
    assert any(p.startswith(f"{module} ") for p in problems), problems


DOWNWARD = [
    ("roombots.robot.fake", "from roombots.lattice.cells import Cell\n"),
    ("roombots.reconfig.agent.fake", "def f():\n    from roombots.reconfig.grid.ports import Site\n"),
    ("roombots.paper.demo.fake", "from ..table1 import INITIAL_SHIFTS\nfrom roombots.errors import RoombotsError\n"),
    ("roombots.cpg.fast.fake", "from roombots.cpg.network import Network\n"),
    ("roombots.cli.fake", "from roombots.paper.figure9 import figure9\n"),
]


@pytest.mark.parametrize(("module", "source"), DOWNWARD, ids=[m for m, _ in DOWNWARD])
def test_a_synthetic_downward_import_passes(module: str, source: str) -> None:
    synthetic = parse_imports(module, source)
    assert synthetic
    assert layer_problems([*all_imports(), *synthetic]) == layer_problems(all_imports())
