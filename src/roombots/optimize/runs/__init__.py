"""Optimisation runs: the optimizer factory, checkpoints, experiments whose every evaluation is
stored in SQLite (resumable to the same evaluations after a crash), and the export of stored
evaluations.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.optimize.runs.checkpoint import dumps, load_checkpoint, loads, save_checkpoint
    from roombots.optimize.runs.experiment import (
        Experiment,
        IterationReport,
        RunSpec,
        best_gait_file,
        check_spec,
        evaluation_settings,
        run_summary,
    )
    from roombots.optimize.runs.export import export_evaluations
    from roombots.optimize.runs.factory import ALGORITHMS, make_optimizer, restore_optimizer
    from roombots.optimize.runs.store import DONE, RUNNING, ExperimentStore

__all__ = [
    "ALGORITHMS",
    "DONE",
    "Experiment",
    "ExperimentStore",
    "IterationReport",
    "RUNNING",
    "RunSpec",
    "best_gait_file",
    "check_spec",
    "dumps",
    "evaluation_settings",
    "export_evaluations",
    "load_checkpoint",
    "loads",
    "make_optimizer",
    "restore_optimizer",
    "run_summary",
    "save_checkpoint",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "checkpoint": ("dumps", "load_checkpoint", "loads", "save_checkpoint"),
    "experiment": (
        "Experiment", "IterationReport", "RunSpec", "best_gait_file", "check_spec", "evaluation_settings",
        "run_summary",
    ),
    "export": ("export_evaluations",),
    "factory": ("ALGORITHMS", "make_optimizer", "restore_optimizer"),
    "store": ("DONE", "ExperimentStore", "RUNNING"),
})
