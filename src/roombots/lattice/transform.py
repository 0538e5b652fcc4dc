"""Rigid lattice transforms: an exact rotation and an integer translation."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.lattice import rotations as rot
from roombots.lattice.cells import Cell


@dataclass(frozen=True, slots=True)
class LatticeTransform:
    """``p -> rotation @ p + translation`` with exact integers (translation in cells)."""

    rotation: rot.Rotation = rot.IDENTITY
    translation: Cell = (0, 0, 0)

    def __matmul__(self, other: LatticeTransform) -> LatticeTransform:
        """Composition ``self @ other`` (apply ``other`` first)."""
        r = rot.compose(self.rotation, other.rotation)
        t = rot.apply(self.rotation, other.translation)
        return LatticeTransform(r, (t[0] + self.translation[0], t[1] + self.translation[1],
                                    t[2] + self.translation[2]))

    def inverse(self) -> LatticeTransform:
        """The inverse transform."""
        r_inv = rot.inverse(self.rotation)
        t = rot.apply(r_inv, self.translation)
        return LatticeTransform(r_inv, (-t[0], -t[1], -t[2]))

    def point(self, p: Cell) -> Cell:
        """Transform a point (a cell centre)."""
        v = rot.apply(self.rotation, p)
        return (v[0] + self.translation[0], v[1] + self.translation[1], v[2] + self.translation[2])

    def vector(self, v: Cell) -> Cell:
        """Transform a direction (rotation only)."""
        return rot.apply(self.rotation, v)

    @staticmethod
    def about_point(rotation: rot.Rotation, pivot: Cell) -> LatticeTransform:
        """Rotation about an axis through an integer ``pivot``: p -> R (p - pivot) + pivot."""
        rp = rot.apply(rotation, pivot)
        return LatticeTransform(rotation, (pivot[0] - rp[0], pivot[1] - rp[1], pivot[2] - rp[2]))

    @staticmethod
    def translate(t: Cell) -> LatticeTransform:
        """Pure translation."""
        return LatticeTransform(rot.IDENTITY, t)

    def matrix(self) -> np.ndarray:
        """4x4 homogeneous matrix (float, translation in cells)."""
        m = np.eye(4)
        m[:3, :3] = rot.as_array(self.rotation)
        m[:3, 3] = self.translation
        return m
