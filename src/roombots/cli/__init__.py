"""The ``roombots`` command-line tool: typer command groups that parse options, call one function of
the layers below (mostly :mod:`roombots.paper`) and print its result.

Top layer: nothing imports from here, so the face exports no names. The entry point is
:func:`roombots.cli.main.main` (a user error becomes one stderr line and exit code 2).
"""

__all__: list[str] = []
