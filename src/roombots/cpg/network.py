"""A batch of CPG networks: same oscillators and topology, parameters per batch member."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import IntEnum
from functools import cached_property
from typing import Literal

import numpy as np
import numpy.typing as npt

from roombots.cpg.arrays import FloatArray, IntArray, frozen, frozen_int

ModulatedParam = Literal["nu_hz", "R", "X"]
MODULATED_PARAMS: tuple[ModulatedParam, ...] = ("nu_hz", "R", "X")


class Mode(IntEnum):
    """Output filter of an oscillator (paper eq. 5)."""

    OSCILLATION = 0
    ROTATION = 1
    LOCKED = 2

    @property
    def label(self) -> str:
        """The lower-case name used in files: ``oscillation``, ``rotation``, ``locked``."""
        return self.name.lower()

    @classmethod
    def from_label(cls, label: str) -> Mode:
        """The mode called ``label`` (``ValueError`` if none is)."""
        for mode in cls:
            if mode.label == label:
                return mode
        raise ValueError(f"unknown mode {label!r} (expected oscillation, rotation or locked)")


@dataclass(frozen=True, kw_only=True)
class Modulation:
    """Hold one parameter of one oscillator at ``value`` while ``t0 <= t < t1``.

    Applies to every batch member. When several modulations cover the same parameter at the
    same time, the last one listed wins.
    """

    t0: float
    """Start time, s (inclusive)."""
    t1: float
    """End time, s (exclusive); ``t1 > t0``."""
    oscillator: str
    """Name of the modulated oscillator."""
    param: ModulatedParam
    """``nu_hz`` (Hz), ``R`` (rad) or ``X`` (rad)."""
    value: float
    """The held value, in the unit of ``param``."""

    def __post_init__(self) -> None:
        if not self.t1 > self.t0:
            raise ValueError(f"modulation needs t1 > t0, got [{self.t0}, {self.t1})")
        if self.param not in MODULATED_PARAMS:
            raise ValueError(f"modulation param must be one of {MODULATED_PARAMS}")


@dataclass(frozen=True, kw_only=True, eq=False)
class CouplingEdges:
    """The couplings of a network as a list of E directed edges ``j -> i`` (j pulls i).

    The sparse form of ``w``, ``psi``: every pair with ``w != 0`` in some batch member.
    """

    i: IntArray
    """Pulled oscillator of each edge, (E,)."""
    j: IntArray
    """Pulling oscillator of each edge, (E,)."""
    w: FloatArray
    """w_ij of each edge, rad/s, (batch, E)."""
    psi: FloatArray
    """psi_ij of each edge, rad, (batch, E)."""
    scatter: FloatArray
    """0/1 matrix (E, n_osc) that sums edge terms onto their pulled oscillator i."""


FLOAT_VECTORS = ("nu_hz", "R", "X", "a", "eps", "phi0", "r0")
FLOAT_MATRICES = ("w", "psi")


@dataclass(frozen=True, kw_only=True, eq=False)
class Network:
    """Parameters of ``batch`` CPG networks with ``n_osc`` oscillators each (eqs. 3-5).

    Per-oscillator arrays are ``(batch, n_osc)``; ``w`` and ``psi`` are
    ``(batch, n_osc, n_osc)``. Arrays are stored as read-only float64 copies. Build one with
    :func:`make_network` (which broadcasts scalars and vectors) or with
    :func:`roombots.cpg.gait_network.gait_network`. The network integrates exactly the
    parameters it holds: the "R = 1 on rotating and locked joints" rule is the gait builder's.
    """

    names: tuple[str, ...]
    """Oscillator names (one per actuated joint), unique."""
    modes: IntArray
    """Mode codes (:class:`Mode`), (batch, n_osc)."""
    nu_hz: FloatArray
    """Intrinsic frequency nu_i, Hz."""
    R: FloatArray
    """Target amplitude R_i, rad."""
    X: FloatArray
    """Offset X_i, rad."""
    a: FloatArray
    """Amplitude gain a_i > 0, 1/s."""
    w: FloatArray
    """Coupling weights: w[b, i, j] is how strongly j pulls i, rad/s (0: not coupled)."""
    psi: FloatArray
    """Phase biases: psi[b, i, j] is the phase by which j should lead i, rad."""
    eps: FloatArray
    """Clock drift eps_i > -1 (dimensionless): oscillator i runs (1 + eps_i) times as fast."""
    phi0: FloatArray
    """Initial phase, rad."""
    r0: FloatArray
    """Initial amplitude, rad."""
    modulations: tuple[Modulation, ...] = field(default=())
    """Piecewise-constant parameter holds, applied to every batch member."""

    def __post_init__(self) -> None:
        n = len(self.names)
        if n == 0:
            raise ValueError("a network needs at least one oscillator")
        if len(set(self.names)) != n:
            raise ValueError(f"oscillator names are not unique: {self.names}")
        modes = np.asarray(self.modes)
        if modes.ndim != 2 or modes.shape[1] != n or modes.shape[0] < 1:
            raise ValueError(f"modes must be (batch, {n}), got shape {modes.shape}")
        vec = (modes.shape[0], n)
        put = object.__setattr__
        put(self, "names", tuple(self.names))
        put(self, "modes", frozen_int(modes, shape=vec, what="modes"))
        for name in FLOAT_VECTORS:
            put(self, name, _exact(getattr(self, name), shape=vec, what=name))
        for name in FLOAT_MATRICES:
            put(self, name, _exact(getattr(self, name), shape=(*vec, n), what=name))
        put(self, "modulations", tuple(self.modulations))
        self._check_values()

    def _check_values(self) -> None:
        for name in (*FLOAT_VECTORS, *FLOAT_MATRICES):
            if not np.all(np.isfinite(getattr(self, name))):
                raise ValueError(f"{name} has non-finite values")
        if np.any(self.a <= 0.0):
            raise ValueError("a must be > 0")
        if np.any(self.eps <= -1.0):
            raise ValueError("eps must be > -1 (a clock cannot stop or run backwards)")
        if not np.all(np.isin(self.modes, [int(m) for m in Mode])):
            raise ValueError("modes must be Mode codes 0, 1 or 2")
        for mod in self.modulations:
            if mod.oscillator not in self.names:
                raise ValueError(f"modulation of unknown oscillator {mod.oscillator!r}")

    @property
    def batch(self) -> int:
        """Number of networks in the batch."""
        return int(self.modes.shape[0])

    @property
    def n_osc(self) -> int:
        """Number of oscillators per network."""
        return len(self.names)

    @cached_property
    def edges(self) -> CouplingEdges:
        """The couplings as directed edges (computed once)."""
        i, j = np.nonzero(np.any(self.w != 0.0, axis=0))
        scatter = np.zeros((i.size, self.n_osc))
        scatter[np.arange(i.size), i] = 1.0
        return CouplingEdges(
            i=i.astype(np.int64),
            j=j.astype(np.int64),
            w=self.w[:, i, j],
            psi=self.psi[:, i, j],
            scatter=scatter,
        )

    def index(self, name: str) -> int:
        """Position of oscillator ``name``."""
        return self.names.index(name)

    def member(self, b: int) -> Network:
        """Batch member ``b`` as a network of batch 1."""
        return stack_networks([self], select=[b])


def _exact(values: npt.ArrayLike, *, shape: tuple[int, ...], what: str) -> FloatArray:
    array = np.asarray(values, dtype=np.float64)
    if array.shape != shape:
        raise ValueError(f"{what} must have shape {shape}, got {array.shape}")
    return frozen(array, shape=shape, what=what)


def make_network(
    *,
    names: Sequence[str],
    batch: int = 1,
    modes: npt.ArrayLike = Mode.OSCILLATION,
    nu_hz: npt.ArrayLike = 0.26,
    R: npt.ArrayLike = 0.0,
    X: npt.ArrayLike = 0.0,
    a: npt.ArrayLike = 10.0,
    w: npt.ArrayLike = 0.0,
    psi: npt.ArrayLike = 0.0,
    eps: npt.ArrayLike = 0.0,
    phi0: npt.ArrayLike = 0.0,
    r0: npt.ArrayLike = 0.0,
    modulations: Sequence[Modulation] = (),
) -> Network:
    """Build a :class:`Network`, broadcasting every parameter to the batch shape.

    Scalars and ``(n_osc,)`` vectors (``(n_osc, n_osc)`` matrices for ``w``, ``psi``) are
    shared by all ``batch`` members; units as in :class:`Network`.
    """
    if batch < 1:
        raise ValueError(f"batch must be >= 1, got {batch}")
    vec = (batch, len(names))
    mat = (*vec, len(names))
    return Network(
        names=tuple(names),
        modes=frozen_int(np.asarray(modes, dtype=np.int64), shape=vec, what="modes"),
        nu_hz=frozen(nu_hz, shape=vec, what="nu_hz"),
        R=frozen(R, shape=vec, what="R"),
        X=frozen(X, shape=vec, what="X"),
        a=frozen(a, shape=vec, what="a"),
        w=frozen(w, shape=mat, what="w"),
        psi=frozen(psi, shape=mat, what="psi"),
        eps=frozen(eps, shape=vec, what="eps"),
        phi0=frozen(phi0, shape=vec, what="phi0"),
        r0=frozen(r0, shape=vec, what="r0"),
        modulations=tuple(modulations),
    )


def stack_networks(networks: Sequence[Network], *, select: Sequence[int] | None = None) -> Network:
    """Concatenate networks with the same names (and modulations) into one batch.

    With ``select``, keep only those batch rows of the concatenation.
    """
    if not networks:
        raise ValueError("nothing to stack")
    first = networks[0]
    for net in networks[1:]:
        if net.names != first.names or net.modulations != first.modulations:
            raise ValueError("stacked networks need the same names and modulations")
    rows = list(range(sum(n.batch for n in networks))) if select is None else list(select)

    def cat(name: str) -> FloatArray:
        return np.concatenate([getattr(n, name) for n in networks])[rows]

    return Network(
        names=first.names,
        modes=np.concatenate([n.modes for n in networks])[rows],
        nu_hz=cat("nu_hz"),
        R=cat("R"),
        X=cat("X"),
        a=cat("a"),
        w=cat("w"),
        psi=cat("psi"),
        eps=cat("eps"),
        phi0=cat("phi0"),
        r0=cat("r0"),
        modulations=first.modulations,
    )
