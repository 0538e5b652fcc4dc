"""Lazy package faces: a package lists its public names, each imported from its module on first use.

A face (a package's ``__init__.py``) declares ``__all__``, imports the same names under
``if TYPE_CHECKING:`` for type checkers, and installs the module-level ``__getattr__`` and
``__dir__`` made here from a table ``{module: names}``. ``import roombots.optimize`` then costs
next to nothing; ``from roombots.optimize import HybridPSO`` imports only the modules that
``HybridPSO`` needs. tests/layout checks that the three lists agree and that no face pulls in a
heavy dependency (scipy, cmaes, numba, dask/distributed, matplotlib).
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping
from typing import Any


def lazy_face(package: str, exports: Mapping[str, tuple[str, ...]]
              ) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for the face of ``package``.

    ``exports`` maps a module path relative to the package (``"hybrid.pso"``) to the public names
    it defines. A name is imported on first access and then kept in the package's namespace.
    """
    home = {name: f"{package}.{module}" for module, names in exports.items() for name in names}

    def __getattr__(name: str) -> Any:
        module = home.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module), name)
        setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(home))

    return __getattr__, __dir__
