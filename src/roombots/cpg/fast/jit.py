"""Optional compiled kernels (numba): the backend choice of the fast paths.

``numba`` is a core dependency, but every compiled kernel has a numpy reference implementation
that is used when numba cannot be imported (``backend="auto"``) or on request
(``backend="numpy"``). numba is imported on the first kernel call, not with the package (it
takes about 0.35 s). Kernels are compiled with ``cache=True``: the first call of a fresh install
compiles (seconds) and writes the machine code to ``__pycache__``; later processes load it.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from types import ModuleType
from typing import Any, Literal, TypeVar, cast

Backend = Literal["auto", "numba", "numpy"]
"""``"numba"``: the compiled kernel; ``"numpy"``: the numpy reference; ``"auto"``: numba if importable."""
BACKENDS: tuple[str, ...] = ("auto", "numba", "numpy")

F = TypeVar("F", bound=Callable[..., Any])


@functools.cache
def numba_module() -> ModuleType | None:
    """The numba module, or None when it cannot be imported (imported once, on first use)."""
    try:
        import numba
    except ImportError:  # pragma: no cover - numba is a dependency; the numpy path is the fallback
        return None
    return numba


def have_numba() -> bool:
    """Whether numba can be imported."""
    return numba_module() is not None


def njit(func: F) -> F:
    """``func`` as ``numba.njit(cache=True)`` compiles it, on its first call (``func`` itself,
    uncompiled, when numba is not importable)."""
    compiled: list[Callable[..., Any]] = []

    @functools.wraps(func)
    def call(*args: Any) -> Any:
        if not compiled:
            nb = numba_module()
            compiled.append(func if nb is None else nb.njit(cache=True)(func))
        return compiled[0](*args)

    return cast(F, call)


def use_numba(backend: Backend) -> bool:
    """True when ``backend`` selects the compiled kernel (``"auto"`` falls back to numpy)."""
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r} (expected one of {BACKENDS})")
    if backend == "numba" and not have_numba():
        raise RuntimeError("backend 'numba' requested but numba cannot be imported")
    return backend == "numba" or (backend == "auto" and have_numba())
