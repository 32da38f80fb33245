"""The exceptions a user of CoRS can meet, one per kind of failure.

Bad input and "no answer" are different exceptions raised at different times, as in
networkx (``NodeNotFound`` before a search, ``NetworkXNoPath`` after it): a
:class:`MapError` or :class:`RankingError` is raised before any search starts and names the
offending place, edge or region; :class:`NoRoute` is raised by a search that found nothing.
"""

from __future__ import annotations


class CorsError(Exception):
    """Base class of every error CoRS raises on purpose."""


class ProblemsError(CorsError, ValueError):
    """Bad input with one line per offending item in ``problems``; ``str()`` joins them, so a
    whole file is reported in one message, prefixed by its ``source``."""

    def __init__(self, problems: str | list[str], source: str | None = None):
        if isinstance(problems, str):
            problems = [problems]
        self.problems = list(problems)
        self.source = source
        prefix = f"{source}: " if source else ""
        if len(self.problems) == 1:
            message = prefix + self.problems[0]
        else:
            message = prefix + f"{len(self.problems)} problems:\n" + "\n".join(
                f"  - {p}" for p in self.problems
            )
        super().__init__(message)


class MapError(ProblemsError):
    """A map (file, graph or problem endpoints) is malformed."""


class RankingError(CorsError, ValueError):
    """A ranking is malformed or does not fit the regions of the map it is used on."""


class NoRoute(CorsError):
    """No route connects the start to the goal on the map."""

    def __init__(self, start: object, goal: object):
        self.start = start
        self.goal = goal
        super().__init__(f"no route from {start!r} to {goal!r}")


class JudgeError(CorsError):
    """A judge could not give a usable judgment."""


class ModelError(CorsError):
    """A model backend failed (network, provider, configuration)."""
