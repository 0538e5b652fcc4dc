"""The paper wing: every reproduction, drawing, demo and benchmark of Sproewitz et al. 2010 in one
place, above ``optimize``, ``reconfig`` and ``viz``; the CLI only declares the commands.

Fig. 6 (:mod:`~roombots.paper.figure6`), Fig. 7 (:mod:`~roombots.paper.figure7`), Fig. 9
(:mod:`~roombots.paper.figure9`), Fig. 10 (:mod:`~roombots.paper.figure10`), Table 1
(:mod:`~roombots.paper.table1`), one reconfiguration run and the cloud report
(:mod:`~roombots.paper.reconfig_run`), the benchmarks (:mod:`~roombots.paper.bench_eval`,
:mod:`~roombots.paper.bench_reconfig`) and the demo (:mod:`roombots.paper.demo`). The gait
snapshot strips of Figs. 11-12 are :mod:`roombots.viz.video`'s.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.paper.bench_eval import measure_eval
    from roombots.paper.bench_furniture import bench_sizes
    from roombots.paper.bench_reconfig import measure, parse_counts, room_for
    from roombots.paper.figure6 import panel_data, reproduce_figure6
    from roombots.paper.figure7 import draw_figure7, figure7_network, reproduce_figure7
    from roombots.paper.figure9 import draw_fig9, figure9_curves, reproduce_figure9
    from roombots.paper.figure10 import (
        FIG10_MODES,
        FIG10_ROBOTS,
        PAPER_BEST_M_S,
        PAPER_WALKING_MAX_M_S,
        Fig10Options,
        draw_fig10,
        fig10_document,
        reproduce_figure10,
        run_fig10,
        run_seed,
        write_summary,
    )
    from roombots.paper.reconfig_run import (
        ReconfigRunOptions,
        cloud_report,
        cloud_tables,
        parse_kind,
        parse_steps,
        parse_strategy,
        run_reconfiguration,
        save_table,
    )
    from roombots.paper.table1 import (
        INITIAL_SHIFTS,
        PAPER_TABLE1,
        PAPER_TOTALS,
        initial_shift,
        reproduce_table1,
        run_table1,
        table1_markdown,
        totals,
    )

__all__ = [
    "FIG10_MODES",
    "FIG10_ROBOTS",
    "Fig10Options",
    "INITIAL_SHIFTS",
    "PAPER_BEST_M_S",
    "PAPER_TABLE1",
    "PAPER_TOTALS",
    "PAPER_WALKING_MAX_M_S",
    "ReconfigRunOptions",
    "bench_sizes",
    "cloud_report",
    "cloud_tables",
    "draw_fig10",
    "draw_fig9",
    "draw_figure7",
    "fig10_document",
    "figure7_network",
    "figure9_curves",
    "initial_shift",
    "measure",
    "measure_eval",
    "panel_data",
    "parse_counts",
    "parse_kind",
    "parse_steps",
    "parse_strategy",
    "reproduce_figure10",
    "reproduce_figure6",
    "reproduce_figure7",
    "reproduce_figure9",
    "reproduce_table1",
    "room_for",
    "run_fig10",
    "run_reconfiguration",
    "run_seed",
    "run_table1",
    "save_table",
    "table1_markdown",
    "totals",
    "write_summary",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "bench_eval": ("measure_eval",),
    "bench_furniture": ("bench_sizes",),
    "bench_reconfig": ("measure", "parse_counts", "room_for"),
    "figure10": (
        "FIG10_MODES", "FIG10_ROBOTS", "Fig10Options", "PAPER_BEST_M_S", "PAPER_WALKING_MAX_M_S", "draw_fig10",
        "fig10_document", "reproduce_figure10", "run_fig10", "run_seed", "write_summary",
    ),
    "figure6": ("panel_data", "reproduce_figure6"),
    "figure7": ("draw_figure7", "figure7_network", "reproduce_figure7"),
    "figure9": ("draw_fig9", "figure9_curves", "reproduce_figure9"),
    "reconfig_run": (
        "ReconfigRunOptions", "cloud_report", "cloud_tables", "parse_kind", "parse_steps", "parse_strategy",
        "run_reconfiguration", "save_table",
    ),
    "table1": (
        "INITIAL_SHIFTS", "PAPER_TABLE1", "PAPER_TOTALS", "initial_shift", "reproduce_table1", "run_table1",
        "table1_markdown", "totals",
    ),
})
