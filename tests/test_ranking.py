"""The ranking's text and JSON forms, and its validation against a map's regions."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors import LEN, Ranking, RankingError, as_ranking
from cors.core.ranking import all_above_len, uniform
from tests.strategies import rankings_for

names = st.lists(
    st.from_regex(r"[a-z][a-z0-9_]{0,6}", fullmatch=True).filter(lambda s: s != LEN),
    unique=True,
    max_size=6,
)


def test_the_text_form_orders_with_gt_and_ties_with_eq():
    r = Ranking.parse("box = ladder > len > sticker")
    assert r.groups == (("box", "ladder"), ("len",), ("sticker",))
    assert r.level == {"box": 0, "ladder": 0, "len": 1, "sticker": 2}
    assert r.above_len("box") and not r.above_len("sticker")
    assert str(r) == "box = ladder > len > sticker"
    assert r.to_json() == [["box", "ladder"], ["len"], ["sticker"]]


def test_whitespace_in_the_text_form_is_free():
    assert Ranking.parse("  box=ladder>len >sticker ") == Ranking.parse(
        "box = ladder > len > sticker"
    )


@given(names.flatmap(rankings_for))
def test_text_and_json_forms_round_trip(ranking):
    assert Ranking.parse(str(ranking)) == ranking
    assert Ranking.from_json(ranking.to_json()) == ranking
    assert as_ranking(str(ranking)) == as_ranking(ranking.to_json()) == ranking


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "the ranking is empty"),
        ("wet > sticker", "has no 'len'"),
        ("wet = len", "'len' must stand alone in its group, not tied with wet"),
        ("wet > len > wet", "'wet' appears more than once"),
        ("wet > > len", "group 2 has an empty name"),
        ("wet floor > len", "'wet floor' is not one name"),
    ],
)
def test_malformed_rankings_are_named(text, message):
    with pytest.raises(RankingError, match=message):
        Ranking.parse(text)


def test_a_ranking_must_cover_exactly_the_map_regions():
    r = Ranking.parse("wet > len")
    r.check_regions(["wet"])
    with pytest.raises(RankingError, match="leaves out region 'box'"):
        r.check_regions(["wet", "box"])
    with pytest.raises(RankingError, match="names 'wet', not a region of the map"):
        r.check_regions([])


def test_the_baseline_rankings():
    assert str(uniform(["a", "b"])) == "a = b > len"
    assert str(uniform([])) == "len"
    assert str(all_above_len(Ranking.parse("a > len > b = c"))) == "a > b = c > len"
