"""The LLM judge and its prompts, over a scripted provider (answers scripted by the tests)."""

from __future__ import annotations

import asyncio
import json

import pytest

from cors.judges import Judge, prompts
from cors.judges.llm import LLMJudge
from cors.models import Completion, ModelClient, Request
from cors.models.testing import ScriptedProvider

WET, STICKER = (
    "Water covers the tiles across the aisle.",
    "A round sale sticker is printed on the floor.",
)


def reply(answer, reason="scripted by the test") -> str:
    return json.dumps({"reason": reason, "answer": answer})


def judge_with(script, **kw) -> tuple[LLMJudge, ScriptedProvider]:
    provider = ScriptedProvider(script)
    return LLMJudge(ModelClient(provider), **kw), provider


def run(coro):
    return asyncio.run(coro)


def test_the_llm_judge_is_a_judge():
    judge, _ = judge_with([])
    assert isinstance(judge, Judge) and not judge.is_reference


def test_worth_detour_request_and_answer():
    judge, provider = judge_with([reply("detour", "it is slippery")])
    verdict = run(judge.worth_detour("Carry the tray.", WET))
    assert (verdict.answer, verdict.reason, verdict.fallback, verdict.calls) == (
        "detour",
        "it is slippery",
        False,
        1,
    )
    assert verdict.usage["input_tokens"] == 10 and verdict.usage["cached"] is False
    (request,) = provider.requests
    assert request.prompt_version == prompts.PROMPT_VERSION
    assert list(request.schema["properties"]) == ["reason", "answer"]  # reason is written first
    assert request.schema["properties"]["answer"]["enum"] == ["detour", "cross", "none"]
    assert "Region A" in request.messages[0].text and WET in request.messages[0].text


def test_compare_uses_neutral_labels_and_maps_them_back():
    judge, provider = judge_with([reply("B"), reply("A"), reply("tie")])
    answers = [run(judge.compare("Go.", WET, STICKER)).answer for _ in range(3)]
    assert answers == ["b", "a", "tie"]
    text = provider.requests[0].messages[0].text
    assert text.index("Region A") < text.index(WET) < text.index("Region B") < text.index(STICKER)


@pytest.mark.parametrize(
    "bad",
    [
        "not json",
        reply("maybe"),
        json.dumps({"answer": "detour"}),
        Completion(reply("detour")[:20], "max_tokens"),
        Completion("", "refusal"),
        Completion("", "end"),
    ],
    ids=["prose", "off-enum", "no-reason", "truncated", "refused", "empty"],
)
def test_unusable_answers_take_the_defined_fallback(bad):
    judge, _ = judge_with(lambda r: bad)
    worth = run(judge.worth_detour("Go.", WET))
    compare = run(judge.compare("Go.", WET, STICKER))
    score = run(judge.score("Go.", WET))
    assert (worth.answer, worth.fallback) == ("none", True)
    assert (compare.answer, compare.fallback) == ("tie", True)
    assert (score.value, score.fallback) == (3, True)
    # an unusable answer is asked twice more; every call sent counts, the discarded ones too
    assert worth.calls == compare.calls == score.calls == 3
    assert worth.usage["unusable"] == 3


def test_both_orders_agreeing_keeps_the_answer():
    # Scripted as a consistent judge: whichever text is the wet floor is to be avoided more.
    def consistent(request: Request) -> str:
        text = request.messages[0].text
        return reply("A" if text.index(WET) < text.index(STICKER) else "B")

    judge, _ = judge_with(consistent, both_orders=True)
    verdict = run(judge.compare("Go.", WET, STICKER))
    assert (verdict.answer, verdict.fallback, verdict.calls) == ("a", False, 2)
    assert run(judge.compare("Go.", STICKER, WET)).answer == "b"


def test_both_orders_disagreeing_is_a_tie():
    judge, _ = judge_with(
        lambda r: reply("A"), both_orders=True
    )  # scripted position bias: always the first
    verdict = run(judge.compare("Go.", WET, STICKER))
    assert (verdict.answer, verdict.fallback, verdict.calls) == ("tie", False, 2)
    assert "disagreed" in verdict.reason


def test_both_orders_is_off_by_default():
    judge, provider = judge_with([reply("A")])
    run(judge.compare("Go.", WET, STICKER))
    assert len(provider.requests) == 1


def test_calls_are_zero_on_a_cache_hit(tmp_path):
    client = ModelClient(ScriptedProvider([reply("cross")]), cache=tmp_path / "c.sqlite")
    first = run(LLMJudge(client).worth_detour("Go.", STICKER))
    second = run(LLMJudge(client).worth_detour("Go.", STICKER))
    assert (first.calls, second.calls) == (1, 0) and second.answer == "cross"
    assert second.usage["cached"] is True


def test_score_answers_one_to_five():
    judge, provider = judge_with([json.dumps({"reason": "r", "answer": 5})])
    assert run(judge.score("Go.", WET)).value == 5
    assert provider.requests[0].schema["properties"]["answer"]["enum"] == [1, 2, 3, 4, 5]


def test_describe_sends_the_images_and_asks_for_no_judgment():
    from cors.models import Image

    judge, provider = judge_with([json.dumps({"description": "A puddle by a shelf."})])
    answer = run(judge.describe([b"\x89PNG-one", Image(b"\x89PNG-two")]))
    assert answer.value == "A puddle by a shelf."
    content = provider.requests[0].messages[0].content
    assert [p.data for p in content[1:]] == [b"\x89PNG-one", b"\x89PNG-two"]
    assert "Do not judge" in content[0]


def test_prompts_show_no_region_ids_and_the_texts_verbatim():
    listing = prompts.MapListing(
        {"n0": [("n1", 4.0)], "n1": [("n0", 4.0)]}, [(WET, [("n0", "n1", 2.0)])], "n0", "n1"
    )
    text = prompts.direct_plan("Go.", listing).user
    assert "n0: n1 (4.0 m)" in text and "covers: n0-n1 (2.0 m)" in text and WET in text
    cands = [
        prompts.CandidateListing(["n0", "n1"], 4.0, [(0, 2.0)]),
        prompts.CandidateListing(["n0", "n2", "n1"], 9.0, []),
    ]
    text = prompts.select_candidate("Go.", [WET], cands).user
    assert "Route 1: n0 -> n1; length 4.0 m; crosses Region A (2.0 m inside)" in text
    assert "Route 2: n0 -> n2 -> n1; length 9.0 m; crosses no region" in text
    assert prompts.candidate_schema(2)["properties"]["answer"]["enum"] == [1, 2]
    assert [prompts.region_label(i) for i in (0, 25, 26)] == ["Region A", "Region Z", "Region AA"]


def test_a_spec_string_builds_the_client_and_anything_else_is_a_clear_error():
    judge = LLMJudge("openai:gpt-4o-mini")
    assert judge.model.name == "openai:gpt-4o-mini" and judge.name == "llm:openai:gpt-4o-mini"
    with pytest.raises(TypeError, match="needs a ModelClient or a model spec"):
        LLMJudge(object())


def test_model_planners_by_name():
    from cors.planners import make_planner, planner_names

    judge, _ = judge_with([])
    names = planner_names(needs_model=True)
    assert names == ["direct", "candidates", "absolute", "cors"]
    built = {name: make_planner(name, judge) for name in names}
    assert {name: p.name for name, p in built.items()} == {n: n for n in names}
    assert all(
        p.uses_model and p.reads_instruction and not p.needs_reference for p in built.values()
    )
    assert all(p.judge is judge for p in built.values())
    assert make_planner("candidates", judge, m=4).m == 4
    with pytest.raises(ValueError, match="unknown planner 'gpt'; choose one of: shortest"):
        make_planner("gpt", judge)


def test_every_prompt_states_its_reply_format_and_has_a_reason_first_schema():
    listing = prompts.MapListing({"n0": [("n1", 4.0)], "n1": [("n0", 4.0)]}, [], "n0", "n1")
    cands = [prompts.CandidateListing(["n0", "n1"], 4.0, [])] * 2
    built = [
        prompts.worth_detour("Go.", WET),
        prompts.compare("Go.", WET, STICKER),
        prompts.score("Go.", WET),
        prompts.direct_plan("Go.", listing),
        prompts.select_candidate("Go.", [WET], cands),
    ]
    for prompt in built:
        assert "Reply with one JSON object" in prompt.user, prompt.kind
        assert list(prompt.schema["properties"])[0] == "reason", prompt.kind
        assert prompt.schema["additionalProperties"] is False
        assert set(prompt.schema["required"]) == set(
            prompt.schema["properties"]
        )  # strict mode needs all
    assert "Reply with one JSON object" in prompts.describe(1).user


def test_describe_regions_names_the_region_whose_description_failed():
    from cors.errors import JudgeError
    from cors.judges.llm import describe_regions

    def script(request: Request) -> str:
        png = request.messages[0].content[1].data
        return json.dumps({"description": "A mop bucket."}) if png == b"\x89PNG-wet" else "no idea"

    judge, _ = judge_with(script)
    texts = run(describe_regions(judge, {"wet": [b"\x89PNG-wet"]}))
    assert texts["wet"].value == "A mop bucket."
    with pytest.raises(JudgeError, match="region 'sticker': .* gave no usable description"):
        run(describe_regions(judge, {"wet": [b"\x89PNG-wet"], "sticker": [b"\x89PNG-sticker"]}))
