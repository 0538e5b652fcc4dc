"""Physical collisions during execution (ROOMBOTS.md: penetration deeper than 2 mm).

Between two metamodules, or between two parts of one metamodule that are not joined by a joint
or docked face to face (those pairs are excluded in the model and never make contacts, so any
contact between two geoms of one metamodule is a non-adjacent self-contact). One collision is
counted per onset: a pair that passes 2 mm counts again only after it has separated (below 2 mm).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from roombots.assembly.world import AssemblyModel
from roombots.robot.solid import PENETRATION_TOLERANCE_M


@dataclass(frozen=True, kw_only=True)
class Collision:
    """One collision onset."""

    time_s: float
    metamodules: tuple[int, int]
    """Owners of the two geoms (equal for a self-contact)."""
    geoms: tuple[str, str]
    depth_m: float
    """Penetration when first seen (m); ``peak_depth_m`` of the monitor has the deepest."""

    def to_json(self) -> dict[str, object]:
        """JSON form."""
        return {"t": round(self.time_s, 4), "metamodules": list(self.metamodules), "geoms": list(self.geoms),
                "depth_m": self.depth_m, "self": self.metamodules[0] == self.metamodules[1]}


@dataclass(kw_only=True)
class ContactMonitor:
    """Counts collision onsets between robot parts."""

    am: AssemblyModel
    collisions: list[Collision] = field(default_factory=list)
    peak_depth_m: float = 0.0
    """Deepest robot-robot penetration seen (m)."""
    _active: set[tuple[int, int]] = field(default_factory=set)

    def check(self, data: mujoco.MjData, time_s: float) -> list[Collision]:
        """Look at the current contacts; return the new collisions."""
        n = data.ncon
        if n == 0:
            self._active.clear()
            return []
        geom = np.asarray(data.contact.geom[:n])
        dist = np.asarray(data.contact.dist[:n])
        o1, o2 = self.am.geom_owner[geom[:, 0]], self.am.geom_owner[geom[:, 1]]
        robot = (o1 >= 0) & (o2 >= 0)
        if robot.any():
            self.peak_depth_m = max(self.peak_depth_m, float(-dist[robot].min()))
        deep = robot & (dist < -PENETRATION_TOLERANCE_M)
        now = {(int(a), int(b)) for a, b in geom[deep]}
        new = []
        for g1, g2 in sorted(now - self._active):
            k = int(np.flatnonzero(deep & (geom[:, 0] == g1) & (geom[:, 1] == g2))[0])
            m = self.am.model
            new.append(Collision(time_s=time_s, metamodules=(int(o1[k]), int(o2[k])),
                                 geoms=(m.geom(g1).name, m.geom(g2).name), depth_m=float(-dist[k])))
        self._active = now
        self.collisions.extend(new)
        return new
