"""Reading YAML and JSON data files within bounds: every bad file is a one-line MapError.

Map files, floor plans and the benchmark's data files are all read by :func:`read_data`.
A file is refused, with a message naming the line where one is known, when it is larger
than :data:`MAX_FILE_BYTES`, nests deeper than :data:`MAX_DEPTH`, uses YAML aliases that
repeat more than :data:`MAX_ALIAS_VALUES` values (or make a value contain itself), holds an
integer of :data:`MAX_INT` or more, or repeats a key. The limits are in docs/map-format.md.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import yaml

from cors.errors import MapError, clip, clip_text

MAX_FILE_BYTES = 32 * 1024 * 1024
"""A map or data file is at most this large (32 MiB); a larger one is refused unread."""

MAX_DEPTH = 64
"""Lists and mappings nest at most this deep in a file (a map needs 4 levels)."""

MAX_ALIAS_VALUES = 100_000
"""YAML aliases (``*name``) may repeat at most this many values in all, so that a few
lines cannot expand into gigabytes (a "billion laughs" file is refused)."""

MAX_INT = 2**63
"""Integers in a file are smaller than this in magnitude (they fit in 64 bits)."""


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe YAML loader that rejects duplicate keys instead of keeping the last one, and
    bounds how deep values nest and how much aliases expand."""

    def __init__(self, stream: str):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):  # noqa: ANN001 - PyYAML's signature
        if self.check_event(yaml.AliasEvent):
            return super().compose_node(parent, index)
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                line = self.peek_event().start_mark.line + 1
                raise MapError(f"line {line}: values nest deeper than {MAX_DEPTH} levels")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def get_single_node(self):  # noqa: ANN201 - PyYAML's signature
        node = super().get_single_node()
        if node is not None:
            _check_expansion(node)
        return node


def _check_expansion(root: yaml.Node) -> None:
    """Refuse a document whose aliases repeat more than :data:`MAX_ALIAS_VALUES` values, nest
    it deeper than :data:`MAX_DEPTH`, or make a value contain itself."""
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    active: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:  # iterative post-order walk over the node graph, each node once
        node, done = stack.pop()
        key = id(node)
        children = _children(node)
        if done:
            active.discard(key)
            size[key] = 1 + sum(size[id(c)] for c in children)
            depth[key] = 1 + max((depth[id(c)] for c in children), default=0)
            continue
        if key in size:
            continue
        if key in active:
            raise MapError(
                f"line {node.start_mark.line + 1}: a YAML alias makes a value contain itself"
            )
        active.add(key)
        stack.append((node, True))
        for child in children:
            if id(child) in active:
                raise MapError(
                    f"line {child.start_mark.line + 1}: a YAML alias makes a value contain itself"
                )
            if id(child) not in size:
                stack.append((child, False))
    repeated = size[id(root)] - len(size)
    if repeated > MAX_ALIAS_VALUES:
        raise MapError(
            f"YAML aliases repeat {repeated} values (at most {MAX_ALIAS_VALUES}); "
            "write the values out"
        )
    if depth[id(root)] > MAX_DEPTH:
        raise MapError(f"values nest deeper than {MAX_DEPTH} levels (through YAML aliases)")


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def _construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False):
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        line = key_node.start_mark.line + 1
        if is_hashable(key) and key in seen:
            raise MapError(f"line {line}: duplicate key {clip(key)} (first at line {seen[key]})")
        if is_hashable(key):
            seen[key] = line
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


_FAST_LOADER: type[Any] | None
"""The libyaml loader where PyYAML has libyaml, else None."""
if getattr(yaml, "__with_libyaml__", False):

    class _FastUniqueKeyLoader(yaml.CSafeLoader):
        """:class:`_UniqueKeyLoader` over libyaml's parser (several times faster; libyaml
        refuses nesting beyond its own limit, and the depth is checked on the composed
        nodes). Only a file it reads without complaint is taken from it: any problem is
        reported by :class:`_UniqueKeyLoader`, so every message is the same either way."""

        def get_single_node(self):  # noqa: ANN201 - PyYAML's signature
            node = super().get_single_node()
            if node is not None:
                _check_expansion(node)
            return node

    _FastUniqueKeyLoader.add_constructor(
        yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping
    )
    _FAST_LOADER = _FastUniqueKeyLoader
else:  # pragma: no cover - PyYAML built without libyaml
    _FAST_LOADER = None


def _load_yaml(text: str) -> Any:
    """``text`` parsed by the fast loader where it reads it without complaint, else by
    :class:`_UniqueKeyLoader` (which then raises the problem, as it always did)."""
    if _FAST_LOADER is not None:
        try:
            data = yaml.load(text, Loader=_FAST_LOADER)  # noqa: S506 - a CSafeLoader subclass
            if _value_problem(data) is None:
                return data
        except (yaml.YAMLError, MapError, RecursionError, ValueError):
            pass
    return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise MapError(f"duplicate key {clip(key)}")
        out[key] = value
    return out


def read_data(path: str | Path) -> Any:
    """Parse a YAML or JSON file (by its suffix; YAML otherwise), rejecting duplicate keys.

    Every way a file can be bad is a :class:`MapError`: larger than :data:`MAX_FILE_BYTES`,
    nested deeper than :data:`MAX_DEPTH`, YAML aliases repeating more than
    :data:`MAX_ALIAS_VALUES` values, an integer of :data:`MAX_INT` or more.
    """
    path = Path(path)
    source = str(path)
    try:
        with path.open("rb") as f:
            raw = f.read(MAX_FILE_BYTES + 1)
        if len(raw) > MAX_FILE_BYTES:
            raise MapError(f"the file is larger than {MAX_FILE_BYTES // 2**20} MiB", source)
        text = raw.decode("utf-8")
    except FileNotFoundError:
        raise MapError("no such file", source) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MapError(f"cannot read the file ({clip_text(str(exc))})", source) from None
    try:
        if path.suffix.lower() in (".json", ".geojson"):
            data = json.loads(text, object_pairs_hook=_json_pairs)
        else:
            data = _load_yaml(text)
        problem = _value_problem(data)
    except MapError as exc:
        raise MapError(exc.problems, source) from None
    except json.JSONDecodeError as exc:
        raise MapError(f"line {exc.lineno}: invalid JSON ({exc.msg})", source) from None
    except yaml.YAMLError as exc:
        raise MapError(_yaml_problem(exc, text), source) from None
    except RecursionError:
        raise MapError(f"values nest deeper than {MAX_DEPTH} levels", source) from None
    except ValueError:  # an integer longer than Python reads (sys.int_max_str_digits)
        raise MapError(
            f"a number has more than {sys.get_int_max_str_digits()} digits", source
        ) from None
    if problem:
        raise MapError(problem, source)
    return data


def _yaml_problem(exc: yaml.YAMLError, text: str) -> str:
    """The message for a YAML syntax error, at the line where the broken construct starts.

    PyYAML notices many mistakes (an unclosed bracket or quote) only on a later line, or at
    the end of the file; its ``context_mark`` is where the construct it was reading began.
    """
    problem = getattr(exc, "problem", None) or str(exc)
    mark = getattr(exc, "problem_mark", None)
    context = getattr(exc, "context", None)
    context_mark = getattr(exc, "context_mark", None)
    last_line = max(1, text.count("\n") + (0 if text.endswith("\n") else 1))
    if mark is None:
        return f"invalid YAML ({clip_text(problem)})"
    line = min(mark.line + 1, last_line)
    if context and context_mark is not None:
        start = min(context_mark.line + 1, last_line)
        at = "" if start == line else f" at line {line}"
        return f"line {start}: invalid YAML ({context}: {clip_text(problem)}{at})"
    return f"line {line}: invalid YAML ({clip_text(problem)})"


def _value_problem(data: Any) -> str | None:
    """Why parsed ``data`` is out of bounds (too deep, an integer too large), or None."""
    stack: list[tuple[Any, int]] = [(data, 1)]
    seen: set[int] = set()
    while stack:
        value, level = stack.pop()
        if isinstance(value, bool):
            continue
        if isinstance(value, int) and abs(value) >= MAX_INT:
            return f"the integer {clip(value, 40)} is too large (at most 2**63 - 1 in magnitude)"
        if isinstance(value, (list, dict)):
            if level > MAX_DEPTH:
                return f"values nest deeper than {MAX_DEPTH} levels"
            if id(value) in seen:  # shared by YAML aliases: already checked
                continue
            seen.add(id(value))
            items = value.items() if isinstance(value, dict) else enumerate(value)
            for k, v in items:
                stack.append((v, level + 1))
                if isinstance(value, dict):
                    stack.append((k, level + 1))
    return None


def is_hashable(x: object) -> bool:
    """Whether ``x`` can be a dict key (parsed data may hold lists where a key is expected)."""
    try:
        hash(x)
    except TypeError:
        return False
    return True
