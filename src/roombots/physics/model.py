"""A compiled robot model with the name lookups that scripts and the engine need."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

import mujoco
import numpy as np

from roombots.physics.mjcf import COLLISION_SENSOR, COM_SENSOR, ROOT_JOINT, VERSION_FIELD, build_mjcf
from roombots.physics.options import PhysicsOptions
from roombots.physics.servo import GEARBOX_SUFFIX
from roombots.robot.description import RobotDescription
from roombots.robot.solid import PENETRATION_TOLERANCE_M


@dataclass(frozen=True, kw_only=True)
class RobotModel:
    """A robot description compiled to MuJoCo, built once and shared by all rollouts."""

    description: RobotDescription
    options: PhysicsOptions
    xml: str
    model: mujoco.MjModel = field(repr=False)

    @classmethod
    def build(cls, description: RobotDescription, options: PhysicsOptions | None = None) -> RobotModel:
        """Generate the MJCF and compile it."""
        opt = options or PhysicsOptions()
        xml = build_mjcf(description, opt)
        return cls(description=description, options=opt, xml=xml,
                   model=mujoco.MjModel.from_xml_string(xml))

    @property
    def sha256(self) -> str:
        """Hash of the MJCF text: identifies the exact simulated model."""
        return hashlib.sha256(self.xml.encode()).hexdigest()

    def joint_qpos_index(self, joint: str) -> int:
        """Address of a hinge in ``qpos``."""
        return int(self.model.jnt_qposadr[self.model.joint(joint).id])

    def joint_dof_index(self, joint: str) -> int:
        """Address of a hinge in ``qvel``."""
        return int(self.model.jnt_dofadr[self.model.joint(joint).id])

    def actuator_index(self, joint: str) -> int:
        """Index of the servo of a joint in ``ctrl`` (its position target, rad)."""
        return int(self.model.actuator(joint).id)

    def gearbox_index(self, joint: str) -> int:
        """Index of the gearbox element of a joint in ``actuator_force`` (its ``ctrl`` is inert)."""
        return int(self.model.actuator(joint + GEARBOX_SUFFIX).id)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """All hinge names in servo order."""
        return self.description.joints

    @property
    def physics_model_version(self) -> int:
        """PHYSICS_MODEL_VERSION of the compiled model (from its ``<custom>`` field)."""
        return int(self.model.numeric(VERSION_FIELD).data[0])

    def ctrl_of(self, targets: np.ndarray) -> np.ndarray:
        """Full control vector(s) ``(..., nu)`` from servo targets ``(..., n_joints)`` (rad).

        Controls ``0 .. n-1`` are the servo targets, ``n .. 2n-1`` the gearbox elements' inert
        inputs (0).
        """
        targets = np.asarray(targets, dtype=float)
        out = np.zeros(targets.shape[:-1] + (self.model.nu,))
        out[..., :len(self.joint_names)] = targets
        return out

    def initial_ctrl(self) -> np.ndarray:
        """The full control vector (``nu``) whose servo targets hold the initial pose."""
        return self.ctrl_of(np.array([self.description.initial_angle(j) for j in self.joint_names]))

    def com_sensor_slice(self) -> slice:
        """Where the robot's centre of mass lies in ``sensordata``."""
        adr = int(self.model.sensor(COM_SENSOR).adr[0])
        return slice(adr, adr + 3)

    def collision_sensor_slice(self) -> slice:
        """Where (found, dist) of the deepest robot-robot contact lie in ``sensordata``."""
        adr = int(self.model.sensor(COLLISION_SENSOR).adr[0])
        return slice(adr, adr + 2)

    def root_qpos_slice(self) -> slice:
        """The free joint's position and quaternion in ``qpos``."""
        adr = int(self.model.jnt_qposadr[self.model.joint(ROOT_JOINT).id])
        return slice(adr, adr + 7)


def deepest_self_penetration(model: mujoco.MjModel, data: mujoco.MjData) -> tuple[float, str, str]:
    """Deepest penetration (m, positive = overlap) between two robot parts, and the two geoms.

    Floor contacts are ignored; excluded pairs never generate contacts.
    """
    depth, pair = 0.0, ("", "")
    floor = model.geom("floor").id
    for i in range(data.ncon):
        c = data.contact[i]
        if floor in (c.geom1, c.geom2):
            continue
        if -c.dist > depth:
            depth = -float(c.dist)
            pair = (model.geom(c.geom1).name, model.geom(c.geom2).name)
    return depth, pair[0], pair[1]


def has_collision(model: mujoco.MjModel, data: mujoco.MjData) -> bool:
    """ROOMBOTS.md collision: penetration deeper than 2 mm between two robot parts."""
    return deepest_self_penetration(model, data)[0] > PENETRATION_TOLERANCE_M
