"""MJCF generated from any robot description (ROOMBOTS.md, physics convention).

One body per hemisphere, named ``<module>/<hemisphere>``; a hinge per joint named
``<module>/M0|M1|M2`` with no range and angle 0 at home (the initial pose is ``qpos0`` through
each hinge's ``ref``). Each joint has a servo (``physics.servo``): a ``<dcmotor>`` named like the
joint (controls ``0 .. n-1``: position targets in rad, one per joint in description order) and the
gearbox (armature, overspeed lock: joint damping and an inert element ``<joint>/gearbox``,
controls ``n .. 2n-1``, ignored). Sites ``<module>/cubeA`` and ``<module>/cubeB`` at the cube
centres, aligned with the module frame. Parts joined by a joint or docked face to face never
collide (listed as ``<exclude>``); every other pair of robot parts does, and a contact sensor
reports the deepest one. ``<custom>`` carries ``roombots_physics_model`` (PHYSICS_MODEL_VERSION).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections import deque
from dataclasses import dataclass

import mujoco
import numpy as np

from roombots.lattice.cells import CELL_EDGE_M
from roombots.physics.geometry import hemisphere_vertices_m, mesh_name
from roombots.physics.options import PHYSICS_MODEL_VERSION, PhysicsOptions
from roombots.physics.servo import GEARBOX_SUFFIX, Servo, dcmotor_attributes, gearbox_attributes
from roombots.robot.assembly import Assembly
from roombots.robot.description import RobotDescription
from roombots.robot.loader import validate
from roombots.robot.module import CUBE_CENTRE, CUBE_OF, DIAGONAL_SIDE, JOINTS

ROOT_JOINT = "root"
COLLISION_SENSOR = "self_collision"
COM_SENSOR = "com"
VERSION_FIELD = "roombots_physics_model"
PALETTE = ((0.85, 0.33, 0.10), (0.00, 0.45, 0.74), (0.47, 0.67, 0.19), (0.93, 0.69, 0.13),
           (0.49, 0.18, 0.56), (0.30, 0.75, 0.93), (0.64, 0.08, 0.18), (0.5, 0.5, 0.5))


def _f(values: object) -> str:
    arr = np.atleast_1d(np.asarray(values, dtype=float))
    return " ".join(repr(float(v)) for v in arr)


def _quat(rotation: np.ndarray) -> np.ndarray:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(rotation, dtype=float).reshape(9))
    return q


@dataclass(frozen=True, kw_only=True)
class _Edge:
    parent: str
    child: str
    joint: str | None
    """Joint name when the edge is a hinge, ``None`` for a dock."""
    reversed_joint: bool = False
    """True when the child is the proximal side of the joint (the axis is negated)."""


def body_tree(desc: RobotDescription, assembly: Assembly) -> list[_Edge]:
    """Edges of the body tree from the root's outer0: hinges inside modules, tree docks across."""
    links: dict[str, list[_Edge]] = {}

    def link(a: str, b: str, joint: str | None, forward: bool) -> None:
        links.setdefault(a, []).append(_Edge(parent=a, child=b, joint=joint, reversed_joint=not forward))
        links.setdefault(b, []).append(_Edge(parent=b, child=a, joint=joint, reversed_joint=forward))

    for m in desc.modules:
        for j in JOINTS:
            link(f"{m}/{j.proximal}", f"{m}/{j.distal}", f"{m}/{j.name}", True)
    for d in assembly.tree_docks:
        link(f"{d.a.module}/{d.a.hemisphere}", f"{d.b.module}/{d.b.hemisphere}", None, True)
    root = f"{assembly.root}/outer0"
    order: list[_Edge] = []
    seen = {root}
    queue = deque([root])
    while queue:
        node = queue.popleft()
        for e in links.get(node, []):
            if e.child not in seen:
                seen.add(e.child)
                order.append(e)
                queue.append(e.child)
    return order


def floor_lift(assembly: Assembly, options: PhysicsOptions) -> np.ndarray:
    """World transform (metres) putting the robot on the floor (z = 0), centred at x = y = 0."""
    pts, centres = [], []
    for name, pose in assembly.poses.items():
        hemi = name.split("/")[1]
        c = np.array(CUBE_CENTRE[CUBE_OF[hemi]], dtype=float)
        v = hemisphere_vertices_m(DIAGONAL_SIDE[hemi], options.mesh_directions) / CELL_EDGE_M + c
        pts.append((pose[:3, :3] @ v.T).T + pose[:3, 3])
        centres.append(pose[:3, :3] @ c + pose[:3, 3])
    allp = np.concatenate(pts) * CELL_EDGE_M
    mid = np.mean(centres, axis=0) * CELL_EDGE_M
    lift = np.eye(4)
    lift[:3, 3] = (-mid[0], -mid[1], -allp[:, 2].min())
    return lift


def build_mjcf(desc: RobotDescription, options: PhysicsOptions | None = None) -> str:
    """The MJCF document (string) of a validated robot description."""
    opt = options or PhysicsOptions()
    assembly = validate(desc)
    poses_m = {}
    for name, pose in assembly.poses.items():
        p = pose.copy()
        p[:3, 3] *= CELL_EDGE_M
        poses_m[name] = p
    lift = floor_lift(assembly, opt)
    root_name = f"{assembly.root}/outer0"

    mj = ET.Element("mujoco", model=desc.name)
    ET.SubElement(mj, "compiler", angle="radian", autolimits="true")
    custom = ET.SubElement(mj, "custom")
    ET.SubElement(custom, "numeric", name=VERSION_FIELD, data=str(PHYSICS_MODEL_VERSION))
    option = ET.SubElement(mj, "option", timestep=repr(opt.timestep_s), integrator=opt.integrator,
                           gravity=_f((0, 0, -opt.gravity_m_s2)), cone=opt.cone,
                           impratio=repr(opt.impratio))
    # A diverging simulation must stay visible (NaN), not be silently reset to qpos0.
    ET.SubElement(option, "flag", autoreset="disable")
    visual = ET.SubElement(mj, "visual")
    ET.SubElement(visual, "global", offwidth="1280", offheight="960")
    ET.SubElement(visual, "quality", shadowsize="4096")
    asset = ET.SubElement(mj, "asset")
    for side in (1, -1):
        ET.SubElement(asset, "mesh", name=mesh_name(side),
                      vertex=_f(hemisphere_vertices_m(side, opt.mesh_directions).ravel()))
    ET.SubElement(asset, "texture", name="grid", type="2d", builtin="checker", width="512",
                  height="512", rgb1="0.82 0.82 0.80", rgb2="0.70 0.70 0.68")
    # One checker square per lattice cell (110 mm): the structured floor's grid, visible as markers.
    ET.SubElement(asset, "material", name="floor", texture="grid", texrepeat=_f((1 / (2 * CELL_EDGE_M),) * 2),
                  texuniform="true", reflectance="0.05")
    ET.SubElement(asset, "texture", name="sky", type="skybox", builtin="gradient",
                  rgb1="0.95 0.96 0.98", rgb2="0.75 0.80 0.88", width="256", height="256")

    world = ET.SubElement(mj, "worldbody")
    ET.SubElement(world, "light", name="sun", pos="0 0 4", dir="0 0.3 -1", directional="true",
                  diffuse="0.8 0.8 0.8", castshadow="true")
    ET.SubElement(world, "geom", {"name": "floor", "type": "plane", "size": _f((opt.floor_size_m,) * 2 + (0.05,)),
                                  "material": "floor", "contype": "1", "conaffinity": "1",
                                  **_contact_attributes(opt, opt.floor_friction)})
    ET.SubElement(world, "camera", name="track", mode="targetbodycom", target=root_name,
                  pos="0.9 -1.2 0.8")

    elements: dict[str, ET.Element] = {}
    root_pose = lift @ poses_m[root_name]
    root = ET.SubElement(world, "body", name=root_name, pos=_f(root_pose[:3, 3]),
                         quat=_f(_quat(root_pose[:3, :3])))
    ET.SubElement(root, "freejoint", name=ROOT_JOINT)
    elements[root_name] = root
    modules = {m: i for i, m in enumerate(desc.modules)}
    joint_spec = {j.name: j for j in JOINTS}
    _hemisphere_geoms(root, root_name, modules, opt)
    for edge in body_tree(desc, assembly):
        rel = np.linalg.inv(poses_m[edge.parent]) @ poses_m[edge.child]
        body = ET.SubElement(elements[edge.parent], "body", name=edge.child, pos=_f(rel[:3, 3]),
                             quat=_f(_quat(rel[:3, :3])))
        elements[edge.child] = body
        if edge.joint is not None:
            spec = joint_spec[edge.joint.split("/")[1]]
            axis = np.array(spec.unit_axis) * (-1.0 if edge.reversed_joint else 1.0)
            servo = Servo.of(edge.joint, opt)
            ET.SubElement(body, "joint", name=edge.joint, type="hinge",
                          pos=_f(np.array(spec.pivot) * CELL_EDGE_M), axis=_f(axis),
                          ref=repr(desc.initial_angle(edge.joint)), armature=repr(servo.armature_kg_m2),
                          damping=repr(servo.lock_damping_nm_s_per_rad))
        _hemisphere_geoms(body, edge.child, modules, opt)

    _contacts(mj, desc, assembly)
    _equalities(mj, assembly, poses_m)
    _actuators(mj, desc, opt)
    _sensors(mj, root_name, opt)
    ET.indent(mj)
    return ET.tostring(mj, encoding="unicode")


def _hemisphere_geoms(body: ET.Element, name: str, modules: dict[str, int], opt: PhysicsOptions) -> None:
    module, hemi = name.split("/")
    centre = np.array(CUBE_CENTRE[CUBE_OF[hemi]], dtype=float) * CELL_EDGE_M
    shade = 1.0 if hemi.startswith("outer") else 0.75
    rgba = tuple(c * shade for c in PALETTE[modules[module] % len(PALETTE)]) + (1.0,)
    ET.SubElement(body, "geom", {"name": name, "type": "mesh", "mesh": mesh_name(DIAGONAL_SIDE[hemi]),
                                 "pos": _f(centre), "mass": repr(1.4 / 4), "rgba": _f(rgba), "contype": "1",
                                 "conaffinity": "1", **_contact_attributes(opt, opt.module_friction)})
    if hemi == "outer0":
        ET.SubElement(body, "site", name=f"{module}/cubeA", pos="0 0 0", size="0.01")
    if hemi == "outer1":
        ET.SubElement(body, "site", name=f"{module}/cubeB", pos=_f(centre), size="0.01")


def excluded_pairs(desc: RobotDescription, assembly: Assembly) -> list[tuple[str, str]]:
    """Body pairs that never collide: joined by a joint, or docked face to face."""
    pairs = [(f"{m}/{j.proximal}", f"{m}/{j.distal}") for m in desc.modules for j in JOINTS]
    pairs += [(f"{d.a.module}/{d.a.hemisphere}", f"{d.b.module}/{d.b.hemisphere}") for d in desc.docks]
    return pairs


def _contacts(mj: ET.Element, desc: RobotDescription, assembly: Assembly) -> None:
    contact = ET.SubElement(mj, "contact")
    for a, b in excluded_pairs(desc, assembly):
        ET.SubElement(contact, "exclude", body1=a, body2=b)


def _equalities(mj: ET.Element, assembly: Assembly, poses_m: dict[str, np.ndarray]) -> None:
    if not assembly.loop_docks:
        return
    eq = ET.SubElement(mj, "equality")
    for d in assembly.loop_docks:
        a, b = f"{d.a.module}/{d.a.hemisphere}", f"{d.b.module}/{d.b.hemisphere}"
        rel = np.linalg.inv(poses_m[a]) @ poses_m[b]
        ET.SubElement(eq, "weld", name=f"dock{d.index}", body1=a, body2=b,
                      relpose=_f(np.concatenate([rel[:3, 3], _quat(rel[:3, :3])])))


def _contact_attributes(opt: PhysicsOptions, friction: float) -> dict[str, str]:
    """friction (sliding, torsional, rolling), solref and solimp of a contacting geom."""
    return {"friction": _f((friction, opt.torsional_friction_m, opt.rolling_friction_m)),
            "solref": _f((opt.contact_timeconst_s, opt.contact_dampratio)), "solimp": _f(opt.contact_impedance)}


def _actuators(mj: ET.Element, desc: RobotDescription, opt: PhysicsOptions) -> None:
    """Servos first (controls 0 .. n-1, position targets), then the inert gearbox elements."""
    act = ET.SubElement(mj, "actuator")
    for joint in desc.joints:
        ET.SubElement(act, "dcmotor", {"name": joint, "joint": joint, **dcmotor_attributes(Servo.of(joint, opt))})
    for joint in desc.joints:
        ET.SubElement(act, "general", {"name": joint + GEARBOX_SUFFIX, "joint": joint,
                                       **gearbox_attributes(Servo.of(joint, opt))})


def _sensors(mj: ET.Element, root_name: str, opt: PhysicsOptions) -> None:
    sensor = ET.SubElement(mj, "sensor")
    ET.SubElement(sensor, "subtreecom", name=COM_SENSOR, body=root_name)
    if opt.contact_sensors:
        ET.SubElement(sensor, "contact", name=COLLISION_SENSOR, subtree1=root_name,
                      subtree2=root_name, data="found dist", reduce="mindist", num="1")


def build_model(desc: RobotDescription, options: PhysicsOptions | None = None) -> mujoco.MjModel:
    """Compile the MJCF of a description."""
    return mujoco.MjModel.from_xml_string(build_mjcf(desc, options))
