"""``cors bench build --explain``: a failing ρ spread shows its histogram and a hint, and the
hinted change, applied as the hint states it, builds.

The failing folders are the tutorial's office (``examples/office-env``) with one region made
thinner than the office has it, so ρ of its pairs rises above the bands with room.
"""

from __future__ import annotations

import math
import re
import shutil

import pytest
import yaml
from typer.testing import CliRunner

from cors.benchmark.conditions import rho_band
from cors.benchmark.explain import BINS, bin_of
from cors.benchmark.hints import LIMITS, NO_RHO, clip_length
from cors.cli import app
from tests.conftest import EXAMPLES, ROOT

HINT = re.compile(
    r"s(?P<n>\d): ρ too (?:high|low): .*?make region '(?P<rid>[^']+)'"
    r"(?: \(and in (?P<also>[s\d, ]+), which shares it\))? (?P<how>deeper|shallower) along "
    r"(?P<axis>[xy]) \((?P<old>[\d.]+) → (?P<new>[\d.]+) m\): rect \[(?P<rect>[^\]]+)\]"
)


def office_with(tmp_path, number: int, region: str, rect: list[float]):
    """A copy of the office whose scenario ``number`` has ``region`` at ``rect``."""
    root = tmp_path / "office-env"
    shutil.copytree(EXAMPLES / "office-env", root)
    (root / "problems-v2.json").unlink(missing_ok=True)
    edit_region(root, [number], region, rect)
    return root


def edit_region(root, numbers, region, rect):
    path = root / "office" / "scenarios.yaml"
    data = yaml.safe_load(path.read_text("utf-8"))
    for scn in data["scenarios"]:
        if scn["number"] in numbers:
            scn["regions"][region]["rect"] = rect
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), "utf-8")


def rect_of(root, number, region):
    data = yaml.safe_load((root / "office" / "scenarios.yaml").read_text("utf-8"))
    return next(s for s in data["scenarios"] if s["number"] == number)["regions"][region]["rect"]


def apply_hint(root, text: str) -> dict:
    """Apply the region change a hint names, exactly as it names it: the new rectangle of
    that region in its scenario and in those the hint says share it."""
    found = HINT.search(text)
    assert found, text
    hint = found.groupdict()
    numbers = [int(hint["n"])] + [
        int(s.strip()[1:]) for s in (hint["also"] or "").split(",") if s.strip()
    ]
    new = [float(v) for v in hint["rect"].split(",")]
    old = rect_of(root, numbers[0], hint["rid"])
    axis = "xy".index(hint["axis"])
    # The hint is self-consistent: only the named axis changes, by the sizes it states.
    assert [new[1 - axis], new[3 - axis]] == [old[1 - axis], old[3 - axis]]
    assert new[axis + 2] - new[axis] == pytest.approx(float(hint["new"]), abs=0.006)
    assert old[axis + 2] - old[axis] == pytest.approx(float(hint["old"]), abs=0.006)
    assert (hint["how"] == "deeper") == (float(hint["new"]) > float(hint["old"]))
    assert all(rect_of(root, n, hint["rid"]) == old for n in numbers)
    edit_region(root, numbers, hint["rid"], new)
    return hint


def build(root, tmp_path, *extra):
    return CliRunner().invoke(
        app, ["bench", "build", "--data", str(root), "--out", str(tmp_path / "p.json"), *extra]
    )


def test_explain_shows_the_histogram_and_a_hint_whose_change_builds(tmp_path):
    # The taped cable of scenario 9 covers 1 m of the middle walkway instead of the office's
    # 2 m: every route around it costs more than 5 × the length inside, and the environment's
    # no_detour_right band 'never' has room for five of its pairs only.
    root = office_with(tmp_path, 9, "cable", [14.3, 9.4, 15.3, 11.6])
    result = build(root, tmp_path, "--explain")
    assert result.exit_code == 2, result.output
    out = result.output.splitlines()
    errors = [line for line in out if line.startswith("error:")]
    assert len(errors) == 1 and errors[0].startswith(
        "error: office-v2/s9: only 5 of 2352 endpoint pairs"
    )
    assert "--explain" not in errors[0]  # it was given
    # The bands with their open and closed ends, the caps and the share rule.
    assert (
        "  ρ bands: pays ρ < 1.44 | refused 1.44 ≤ ρ < 1.51 | middle 1.51 ≤ ρ ≤ 3.99 | "
        "refused 3.99 < ρ ≤ 5.01 | never ρ > 5.01"
    ) in out
    assert any("caps (hard)" in line and "no_detour_right 8 of 20" in line for line in out)
    assert any(line.startswith("  first pass (a preference)") for line in out)
    # Scenario 9's block: its failures, one histogram row per bin, its bands, its hint.
    start = out.index("    office-v2/s9 (no_detour_right)")
    block = out[start : start + 4 + len(BINS) + 3]
    assert (
        block[1]
        == "      pairs failing each condition (alone): a shortest route crosses no region (condition a) 2238"
    )
    rows = block[3 : 3 + len(BINS)]
    assert [r.split()[0] for r in rows] == [b[0] for b in BINS]
    counts = [int(r.split()[2]) for r in rows]
    assert sum(counts) == 114 and all(n == 0 for n, b in zip(counts, BINS) if b[0] != "never")
    hint = next(line for line in block if line.startswith("      hint: "))
    assert "s9: ρ too high: every candidate pair has ρ ≥ 5.40;" in hint
    assert "room for pays 4, middle 5, never 5 more pairs" in hint
    assert "make the route around the regions cheaper: at most 3.99 m longer" in hint

    applied = apply_hint(root, hint)
    assert (applied["rid"], applied["how"], applied["axis"]) == ("cable", "deeper", "x")
    assert float(applied["new"]) < 2.0  # less than the office's own region: the hint's number
    result = build(root, tmp_path)
    assert result.exit_code == 0, result.output
    assert "every condition met" in result.output


def test_the_plain_failure_is_one_line_ending_with_the_next_step_which_builds(tmp_path):
    # The issue's case: scenario 7's fallen box on 1 m of the middle passage (the office has
    # 2.6 m), shared with scenario 8; every pair has a high ρ.
    root = office_with(tmp_path, 7, "box", [15, 2.6, 17, 3.6])
    edit_region(root, [8], "box", [15, 2.6, 17, 3.6])
    result = build(root, tmp_path)
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line]
    assert len(lines) == 1 and lines[0].startswith(
        "error: office-v2/s7, office-v2/s8: only 6 of 2352"
    )
    assert lines[0].endswith("; run with --explain for the ρ histogram")
    step = lines[0].split("; next: ", 1)[1]
    assert step.startswith("s7: ρ too high: every candidate pair has ρ ≥ 8.00;")
    # The other way, for the pairs that need the least change: a detour at most 3.99 × the
    # 1 m inside regions longer (a pair and its reverse count once, as pair choice has it).
    assert (
        "; or make the detour cheaper: at most 3.99 m longer than the shortest route for 2 pairs"
        in step
    )
    applied = apply_hint(root, step)
    assert (applied["rid"], applied["also"]) == ("box", "s8")
    result = build(root, tmp_path)
    assert result.exit_code == 0, result.output


def test_the_histogram_bins_follow_the_bands_open_and_closed_ends():
    edges = [1.44 - 1e-9, 1.44, 1.51 - 1e-9, 1.51, 3.99, 3.99 + 1e-9, 5.01, 5.01 + 1e-9]
    for value in [0.0, 0.7, *edges, 9.0, 1e6]:
        label = BINS[bin_of(value)][0]
        assert label == (rho_band(value) or "refused"), value
        lo, hi = BINS[bin_of(value)][1:]
        assert lo <= value <= hi
    assert LIMITS == {"pays": (None, 1.44), "middle": (1.51, 3.99), "never": (5.01, None)}


def test_the_docs_state_every_band_and_gap_as_pair_choice_applies_them():
    # docs/benchmark.md's table, row by row, against rho_band on each side of every edge.
    text = (ROOT / "docs" / "benchmark.md").read_text("utf-8")
    section = text.split("### ρ bands and shares", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| ([^|]*ρ [^|]*?) \| (?:\*\*(\w+)\*\*|refused)", section, re.MULTILINE)
    assert len(rows) == 5, rows
    for cond, band in rows:
        nums = [float(x) for x in re.findall(r"\d+\.\d+", cond)]
        lo_ok, hi_ok = (("≤" in cond.split("ρ")[0]), ("≤" in cond.split("ρ")[1]))
        if cond.startswith("ρ <"):
            inside, outside = [nums[0] - 1e-6], [nums[0]]
        elif cond.startswith("ρ >"):
            inside, outside = [nums[0] + 1e-6], [nums[0]]
        else:
            lo, hi = nums
            inside = [lo if lo_ok else lo + 1e-6, hi if hi_ok else hi - 1e-6]
            outside = [lo - 1e-6 if lo_ok else lo, hi + 1e-6 if hi_ok else hi]
        assert all(rho_band(v) == (band or None) for v in inside), cond
        assert all(rho_band(v) != (band or None) for v in outside), cond
    assert "is a preference, not a rule" in section and "**The cap is a rule.**" in section


@pytest.mark.parametrize(
    ("seg", "rect", "length"),
    [
        ((0, 0, 10, 0), (2, -1, 5, 1), 3.0),  # through
        ((0, 0, 10, 0), (2, 0, 5, 1), 3.0),  # along the rectangle's edge: shapely counts it
        ((3, 0, 3, 10), (2, 2, 5, 4), 2.0),
        ((0, 0, 10, 0), (12, -1, 15, 1), 0.0),
        ((0, 0, 3, 4), (0, 0, 10, 10), 5.0),
    ],
)
def test_a_segment_is_clipped_to_its_length_inside_a_rectangle(seg, rect, length):
    assert math.isclose(clip_length(seg, rect), length)


def test_explain_on_a_passing_folder_writes_what_the_plain_build_writes(tmp_path):
    root = tmp_path / "office-env"
    shutil.copytree(EXAMPLES / "office-env", root)
    plain = CliRunner().invoke(
        app, ["bench", "build", "--data", str(root), "--out", str(tmp_path / "a.json")]
    )
    explained = build(root, tmp_path, "--explain")
    assert plain.exit_code == 0 and explained.exit_code == 0, explained.output
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "p.json").read_bytes()
    out = explained.output.splitlines()
    assert "hint: " not in explained.output  # no group fails
    groups = [line for line in out if line.startswith("  s") and "pairs chosen" in line]
    assert [g.split(":")[0] for g in groups] == [
        "  s1, s2",
        "  s3, s4",
        "  s5, s6",
        "  s7, s8",
        "  s9",
    ]
    assert all("10 of 10 pairs chosen (ok)" in g for g in groups)
    assert out[-1].startswith("built problem set v2+office-env: 450 problems")


def test_a_pair_a_change_leaves_outside_every_region_has_no_band():
    # It would break condition (a); counted as 'never' (ρ = inf) it made a region hint that
    # fits no real pair, and its example divided by a length inside of 0.
    assert rho_band(NO_RHO) is None
    assert rho_band((math.inf, math.inf)) == "never"  # why NO_RHO is not (inf, inf)
