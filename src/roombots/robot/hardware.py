"""Hardware numbers of one Roombots module (paper, Section III; ROOMBOTS.md)."""

from __future__ import annotations

import math

MODULE_MASS_KG = 1.4
"""Mass of one module, battery and boards included."""

HEMISPHERES_PER_MODULE = 4
HEMISPHERE_MASS_KG = MODULE_MASS_KG / HEMISPHERES_PER_MODULE

OUTER_TORQUE_LIMIT_NM = 7.0
"""Peak torque of the outer joints M0 and M2."""
CENTER_TORQUE_LIMIT_NM = 5.0
"""Peak torque of the center joint M1."""

OUTER_SPEED_LIMIT_RAD_S = 2.0 * math.pi / 2.0
"""Outer joints: about 2 s per 360 deg."""
CENTER_SPEED_LIMIT_RAD_S = 2.0 * math.pi / 3.0
"""Center joint: about 3 s per 360 deg."""

GEAR_RATIO = 360.0
"""Gearbox ratio (about 360:1)."""

ROTOR_INERTIA_KG_M2 = 1.0e-7
"""Motor rotor inertia (a small coreless DC motor; assumption, documented in docs/physics.md).

The gearbox reflects it to the joint as armature = rotor inertia x ratio^2."""

ARMATURE_KG_M2 = ROTOR_INERTIA_KG_M2 * GEAR_RATIO**2
"""Reflected rotor inertia at the joint (MuJoCo ``armature``), 0.013 kg m^2."""
