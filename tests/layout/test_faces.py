"""Package faces: every package has an ``__init__`` with a docstring and ``__all__``; faces are
light; other packages import only public names, from the face or from the defining module; one
place sets ``MUJOCO_GL``."""

from __future__ import annotations

import ast
import importlib
import json
import subprocess
import sys
from collections.abc import Callable
from dataclasses import dataclass

from ._source import (
    SRC,
    Import,
    all_imports,
    face_exports,
    home_package,
    is_module,
    is_package,
    module_exports,
    modules,
    packages,
)
from ._source import top_level_names as defined

HEAVY = ("scipy", "cmaes", "numba", "dask", "distributed", "matplotlib")
"""What importing a face must not import (seconds each; scipy.stats alone about 1 s)."""

FACES = packages()


def _face_source(package: str) -> str:
    return (SRC / package.replace(".", "/") / "__init__.py").read_text()


def test_every_package_has_a_face_with_a_docstring_and_all() -> None:
    problems = []
    for package in FACES:
        path = SRC / package.replace(".", "/") / "__init__.py"
        if not path.is_file():
            problems.append(f"{package}: no __init__.py")
            continue
        doc = ast.get_docstring(ast.parse(path.read_text())) or ""
        if len(doc.split()) < 8:
            problems.append(f"{package}: the docstring should say what the package is for, got {doc!r}")
        if face_exports(package) is None:
            problems.append(f"{package}: no literal __all__")
    assert not problems, "\n".join(problems)


def _lazy_table(package: str) -> dict[str, set[str]] | None:
    """The ``{module: names}`` table given to ``lazy_face`` (absolute module names)."""
    for node in ast.walk(ast.parse(_face_source(package))):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "lazy_face":
            table = ast.literal_eval(node.args[1])
            return {f"{package}.{module}": set(names) for module, names in table.items()}
    return None


def _type_checking_imports(package: str) -> dict[str, set[str]]:
    found: dict[str, set[str]] = {}
    for node in ast.parse(_face_source(package)).body:
        if isinstance(node, ast.If) and getattr(node.test, "id", None) == "TYPE_CHECKING":
            for stmt in node.body:
                if isinstance(stmt, ast.ImportFrom) and stmt.module:
                    found.setdefault(stmt.module, set()).update(a.name for a in stmt.names)
    return found


def _eager_names(package: str) -> set[str]:
    """Names the face imports directly from its own modules (re-exports of light modules) or
    defines itself (``__version__``)."""
    imported = {a.asname or a.name for node in ast.parse(_face_source(package)).body
                if isinstance(node, ast.ImportFrom) and (node.module or "").startswith(package + ".")
                for a in node.names}
    return imported | (defined(package) - {"__all__", "__getattr__", "__dir__"})


def test_faces_agree_with_all_and_the_type_checking_imports() -> None:
    """``__all__`` = the lazy table's names + the directly imported ones; type checkers see the
    lazy names through ``if TYPE_CHECKING:`` imports of the very same modules."""
    problems = []
    for package in FACES:
        table = _lazy_table(package) or {}
        lazy = set().union(*table.values()) if table else set()
        exported = set(face_exports(package) or [])
        if lazy | _eager_names(package) != exported:
            problems.append(f"{package}: __all__ and the face's imports differ by "
                            f"{sorted((lazy | _eager_names(package)) ^ exported)}")
        if _type_checking_imports(package) != table:
            problems.append(f"{package}: the TYPE_CHECKING imports differ from the lazy table")
    assert not problems, "\n".join(problems)


def test_no_lazy_name_shadows_a_submodule() -> None:
    """Importing ``pkg.name`` binds the sub-module as attribute ``name`` of ``pkg``; a lazily
    exported ``name`` would then be the module, so such names must be imported directly."""
    clashes = [f"{package}.{name}" for package in FACES for names in (_lazy_table(package) or {}).values()
               for name in names if is_module(f"{package}.{name}")]
    assert not clashes, clashes


def test_every_exported_name_resolves_to_its_defining_module() -> None:
    problems = []
    for package in FACES:
        face = importlib.import_module(package)
        table = _lazy_table(package) or {}
        for name in face_exports(package) or []:
            try:
                value = getattr(face, name)
            except AttributeError as exc:
                problems.append(f"{package}.{name}: {exc}")
                continue
            home = next((m for m, names in table.items() if name in names), None)
            if home is not None and getattr(importlib.import_module(home), name) is not value:
                problems.append(f"{package}.{name}: not the object of {home}")
        if not set(face_exports(package) or []) <= set(dir(face)):
            problems.append(f"{package}: dir() misses exported names")
    assert not problems, "\n".join(problems)


def test_faces_import_no_heavy_dependency() -> None:
    """All faces in one fresh interpreter (imports only add modules, so a clean total means every
    face is clean); on failure, each face alone names the culprit."""
    probe = ("import importlib, json, sys\n"
             "for name in sys.argv[2:]: importlib.import_module(name)\n"
             "heavy = json.loads(sys.argv[1])\n"
             "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules} & set(heavy))))\n")

    def heavy_after(*faces: str) -> list[str]:
        proc = subprocess.run([sys.executable, "-c", probe, json.dumps(HEAVY), *faces],
                              capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stderr
        return list(json.loads(proc.stdout))

    if heavy_after(*FACES):
        culprits = {face: found for face in FACES if (found := heavy_after(face))}
        raise AssertionError(f"faces that import heavy modules: {culprits}")


def _defining_package(imp: Import) -> str:
    """The package whose face must list a name imported by ``imp``."""
    return imp.target if is_package(imp.target) else home_package(imp.target)


def _crosses(imp: Import) -> bool:
    """Whether ``imp`` reaches into another package or sub-package (a face re-exporting from its
    own sub-packages crosses too: it may re-export only their public names)."""
    return _defining_package(imp) != home_package(imp.importer)


@dataclass(frozen=True, kw_only=True)
class Tree:
    """What the public-name rule reads about the tree (replaceable in the self-test)."""

    face_all: Callable[[str], list[str]]
    """``__all__`` of a package's face."""
    module_all: Callable[[str], list[str]]
    """``__all__`` of a module itself (its explicit exports, re-exports included)."""
    defines: Callable[[str], set[str]]
    """Names a module defines itself."""
    exists: Callable[[str], bool]


REAL = Tree(face_all=lambda p: face_exports(p) or [],
            module_all=lambda m: (module_exports(modules()[m]) or []) if m in modules() else [],
            defines=defined, exists=is_module)


def public_name_problems(imports: list[Import], tree: Tree = REAL) -> list[str]:
    """Names taken across a package boundary that are not public, or not taken from where they are.

    Public: listed in ``__all__`` of the face of the package, or in ``__all__`` of the module they
    are imported from (a module's own exports, for names two modules of one package share), or a
    module's namesake (``roombots.sim.random_gaits.random_gaits``: a lazy face cannot export it,
    Python binds the sub-module over that name); never an ``_underscore`` name. Taken from: the
    face, the defining module, or a module whose own ``__all__`` re-exports the name."""
    problems = []
    for imp in imports:
        if imp.name is None or not _crosses(imp) or imp.target == "roombots":
            continue
        package = _defining_package(imp)
        if package == "roombots":  # root modules: errors, fileformat, _lazy
            continue
        if not tree.exists(imp.target):
            problems.append(f"{imp}: no such module")
            continue
        if imp.name.startswith("_"):
            problems.append(f"{imp}: a private name")
            continue
        own = tree.module_all(imp.target)
        if imp.name == imp.target.rsplit(".", 1)[1] and imp.name in tree.defines(imp.target):
            continue
        if imp.name not in tree.face_all(package) and imp.name not in own:
            problems.append(f"{imp}: not in __all__ of {package} (nor of {imp.target})")
        elif imp.target != package and imp.name not in tree.defines(imp.target) and imp.name not in own:
            problems.append(f"{imp}: {imp.target} only re-imports it; import it from where it is defined "
                            f"or from {package}")
    return problems


def test_other_packages_import_only_public_names() -> None:
    problems = public_name_problems(list(all_imports()))
    assert not problems, "\n".join(problems)


def test_a_private_unlisted_or_reimported_name_is_caught() -> None:
    fake = Tree(face_all=lambda p: {"roombots.cpg": ["Network", "simulate"]}.get(p, []),
                module_all=lambda m: {"roombots.cpg.runner": ["CpgRunner", "simulate"]}.get(m, []),
                defines=lambda m: {"roombots.cpg.network": {"Network", "_hidden"}, "roombots.cpg.runner": {"CpgRunner"},
                                   "roombots.cpg.integrate": {"simulate", "rates"},
                                   "roombots.sim.random_gaits": {"random_gaits", "R_MAX_RAD"}}.get(m, set()),
                exists=lambda m: True)

    def problems(target: str, name: str) -> list[str]:
        imp = Import(importer="roombots.paper.fake", target=target, name=name, line=1)
        return public_name_problems([imp], fake)

    assert problems("roombots.cpg.network", "_hidden")  # private
    assert problems("roombots.cpg.integrate", "rates")  # defined there, listed nowhere
    assert problems("roombots.cpg.runner", "Network")  # public, but runner only re-imports it
    assert problems("roombots.sim.random_gaits", "R_MAX_RAD")
    assert not problems("roombots.cpg.network", "Network") and not problems("roombots.cpg", "Network")
    assert not problems("roombots.cpg.runner", "CpgRunner")  # in the module's own __all__
    assert not problems("roombots.cpg.runner", "simulate")  # an explicit re-export (runner's __all__)
    assert not problems("roombots.sim.random_gaits", "random_gaits")  # the module's namesake
    inside = Import(importer="roombots.cpg.runner", target="roombots.cpg.integrate", name="rates", line=1)
    assert not public_name_problems([inside], fake)  # within one package anything goes


def _sets_mujoco_gl(tree: ast.AST) -> bool:
    """``os.environ.setdefault("MUJOCO_GL", ...)``, ``os.environ["MUJOCO_GL"] = ...`` or ``os.putenv``."""
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and getattr(node.func, "attr", None) in ("setdefault", "putenv", "update")
                and any(isinstance(a, ast.Constant) and a.value == "MUJOCO_GL" for a in node.args)):
            return True
        if isinstance(node, (ast.Assign, ast.AugAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any(isinstance(t, ast.Subscript) and isinstance(t.slice, ast.Constant) and t.slice.value == "MUJOCO_GL"
                   for t in targets):
                return True
    return False


def test_mujoco_gl_is_set_in_one_place() -> None:
    setters = sorted(name for name, path in modules().items() if _sets_mujoco_gl(ast.parse(path.read_text())))
    assert setters == ["roombots"], setters
    assert _sets_mujoco_gl(ast.parse('import os\nos.environ["MUJOCO_GL"] = "egl"\n'))
