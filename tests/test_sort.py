"""The commonsense sort: a permutation in few rounds, each question at most once, whatever the answers."""

from __future__ import annotations

import asyncio
import random

import pytest
from hypothesis import given
from hypothesis import strategies as st

from cors import LEN, Ranking, ReferenceJudge, commonsense_sort
from cors.errors import JudgeError
from cors.judges import Verdict
from cors.judges.testing import ScriptedJudge
from tests.strategies import rankings_for


def texts_for(n: int) -> dict[str, str]:
    return {f"r{i}": f"text of region {i}" for i in range(n)}


def region_of(text: str) -> str:
    return "r" + text.rsplit(" ", 1)[1]


def sort(texts, judge, seed=0):
    return asyncio.run(commonsense_sort("go", texts, judge, seed=seed))


def check_sort_contract(texts, judge, result):
    items = [i for g in result.ranking.groups for i in g]
    assert sorted(items) == sorted([*texts, LEN]), "a permutation of R ∪ {len}"
    worth = [q for q in judge.log if q[0] == "worth_detour"]
    assert sorted(q[1] for q in worth) == sorted(texts.values()), "each WorthDetour once"
    pairs = [frozenset(q[1:]) for q in judge.log if q[0] == "compare"]
    assert len(pairs) == len(set(pairs)), "no pair asked twice"
    assert all(len(p) == 2 for p in pairs), "no region compared with itself"
    assert len(result.judgments) == len(judge.log), "every question is recorded"


answers = st.sampled_from(["a", "b", "tie"])
worths = st.sampled_from(["detour", "cross", "none"])


@given(n=st.integers(0, 8), seed=st.integers(0, 2**16), data=st.data())
def test_random_answers_give_a_permutation_asking_nothing_twice(n, seed, data):
    texts = texts_for(n)
    judge = ScriptedJudge(
        lambda _i, _t: data.draw(worths),
        lambda _i, _a, _b: data.draw(answers),
    )
    check_sort_contract(texts, judge, sort(texts, judge, seed))


@given(n=st.integers(0, 8), seed=st.integers(0, 2**16))
def test_non_transitive_answers_still_terminate_with_a_permutation(n, seed):
    # rock-paper-scissors: region i beats i+1 (mod 3) — no order satisfies the answers
    texts = texts_for(n)

    def compare(_i, a, b):
        ia, ib = int(region_of(a)[1:]), int(region_of(b)[1:])
        return "a" if (ia - ib) % 3 == 1 else "b" if (ib - ia) % 3 == 1 else "tie"

    judge = ScriptedJudge(lambda _i, t: "cross" if int(region_of(t)[1:]) % 2 else "detour", compare)
    check_sort_contract(texts, judge, sort(texts, judge, seed))


@given(n=st.integers(0, 8), seed=st.integers(0, 2**16))
def test_an_adversary_that_contradicts_itself_cannot_break_the_sort(n, seed):
    # answers depend on the order the texts are shown and on how often it was asked
    texts = texts_for(n)
    calls = {"n": 0}

    def compare(_i, a, b):
        calls["n"] += 1
        return ["a", "b", "tie"][(calls["n"] + len(a)) % 3]

    judge = ScriptedJudge(lambda _i, _t: "none", compare)
    check_sort_contract(texts, judge, sort(texts, judge, seed))


@given(
    st.integers(0, 7).flatmap(lambda n: rankings_for([f"r{i}" for i in range(n)])),
    st.integers(0, 99),
)
def test_consistent_answers_reproduce_the_ranking_exactly(truth: Ranking, seed):
    texts = {r: f"text of region {r[1:]}" for r in truth.regions}
    result = sort(texts, ReferenceJudge(truth, texts), seed)
    assert [set(g) for g in result.ranking.groups] == [set(g) for g in truth.groups]


class LoggingJudge:
    """Delegates to another judge and logs every question, like ScriptedJudge does."""

    is_reference = False
    name = "logging"

    def __init__(self, inner):
        self.inner = inner
        self.log: list[tuple] = []

    async def worth_detour(self, instruction, text):
        self.log.append(("worth_detour", text))
        return await self.inner.worth_detour(instruction, text)

    async def compare(self, instruction, a, b):
        self.log.append(("compare", a, b))
        return await self.inner.compare(instruction, a, b)


def test_it_asks_for_far_fewer_pairs_than_all_of_them():
    n = 12
    regions = [f"r{i}" for i in range(n)]
    truth = Ranking(tuple((r,) for r in regions[:6]) + ((LEN,),) + tuple((r,) for r in regions[6:]))
    texts = {r: f"text of region {r[1:]}" for r in regions}
    judge = LoggingJudge(ReferenceJudge(truth, texts))
    result = sort(texts, judge, seed=3)
    check_sort_contract(texts, judge, result)
    assert [set(g) for g in result.ranking.groups] == [set(g) for g in truth.groups]
    assert sum(q[0] == "compare" for q in judge.log) < n * (n - 1) // 2


class GatedJudge:
    """A judge whose answers wait until the test opens the gate, so rounds can be counted."""

    is_reference = False
    name = "gated"

    def __init__(self, truth: Ranking, texts):
        self.ref = ReferenceJudge(truth, texts)
        self.waiting: list[tuple] = []
        self.gate = asyncio.Event()

    async def _wait(self, question):
        self.waiting.append(question)
        await self.gate.wait()

    async def worth_detour(self, instruction, text):
        await self._wait(("worth_detour", text))
        return await self.ref.worth_detour(instruction, text)

    async def compare(self, instruction, a, b):
        await self._wait(("compare", a, b))
        return await self.ref.compare(instruction, a, b)


def test_every_question_that_waits_on_no_other_is_asked_at_once():
    truth = Ranking.parse("r0 > r1 = r2 > len > r3 > r4 > r5 > r6")
    texts = {r: f"text of region {r[1:]}" for r in truth.regions}

    async def run():
        judge = GatedJudge(truth, texts)
        task = asyncio.create_task(commonsense_sort("go", texts, judge, seed=1))
        batches = []
        while not task.done():
            for _ in range(20):  # let every question of this round reach the judge
                await asyncio.sleep(0)
            if judge.waiting:
                batches.append(list(judge.waiting))
                judge.waiting.clear()
                judge.gate.set()
                await asyncio.sleep(0)
                judge.gate = asyncio.Event()
        return batches, task.result()

    batches, result = asyncio.run(run())
    first = batches[0]
    # round one: every WorthDetour and nothing else (len is the first pivot, and partitioning
    # around it needs only those answers); the comparisons come in the rounds after it
    assert sorted(first) == sorted(("worth_detour", t) for t in texts.values())
    assert all(q[0] == "compare" for batch in batches[1:] for q in batch)
    assert len(batches) == result.rounds
    assert [set(g) for g in result.ranking.groups] == [set(g) for g in truth.groups]
    # latency follows the depth of the sort, not the number of questions
    assert result.rounds < sum(len(b) for b in batches)


class StaggeredJudge:
    """Answers from a reference ranking, each after a delay that shrinks with every question
    asked: within a round, the later questions are answered first. The delay is counted in
    turns of the event loop, not in seconds, so the order of the answers does not depend on
    the machine's load."""

    is_reference = False
    name = "staggered"

    def __init__(self, truth: Ranking, texts):
        self.ref = ReferenceJudge(truth, texts)
        self.region = {t: r for r, t in texts.items()}
        self.asked: list[tuple] = []
        self.answered: list[tuple] = []

    async def _stagger(self, question):
        self.asked.append(question)
        for _ in range(10 * (100 - len(self.asked))):
            await asyncio.sleep(0)
        self.answered.append(question)

    async def worth_detour(self, instruction, text):
        await self._stagger(("worth_detour", self.region[text]))
        return await self.ref.worth_detour(instruction, text)

    async def compare(self, instruction, a, b):
        await self._stagger(("compare", self.region[a], self.region[b]))
        return await self.ref.compare(instruction, a, b)


def test_judgments_are_recorded_in_the_order_the_questions_were_asked_not_answered():
    truth = Ranking.parse("r0 > r1 > r2 > r3 > len > r4 > r5 > r6")
    texts = {r: f"text of region {r[1:]}" for r in truth.regions}
    judge = StaggeredJudge(truth, texts)
    result = sort(texts, judge, seed=2)
    assert judge.answered != judge.asked  # the answers did arrive out of order
    assert [(j.kind, *j.regions) for j in result.judgments] == judge.asked
    assert result.ranking == truth


def test_rounds_grow_like_the_depth_not_the_number_of_comparisons():
    rng = random.Random(0)
    n = 32
    order = [f"r{i}" for i in range(n)]
    rng.shuffle(order)
    truth = Ranking(tuple((r,) for r in order[:16]) + ((LEN,),) + tuple((r,) for r in order[16:]))
    texts = {r: f"text of region {r[1:]}" for r in truth.regions}
    result = sort(texts, ReferenceJudge(truth, texts), seed=0)
    compares = sum(j.kind == "compare" for j in result.judgments)
    assert result.rounds <= 16 < compares


def test_judgments_record_question_answer_and_round():
    truth = Ranking.parse("r0 > len > r1")
    texts = {"r0": "text of region 0", "r1": "text of region 1"}
    result = sort(texts, ReferenceJudge(truth, texts, {"r0": "wet and slippery"}))
    # r0 and r1 lie on opposite sides of len: their WorthDetour answers are all it takes
    asked = [(j.kind, j.regions) for j in result.judgments]
    assert asked == [("worth_detour", ("r0",)), ("worth_detour", ("r1",))]
    wd = next(j for j in result.judgments if j.regions == ("r0",))
    assert wd.answer == "detour" and "wet and slippery" in wd.reason and wd.round == 1
    assert result.calls == 0 and result.fallbacks == 0


def test_an_answer_outside_the_allowed_set_is_a_judge_error():
    judge = ScriptedJudge(lambda _i, _t: "maybe")
    with pytest.raises(JudgeError, match="worth_detour answer must be one of detour, cross, none"):
        sort(texts_for(2), judge)


def test_fallback_verdicts_are_counted():
    judge = ScriptedJudge(lambda _i, _t: Verdict("none", "unparseable", fallback=True, calls=1))
    result = sort(texts_for(3), judge)
    assert result.fallbacks == 3 and result.calls == 3


def test_an_empty_map_ranks_len_alone():
    result = sort({}, ScriptedJudge())
    assert result.ranking == Ranking(((LEN,),)) and result.rounds == 0


@given(n=st.integers(0, 8), seed=st.integers(0, 2**16), data=st.data())
def test_whatever_the_answers_detour_and_none_end_above_len_and_cross_below(n, seed, data):
    # The paper's promise (equation 5 and the sentence after it), checked against the
    # WorthDetour answers themselves, whatever the Compare answers are.
    texts = texts_for(n)
    said: dict[str, str] = {}

    def worth(_i, text):
        said[region_of(text)] = data.draw(worths)
        return said[region_of(text)]

    judge = ScriptedJudge(worth, lambda _i, _a, _b: data.draw(answers))
    ranking = sort(texts, judge, seed).ranking
    assert {r for r in texts if ranking.above_len(r)} == {
        r for r, a in said.items() if a != "cross"
    }


@pytest.mark.parametrize("seed", range(8))
def test_a_compare_answer_against_the_worth_detour_answers_cannot_move_a_region_across_len(seed):
    # x = cross, y = detour, and Compare says x is to be avoided more than y.
    texts = {"x": "text of region x", "y": "text of region y"}
    judge = ScriptedJudge(
        {"text of region x": "cross", "text of region y": "detour"},
        lambda _i, a, _b: "a" if a == "text of region x" else "b",
    )
    result = sort(texts, judge, seed)
    assert str(result.ranking) == "y > len > x"
    assert result.rounds == 1 and not any(q[0] == "compare" for q in judge.log)


def test_the_worth_detour_answers_come_first_and_alone():
    truth = Ranking.parse("r0 > r1 > len > r2 = r3")
    texts = {r: f"text of region {r[1:]}" for r in truth.regions}
    judge = LoggingJudge(ReferenceJudge(truth, texts))
    result = sort(texts, judge, seed=5)
    assert [q[0] for q in judge.log[:4]] == ["worth_detour"] * 4
    assert {j.kind for j in result.judgments if j.round == 1} == {"worth_detour"}
    # a pair on opposite sides of len is never asked
    sides = {"r0": 0, "r1": 0, "r2": 1, "r3": 1}
    assert all(
        sides[region_of(a)] == sides[region_of(b)]
        for k, a, b in (q for q in judge.log if q[0] == "compare")
    )
    assert result.ranking == truth and result.rounds == 2


def test_which_region_is_shown_first_is_drawn_per_pair_not_always_the_pivot_second():
    # All six regions on one side, so the first partition compares five regions with one pivot.
    texts = texts_for(6)
    shown_first_is_pivot = set()
    for seed in range(20):
        judge = ScriptedJudge(lambda _i, _t: "detour", lambda _i, _a, _b: "tie")
        result = sort(texts, judge, seed)
        first_round = [j.regions for j in result.judgments if j.round == 2]
        (pivot,) = set.intersection(*(set(p) for p in first_round))
        shown_first_is_pivot |= {a == pivot for a, _b in first_round}
        # the record keeps the order the judge saw
        asked = [
            (region_of(a), region_of(b)) for k, a, b in (q for q in judge.log if q[0] == "compare")
        ]
        assert asked == [j.regions for j in result.judgments if j.kind == "compare"]
    assert shown_first_is_pivot == {True, False}


def test_a_judge_that_always_prefers_region_a_does_not_always_favour_the_pivot():
    # Position bias: the answer is always "a". Were the pivot always Region B, every other
    # region would land above it; drawn per pair, some land below.
    texts = texts_for(7)
    judge = ScriptedJudge(lambda _i, _t: "detour", lambda _i, _a, _b: "a")
    result = sort(texts, judge, seed=0)
    first_round = [j.regions for j in result.judgments if j.round == 2]
    (pivot,) = set.intersection(*(set(p) for p in first_round))
    level = result.ranking.level
    assert {level[x] < level[pivot] for pair in first_round for x in pair if x != pivot} == {
        True,
        False,
    }
