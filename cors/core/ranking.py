"""The commonsense ranking: ordered tie groups over regions and the route length ``len``.

A ranking lists what to avoid most first (Section IV-C of the CoRS paper). Its text form
is ``"box = ladder > len > sticker"``: ``>`` orders, ``=`` ties. ``len`` stands alone in its
group. A region above ``len`` costs more than any detour around it; a region below ``len``
matters only between routes of equal length.

:func:`as_ranking` is the one place where a flexible ranking argument (text, a
:class:`Ranking`, or a list of groups) becomes a :class:`Ranking`.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property

from cors.errors import RankingError

LEN = "len"
"""The element of a ranking that stands for the length of the route."""


@dataclass(frozen=True)
class Ranking:
    """Tie groups from most to least to be avoided, over region ids and :data:`LEN`."""

    groups: tuple[tuple[str, ...], ...]

    def __post_init__(self) -> None:
        seen: set[str] = set()
        groups = tuple(tuple(g) for g in self.groups)
        object.__setattr__(self, "groups", groups)
        for group in groups:
            if not group:
                raise RankingError("a ranking has an empty group")
            for item in group:
                if not isinstance(item, str) or not item:
                    raise RankingError(f"ranking item {item!r} must be a non-empty string")
                if item in seen:
                    raise RankingError(f"{item!r} appears more than once in the ranking")
                seen.add(item)
            if LEN in group and len(group) > 1:
                others = " = ".join(i for i in group if i != LEN)
                raise RankingError(f"'len' must stand alone in its group, not tied with {others}")
        if LEN not in seen:
            raise RankingError(
                "the ranking has no 'len': say where the route length stands, e.g. 'wet > len'"
            )

    # -- forms ---------------------------------------------------------------------------

    @classmethod
    def parse(cls, text: str) -> Ranking:
        """Parse the text form, e.g. ``"box = ladder > len > sticker"``."""
        if not isinstance(text, str) or not text.strip():
            raise RankingError("the ranking is empty; write e.g. 'wet > len > sticker'")
        groups = []
        for i, part in enumerate(text.split(">")):
            items = [item.strip() for item in part.split("=")]
            if any(not item for item in items):
                raise RankingError(
                    f"ranking {text!r}: group {i + 1} has an empty name "
                    "(write 'a = b > len', with a name on each side of '=' and '>')"
                )
            bad = [item for item in items if any(c.isspace() for c in item)]
            if bad:
                raise RankingError(
                    f"ranking {text!r}: {bad[0]!r} is not one name; separate names with '>' or '='"
                )
            groups.append(tuple(items))
        return cls(tuple(groups))

    @classmethod
    def from_json(cls, data: Sequence[Sequence[str]]) -> Ranking:
        """From the JSON form ``[["box", "ladder"], ["len"], ["sticker"]]``."""
        if isinstance(data, str) or not isinstance(data, Sequence):
            raise RankingError(f"a ranking in JSON is a list of lists of names, got {data!r}")
        groups = []
        for group in data:
            if isinstance(group, str) or not isinstance(group, Sequence):
                raise RankingError(f"ranking group {group!r} must be a list of names")
            groups.append(tuple(group))
        return cls(tuple(groups))

    def to_json(self) -> list[list[str]]:
        return [list(g) for g in self.groups]

    def __str__(self) -> str:
        return " > ".join(" = ".join(g) for g in self.groups)

    # -- queries -------------------------------------------------------------------------

    @cached_property
    def level(self) -> dict[str, int]:
        """The level (0 = most to be avoided) of every item."""
        return {item: i for i, group in enumerate(self.groups) for item in group}

    @property
    def len_level(self) -> int:
        return self.level[LEN]

    @property
    def regions(self) -> list[str]:
        """The regions in ranking order (ties in their written order)."""
        return [item for group in self.groups for item in group if item != LEN]

    def above_len(self, region: str) -> bool:
        """Whether ``region`` is to be avoided where a route allows (ranked above ``len``)."""
        return self.level[region] < self.len_level

    def check_regions(self, regions: Iterable[str]) -> None:
        """Raise :class:`RankingError` unless the ranking covers exactly ``regions``."""
        regions = list(regions)
        missing = [r for r in regions if r not in self.level]
        unknown = [r for r in self.regions if r not in set(regions)]
        problems = []
        if missing:
            problems.append("leaves out region " + ", ".join(repr(r) for r in missing))
        if unknown:
            problems.append(
                "names " + ", ".join(repr(r) for r in unknown) + ", not a region of the map"
            )
        if problems:
            known = ", ".join(repr(r) for r in regions) or "none"
            raise RankingError(
                f"ranking '{self}' " + " and ".join(problems) + f" (the map's regions: {known})"
            )


RankingLike = Ranking | str | Sequence[Sequence[str]]


def as_ranking(spec: RankingLike) -> Ranking:
    """Normalise a ranking argument: a :class:`Ranking`, its text form, or its JSON form."""
    if isinstance(spec, Ranking):
        return spec
    if isinstance(spec, str):
        return Ranking.parse(spec)
    return Ranking.from_json(spec)


def uniform(regions: Iterable[str]) -> Ranking:
    """Every region tied one level above ``len`` (the Uniform caution baseline)."""
    regions = tuple(regions)
    return Ranking(((regions,) if regions else ()) + ((LEN,),))


def all_above_len(reference: Ranking) -> Ranking:
    """``reference``'s order of regions with ``len`` moved below all of them (Oracle ranking)."""
    groups = tuple(tuple(i for i in g if i != LEN) for g in reference.groups)
    return Ranking(tuple(g for g in groups if g) + ((LEN,),))
