"""read_data parses YAML with libyaml where PyYAML has it: the same values as the pure-Python
loader for every file, and every problem reported as the pure-Python loader reports it."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

from cors.errors import MapError
from cors.maps.datafile import _UniqueKeyLoader, read_data
from tests.conftest import EXAMPLES, ROOT

DATA_FILES = sorted(
    [*(ROOT / "cors" / "benchmark" / "data").rglob("*.yaml"), *EXAMPLES.rglob("*.yaml")]
)


def pure(text: str):
    return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass


def test_libyaml_is_there_to_be_used():
    assert yaml.__with_libyaml__  # else every file takes the pure-Python loader (still correct)


@pytest.mark.parametrize("path", DATA_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_yaml_file_reads_as_the_pure_python_loader_reads_it(path: Path):
    assert read_data(path) == pure(path.read_text("utf-8"))


scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**62), 2**62),
    st.floats(allow_nan=False),
    st.text(max_size=12),
    st.sampled_from(["yes", "no", "on", "~", "0x1F", "1e3", "2026-01-01", "a: b", "- x"]),
)
values = st.recursive(
    scalars,
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4)
    ),
    max_leaves=20,
)


@given(values, st.sampled_from([False, True]))
def test_generated_documents_read_the_same(tmp_path_factory, value, flow):
    path = tmp_path_factory.mktemp("doc") / "doc.yaml"
    path.write_text(yaml.safe_dump(value, default_flow_style=flow, allow_unicode=True), "utf-8")
    assert read_data(path) == pure(path.read_text("utf-8"))


BAD = {
    "duplicate key": "a: 1\nb: 2\na: 3\n",
    "unclosed bracket": "places: [a, b\nedges: []\n",
    "tab indentation": "a:\n\t- 1\n",
    "deep": "x: " + "[" * 70 + "]" * 70 + "\n",
    "very deep": "x: " + "[" * 2000 + "]" * 2000 + "\n",
    "alias bomb": "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
    + "".join(f"{c}: &{c} [{', '.join(['*' + p] * 10)}]\n" for p, c in zip("abcdef", "bcdefg")),
    "big integer": "n: 9223372036854775808\n",
}


@pytest.mark.parametrize("name", list(BAD))
def test_a_bad_file_gets_the_pure_python_loaders_message(tmp_path, name):
    path = tmp_path / "bad.yaml"
    path.write_text(BAD[name], "utf-8")
    with pytest.raises(MapError) as fast:
        read_data(path)
    try:  # what the pure-Python loader alone says (as read_data said before libyaml)
        message = str(MapError(_problem_of_pure(BAD[name]), str(path)))
    except MapError as exc:
        message = str(MapError(exc.problems, str(path)))
    assert str(fast.value) == message


def _problem_of_pure(text: str) -> str:
    from cors.maps.datafile import _value_problem, _yaml_problem

    try:
        problem = _value_problem(pure(text))
    except yaml.YAMLError as exc:
        return _yaml_problem(exc, text)
    except RecursionError:
        from cors.maps.datafile import MAX_DEPTH

        return f"values nest deeper than {MAX_DEPTH} levels"
    assert problem, "the pure-Python loader finds nothing wrong"
    return problem
