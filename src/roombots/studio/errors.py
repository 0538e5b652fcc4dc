"""Errors of the studio's API; each is one line and maps to one HTTP status (docs/studio.md)."""

from __future__ import annotations

from roombots.errors import RoombotsError


class StudioError(RoombotsError):
    """A request the studio cannot serve; ``status`` is its HTTP status code."""

    status = 400


class NotFound(StudioError):
    """An unknown library piece, robot, job or job file (HTTP 404)."""

    status = 404


class Refused(StudioError):
    """The planner refused the goal or type; the message is its one-line reason (HTTP 422)."""

    status = 422


class NotReady(StudioError):
    """A job's file asked for before the job has written it (HTTP 409)."""

    status = 409
