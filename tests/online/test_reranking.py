"""The incremental ranking: the ranking of a fresh sort from a consistent judge, the sides of
``len`` kept whatever the answers, and at most 1 + ceil(log2(g + 1)) questions a region."""

from __future__ import annotations

import asyncio
import math
import random

from hypothesis import given
from hypothesis import strategies as st

from cors.core.ranking import LEN
from cors.core.sort import commonsense_sort
from cors.judges.base import Verdict
from cors.online.reranking import IncrementalRanking, max_calls


class PreorderJudge:
    """Answers from one total preorder: a text's class (lower = avoid more), ``len`` at 0.

    Texts name their class: ``"c<k> <name>"``. Classes below 0 are worth a detour, above 0
    crossed; the judge never calls anything ``none``."""

    is_reference = False
    name = "preorder"

    def __init__(self):
        self.asked: list[tuple] = []

    @staticmethod
    def cls(text: str) -> int:
        return int(text.split()[0][1:])

    async def worth_detour(self, instruction, text):
        self.asked.append(("worth_detour", text))
        return Verdict("detour" if self.cls(text) < 0 else "cross")

    async def compare(self, instruction, a, b):
        self.asked.append(("compare", a, b))
        ca, cb = self.cls(a), self.cls(b)
        return Verdict("a" if ca < cb else "b" if cb < ca else "tie")


class RandomJudge:
    """Any answers at all, drawn from a seed (inconsistent and non-transitive)."""

    is_reference = False
    name = "random"

    def __init__(self, seed):
        self.rng = random.Random(seed)

    async def worth_detour(self, instruction, text):
        return Verdict(self.rng.choice(["detour", "cross", "none"]))

    async def compare(self, instruction, a, b):
        return Verdict(self.rng.choice(["a", "b", "tie"]))


def groups_as_sets(ranking):
    return [frozenset(g) for g in ranking.groups]


# an operation: (region index, class) to set a text, or (region index, None) to clear it
operations = st.lists(
    st.tuples(st.integers(0, 7), st.one_of(st.none(), st.integers(-3, 3).filter(lambda c: c != 0))),
    min_size=1,
    max_size=25,
)


@given(operations, st.integers(0, 3))
def test_with_a_consistent_judge_any_insertions_and_removals_give_the_fresh_sort(ops, seed):
    async def run():
        judge = PreorderJudge()
        live = IncrementalRanking("go", judge, seed=seed)
        texts: dict[str, str] = {}
        for step, (i, cls) in enumerate(ops):
            region = f"r{i}"
            if cls is None:
                if region in texts:
                    del texts[region]
                    live.remove(region)
                continue
            texts[region] = f"c{cls} seen at step {step}"
            await live.update({region: texts[region]})
            fresh = await commonsense_sort("go", texts, PreorderJudge(), seed=seed)
            assert groups_as_sets(live.ranking) == groups_as_sets(fresh.ranking)
        assert set(live.ranking.regions) == set(texts)

    asyncio.run(run())


@given(operations, st.integers(0, 1000))
def test_with_any_answers_detour_and_none_stay_above_len_and_cross_below(ops, seed):
    async def run():
        live = IncrementalRanking("go", RandomJudge(seed), seed=seed)
        for step, (i, cls) in enumerate(ops):
            region = f"r{i}"
            if cls is None:
                if region in live:
                    live.remove(region)
                continue
            await live.update({region: f"text {step}"})
            ranking = live.ranking
            for r in ranking.regions:
                assert ranking.above_len(r) == (live.worth[r] != "cross"), (
                    r,
                    live.worth[r],
                    str(ranking),
                )
            assert sorted(ranking.regions) == sorted(live.texts)
            assert ranking.groups[ranking.len_level] == (LEN,)

    asyncio.run(run())


@given(
    st.lists(st.integers(-4, 4).filter(lambda c: c != 0), min_size=1, max_size=20),
    st.integers(0, 5),
)
def test_an_insertion_asks_at_most_one_plus_log2_of_the_groups_on_its_side(classes, seed):
    async def run():
        judge = PreorderJudge()
        live = IncrementalRanking("go", judge, seed=seed)
        for k, cls in enumerate(classes):
            side = live.above if cls < 0 else live.below
            groups = len(side)
            before = len(judge.asked)
            await live.update({f"r{k}": f"c{cls} region {k}"})
            asked = len(judge.asked) - before
            assert asked <= max_calls(groups) == 1 + math.ceil(math.log2(groups + 1))

    asyncio.run(run())


def test_an_unchanged_region_asks_nothing_and_a_cleared_one_asks_nothing():
    async def run():
        judge = PreorderJudge()
        live = IncrementalRanking("go", judge)
        await live.update({"a": "c-1 wet floor", "b": "c2 sticker", "c": "c-2 ladder"})
        asked = len(judge.asked)
        assert await live.update({"a": "c-1 wet floor"}) == ()
        live.remove("b")
        assert len(judge.asked) == asked
        assert str(live.ranking) == "c > a > len"

    asyncio.run(run())


def test_a_changed_text_is_judged_again_and_moves():
    async def run():
        live = IncrementalRanking("go", PreorderJudge())
        await live.update({"a": "c-1 wet floor", "b": "c-2 ladder"})
        assert str(live.ranking) == "b > a > len"
        judgments = await live.update({"a": "c1 the floor is dry now"})
        assert [j.kind for j in judgments] == ["worth_detour"]  # nothing else on its side
        assert str(live.ranking) == "b > len > a"

    asyncio.run(run())


def test_the_same_seed_asks_the_same_questions_in_the_same_order():
    async def questions(seed):
        judge = PreorderJudge()
        live = IncrementalRanking("go", judge, seed=seed)
        for k, cls in enumerate([-1, -2, -3, -1, -2, 2, 3, 1]):
            await live.update({f"r{k}": f"c{cls} region {k}"})
        return judge.asked

    first, again = asyncio.run(questions(7)), asyncio.run(questions(7))
    assert first == again
    assert any(asyncio.run(questions(s)) != first for s in range(8, 20))


def test_state_round_trips():
    async def run():
        live = IncrementalRanking("go", PreorderJudge(), seed=3)
        await live.update({"a": "c-1 wet", "b": "c2 sticker", "c": "c-1 puddle"})
        back = IncrementalRanking.from_state(live.state(), PreorderJudge())
        assert (
            back.ranking == live.ranking and back.worth == live.worth and back.texts == live.texts
        )

    asyncio.run(run())
