"""Situation catalogues: what can be seen in a region, how to draw it, whether it is critical.

Format: docs/floorplan-format.md ("Situation catalogue"). A source description is what a
camera shows, in neutral words; :data:`JUDGMENT_WORDS` lists words that would pass a
judgment instead and are rejected when a catalogue is loaded.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from cors.benchmark.errors import BenchmarkError
from cors.kinds import COMMON_PROP_KEYS, PROPS
from cors.mapfile import read_data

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
class Situation:
    """A catalogue entry: id, neutral source description, critical flag, drawing recipe."""

    id: str
    description: str
    critical: bool
    props: list[dict] = field(default_factory=list)


def prop_problems(where: str, prop: Any) -> list[str]:
    """Why ``prop`` is not a valid drawing instruction, one line each."""
    if not isinstance(prop, Mapping):
        return [f"{where}: a prop must be a mapping with kind and at"]
    kind = prop.get("kind")
    if kind not in PROPS:
        return [f"{where}: unknown prop kind {kind!r}; known kinds: {', '.join(PROPS)}"]
    keys = PROPS[kind].keys
    problems = []
    at = prop.get("at")
    if not (
        isinstance(at, list)
        and len(at) == 2
        and all(isinstance(c, (int, float)) and 0 <= c <= 1 for c in at)
    ):
        problems.append(f"{where} ({kind}): at must be [u, v] in region-relative coordinates 0..1")
    size = prop.get("size")
    if size is not None and not (
        isinstance(size, list)
        and len(size) == 2
        and all(isinstance(c, (int, float)) and c > 0 for c in size)
    ):
        problems.append(f"{where} ({kind}): size must be [w, d] in metres")
    extra = set(prop) - set(COMMON_PROP_KEYS) - set(keys)
    if extra:
        problems.append(f"{where} ({kind}): unknown key(s) {', '.join(sorted(extra))}")
    for key, allowed in keys.items():
        if key not in prop or allowed is None:
            continue
        if prop[key] not in allowed or type(prop[key]) is not type(allowed[0]):
            shown = ", ".join(str(a).lower() if isinstance(a, bool) else str(a) for a in allowed)
            problems.append(f"{where} ({kind}): {key} {prop[key]!r} is not one of {shown}")
    return problems


def parse_catalogue(data: Any, env_id: str, source: str) -> dict[str, Situation]:
    """The situations of a parsed ``situations.yaml``; :class:`BenchmarkError` lists every problem."""
    problems: list[str] = []
    if not isinstance(data, Mapping) or not isinstance(data.get("situations"), Mapping):
        raise BenchmarkError(f"{source}: the file must hold env: ... and situations: {{id: ...}}")
    if data.get("env") != env_id:
        problems.append(f"env is {data.get('env')!r}, expected {env_id!r}")
    out: dict[str, Situation] = {}
    for sid, spec in data["situations"].items():
        where = f"situation {sid!r}"
        if not isinstance(spec, Mapping):
            problems.append(f"{where}: must be a mapping")
            continue
        unknown = set(spec) - {"description", "critical", "props"}
        if unknown:
            problems.append(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")
        desc = spec.get("description")
        if not isinstance(desc, str) or not desc.strip():
            problems.append(f"{where}: needs a description")
            desc = ""
        bad = judgment_words_in(desc)
        if bad:
            problems.append(
                f"{where}: the description passes judgment ({', '.join(bad)}); describe what is seen"
            )
        if not isinstance(spec.get("critical"), bool):
            problems.append(f"{where}: critical must be true or false")
        props = spec.get("props")
        if not isinstance(props, list) or not props:
            problems.append(f"{where}: needs at least one prop")
            props = []
        for i, prop in enumerate(props):
            problems += prop_problems(f"{where} props[{i}]", prop)
        out[str(sid)] = Situation(
            str(sid),
            desc,
            bool(spec.get("critical")),
            [dict(p) for p in props if isinstance(p, Mapping)],
        )
    texts: dict[str, str] = {}
    for s in out.values():
        if s.description in texts:
            problems.append(
                f"situations {texts[s.description]!r} and {s.id!r} have the same description"
            )
        texts[s.description] = s.id
    if problems:
        raise BenchmarkError(
            f"{source}: "
            + (
                "\n  - ".join([f"{len(problems)} problems:", *problems])
                if len(problems) > 1
                else problems[0]
            )
        )
    return out


def load_catalogue(path: str | Path, env_id: str) -> dict[str, Situation]:
    """Read and check a situation catalogue."""
    return parse_catalogue(read_data(path), env_id, str(path))
