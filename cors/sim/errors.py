"""The error the simulator raises for a floor plan, situation or camera it cannot use."""

from __future__ import annotations

from cors.errors import ProblemsError


class SceneError(ProblemsError):
    """A floor plan, situation, prop or camera request is malformed or cannot be rendered.

    ``problems`` holds one line per offending item; ``str()`` joins them, so a whole floor
    plan is reported in one message.
    """
