"""The exceptions a user of CoRS can meet, one per kind of failure.

Bad input and "no answer" are different exceptions raised at different times, as in
networkx (``NodeNotFound`` before a search, ``NetworkXNoPath`` after it): a
:class:`MapError` or :class:`RankingError` is raised before any search starts and names the
offending place, edge or region; :class:`NoRoute` is raised by a search that found nothing.

Messages quote input through :func:`clip` and :func:`problems_message`, so no value, however
large, floods the output; :func:`install_hint` words every "pip install" hint the same way.
"""

from __future__ import annotations

import re
import reprlib

MAX_QUOTE = 200
"""At most this many characters of any value are quoted in a message (:func:`clip`)."""

MAX_PROBLEMS_SHOWN = 20
"""A :class:`ProblemsError` message lists at most this many problems, then how many more."""

MAX_LINE = 500
"""A problem line in a message is cut to this many characters."""


_REPR = reprlib.Repr()
_REPR.maxlevel = 3
_REPR.maxstring = MAX_QUOTE
_REPR.maxother = MAX_QUOTE
_REPR.maxlong = 40


def install_hint(extra: str) -> str:
    """How to install the optional dependencies ``extra``, in both forms the README uses."""
    return f"pip install 'cors-planner[{extra}]' (from a checkout: pip install '.[{extra}]')"


def clip(value: object, limit: int = MAX_QUOTE) -> str:
    """A ``repr`` of ``value`` of at most about ``limit`` characters, for quoting input in a
    message: a huge value (a long text, a deep or aliased structure) never floods the output,
    and is never expanded in full to be shown."""
    try:
        text = _REPR.repr(value)
    except ValueError:  # an integer too long to print (Python's int_max_str_digits)
        text = (
            f"<an integer of {value.bit_length()} bits>"
            if isinstance(value, int)
            else "<unprintable>"
        )
    return clip_text(text, limit)


def clip_text(text: str, limit: int = MAX_QUOTE) -> str:
    """``text`` cut to ``limit`` characters, with ``… (N characters)`` when it was cut."""
    if len(text) <= limit:
        return text
    return f"{text[:limit]}… ({len(text)} characters)"


def one_line(message: str) -> str:
    """A message that lists several problems on several lines, as one line for a CLI's
    ``error:``: ``N problems: first; second``."""
    # a line's list bullet ("- ") goes, an option's dashes ("--sample") stay
    parts = [re.sub(r"^\s*-\s+", "", part).strip() for part in message.splitlines() if part.strip()]
    return "".join(
        p + ("" if i == len(parts) - 1 else " " if p.endswith(":") else "; ")
        for i, p in enumerate(parts)
    )


class CorsError(Exception):
    """Base class of every error CoRS raises on purpose."""


def problems_message(source: str | None, problems: list[str]) -> str:
    """One message for every problem of ``source``: one line, or a count and a list of at most
    :data:`MAX_PROBLEMS_SHOWN` lines of at most :data:`MAX_LINE` characters each."""
    prefix = f"{clip_text(source, MAX_LINE)}: " if source else ""
    shown = [clip_text(p, MAX_LINE) for p in problems[:MAX_PROBLEMS_SHOWN]]
    if len(problems) == 1:
        return prefix + shown[0]
    message = prefix + f"{len(problems)} problems:\n" + "\n".join(f"  - {p}" for p in shown)
    if len(problems) > len(shown):
        message += f"\n  … and {len(problems) - len(shown)} more"
    return message


class ProblemsError(CorsError, ValueError):
    """Bad input with one line per offending item in ``problems``; ``str()`` joins them, so a
    whole file is reported in one message, prefixed by its ``source``. The message shows at
    most :data:`MAX_PROBLEMS_SHOWN` problems, each cut to :data:`MAX_LINE` characters;
    ``problems`` keeps them all."""

    def __init__(self, problems: str | list[str], source: str | None = None):
        if isinstance(problems, str):
            problems = [problems]
        self.problems = list(problems)
        self.source = source
        super().__init__(problems_message(source, self.problems))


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
