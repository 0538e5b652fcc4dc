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
from roombots.cpg.fast.jit import Backend, njit, use_numba
from roombots.physics.servo import control_count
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


def slew_limit(targets: np.ndarray, start: np.ndarray, max_step: np.ndarray, *,
               backend: Backend = "auto") -> np.ndarray:
    """Servo firmware slew: each step the target moves at most ``speed limit x dt``.

    u_k = u_{k-1} + clip(theta_k - u_{k-1}, -omega_max dt, +omega_max dt),  u_{-1} = start.
    ``targets`` (batch, steps, n), ``start`` (n,) or (batch, n), ``max_step`` (n,).
    The recurrence runs step by step (it is not associative): one compiled loop
    (``backend="numba"``, the default when numba is importable) or four in-place numpy calls per
    step (``"numpy"``, the reference); both clip as ``minimum(maximum(x, -m), m)``, exactly
    ``np.clip`` (NaN propagates), and give the same numbers bit for bit.
    """
    shape = targets[:, 0].shape
    upper = np.broadcast_to(np.asarray(max_step, dtype=float), shape).copy()  # same shapes: numpy's fast loops
    current = np.array(np.broadcast_to(start, shape), dtype=float, order="C")  # own C-ordered buffer
    if use_numba(backend):
        theta = np.ascontiguousarray(targets, dtype=float)
        out = np.empty_like(theta)
        _slew_kernel(theta, out, current, upper)
        return out
    lower = -upper
    steps = np.ascontiguousarray(targets.transpose(1, 0, 2), dtype=float)  # time-major, slewed in place
    move = np.empty_like(current)
    sub, maximum, minimum, add = np.subtract, np.maximum, np.minimum, np.add
    for step in steps:
        sub(step, current, move)
        maximum(move, lower, out=move)
        minimum(move, upper, out=move)
        add(current, move, current)
        step[...] = current
    return steps.transpose(1, 0, 2).copy()


@njit
def _slew_kernel(theta, out, current, upper):  # type: ignore[no-untyped-def]
    """The slew recurrence of ``theta`` into ``out`` (batch, steps, n); ``current`` (batch, n) holds
    u_{-1} (overwritten), ``upper`` (batch, n) the largest step."""
    batch, steps, n = out.shape
    for b in range(batch):
        u = current[b]
        m = upper[b]
        for k in range(steps):
            for o in range(n):  # independent chains side by side, memory in order
                move = theta[b, k, o] - u[o]
                if move < -m[o]:  # maximum(move, -m); a NaN move stays NaN
                    move = -m[o]
                if move > m[o]:  # minimum(move, m)
                    move = m[o]
                u[o] = u[o] + move
                out[b, k, o] = u[o]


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

    def controls(self, gaits: Sequence[Gait], *, fast: bool = True, backend: Backend = "auto") -> np.ndarray:
        """The model's controls at every step: (batch, steps, nu), servo targets in rad.

        Columns ``0 .. n-1`` are the servo targets of all joints (description order), columns
        ``n .. 2n-1`` the inert inputs of the gearbox elements (0; docs/physics.md). Step k
        applies theta(t_k) of the CPG (t_k = k dt) to the actuated joints, slewed at the speed
        limit; the other joints hold their initial angle (the slew leaves them there, so only the
        actuated joints are slewed). ``fast=False`` integrates the CPG on the general
        step-by-step path instead of the fast one (equal to round-off; see roombots.cpg.fast.path);
        ``backend`` picks the compiled (``"numba"``) or numpy loops of the fast path and the slew.
        """
        s = self.settings
        traj = simulate(self.network(gaits), duration=(s.steps - 1) * s.timestep_s, dt=s.timestep_s,
                        fast=fast, backend=backend)
        joints = self.description.joints
        initial = np.array([self.description.initial_angle(j) for j in joints])
        columns = [joints.index(j) for j in self.description.actuated]
        targets = np.zeros((len(gaits), s.steps, control_count(len(joints))))
        targets[:, :, :len(joints)] = initial
        targets[:, :, columns] = slew_limit(traj.theta, initial[columns], self.max_step()[columns],
                                                 backend=backend)
        return targets
