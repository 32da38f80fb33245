"""The error the simulator raises for a floor plan, situation or camera it cannot use."""

from __future__ import annotations

from cors.errors import CorsError


class SceneError(CorsError, ValueError):
    """A floor plan, situation, prop or camera request is malformed or cannot be rendered.

    ``problems`` holds one line per offending item; ``str()`` joins them, so a whole floor
    plan is reported in one message.
    """

    def __init__(self, problems: str | list[str], source: str | None = None):
        if isinstance(problems, str):
            problems = [problems]
        self.problems = list(problems)
        self.source = source
        prefix = f"{source}: " if source else ""
        if len(self.problems) == 1:
            message = prefix + self.problems[0]
        else:
            message = (
                prefix
                + f"{len(self.problems)} problems:\n"
                + "\n".join(f"  - {p}" for p in self.problems)
            )
        super().__init__(message)
