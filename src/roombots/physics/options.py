"""Physics settings (kw-only, SI units), documented in docs/physics.md."""

from __future__ import annotations

from dataclasses import dataclass

from roombots.robot import hardware


@dataclass(frozen=True, kw_only=True)
class PhysicsOptions:
    """Everything of the MuJoCo model that is not the robot itself."""

    timestep_s: float = 0.002
    """Integration step of MuJoCo (s)."""
    integrator: str = "implicitfast"
    """MuJoCo integrator (implicit in the joint damping that models back-EMF)."""
    floor_friction: float = 0.8
    """Sliding friction coefficient between module shell (ABS) and floor."""
    module_friction: float = 0.5
    """Sliding friction between two module shells."""
    servo_kp_nm_per_rad: float = 50.0
    """Proportional gain of each joint's position servo (Nm/rad); output clipped at the torque limit."""
    armature_kg_m2: float = hardware.ARMATURE_KG_M2
    """Reflected gearbox inertia at each joint (rotor inertia x ratio^2)."""
    gravity_m_s2: float = 9.81
    mesh_directions: int = 160
    """Rays used to sample each hemisphere's surface (more: smoother, slower collisions)."""
    contact_sensors: bool = True
    """Compile a contact sensor reporting the deepest robot-robot penetration (for rollouts)."""
    floor_size_m: float = 20.0
    """Half-size of the floor plane."""

    def damping_nm_s_per_rad(self, torque_limit_nm: float, speed_limit_rad_s: float) -> float:
        """Back-EMF damping D = tau_max / omega_max: at full torque the no-load speed is the limit."""
        return torque_limit_nm / speed_limit_rad_s
