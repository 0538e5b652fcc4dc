"""The MuJoCo world of a reconfiguration: floor with connector plates, walls, obstacles, and N
metamodules, each the physics package's own MJCF of its type (same bodies, hinges, servos,
gearboxes and excluded pairs as the gaits), attached as a free body under the prefix ``m<i>:``.

Latches are weld equalities, created inactive (``eq_active`` switches them, docs/assembly.md):
for each metamodule and each of its active connectors (X0, X1) one weld to the world (floor and
wall plates) and one to every hemisphere of every other metamodule (its sockets).
"""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import mujoco
import numpy as np

from roombots.assembly.frames import END_BODY, HEMISPHERE_BODIES, LatticeState, point_m, pose_m
from roombots.lattice.cells import CELL_EDGE_M, Cell
from roombots.physics import build_mjcf
from roombots.physics.options import PhysicsOptions
from roombots.reconfig.grid.world import World
from roombots.robot.loader import load_robot
from roombots.robot.metamodule import METAMODULE_JOINTS, MetamoduleType

CLEARANCE_M = 0.0005
"""Walls and obstacles keep the hemisphere solid's clearance from their cell faces (m)."""
PLATE_HALF_M = (0.04, 0.04, 0.0005)
"""Half-sizes of a drawn connector plate (m): visual only, no contact."""
LATCH_SOLREF = (0.004, 1.0)
"""Weld stiffness of a closed latch: time constant (s) and damping ratio (MuJoCo ``solref``).
0.004 s is twice the 2 ms timestep, the stiffest MuJoCo keeps stable: a mechanical latch is a
rigid lock, and a softer weld (0.01 s) bent 0.4-0.5 deg under a standing metamodule, which
accumulated along metamodules latched on metamodules to 5-7 mm at the top (docs/assembly.md)."""
MAX_PLATES = 4000
"""More floor ports than this: plates are drawn only where the trace latches."""
WORLD = "world"


def _prefix(i: int) -> str:
    return f"m{i}:"


def _parent_xml(kind: MetamoduleType, options: PhysicsOptions) -> tuple[str, str]:
    """(world document, metamodule document): the physics MJCF of one metamodule, and the same
    document emptied of the robot (options, floor, light, assets kept)."""
    desc = dataclasses.replace(load_robot(kind.name), initial_angles={})
    robot = build_mjcf(desc, dataclasses.replace(options, contact_sensors=False))
    root = ET.fromstring(robot)
    world = root.find("worldbody")
    assert world is not None
    for child in list(world):
        if child.tag in ("body", "camera"):
            world.remove(child)
    for tag in ("contact", "equality", "actuator", "sensor"):
        for el in root.findall(tag):
            root.remove(el)
    asset = root.find("asset")
    if asset is not None:
        for mesh in asset.findall("mesh"):
            asset.remove(mesh)
    root.set("model", "assembly")
    return ET.tostring(root, encoding="unicode"), robot


def _box(body: mujoco.MjsBody, centre: np.ndarray, half: np.ndarray, rgba: tuple[float, ...],
         collide: bool, options: PhysicsOptions) -> None:
    g = body.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, pos=centre, size=half, rgba=list(rgba))
    g.contype = g.conaffinity = 1 if collide else 0
    if collide:
        g.friction = [options.floor_friction, options.torsional_friction_m, options.rolling_friction_m]
        g.solref = [options.contact_timeconst_s, options.contact_dampratio]
        g.solimp = list(options.contact_impedance)


def _environment(spec: mujoco.MjSpec, world: World, plates: list[Cell], options: PhysicsOptions) -> None:
    wb = spec.worldbody
    for cell in plates:  # floor plates under cells z = 0 (drawn at the floor surface)
        _box(wb, point_m(cell) - np.array([0, 0, CELL_EDGE_M / 2 - PLATE_HALF_M[2]]), np.array(PLATE_HALF_M),
             (0.75, 0.8, 0.2, 1.0), False, options)
    (x0, y0), (x1, y1) = world.floor_min, world.floor_max
    for w in world.walls:
        lo = np.array([x0 - 0.5, y0 - 0.5, -0.5])
        hi = np.array([x1 + 0.5, y1 + 0.5, world.height - 0.5])
        i = 0 if w.axis == "x" else 1
        lo[i], hi[i] = w.at - 0.5, w.at + 0.5
        centre, half = point_m(tuple((lo + hi) / 2)), (hi - lo) / 2 * CELL_EDGE_M - CLEARANCE_M
        _box(wb, centre, half, (0.7, 0.7, 0.75, 1.0), True, options)
    for cell in sorted(world.obstacles):
        _box(wb, point_m(cell), np.full(3, CELL_EDGE_M / 2 - CLEARANCE_M), (0.55, 0.5, 0.5, 1.0), True, options)


@dataclass(kw_only=True)
class AssemblyModel:
    """The compiled world and the name look-ups the executor needs (per metamodule, physical
    joint order A/M0 .. B/M2)."""

    model: mujoco.MjModel
    kind: MetamoduleType
    count: int
    options: PhysicsOptions
    qpos_adr: np.ndarray
    """(N, 6) hinge addresses in ``qpos``."""
    dof_adr: np.ndarray
    """(N, 6) hinge addresses in ``qvel``."""
    servo: np.ndarray
    """(N, 6) servo indices in ``ctrl`` / ``actuator_force``."""
    cube_sites: np.ndarray
    """(N, 4) site ids of the cube centres: A/cubeA, A/cubeB, B/cubeA, B/cubeB."""
    geom_owner: np.ndarray
    """Metamodule of each geom (-1: the environment)."""
    geom_body: np.ndarray
    """Body id of each geom."""
    body_ids: dict[str, int]
    latches: dict[tuple[int, str, str], int] = field(default_factory=dict)
    """(metamodule, connector X0|X1, target ``world`` or ``m<j>:<hemisphere>``) -> equality id."""

    def body(self, i: int, name: str) -> int:
        """Body id of hemisphere ``name`` (``A/outer0`` ...) of metamodule ``i``."""
        return self.body_ids[_prefix(i) + name]

    def place(self, data: mujoco.MjData, i: int, state: LatticeState) -> None:
        """Put metamodule ``i`` at a lattice state (free joint and hinges), velocities zero."""
        m = self.model
        root = int(m.body_jntadr[self.body(i, "A/outer0")])  # the free joint of the metamodule
        adr = int(m.jnt_qposadr[root])
        pose = pose_m(state.module_a)
        quat = np.zeros(4)
        mujoco.mju_mat2Quat(quat, np.ascontiguousarray(pose[:3, :3]).ravel())
        data.qpos[adr:adr + 3] = pose[:3, 3]
        data.qpos[adr + 3:adr + 7] = quat
        data.qpos[self.qpos_adr[i]] = state.physical.angles
        dadr = int(m.jnt_dofadr[root])
        data.qvel[dadr:dadr + 6] = 0.0
        data.qvel[self.dof_adr[i]] = 0.0


def build_world(world: World, kind: MetamoduleType, count: int, *, options: PhysicsOptions | None = None,
                plates: list[Cell] | None = None) -> AssemblyModel:
    """Compile the world with ``count`` metamodules of one type (placed with :meth:`place`).

    ``plates``: floor cells whose ports are drawn (default: every port of the floor region, or
    none beyond :data:`MAX_PLATES`).
    """
    opt = options or PhysicsOptions()
    parent_xml, robot_xml = _parent_xml(kind, opt)
    spec = mujoco.MjSpec.from_string(parent_xml)
    if plates is None:
        (x0, y0), (x1, y1) = world.floor_min, world.floor_max
        n = (x1 - x0 + 1) * (y1 - y0 + 1)
        plates = [(x, y, 0) for x in range(x0, x1 + 1) for y in range(y0, y1 + 1)] if n <= MAX_PLATES else []
    _environment(spec, world, plates, opt)
    for i in range(count):
        child = mujoco.MjSpec.from_string(robot_xml)
        spec.worldbody.add_frame(pos=[0.0, 0.0, 0.5 + i]).attach_body(child.body("A/outer0"), _prefix(i), "")
    keys: list[tuple[int, str, str]] = []
    for i in range(count):
        for conn, end in END_BODY.items():
            anchor = np.zeros(3)  # the weld acts at the end body's origin (its module frame)
            targets = [WORLD] + [_prefix(j) + h for j in range(count) if j != i for h in HEMISPHERE_BODIES]
            for t in targets:
                spec.add_equality(name=f"latch/{i}/{conn}/{t}", type=mujoco.mjtEq.mjEQ_WELD, active=0,
                                  name1=t, name2=_prefix(i) + end, objtype=mujoco.mjtObj.mjOBJ_BODY,
                                  data=[*anchor, 0, 0, 0, 1, 0, 0, 0, 1, 0], solref=list(LATCH_SOLREF))
                keys.append((i, conn, t))
    m = spec.compile()
    names = {m.body(b).name: b for b in range(m.nbody)}
    owner = np.full(m.ngeom, -1, dtype=int)
    for g in range(m.ngeom):
        body = m.body(int(m.geom_bodyid[g])).name
        if body.startswith("m") and ":" in body:
            owner[g] = int(body[1:body.index(":")])

    qpos = np.array([[int(m.jnt_qposadr[m.joint(_prefix(i) + j).id]) for j in METAMODULE_JOINTS]
                     for i in range(count)], dtype=int)
    dof = np.array([[int(m.jnt_dofadr[m.joint(_prefix(i) + j).id]) for j in METAMODULE_JOINTS]
                    for i in range(count)], dtype=int)
    servo = np.array([[int(m.actuator(_prefix(i) + j).id) for j in METAMODULE_JOINTS] for i in range(count)],
                     dtype=int)
    sites = np.array([[int(m.site(_prefix(i) + s).id) for s in ("A/cubeA", "A/cubeB", "B/cubeA", "B/cubeB")]
                      for i in range(count)], dtype=int)
    latches = {k: int(m.equality(f"latch/{k[0]}/{k[1]}/{k[2]}").id) for k in keys}
    return AssemblyModel(model=m, kind=kind, count=count, options=opt, qpos_adr=qpos, dof_adr=dof, servo=servo,
                         cube_sites=sites, geom_owner=owner, geom_body=m.geom_bodyid.copy(), body_ids=names,
                         latches=latches)
