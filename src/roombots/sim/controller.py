"""From gaits to servo targets: the CPG network of a robot, and the servo's slew limit.

The controller is built once per robot ("brain"); each batch of gaits gets its own networks
("brain instances"). Without sensory feedback the CPG does not depend on the physics, so the
targets of a whole batch are computed in one vectorised pass before the physics runs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from roombots.cpg import CpgTopology, Network, gait_network, mode_codes, simulate
from roombots.robot.assembly import actuated_neighbours
from roombots.robot.description import RobotDescription
from roombots.robot.module import JOINT_BY_NAME
from roombots.sim.gait import Gait, check_gait, edge_key
from roombots.sim.settings import EvaluationSettings


def robot_topology(desc: RobotDescription) -> CpgTopology:
    """CPG oscillators (actuated joints, in file order) and edges (ROOMBOTS.md neighbour rule)."""
    index = {j: i for i, j in enumerate(desc.actuated)}
    edges = sorted((min(index[a], index[b]), max(index[a], index[b])) for a, b in actuated_neighbours(desc))
    return CpgTopology(oscillators=tuple(desc.actuated), edges=tuple(edges))


def slew_limit(targets: np.ndarray, start: np.ndarray, max_step: np.ndarray) -> np.ndarray:
    """Servo firmware slew: each step the target moves at most ``speed limit x dt``.

    u_k = u_{k-1} + clip(theta_k - u_{k-1}, -omega_max dt, +omega_max dt),  u_{-1} = start.
    ``targets`` (batch, steps, n), ``start`` (n,) or (batch, n), ``max_step`` (n,).
    """
    out = np.empty_like(targets)
    current = np.broadcast_to(start, targets[:, 0].shape).astype(float)
    for k in range(targets.shape[1]):
        current = current + np.clip(targets[:, k] - current, -max_step, max_step)
        out[:, k] = current
    return out


@dataclass(frozen=True, kw_only=True)
class GaitController:
    """The CPG controller of one robot under fixed evaluation settings."""

    description: RobotDescription
    settings: EvaluationSettings
    topology: CpgTopology

    @classmethod
    def build(cls, description: RobotDescription, settings: EvaluationSettings) -> GaitController:
        """Topology from the robot's morphology."""
        return cls(description=description, settings=settings, topology=robot_topology(description))

    @property
    def edge_keys(self) -> tuple[str, ...]:
        """Names ``"a|b"`` of the CPG edges (one phase lag each)."""
        return tuple(edge_key(a, b) for a, b in self.topology.edge_names())

    def check(self, gait: Gait, source: str = "<gait>") -> None:
        """Raise GaitError unless the gait fits this robot."""
        check_gait(gait, actuated=self.description.actuated, edges=self.edge_keys, source=source)

    def network(self, gaits: Sequence[Gait]) -> Network:
        """The batch of CPG networks of these gaits (R = 1 on rotating and locked joints)."""
        joints = self.description.actuated
        modes = np.array([[g.modes[j] for j in joints] for g in gaits], dtype=object)
        amp = np.array([[g.amplitude(j) for j in joints] for g in gaits])
        off = np.array([[g.offset(j) for j in joints] for g in gaits])
        psi = np.array([[g.psi[e] for e in self.edge_keys] for g in gaits]).reshape(len(gaits), -1)
        s = self.settings
        return gait_network(topology=self.topology, modes=mode_codes(modes), R=amp, X=off, psi=psi,
                            nu_hz=s.nu_hz, w=s.coupling_weight, a=s.amplitude_gain)

    def max_step(self) -> np.ndarray:
        """Per-joint target slew per timestep (rad), all joints in actuator order."""
        return np.array([JOINT_BY_NAME[j.split("/")[1]].speed_limit_rad_s * self.settings.timestep_s
                         for j in self.description.joints])

    def controls(self, gaits: Sequence[Gait]) -> np.ndarray:
        """Servo targets of every joint at every step: (batch, steps, n_joints), rad.

        Step k applies theta(t_k) of the CPG (t_k = k dt) to the actuated joints, slewed at the
        speed limit; the other joints hold their initial angle.
        """
        s = self.settings
        traj = simulate(self.network(gaits), duration=(s.steps - 1) * s.timestep_s, dt=s.timestep_s)
        joints = self.description.joints
        initial = np.array([self.description.initial_angle(j) for j in joints])
        targets = np.broadcast_to(initial, (len(gaits), s.steps, len(joints))).copy()
        columns = [joints.index(j) for j in self.description.actuated]
        targets[:, :, columns] = traj.theta
        return slew_limit(targets, initial, self.max_step())
