"""The ``cors render`` sub-app: images and index.json from files; clear errors otherwise."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from PIL import Image
from typer.testing import CliRunner

from cors.cli.render import app

HERE = Path(__file__).parent
ARGS = [
    str(HERE / "shop.yaml"),
    "--situations",
    str(HERE / "situations.yaml"),
    "--size",
    "64",
    "--supersample",
    "1",
    "--jobs",
    "1",
]


def test_render_writes_images_and_an_index(tmp_path):
    result = CliRunner().invoke(app, [*ARGS, "--scenario", "s2", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    index = json.loads((tmp_path / "index.json").read_text())
    regions = index["scenarios"]["s2"]
    assert set(regions) == {"sign", "ladder", "shoppers"}
    for entry in regions.values():
        assert 1 <= len(entry["images"]) <= 3
        for image in entry["images"]:
            assert {"place", "x", "y", "height", "pitch", "yaw", "fov"} <= set(image["camera"])
            with Image.open(tmp_path / image["file"]) as im:
                assert im.size == (64, 64)
    assert regions["ladder"]["situation"] == "ladder_worker"


def test_renders_into_one_directory_share_one_index(tmp_path):
    for scenario in ("s2", "s1"):
        result = CliRunner().invoke(app, [*ARGS, "--scenario", scenario, "--out", str(tmp_path)])
        assert result.exit_code == 0, result.output
    index = json.loads((tmp_path / "index.json").read_text())
    assert {"s1", "s2"} <= set(index["scenarios"])
    assert index["envs"] == [index["env"]]


def test_contact_sheet_is_one_png_per_scenario(tmp_path):
    result = CliRunner().invoke(app, [*ARGS, "--out", str(tmp_path), "--contact-sheet"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in tmp_path.glob("*_sheet.png")) == [
        "s1_sheet.png",
        "s2_sheet.png",
        "s3_sheet.png",
    ]


def test_an_unknown_scenario_is_a_clear_error(tmp_path):
    result = CliRunner().invoke(app, [*ARGS, "--scenario", "nope", "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "no scenario 'nope'" in result.output


def test_a_floor_plan_without_situations_is_a_clear_error(tmp_path):
    result = CliRunner().invoke(app, [str(HERE / "shop.yaml"), "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert "--situations" in result.output


def test_a_region_no_camera_sees_fails_naming_it(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "situations:\n  s: {description: x, critical: false,"
        " props: [{kind: puddle, at: [0.5, 0.5]}]}\n"
        # A region wholly inside shelf_1: no camera can see its floor.
        "scenarios:\n  - {id: x1, regions: {corner: {rect: [5.0, 3.2, 11.0, 4.0], situation: s}}}\n"
    )
    result = CliRunner().invoke(
        app,
        [
            str(HERE / "shop.yaml"),
            "--situations",
            str(bad),
            "--size",
            "64",
            "--jobs",
            "1",
            "--out",
            str(tmp_path / "o"),
        ],
    )
    assert result.exit_code == 2
    assert "region 'corner'" in result.output


def test_an_environment_name_renders_through_the_benchmark_api(tmp_path, monkeypatch):
    """ENV names go through the benchmark's load_problem_set() (cors.benchmark.renders)."""
    import types

    import yaml

    catalogue_data = yaml.safe_load((HERE / "situations.yaml").read_text())
    situations = {
        sid: types.SimpleNamespace(
            description=s["description"], critical=s["critical"], props=s["props"]
        )
        for sid, s in catalogue_data["situations"].items()
    }
    region = types.SimpleNamespace(rect=(7.0, 4.4, 9.0, 6.4), situation_id="wet_floor")
    env = types.SimpleNamespace(
        floorplan=yaml.safe_load((HERE / "shop.yaml").read_text()),
        catalogue=situations,
        scenarios=[types.SimpleNamespace(id="supermarket-1", regions={"wet": region})],
    )
    monkeypatch.setattr(
        "cors.benchmark.renders.load_problem_set",
        lambda **kwargs: types.SimpleNamespace(environments={"supermarket": env}),
    )
    result = CliRunner().invoke(
        app,
        [
            "supermarket",
            "--out",
            str(tmp_path),
            "--size",
            "64",
            "--supersample",
            "1",
            "--jobs",
            "1",
        ],
    )
    assert result.exit_code == 0, result.output
    index = json.loads((tmp_path / "index.json").read_text())
    assert index["scenarios"]["supermarket-1"]["wet"]["situation"] == "wet_floor"
    assert index["env"] == "test-shop-v1"


def test_the_number_of_workers_does_not_change_the_images(tmp_path):
    from cors.sim.batch import Settings, render_jobs
    from cors.sim.camera import CameraRig
    from cors.sim.sources import from_files

    source = from_files(HERE / "shop.yaml", [HERE / "situations.yaml"]).only("s2")
    settings = Settings(CameraRig(width=48), max_views=2, supersample=1)
    one = render_jobs(source.floorplan, source.jobs, tmp_path / "one", settings=settings, workers=1)
    two = render_jobs(source.floorplan, source.jobs, tmp_path / "two", settings=settings, workers=2)
    assert one == two
    for region in one["scenarios"]["s2"].values():
        for image in region["images"]:
            assert (tmp_path / "one" / image["file"]).read_bytes() == (
                tmp_path / "two" / image["file"]
            ).read_bytes()


def test_in_the_main_cli_options_follow_the_argument(tmp_path):
    from cors.cli import app as main

    result = CliRunner().invoke(main, ["render", *ARGS, "--scenario", "s3", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "index.json").is_file()


def test_render_help_shows_no_sub_commands():
    from cors.cli import app as main

    result = CliRunner().invoke(main, ["render", "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    assert "COMMAND" not in result.output
    assert "SITUATION_FILES" in result.output


def _split_situations(tmp_path):
    """The test catalogue and its scenarios as two files."""
    import yaml

    data = yaml.safe_load((HERE / "situations.yaml").read_text())
    cat, scen = tmp_path / "cat.yaml", tmp_path / "scen.yaml"
    cat.write_text(yaml.safe_dump({"env": data["env"], "situations": data["situations"]}))
    scen.write_text(yaml.safe_dump({"scenarios": data["scenarios"]}))
    return cat, scen


def test_situations_takes_several_files_after_one_flag(tmp_path):
    from cors.cli import app as main

    cat, scen = _split_situations(tmp_path)
    args = [str(HERE / "shop.yaml"), "--situations", str(cat), str(scen)]
    rest = ["--size", "64", "--supersample", "1", "--jobs", "1", "--scenario", "s3"]
    result = CliRunner().invoke(main, ["render", *args, *rest, "--out", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    assert "s3" in json.loads((tmp_path / "o" / "index.json").read_text())["scenarios"]


def test_files_after_the_argument_without_situations_are_a_clear_error(tmp_path):
    result = CliRunner().invoke(
        app, [str(HERE / "shop.yaml"), str(HERE / "situations.yaml"), "--out", str(tmp_path)]
    )
    assert result.exit_code == 2
    assert "read only with --situations" in result.output


def test_without_pillow_render_says_which_extra_to_install(tmp_path, monkeypatch):

    for name in [m for m in sys.modules if m == "PIL" or m.startswith(("PIL.", "cors.sim."))]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "PIL", None)  # import PIL now fails
    result = CliRunner().invoke(app, [*ARGS, "--out", str(tmp_path)])
    assert result.exit_code == 2
    assert (
        "rendering needs Pillow: pip install 'cors-planner[sim]'"
        " (from a checkout: pip install '.[sim]')" in result.output
    )


def test_a_scenario_is_named_by_its_id_or_by_its_last_part():
    from cors.benchmark.renders import from_benchmark

    shipped = from_benchmark("supermarket")
    assert shipped.only("s2").scenario_ids() == ["supermarket-v2/s2"]
    assert shipped.only("supermarket-v2/s2").scenario_ids() == ["supermarket-v2/s2"]
    assert shipped.only(None).scenario_ids() == shipped.scenario_ids()


def test_an_unknown_key_in_a_situations_file_is_a_clear_error(tmp_path):
    import yaml

    data = yaml.safe_load((HERE / "situations.yaml").read_text())
    data["situations"]["wet_floor"]["descripton"] = data["situations"]["wet_floor"]["description"]
    typo = tmp_path / "typo.yaml"
    typo.write_text(yaml.safe_dump(data))
    top = tmp_path / "top.yaml"
    top.write_text(yaml.safe_dump({**data, "situation": {}}))
    for path, message in [
        (
            typo,
            "situation 'wet_floor': unknown key(s) 'descripton'; a situation takes description, "
            "critical, props, facts",
        ),
        (
            top,
            f"{top}: unknown key(s) 'situation'; a situations file takes env, situations, "
            "scenarios",
        ),
    ]:
        args = [str(HERE / "shop.yaml"), "--situations", str(path), "--out", str(tmp_path / "o")]
        result = CliRunner().invoke(app, args)
        assert result.exit_code != 0
        assert message in result.output.replace("\n", " ").replace("  ", " ")
