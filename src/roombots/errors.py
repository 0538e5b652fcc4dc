"""Errors a user can act on. The CLI prints them as one line and exits with code 2."""


class RoombotsError(Exception):
    """Base class of every error caused by bad input (files, parameters, options)."""


class DescriptionError(RoombotsError):
    """A robot description (YAML) is malformed or physically impossible."""


class GaitError(RoombotsError):
    """A gait or CPG network file is malformed."""


class RecipeError(RoombotsError):
    """A seeding recipe is malformed or cannot be built."""


class GoalError(RoombotsError):
    """A furniture goal file is malformed, or its structure cannot be planned (a refusal)."""
