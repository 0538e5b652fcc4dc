"""Roombots modules and the robots built from them: kinematics, metamodules, shapes, robot files.

A module is four hemispheres on three continuous joints with ten sockets (ROOMBOTS.md); a
metamodule is two modules docked in series, in one of four types (PAR, SRS, PER, SRZ) with
1296 lattice configurations and the paper's five shapes. Any structure of modules is a
:class:`RobotDescription`, read from a YAML robot file (docs/robots.md) or a built-in name.
Everything here is pure geometry (no physics); ``physics`` builds the MuJoCo model from it.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.robot.assembly import Assembly, actuated_neighbours, assemble, body_joint_edges, dock_transform
    from roombots.robot.description import Dock, RobotDescription, Socket
    from roombots.robot.hardware import (
        CENTER_SPEED_LIMIT_RAD_S,
        CENTER_TORQUE_LIMIT_NM,
        MODULE_MASS_KG,
        OUTER_SPEED_LIMIT_RAD_S,
        OUTER_TORQUE_LIMIT_NM,
    )
    from roombots.robot.kinematics import axis_angle_matrix, joint_matrix, module_lattice_poses, module_poses
    from roombots.robot.loader import BUILTIN_ROBOTS, builtin_names, load_robot, parse_robot, validate
    from roombots.robot.metamodule import (
        METAMODULE_JOINTS,
        LatticeConfiguration,
        MetamoduleType,
        all_configurations,
        cells,
        continuous_poses,
        dock_offset,
        dock_offset_matrix,
        head_frame,
        lattice_poses,
    )
    from roombots.robot.module import (
        ACTIVE_CONNECTORS,
        CUBE_CENTRE,
        CUBE_OF,
        DIAGONAL_SIDE,
        END_SWAP,
        HEMISPHERES,
        JOINT_BY_NAME,
        JOINT_NAMES,
        JOINTS,
        JointKind,
        JointSpec,
    )
    from roombots.robot.shapes import Shape, classify, shape_counts
    from roombots.robot.solid import PENETRATION_TOLERANCE_M, boundary_points, contains, volume_samples

__all__ = [
    "ACTIVE_CONNECTORS",
    "Assembly",
    "BUILTIN_ROBOTS",
    "CENTER_SPEED_LIMIT_RAD_S",
    "CENTER_TORQUE_LIMIT_NM",
    "CUBE_CENTRE",
    "CUBE_OF",
    "DIAGONAL_SIDE",
    "Dock",
    "END_SWAP",
    "HEMISPHERES",
    "JOINTS",
    "JOINT_BY_NAME",
    "JOINT_NAMES",
    "JointKind",
    "JointSpec",
    "LatticeConfiguration",
    "METAMODULE_JOINTS",
    "MODULE_MASS_KG",
    "MetamoduleType",
    "OUTER_SPEED_LIMIT_RAD_S",
    "OUTER_TORQUE_LIMIT_NM",
    "PENETRATION_TOLERANCE_M",
    "RobotDescription",
    "Shape",
    "Socket",
    "actuated_neighbours",
    "all_configurations",
    "assemble",
    "axis_angle_matrix",
    "body_joint_edges",
    "boundary_points",
    "builtin_names",
    "cells",
    "classify",
    "contains",
    "continuous_poses",
    "dock_offset",
    "dock_offset_matrix",
    "dock_transform",
    "head_frame",
    "joint_matrix",
    "lattice_poses",
    "load_robot",
    "module_lattice_poses",
    "module_poses",
    "parse_robot",
    "shape_counts",
    "validate",
    "volume_samples",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "assembly": ("Assembly", "actuated_neighbours", "assemble", "body_joint_edges", "dock_transform"),
    "description": ("Dock", "RobotDescription", "Socket"),
    "hardware": (
        "CENTER_SPEED_LIMIT_RAD_S", "CENTER_TORQUE_LIMIT_NM", "MODULE_MASS_KG", "OUTER_SPEED_LIMIT_RAD_S",
        "OUTER_TORQUE_LIMIT_NM",
    ),
    "kinematics": ("axis_angle_matrix", "joint_matrix", "module_lattice_poses", "module_poses"),
    "loader": ("BUILTIN_ROBOTS", "builtin_names", "load_robot", "parse_robot", "validate"),
    "metamodule": (
        "LatticeConfiguration", "METAMODULE_JOINTS", "MetamoduleType", "all_configurations", "cells",
        "continuous_poses", "dock_offset", "dock_offset_matrix", "head_frame", "lattice_poses",
    ),
    "module": (
        "ACTIVE_CONNECTORS", "CUBE_CENTRE", "CUBE_OF", "DIAGONAL_SIDE", "END_SWAP", "HEMISPHERES", "JOINTS",
        "JOINT_BY_NAME", "JOINT_NAMES", "JointKind", "JointSpec",
    ),
    "shapes": ("Shape", "classify", "shape_counts"),
    "solid": ("PENETRATION_TOLERANCE_M", "boundary_points", "contains", "volume_samples"),
})
