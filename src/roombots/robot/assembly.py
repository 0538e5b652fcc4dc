"""Placing the modules of a description in space, and the joint graph that the CPG follows.

Poses are 4x4 matrices in cell units (module frame of the root module = assembly frame).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from roombots.errors import DescriptionError
from roombots.lattice.faces import face_normal, face_tangent
from roombots.lattice.rotations import quarter_turn
from roombots.robot.description import Dock, RobotDescription, Socket
from roombots.robot.kinematics import module_poses
from roombots.robot.module import CUBE_CENTRE, CUBE_OF, HEMISPHERES, JOINTS

POSITION_TOLERANCE_CELLS = 1e-6


def _basis(normal: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    return np.stack([normal, tangent, np.cross(normal, tangent)], axis=1)


def dock_transform(a: Socket, b: Socket, rotation: int) -> np.ndarray:
    """Pose of hemisphere ``b`` in the frame of hemisphere ``a`` when the two are docked.

    D = Trans(c_a + n_a) Rot(n_a, rotation x 90 deg) R0 Trans(-c_b), where c are the cube
    centres of the two hemispheres, n their outward face normals, and R0 maps n_b to -n_a and
    b's reference tangent to a's.
    """
    n_a = np.array(face_normal(a.face), dtype=float)
    n_b = np.array(face_normal(b.face), dtype=float)
    t_a = np.array(face_tangent(a.face), dtype=float)
    t_b = np.array(face_tangent(b.face), dtype=float)
    r0 = _basis(-n_a, t_a) @ _basis(n_b, t_b).T
    rk = np.array(quarter_turn(face_normal(a.face), rotation), dtype=float)
    c_a = np.array(CUBE_CENTRE[CUBE_OF[a.hemisphere]], dtype=float)
    c_b = np.array(CUBE_CENTRE[CUBE_OF[b.hemisphere]], dtype=float)
    m = np.eye(4)
    m[:3, :3] = rk @ r0
    m[:3, 3] = c_a + n_a - m[:3, :3] @ c_b
    return m


@dataclass(frozen=True, kw_only=True)
class Assembly:
    """World poses of every hemisphere (``"<module>/<hemisphere>"`` -> 4x4, cells)."""

    poses: dict[str, np.ndarray]
    tree_docks: tuple[Dock, ...]
    """Docks of the spanning tree, in placement order (the rest close loops)."""
    loop_docks: tuple[Dock, ...]
    root: str

    def cube_centre(self, module: str, cube: str) -> np.ndarray:
        """Centre of a module's cube ("A" or "B"), in cells."""
        hemi = "outer0" if cube == "A" else "outer1"
        c = np.array(CUBE_CENTRE[cube] + (1,), dtype=float)
        return (self.poses[f"{module}/{hemi}"] @ c)[:3]


def _angles(desc: RobotDescription, module: str) -> tuple[float, float, float]:
    return tuple(desc.initial_angle(f"{module}/{j.name}") for j in JOINTS)  # type: ignore[return-value]


def assemble(desc: RobotDescription) -> Assembly:
    """Place all modules from the docks and initial angles (breadth first from the first)."""
    root = desc.modules[0]
    poses: dict[str, np.ndarray] = {}

    def place(module: str, hemi: str, pose: np.ndarray) -> None:
        local = module_poses(_angles(desc, module))
        base = pose @ np.linalg.inv(local[hemi])
        for h in HEMISPHERES:
            poses[f"{module}/{h}"] = base @ local[h]

    place(root, "outer0", np.eye(4))
    placed = {root}
    tree: list[Dock] = []
    loops: list[Dock] = []
    used: set[int] = set()
    queue = deque([root])
    while queue:
        current = queue.popleft()
        for dock in desc.docks:
            if dock.index in used or current not in (dock.a.module, dock.b.module):
                continue
            other_side_placed = dock.a.module in placed and dock.b.module in placed
            used.add(dock.index)
            if other_side_placed:
                loops.append(dock)
                continue
            d = dock_transform(dock.a, dock.b, dock.rotation)
            if dock.a.module in placed:
                place(dock.b.module, dock.b.hemisphere, poses[f"{dock.a.module}/{dock.a.hemisphere}"] @ d)
                new = dock.b.module
            else:
                place(dock.a.module, dock.a.hemisphere,
                      poses[f"{dock.b.module}/{dock.b.hemisphere}"] @ np.linalg.inv(d))
                new = dock.a.module
            placed.add(new)
            tree.append(dock)
            queue.append(new)
    missing = [m for m in desc.modules if m not in placed]
    if missing:
        raise DescriptionError(
            f"{desc.source}: modules: structure is not connected: {', '.join(missing)} "
            f"not docked (directly or indirectly) to {root}"
        )
    return Assembly(poses=poses, tree_docks=tuple(tree), loop_docks=tuple(loops), root=root)


def check_loops(desc: RobotDescription, assembly: Assembly) -> None:
    """A dock that closes a loop must join faces that really meet at the initial pose."""
    for dock in assembly.loop_docks:
        want = assembly.poses[f"{dock.a.module}/{dock.a.hemisphere}"] @ dock_transform(
            dock.a, dock.b, dock.rotation)
        have = assembly.poses[f"{dock.b.module}/{dock.b.hemisphere}"]
        ca = CUBE_CENTRE[CUBE_OF[dock.a.hemisphere]]
        cb = CUBE_CENTRE[CUBE_OF[dock.b.hemisphere]]
        pa = (assembly.poses[f"{dock.a.module}/{dock.a.hemisphere}"] @ np.array(ca + (1,)))[:3]
        pb = (have @ np.array(cb + (1,)))[:3]
        if abs(np.linalg.norm(pa - pb) - 1.0) > 1e-6:
            raise DescriptionError(
                f"{desc.source}: docks[{dock.index}]: {dock.a} and {dock.b} are in cells "
                f"{_fmt(pa)} and {_fmt(pb)}, which are not adjacent")
        if not np.allclose(want, have, atol=1e-6):
            raise DescriptionError(
                f"{desc.source}: docks[{dock.index}]: faces {dock.a} and {dock.b} do not meet "
                f"face to face with rotation {dock.rotation} at the initial pose")


def check_cells(desc: RobotDescription, assembly: Assembly) -> None:
    """No two cubes (of any modules) may share a cell at the initial pose."""
    centres = [(m, c, assembly.cube_centre(m, c)) for m in desc.modules for c in ("A", "B")]
    for i, (m1, c1, p1) in enumerate(centres):
        for m2, c2, p2 in centres[i + 1:]:
            if np.linalg.norm(p1 - p2) < 0.5:
                raise DescriptionError(
                    f"{desc.source}: modules: {m1} (cube {c1}) and {m2} (cube {c2}) are both "
                    f"in cell {_fmt(p1)}")


def _fmt(p: np.ndarray) -> str:
    r = np.round(p, 3)
    vals = [f"{int(v)}" if float(v).is_integer() else f"{v:g}" for v in r]
    return "(" + ", ".join(vals) + ")"


def body_joint_edges(desc: RobotDescription) -> list[tuple[str, str]]:
    """Edges of the body-joint graph: (rigid body cluster, joint) pairs.

    Hemispheres joined by a dock are one rigid cluster; a joint links the clusters of its
    proximal and distal hemispheres.
    """
    parent = {f"{m}/{h}": f"{m}/{h}" for m in desc.modules for h in HEMISPHERES}

    def find(x: str) -> str:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for dock in desc.docks:
        parent[find(f"{dock.a.module}/{dock.a.hemisphere}")] = find(
            f"{dock.b.module}/{dock.b.hemisphere}")
    edges = []
    for m in desc.modules:
        for j in JOINTS:
            joint = f"{m}/{j.name}"
            edges.append((find(f"{m}/{j.proximal}"), joint))
            edges.append((find(f"{m}/{j.distal}"), joint))
    return edges


def actuated_neighbours(desc: RobotDescription) -> list[tuple[str, str]]:
    """Pairs of actuated joints whose connecting path passes through no other actuated joint.

    The CPG couples exactly these pairs (ROOMBOTS.md, CPG convention). Sorted, each pair once,
    ordered as the joints appear in ``desc.actuated``.
    """
    adjacency: dict[str, set[str]] = {}
    for body, joint in body_joint_edges(desc):
        adjacency.setdefault(body, set()).add(joint)
        adjacency.setdefault(joint, set()).add(body)
    actuated = set(desc.actuated)
    order = {j: i for i, j in enumerate(desc.actuated)}
    pairs: set[tuple[str, str]] = set()
    for start in desc.actuated:
        seen = {start}
        frontier = deque(adjacency[start])
        seen.update(frontier)
        while frontier:
            node = frontier.popleft()
            if node in actuated:
                pairs.add(tuple(sorted((start, node), key=order.__getitem__)))  # type: ignore[arg-type]
                continue
            for nxt in adjacency[node]:
                if nxt not in seen:
                    seen.add(nxt)
                    frontier.append(nxt)
    return sorted(pairs, key=lambda p: (order[p[0]], order[p[1]]))
