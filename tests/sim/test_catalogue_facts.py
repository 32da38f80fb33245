"""The benchmark catalogues' facts are drawn, and the texts their descriptions quote read.

Every situation lists the facts a person judges it by, each with the props that show it;
a thing its description names (tests/sim/fact_nouns.yaml) is covered by a fact whose props
draw it; and every text the description quotes (capitals) is printed exactly by a prop and
reads — upright, not mirrored, letters tall enough — in at least one of the views the
simulator renders of every region the situation is used in.
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import pytest
import yaml

from cors.benchmark.catalogue import load_catalogue, parse_catalogue
from cors.benchmark.errors import BenchmarkError
from cors.benchmark.problems import data_dir
from cors.benchmark.renders import BENCHMARK_ENVS, from_benchmark
from cors.sim import Scene
from cors.sim.legibility import MIN_GLYPH_PX, best_reading, read
from cors.sim.observe import plan_region
from cors.sim.props import text_faces

NOUNS = yaml.safe_load((Path(__file__).parent / "fact_nouns.yaml").read_text("utf-8"))
QUOTED = re.compile(r"\b[A-Z0-9][A-Z0-9 \-]*[A-Z0-9]\b")
_WORD = re.compile(r"[a-z]+")


def _catalogue(env: str):
    folder = data_dir() / env
    env_id = yaml.safe_load((folder / "floorplan.yaml").read_text("utf-8"))["id"]
    return load_catalogue(folder / "situations.yaml", env_id)


SITUATIONS = [(env, sid) for env in BENCHMARK_ENVS for sid in _catalogue(env)]


def quoted_texts(description: str) -> list[str]:
    """The printed texts a description quotes: runs of capitals (WET FLOOR, 2 FOR 1 ...)."""
    return [m for m in QUOTED.findall(description) if sum(c.isalpha() for c in m) >= 2]


def _shows(prop: dict, spec: str) -> bool:
    kind, _, cond = spec.partition(".")
    if prop["kind"] != kind:
        return False
    if not cond:
        return True
    key, _, value = cond.partition("=")
    return str(prop.get(key)).lower() == value.lower()


@pytest.mark.parametrize(("env", "sid"), SITUATIONS)
def test_every_named_thing_is_a_fact_drawn_by_a_prop(env, sid):
    situation = _catalogue(env)[sid]
    assert situation.facts, f"{sid}: no facts"
    described = set(_WORD.findall(situation.description.lower()))
    for noun, entry in NOUNS.items():
        words = set(entry["words"])
        if not words & described:
            continue
        covering = [f for f in situation.facts if words & set(_WORD.findall(f.fact.lower()))]
        assert covering, f"{sid}: the description names {noun} but no fact does"
        drawn = [
            f
            for f in covering
            if any(_shows(situation.props[i], s) for i in f.props for s in entry["shown_by"])
        ]
        assert drawn, (
            f"{sid}: no fact naming {noun} lists a prop that draws it ({entry['shown_by']})"
        )


@pytest.mark.parametrize(("env", "sid"), SITUATIONS)
def test_every_quoted_text_is_in_a_fact_and_printed_exactly(env, sid):
    situation = _catalogue(env)[sid]
    printed = {p.get("text") for p in situation.props}
    for text in quoted_texts(situation.description):
        assert text in printed, f"{sid}: {text!r} is quoted but no prop prints it"
        assert any(text in f.fact for f in situation.facts), f"{sid}: no fact names {text!r}"


@cache
def _regions(env: str):
    source = from_benchmark(env)
    # Every scenario region, and the catalogue's own staging (for situations no scenario uses).
    return Scene.from_floorplan(source.floorplan), source.jobs + source.whole_catalogue().jobs


# only the situations whose description quotes a text (collected, not skipped: a skip in CI
# would hide a situation that lost its quote)
QUOTING = [(env, sid) for env, sid in SITUATIONS if quoted_texts(_catalogue(env)[sid].description)]


def test_some_situations_quote_printed_text():
    assert len(QUOTING) >= 6  # WET FLOOR, STAFF ONLY, CORROSIVE, ... in each environment


@pytest.mark.parametrize(("env", "sid"), QUOTING)
def test_every_quoted_text_reads_in_a_view_of_every_region(env, sid):
    situation = _catalogue(env)[sid]
    quoted = quoted_texts(situation.description)
    scene, jobs = _regions(env)
    regions = [j for j in jobs if j.situation_id == sid]
    for job in regions:
        views, drawn = plan_region(scene, job.rect, job.props, region_id=job.region_id)
        faces = text_faces(scene.with_situation(job.rect, drawn).situations[-1])
        cameras = [v.camera for v in views]
        for text in quoted:
            mine = [f for f in faces if f.text == text]
            assert mine, f"{sid}: {text!r} is not drawn"
            readings = [best_reading(f, cameras) for f in mine]
            assert any(readings), (
                f"{sid} in {job.scenario_id}/{job.region_id}: {text!r} reads in no view: "
                + "; ".join(f"{v.camera.place}: {read(f, v.camera)}" for f in mine for v in views)
            )


@pytest.mark.parametrize(
    "facts,message",
    [
        (
            [{"fact": "a box", "props": [0]}, {"fact": "a bed", "props": [3]}],
            r"facts\[1\] \('a bed'\): props \[3\] do not exist",
        ),
        (
            [{"fact": "a box", "props": []}],
            r"situations\.s\.facts\.0\.props: \[\] should be non-empty",
        ),
    ],
    ids=["a fact pointing at a missing prop", "a fact with no prop"],
)
def test_a_fact_must_name_props_of_its_situation(facts, message):
    data = {
        "env": "x-v1",
        "situations": {
            "s": {
                "description": "A box.",
                "critical": False,
                "props": [{"kind": "box", "at": [0.5, 0.5]}],
                "facts": facts,
            }
        },
    }
    with pytest.raises(BenchmarkError, match=message):
        parse_catalogue(data, "x-v1", "test")


def test_a_mirrored_or_tiny_text_does_not_read():
    from cors.sim.camera import Camera
    from cors.sim.textures import TextFace

    camera = Camera("c", 0.0, 0.0, height=3.0, pitch=45, yaw=90, fov=60, width=512)
    facing = TextFace("A", (0.0, 3.0, 1.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.12)
    assert read(facing, camera).readable
    mirrored = TextFace("A", (0.0, 3.0, 1.0), (-1.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.12)
    assert read(mirrored, camera).mirrored
    upside_down = TextFace("A", (0.0, 3.0, 1.0), (-1.0, 0.0, 0.0), (0.0, 0.0, -1.0), 0.12)
    assert not read(upside_down, camera).upright
    sideways = TextFace("A", (0.0, 3.0, 1.0), (0.0, 0.0, 1.0), (-1.0, 0.0, 0.0), 0.12)
    assert not read(sideways, camera).upright
    tiny = TextFace("A", (0.0, 3.0, 1.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0), 0.01)
    assert read(tiny, camera).glyph_px < MIN_GLYPH_PX
