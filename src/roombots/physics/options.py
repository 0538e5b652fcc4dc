"""Physics settings (kw-only, SI units), documented in docs/physics.md."""

from __future__ import annotations

from dataclasses import dataclass

from roombots.robot import hardware

PHYSICS_MODEL_VERSION = 2
"""Version of the simulated physics (servo and contact model); part of every exported MJCF.

1: position servo (kp, forcerange) with back-EMF as passive joint damping, pyramidal cone.
2: DC-motor servo with voltage and current limits (torque incl. back-EMF within the hardware
   limit), gearbox overspeed lock, explicit contact parameters (docs/physics.md).
"""

CONES = ("pyramidal", "elliptic")


@dataclass(frozen=True, kw_only=True)
class PhysicsOptions:
    """Everything of the MuJoCo model that is not the robot itself."""

    timestep_s: float = 0.002
    """Integration step of MuJoCo (s)."""
    integrator: str = "implicitfast"
    """MuJoCo integrator: implicit in the velocity-dependent servo and gearbox forces."""
    floor_friction: float = 0.8
    """Sliding friction coefficient between module shell (ABS) and the structured floor."""
    module_friction: float = 0.5
    """Sliding friction coefficient between two module shells."""
    cone: str = "elliptic"
    """MuJoCo friction cone, ``elliptic`` (Coulomb's cone; converged in the timestep) or ``pyramidal``."""
    impratio: float = 1.0
    """Ratio of frictional to normal constraint impedance (MuJoCo ``impratio``; > 1: less creep)."""
    contact_timeconst_s: float = 0.02
    """Contact stiffness as a time constant (s): MuJoCo ``solref`` = (timeconst, dampratio)."""
    contact_dampratio: float = 1.0
    """Contact damping ratio (``solref`` second value; 1 = critically damped, no bounce)."""
    contact_impedance: tuple[float, float, float] = (0.9, 0.95, 0.001)
    """MuJoCo ``solimp`` (d0, dwidth, width in m) of every contact."""
    rolling_friction_m: float = 0.0001
    """Rolling friction (m) of every contact (``condim`` 3 ignores it; kept for condim 6)."""
    torsional_friction_m: float = 0.005
    """Torsional friction (m) of every contact (``condim`` 3 ignores it; kept for condim 4)."""
    servo_kp_nm_per_rad: float = 50.0
    """Proportional gain of each joint's position servo (Nm/rad), in torque space."""
    supply_voltage_v: float = 12.0
    """Motor supply voltage (V); with the stall torque and no-load speed it fixes K and R."""
    armature_kg_m2: float = hardware.ARMATURE_KG_M2
    """Reflected gearbox inertia at each joint (rotor inertia x ratio^2)."""
    lock_damping_nm_s_per_rad: float = 100.0
    """Stiffness K_g of the gearbox overspeed lock (Nm s/rad) beyond its onset speed."""
    lock_onset: float = 0.95
    """Onset of the overspeed lock as a fraction of the joint's speed limit."""
    gravity_m_s2: float = 9.81
    mesh_directions: int = 160
    """Rays used to sample each hemisphere's surface (more: smoother, slower collisions)."""
    contact_sensors: bool = True
    """Compile a contact sensor reporting the deepest robot-robot penetration (for rollouts)."""
    floor_size_m: float = 20.0
    """Half-size of the floor plane."""

    def __post_init__(self) -> None:
        if self.cone not in CONES:
            raise ValueError(f"physics options: cone must be one of {CONES}, got {self.cone!r}")
        if not 0.0 < self.lock_onset <= 1.0:
            raise ValueError(f"physics options: lock_onset must lie in (0, 1], got {self.lock_onset}")
