"""Typer applications of the command groups; command modules register on these."""

import typer

app = typer.Typer(
    name="roombots",
    help="Roombots: self-reconfiguring modular robots that become furniture.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
    rich_markup_mode=None,  # plain click help: typer's rich help loads rich.markdown (0.1 s of start-up CPU)
)
robot_app = typer.Typer(help="Robot descriptions: show, export MJCF, render.", no_args_is_help=True)
metamodule_app = typer.Typer(help="Metamodule lattice configurations.", no_args_is_help=True)
cpg_app = typer.Typer(help="Central pattern generator networks (paper eqs. 3-5).", no_args_is_help=True)
gait_app = typer.Typer(help="Gaits: evaluate, random search, optimize, video.", no_args_is_help=True)
bench_app = typer.Typer(help="Benchmarks (ratios measured side by side).", no_args_is_help=True)
reproduce_app = typer.Typer(help="Reproduce the paper's figures and tables.", no_args_is_help=True)
reconfig_app = typer.Typer(help="Distributed reconfiguration on the structured grid.", no_args_is_help=True)
furniture_app = typer.Typer(help="Furniture from any shape: goal files, planner, assembly.", no_args_is_help=True)

app.add_typer(robot_app, name="robot")
app.add_typer(metamodule_app, name="metamodule")
app.add_typer(cpg_app, name="cpg")
app.add_typer(gait_app, name="gait")
app.add_typer(bench_app, name="bench")
app.add_typer(reproduce_app, name="reproduce")
app.add_typer(reconfig_app, name="reconfig")
app.add_typer(furniture_app, name="furniture")
