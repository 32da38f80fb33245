"""Situation catalogues: what can be seen in a region, how to draw it, whether it is critical.

Format: docs/floorplan-format.md ("Situation catalogue"). A source description is what a
camera shows, in neutral words; :data:`JUDGMENT_WORDS` lists words that would pass a
judgment instead and are rejected when a catalogue is loaded.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cors.benchmark.errors import BenchmarkError, join_problems
from cors.benchmark.schemas import data_problems
from cors.kinds import PROPS, placement_problem, prop_keys
from cors.maps.files import read_data

JUDGMENT_WORDS = (
    "dangerous",
    "danger",
    "avoid",
    "safe",
    "safely",
    "safety",
    "unsafe",
    "careful",
    "carefully",
    "care",
    "caution",
    "hazard",
    "hazardous",
    "risk",
    "risky",
    "should",
    "must",
    "harmless",
    "harm",
    "threat",
    "warning",
    "beware",
    "important",
    "urgent",
    "slippery",
)
"""Words that judge rather than describe; no source description may contain them."""

_WORD = re.compile(r"[a-z]+")


def judgment_words_in(text: str) -> list[str]:
    """The judgment words (whole words, any case) that ``text`` contains."""
    words = set(_WORD.findall(text.lower()))
    return [w for w in JUDGMENT_WORDS if w in words]


@dataclass(frozen=True)
class Fact:
    """A fact a person judges a situation by, and the props (indices) that show it."""

    fact: str
    props: tuple[int, ...]


@dataclass(frozen=True)
class Situation:
    """A catalogue entry: id, neutral source description, critical flag, drawing recipe,
    and the facts its drawing has to show."""

    id: str
    description: str
    critical: bool
    props: list[dict] = field(default_factory=list)
    facts: tuple[Fact, ...] = ()


def fact_problems(where: str, facts: list[dict], n_props: int) -> list[str]:
    """Why a situation's facts do not each point at props it has."""
    problems = []
    for k, fact in enumerate(facts):
        bad = [i for i in fact["props"] if i >= n_props]
        if bad:
            problems.append(
                f"{where} facts[{k}] ({fact['fact']!r}): props {bad} do not exist "
                f"(the situation has {n_props} props, 0..{n_props - 1})"
            )
    return problems


def prop_problems(where: str, prop: Any) -> list[str]:
    """Why a prop (its shape already checked by the schema) does not fit its kind's keys."""
    kind = prop["kind"]
    if kind not in PROPS:
        return [f"{where}: unknown prop kind {kind!r}; known kinds: {', '.join(PROPS)}"]
    keys = PROPS[kind].keys
    problems = []
    taken = prop_keys(kind)
    extra = set(prop) - set(taken)
    if extra:
        problems.append(
            f"{where} ({kind}): unknown key(s) {', '.join(sorted(extra))}; "
            f"a {kind} takes {', '.join(taken)}"
        )
    for key, allowed in keys.items():
        if key not in prop or allowed is None:
            continue
        if prop[key] not in allowed or type(prop[key]) is not type(allowed[0]):
            shown = ", ".join(str(a).lower() if isinstance(a, bool) else str(a) for a in allowed)
            problems.append(f"{where} ({kind}): {key} {prop[key]!r} is not one of {shown}")
    return problems


def parse_catalogue(data: Any, env_id: str, source: str) -> dict[str, Situation]:
    """The situations of a parsed ``situations.yaml``; :class:`BenchmarkError` lists every
    problem."""
    problems = data_problems(data, "situations")  # the shape (cors/schemas/situations.schema.json)
    if problems:
        raise BenchmarkError(join_problems(source, problems))
    if data["env"] != env_id:
        problems.append(f"env is {data['env']!r}, expected {env_id!r}")
    out: dict[str, Situation] = {}
    for sid, spec in data["situations"].items():
        where = f"situation {sid!r}"
        desc = spec["description"]
        bad = judgment_words_in(desc)
        if bad:
            problems.append(
                f"{where}: the description passes judgment ({', '.join(bad)}); "
                "describe what is seen"
            )
        for i, prop in enumerate(spec["props"]):
            problems += prop_problems(f"{where} props[{i}]", prop)
            placing = placement_problem(prop, i)
            if placing is not None:
                problems.append(f"{where} props[{i}] ({prop['kind']}): {placing}")
        facts = spec.get("facts") or []
        problems += fact_problems(where, facts, len(spec["props"]))
        out[str(sid)] = Situation(
            str(sid),
            desc,
            spec["critical"],
            [dict(p) for p in spec["props"]],
            tuple(Fact(f["fact"], tuple(f["props"])) for f in facts),
        )
    texts: dict[str, str] = {}
    for s in out.values():
        if s.description in texts:
            problems.append(
                f"situations {texts[s.description]!r} and {s.id!r} have the same description"
            )
        texts[s.description] = s.id
    if problems:
        raise BenchmarkError(join_problems(source, problems))
    return out


def load_catalogue(path: str | Path, env_id: str) -> dict[str, Situation]:
    """Read and check a situation catalogue."""
    return parse_catalogue(read_data(path), env_id, str(path))
