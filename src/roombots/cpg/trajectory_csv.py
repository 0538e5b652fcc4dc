"""Write a CPG trajectory as CSV: ``t`` then ``theta:NAME, phi:NAME, r:NAME`` per oscillator."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from roombots.cpg.arrays import FloatArray
from roombots.cpg.integrate import Trajectory


def trajectory_columns(names: Sequence[str]) -> list[str]:
    """Header of the CSV: ``t``, then per oscillator ``theta:NAME``, ``phi:NAME``, ``r:NAME``."""
    return ["t"] + [f"{kind}:{name}" for name in names for kind in ("theta", "phi", "r")]


def trajectory_table(trajectory: Trajectory, *, member: int = 0) -> FloatArray:
    """The CSV body of one batch member, (steps+1, 1 + 3 n_osc), in the column order above."""
    b = member
    per_osc = np.stack(
        [trajectory.theta[b], trajectory.phi[b], trajectory.r[b]], axis=-1
    )  # (steps+1, n_osc, 3)
    rows = per_osc.reshape(per_osc.shape[0], -1)
    table: FloatArray = np.column_stack([trajectory.t, rows])
    return table


def write_trajectory_csv(
    path: str | Path, trajectory: Trajectory, *, names: Sequence[str], member: int = 0
) -> int:
    """Write one batch member to ``path``; returns the row count.

    Numbers are written as the shortest text that reads back to the same float64.
    """
    table = trajectory_table(trajectory, member=member)
    lines = [",".join(trajectory_columns(names))]
    lines += [",".join(map(repr, row)) for row in table.tolist()]
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")
    return int(table.shape[0])
