"""CPG topology from a robot's joint tree (paper Section V.B: coupling follows the morphology).

Joints are the nodes of a graph whose edges are given generically as pairs of joint names
(two joints are adjacent when they move one common part, or parts docked together). One
oscillator per actuated joint; two actuated joints are neighbours when a path between them
passes through no other actuated joint. On a tree that path is unique (the project
convention); on a graph with cycles any such path counts.

Note that the neighbour graph of a tree can have cycles: an unactuated joint with three or
more actuated joints around it couples them all to each other. Lags around such a cycle are
consistent only when they sum to 0 (mod 2 pi); :func:`lag_inconsistency` measures this.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from roombots.cpg.arrays import FloatArray
from roombots.errors import DescriptionError


@dataclass(frozen=True, kw_only=True)
class CpgTopology:
    """Oscillators and undirected coupling edges of a CPG network."""

    oscillators: tuple[str, ...]
    """Names of the actuated joints, in the joint order of the tree: oscillator i."""
    edges: tuple[tuple[int, int], ...]
    """Undirected edges (i, j) with i < j, sorted. The edge's lag psi is psi_ij."""

    @property
    def n_osc(self) -> int:
        """Number of oscillators."""
        return len(self.oscillators)

    @property
    def n_edges(self) -> int:
        """Number of undirected edges (one phase lag each)."""
        return len(self.edges)

    def edge_names(self) -> tuple[tuple[str, str], ...]:
        """The edges as pairs of oscillator names."""
        return tuple((self.oscillators[i], self.oscillators[j]) for i, j in self.edges)

    def is_tree(self) -> bool:
        """True when the coupling edges form a forest (every choice of lags is consistent)."""
        return len(self.edges) == self.n_osc - _components(self.n_osc, self.edges)


def cpg_topology(
    *,
    joints: Sequence[str],
    adjacency: Iterable[tuple[str, str]],
    actuated: Iterable[str],
) -> CpgTopology:
    """Couple actuated joints whose connecting path crosses no other actuated joint.

    ``joints`` lists every joint (actuated or not), ``adjacency`` the joint-tree edges as
    name pairs, ``actuated`` the names that get an oscillator. Raises
    :class:`~roombots.errors.DescriptionError` for names that are not in ``joints``.
    """
    names = tuple(joints)
    if len(set(names)) != len(names):
        raise DescriptionError(f"joint tree: joint names are not unique: {names}")
    index = {name: k for k, name in enumerate(names)}
    neighbours: list[set[int]] = [set() for _ in names]
    for n, pair in enumerate(adjacency):
        u, v = (_lookup(index, name, f"adjacency entry {n} {pair!r}") for name in pair)
        if u != v:
            neighbours[u].add(v)
            neighbours[v].add(u)
    active = {_lookup(index, name, "actuated") for name in actuated}
    order = sorted(active)
    osc_of = {joint: i for i, joint in enumerate(order)}
    edges: set[tuple[int, int]] = set()
    for start in order:
        for reached in _reachable_actuated(start, neighbours, active):
            i, j = sorted((osc_of[start], osc_of[reached]))
            edges.add((i, j))
    return CpgTopology(oscillators=tuple(names[k] for k in order), edges=tuple(sorted(edges)))


def _lookup(index: dict[str, int], name: str, where: str) -> int:
    if name not in index:
        raise DescriptionError(f"joint tree: {where}: unknown joint {name!r}")
    return index[name]


def _reachable_actuated(start: int, neighbours: list[set[int]], active: set[int]) -> set[int]:
    """Actuated joints reachable from ``start`` through unactuated joints only (BFS)."""
    found: set[int] = set()
    seen = {start}
    queue = deque([start])
    while queue:
        node = queue.popleft()
        for nxt in neighbours[node]:
            if nxt in seen:
                continue
            seen.add(nxt)
            if nxt in active:
                found.add(nxt)  # stop here: the path may not cross an actuated joint
            else:
                queue.append(nxt)
    return found


def _components(n: int, edges: Iterable[tuple[int, int]]) -> int:
    parent = list(range(n))

    def root(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for i, j in edges:
        parent[root(i)] = root(j)
    return len({root(k) for k in range(n)})


def lag_matrix(topology: CpgTopology, psi_edges: FloatArray) -> FloatArray:
    """Antisymmetric phase-bias matrices from one lag per edge.

    ``psi_edges`` is (..., n_edges); returns (..., n_osc, n_osc) with ``psi_ij = psi_e`` and
    ``psi_ji = -psi_e`` for edge ``e = (i, j)``, zero elsewhere (rad).
    """
    lags = np.asarray(psi_edges, dtype=np.float64)
    if lags.shape[-1:] != (topology.n_edges,):
        raise ValueError(f"psi per edge must end in {topology.n_edges} values, got {lags.shape}")
    out = np.zeros((*lags.shape[:-1], topology.n_osc, topology.n_osc))
    for e, (i, j) in enumerate(topology.edges):
        out[..., i, j] = lags[..., e]
        out[..., j, i] = -lags[..., e]
    return out


def weight_matrix(topology: CpgTopology, w_edges: FloatArray) -> FloatArray:
    """Symmetric coupling weights (..., n_osc, n_osc) from one weight per edge (rad/s).

    ``w_ij = w_ji = w_e`` for edge ``e = (i, j)``, zero for oscillators that are not coupled.
    """
    weights = np.asarray(w_edges, dtype=np.float64)
    if weights.shape[-1:] != (topology.n_edges,):
        raise ValueError(f"w per edge must end in {topology.n_edges} values, got {weights.shape}")
    out = np.zeros((*weights.shape[:-1], topology.n_osc, topology.n_osc))
    for e, (i, j) in enumerate(topology.edges):
        out[..., i, j] = out[..., j, i] = weights[..., e]
    return out


def coupling_mask(topology: CpgTopology) -> FloatArray:
    """Symmetric 0/1 matrix (n_osc, n_osc): 1 where two oscillators are coupled."""
    mask = np.zeros((topology.n_osc, topology.n_osc))
    for i, j in topology.edges:
        mask[i, j] = mask[j, i] = 1.0
    return mask


def locked_phases(topology: CpgTopology, psi_edges: FloatArray) -> FloatArray:
    """Phases (..., n_osc) that satisfy ``phi_j - phi_i = psi_ij`` along a spanning forest.

    The first oscillator of each connected component gets phase 0. On a tree (see
    :meth:`CpgTopology.is_tree`) this is the phase-locked pattern of the network with equal
    frequencies and no drift, up to a common phase; on a graph with cycles it ignores the
    edges outside the spanning forest, whose lags need not be consistent.
    """
    lags = np.asarray(psi_edges, dtype=np.float64)
    lag = lag_matrix(topology, lags)
    adjacency = coupling_mask(topology)
    out = np.zeros((*lags.shape[:-1], topology.n_osc))
    placed = [False] * topology.n_osc
    for root in range(topology.n_osc):
        if placed[root]:
            continue
        placed[root] = True
        queue = deque([root])
        while queue:
            i = queue.popleft()
            for j in np.flatnonzero(adjacency[i]):
                if not placed[j]:
                    placed[j] = True
                    out[..., j] = out[..., i] + lag[..., i, j]
                    queue.append(int(j))
    return out


def lag_inconsistency(topology: CpgTopology, psi_edges: FloatArray) -> FloatArray:
    """How far per-edge lags are from a consistent set, rad, shape (...).

    The largest ``|wrap(phi_j - phi_i - psi_ij)|`` over all edges for the phases of
    :func:`locked_phases`: 0 when every cycle's lags sum to 0 mod 2 pi (always on a forest),
    so that the network can lock with every coupling term at zero.
    """
    lags = np.asarray(psi_edges, dtype=np.float64)
    if topology.n_edges == 0:
        return np.zeros(lags.shape[:-1])
    phases = locked_phases(topology, lags)
    i = np.array([e[0] for e in topology.edges])
    j = np.array([e[1] for e in topology.edges])
    residual = np.angle(np.exp(1j * (phases[..., j] - phases[..., i] - lags)))
    out: FloatArray = np.abs(residual).max(axis=-1)
    return out
