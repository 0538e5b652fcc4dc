"""The source tree as the layout tests see it: modules, packages, and every import parsed with ``ast``.

Nothing here imports the package: the tests read the files, so they also see imports inside
functions and under ``if TYPE_CHECKING:``.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from functools import cache
from pathlib import Path

SRC = Path(__file__).resolve().parents[2] / "src"
"""The folder that holds the ``roombots`` package."""
ROOT = SRC / "roombots"


@dataclass(frozen=True, kw_only=True)
class Import:
    """One imported module, or one name imported from a module."""

    importer: str
    """Dotted name of the importing module (a package's face is the package's name)."""
    target: str
    """Dotted name of the module imported from (a sub-module when the imported name is one)."""
    name: str | None
    """The imported name; ``None`` for ``import a.b`` and for a sub-module imported by name."""
    line: int

    def __str__(self) -> str:
        what = f"{self.target}.{self.name}" if self.name else self.target
        return f"{self.importer} (line {self.line}) imports {what}"


def module_name(path: Path) -> str:
    """``src/roombots/a/b.py`` -> ``roombots.a.b``; ``src/roombots/a/__init__.py`` -> ``roombots.a``."""
    parts = list(path.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def is_package(name: str) -> bool:
    """Whether ``name`` is a package of the tree: a folder of Python modules (with or without a
    face), not a data folder, and not shadowed by a module of the same name."""
    folder = SRC / name.replace(".", "/")
    if not folder.is_dir() or folder.with_suffix(".py").is_file():
        return False
    return any(folder.glob("*.py"))


def is_module(name: str) -> bool:
    """Whether ``name`` is a module or a package of the tree."""
    return is_package(name) or (SRC / (name.replace(".", "/") + ".py")).is_file()


@cache
def modules() -> dict[str, Path]:
    """Every module of the package, by dotted name."""
    return {module_name(p): p for p in sorted(ROOT.rglob("*.py")) if "__pycache__" not in p.parts}


def packages() -> list[str]:
    """Every folder of the package that holds Python modules."""
    return sorted({module_name(p.parent / "__init__.py") for p in modules().values()})


def _resolve(importer: str, is_face: bool, node: ast.ImportFrom) -> str:
    """The absolute module of ``from ... import``, relative imports included."""
    if node.level == 0:
        return node.module or ""
    base = importer.split(".")
    base = base if is_face else base[:-1]  # a face's package is itself
    if node.level > 1:
        base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def parse_imports(importer: str, source: str, *, is_face: bool = False) -> list[Import]:
    """Every ``roombots`` import in ``source`` (module ``importer``), at any depth of the code."""
    found: list[Import] = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [Import(importer=importer, target=a.name, name=None, line=node.lineno)
                      for a in node.names if a.name == "roombots" or a.name.startswith("roombots.")]
        elif isinstance(node, ast.ImportFrom):
            base = _resolve(importer, is_face, node)
            if base != "roombots" and not base.startswith("roombots."):
                continue
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                if is_module(sub):
                    found.append(Import(importer=importer, target=sub, name=None, line=node.lineno))
                else:
                    found.append(Import(importer=importer, target=base, name=alias.name, line=node.lineno))
    return found


@cache
def all_imports() -> tuple[Import, ...]:
    """The imports of every module of the package."""
    out: list[Import] = []
    for name, path in modules().items():
        out += parse_imports(name, path.read_text(), is_face=path.name == "__init__.py")
    return tuple(out)


def face_exports(package: str) -> list[str] | None:
    """The literal ``__all__`` of a package's face (``None``: no face or no literal ``__all__``)."""
    return module_exports(SRC / package.replace(".", "/") / "__init__.py")


def module_exports(path: Path) -> list[str] | None:
    """The literal ``__all__`` of a module file (``None``: no file or no literal ``__all__``)."""
    if not path.is_file():
        return None
    for node in ast.parse(path.read_text()).body:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(
            node, ast.AnnAssign) and node.value is not None else []
        if any(isinstance(t, ast.Name) and t.id == "__all__" for t in targets):
            value = ast.literal_eval(node.value)  # type: ignore[union-attr, arg-type]
            return [str(v) for v in value]
    return None


def top_level_names(module: str) -> set[str]:
    """Names a module defines itself (functions, classes, assignments), at top level or under a
    top-level ``if``/``try``; imported names are not among them."""
    path = modules()[module]
    names: set[str] = set()

    def visit(body: list[ast.stmt]) -> None:
        for node in body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                names.add(node.name)
            elif isinstance(node, ast.Assign):
                for target in node.targets:
                    names.update(n.id for n in ast.walk(target) if isinstance(n, ast.Name))
            elif isinstance(node, (ast.AnnAssign, ast.AugAssign)) and isinstance(node.target, ast.Name):
                names.add(node.target.id)
            elif isinstance(node, ast.If):
                visit(node.body)
                visit(node.orelse)
            elif isinstance(node, ast.Try):
                visit(node.body)
                for handler in node.handlers:
                    visit(handler.body)
                visit(node.orelse)

    visit(ast.parse(path.read_text()).body)
    return names


def home_package(module: str) -> str:
    """The package a module belongs to: the package itself for a face, else its parent."""
    path = modules().get(module)
    if path is not None and path.name == "__init__.py":
        return module
    return module.rsplit(".", 1)[0]
