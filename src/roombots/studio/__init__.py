"""Roombots Studio: a local web app to draw furniture on the 110 mm grid, plan its seeding
recipe, watch the metamodules assemble it and take the files away (docs/studio.md).

Layer: above ``paper`` and ``viz``, below ``cli``. Every call into the furniture planner goes
through :mod:`roombots.studio.backend`.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.studio.app import create_app
    from roombots.studio.options import StudioOptions
    from roombots.studio.server import serve

__all__ = [
    "StudioOptions",
    "create_app",
    "serve",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "app": ("create_app",),
    "options": ("StudioOptions",),
    "server": ("serve",),
})
