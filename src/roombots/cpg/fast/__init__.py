"""The fast path of the CPG integrator: fixed-step RK4 of feedback-free networks, planned once
per batch and run in a numba kernel when numba is present (numpy otherwise).

:func:`roombots.cpg.integrate.simulate` chooses it when :func:`fast_path_applies`; it agrees
with the reference integrator to round-off (tests/cpg/test_fast.py). numba is imported only
when a kernel is first compiled (:mod:`roombots.cpg.fast.jit`).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.cpg.fast.jit import BACKENDS, Backend, have_numba, njit, use_numba
    from roombots.cpg.fast.path import fast_path_applies, integrate_fast
    from roombots.cpg.fast.plan import FastPlan, fast_plan
    from roombots.cpg.fast.terms import run_outputs

__all__ = [
    "BACKENDS",
    "Backend",
    "FastPlan",
    "fast_path_applies",
    "fast_plan",
    "have_numba",
    "integrate_fast",
    "njit",
    "run_outputs",
    "use_numba",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "jit": ("BACKENDS", "Backend", "have_numba", "njit", "use_numba"),
    "path": ("fast_path_applies", "integrate_fast"),
    "plan": ("FastPlan", "fast_plan"),
    "terms": ("run_outputs",),
})
